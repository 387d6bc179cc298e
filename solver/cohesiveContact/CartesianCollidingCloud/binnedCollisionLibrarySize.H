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

Function
    Foam::binnedCollisionLibrarySize

Group
    fbald cohesiveContact

Description
    The size of a BinnedCollision<CloudType> as libfbaldCohesiveContact was
    compiled. An executable compiles the engine's templates it calls
    (CartesianCollidingCloud: setPositions, returnHistory) and its copies
    take precedence over the library's at run time; built against other
    headers than the library's, they would run on the library's engine with
    another layout of its members. CartesianCollidingCloud compares this
    size with its own.

SourceFiles
    binnedCollisionLibrarySize.C

\*---------------------------------------------------------------------------*/

#ifndef binnedCollisionLibrarySize_H
#define binnedCollisionLibrarySize_H

#include <cstddef>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- sizeof(BinnedCollision<CloudType>) in the library (defined there only,
//  for the clouds it builds the engine for)
template<class CloudType>
std::size_t binnedCollisionLibrarySize();

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
