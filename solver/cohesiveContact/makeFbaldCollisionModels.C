/*---------------------------------------------------------------------------*\
    fbald: ultrasonic-vibration-assisted fluidized-bed CFD-DEM
-------------------------------------------------------------------------------
Description
    Registers fbald's collision sub-models for the solver's cloud type,
    basicKinematicCollidingCloud, in the selection tables that live in
    liblagrangianIntermediate:
        pairHertzMindlinJKR   (PairModel)
        wallHertzMindlin      (WallModel)
        binnedCollision       (CollisionModel)

\*---------------------------------------------------------------------------*/

#include "basicKinematicCollidingCloud.H"

#include "PairHertzMindlinJKR.H"
#include "WallHertzMindlin.H"
#include "BinnedCollision.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makePairModelType(PairHertzMindlinJKR, basicKinematicCollidingCloud);
makeWallModelType(WallHertzMindlin, basicKinematicCollidingCloud);
makeCollisionModelType(BinnedCollision, basicKinematicCollidingCloud);


// ************************************************************************* //
