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
    Foam::CartesianPairModel

Group
    fbald cohesiveContact

Description
    The fast path of a pair model for binnedCollision: the contact of a
    pair at Cartesian positions the engine computes once a sub-step, with
    the pair's history in the collision records or in the engine's arrays,
    and what the engine needs for its range and its sub-cycle count. A pair
    model implements it beside PairModel; the engine calls any other pair
    model through PairModel (positions from the barycentric coordinates,
    history in the records).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef CartesianPairModel_H
#define CartesianPairModel_H

#include "point.H"
#include "label.H"
#include "UList.H"
#include "CartesianParcels.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class CartesianPairModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CartesianPairModel
{
public:

    typedef typename CloudType::parcelType parcelType;


    //- Destructor
    virtual ~CartesianPairModel() = default;


    // Member Functions

        //- Largest centre gap beyond rA + rB at which a pair of the cloud
        //  still interacts
        virtual scalar separationDistance() const = 0;

        //- Sub-cycles for an impact at speed UMagMax (the fastest parcel
        //  that can touch another within the fluid step)
        virtual label nSubCycles(const scalar UMagMax) const = 0;

        //- Contact of a pair at the positions xA, xB, history in the
        //  collision records
        virtual void evaluatePair
        (
            parcelType& pA,
            parcelType& pB,
            const point& xA,
            const point& xB
        ) const = 0;

        //- The same with the history in the engine's arrays: the
        //  tangential spring as pA's record holds it, the state (bit 1: in
        //  contact, as a record's existence; bit 2: touched this sub-step,
        //  as a record's access) and a root the model may keep from one
        //  sub-step to the next (0: none)
        virtual void evaluatePair
        (
            parcelType& pA,
            parcelType& pB,
            const point& xA,
            const point& xB,
            vector& spring,
            unsigned char& state,
            scalar& root
        ) const = 0;

        //- Every listed pair of a sub-step, history in the engine's
        //  arrays: the pairs (i, neighbours[s]) for s in
        //  [start[i], start[i+1]) whose centres lie within sqrt(rangeSqr),
        //  each as evaluatePair with the history of entry s; forces and
        //  torques added to parcels.f and parcels.torque
        virtual void evaluatePairs
        (
            const CartesianParcels<parcelType>& parcels,
            const UList<label>& start,
            const UList<label>& neighbours,
            const scalar rangeSqr,
            UList<vector>& spring,
            UList<unsigned char>& state,
            UList<scalar>& root
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
