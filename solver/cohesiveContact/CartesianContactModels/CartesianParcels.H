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
    Foam::CartesianParcels

Group
    fbald cohesiveContact

Description
    The parcels of one collision sub-step as binnedCollision hands them to
    a fast-path contact model: contiguous arrays in the engine's order of
    what a contact reads (Cartesian position, velocity, angular velocity,
    radius, mass, moment of inertia, each the parcel's own value) and the
    force and torque it adds, which the engine adds to the parcels once a
    sub-step. The loops over the neighbour list then read no parcel
    object but for its force ramp.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef CartesianParcels_H
#define CartesianParcels_H

#include "point.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class CartesianParcels Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
struct CartesianParcels
{
    //- The parcels (for what a model reads rarely: the force ramp)
    ParcelType* const* parcel;

    //- Position, velocity, angular velocity
    const point* x;
    const vector* U;
    const vector* omega;

    //- Radius d/2, mass, moment of inertia
    const scalar* r;
    const scalar* mass;
    const scalar* I;

    //- Contact force and torque of this sub-step, added to
    vector* f;
    vector* torque;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
