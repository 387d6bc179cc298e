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

#include "BinnedCollision.H"
#include "PairModel.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
bool Foam::BinnedCollision<CloudType>::useFlatHistory() const
{
    return
        flatHistoryEnabled_
     && externalPositions_
     && fastPair_;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::takeHistory()
{
    const bool kept = history_.kept();
    history_.take(parcels_, origIds_, pairList_);

    if (debug)
    {
        Info<< "    " << typeName << ": pair history of "
            << history_.nContacts() << " contacts in arrays"
            << (kept ? " (kept)" : "") << endl;
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::returnHistory()
{
    history_.giveBack(parcels_, pairList_);
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::pairInteraction()
{
    const scalar rangeSqr = sqr(maxInteractionDistance_);
    const PairModel<CloudType>& pairModel = pairModel_();

    // A model with the Cartesian fast path takes the positions computed
    // here; any other recomputes them from the barycentric coordinates
    const CartesianPairModel<CloudType>* fastPairPtr = fastPair_;

    const label nParcels = parcels_.size();

    if (history_.taken())
    {
        // The parcels' values in arrays (gatherParcels), one loop of the
        // model over the list, the forces added to the parcels (zero
        // before: the same sums in the same order)
        parcelF_.setSize(nParcels);
        parcelTorque_.setSize(nParcels);
        parcelF_ = Zero;
        parcelTorque_ = Zero;

        const CartesianParcels<parcelType> arrays
        {
            parcels_.cdata(),
            positions_.cdata(),
            parcelU_.cdata(),
            parcelOmega_.cdata(),
            parcelR_.cdata(),
            parcelMass_.cdata(),
            parcelI_.cdata(),
            parcelF_.data(),
            parcelTorque_.data()
        };
        fastPairPtr->evaluatePairs
        (
            arrays, pairList_.start(), pairList_.neighbours(), rangeSqr,
            history_.spring(), history_.state(), history_.root()
        );

        // In the cloud's order, the order of the parcels in memory
        for (const label i : engineIndex_)
        {
            parcelType& p = *parcels_[i];
            p.f() = parcelF_[i];
            p.torque() = parcelTorque_[i];
        }
    }

    const labelUList& start = pairList_.start();
    const labelUList& neighbours = pairList_.neighbours();
    for (label i = 0; !history_.taken() && i < nParcels; ++i)
    {
        const point& x = positions_[i];
        parcelType& pA = *parcels_[i];

        for (label s = start[i]; s < start[i + 1]; ++s)
        {
            const label j = neighbours[s];
            if (magSqr(positions_[j] - x) <= rangeSqr)
            {
                if (fastPairPtr)
                {
                    fastPairPtr->evaluatePair(pA, *parcels_[j], x, positions_[j]);
                }
                else
                {
                    pairModel.evaluatePair(pA, *parcels_[j]);
                }
            }
        }
    }

    // Real parcels against the halo copies from other processors
    if (halo_.paired(nParcels))
    {
        const labelUList& haloStart = halo_.start();
        const labelUList& haloNeighbours = halo_.neighbours();
        const UList<point>& haloPositions = halo_.positions();
        PtrList<parcelType>& copies = halo_.copies();

        for (label i = 0; i < nParcels; ++i)
        {
            const point& x = positions_[i];
            parcelType& pA = *parcels_[i];

            for (label s = haloStart[i]; s < haloStart[i + 1]; ++s)
            {
                const label h = haloNeighbours[s];
                if (magSqr(haloPositions[h] - x) <= rangeSqr)
                {
                    if (fastPairPtr)
                    {
                        fastPairPtr->evaluatePair
                        (
                            pA, copies[h], x, haloPositions[h]
                        );
                    }
                    else
                    {
                        pairModel.evaluatePair(pA, copies[h]);
                    }
                }
            }
        }
    }
}


// ************************************************************************* //
