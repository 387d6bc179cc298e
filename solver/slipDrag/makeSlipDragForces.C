/*---------------------------------------------------------------------------*\
    fbald: ultrasonic-vibration-assisted fluidized-bed CFD-DEM
-------------------------------------------------------------------------------
Description
    Registers ErgunWenYuSlipDrag as a particle force of the solver's cloud
    (basicKinematicCollidingCloud).

\*---------------------------------------------------------------------------*/

#include "basicKinematicCollidingCloud.H"
#include "ErgunWenYuSlipDragForce.H"

makeParticleForceModelType(ErgunWenYuSlipDragForce, basicKinematicCollidingCloud);

// ************************************************************************* //
