/*---------------------------------------------------------------------------*\
    fbald: ultrasonic-vibration-assisted fluidized-bed CFD-DEM
-------------------------------------------------------------------------------
Typedef
    Foam::basicCartesianCollidingCloud

Description
    The solver's cloud: upstream's basicKinematicCollidingCloud with
    Cartesian DEM sub-cycles (CartesianCollidingCloud). Every sub-model
    (collision, forces, injection, patch interaction) is the one built for
    basicKinematicCollidingCloud.

\*---------------------------------------------------------------------------*/

#ifndef basicCartesianCollidingCloud_H
#define basicCartesianCollidingCloud_H

#include "basicKinematicCollidingCloud.H"
#include "CartesianCollidingCloud.H"

namespace Foam
{
    typedef CartesianCollidingCloud<basicKinematicCollidingCloud>
        basicCartesianCollidingCloud;
}

#endif

// ************************************************************************* //
