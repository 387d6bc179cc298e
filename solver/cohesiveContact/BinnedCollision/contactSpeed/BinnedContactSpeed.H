/*---------------------------------------------------------------------------*\
    fbald: ultrasonic-vibration-assisted fluidized-bed CFD-DEM
-------------------------------------------------------------------------------
License
    This file is part of fbald.

    fbald is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    fbald is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with fbald.  If not, see <http://www.gnu.org/licenses/>.

Class
    Foam::BinnedContactSpeed

Group
    fbald cohesiveContact

Description
    binnedCollision's contact-speed bound: the largest contact speed
    (|U| + |omega| r) of the parcels that can touch another parcel within
    the fluid step, the speed whose impact a fast-path pair model resolves
    in its sub-cycles (not that of the fastest parcel of the cloud). Two
    parcels can touch within the step if their centre distance is below
    the sum of their radii and the pair model's separation distance plus
    twice the distance both travel at their present speeds (twice: the
    speeds change in the step). Parallel: with the parcels of other
    processors near this one's bounds (one exchange).

SourceFiles
    BinnedContactSpeed.C

\*---------------------------------------------------------------------------*/

#ifndef BinnedContactSpeed_H
#define BinnedContactSpeed_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class BinnedContactSpeed Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class BinnedContactSpeed
{
public:

    // Static Member Functions

        //- The largest contact speed of the cloud's parcels that can touch
        //  another one in this fluid step, for pairs that interact up to
        //  the given gap beyond the sum of their radii
        static scalar fastestToTouch
        (
            const CloudType& cloud,
            const scalar separation
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "BinnedContactSpeed.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
