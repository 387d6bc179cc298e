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
\*---------------------------------------------------------------------------*/

#include "binnedCollisionLibrarySize.H"
#include "basicKinematicCollidingCloud.H"
#include "BinnedCollision.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

template<class CloudType>
std::size_t Foam::binnedCollisionLibrarySize()
{
    return sizeof(BinnedCollision<CloudType>);
}


// The library's only engine (makeFbaldCollisionModels.C)
template std::size_t
Foam::binnedCollisionLibrarySize<Foam::basicKinematicCollidingCloud>();


// ************************************************************************* //
