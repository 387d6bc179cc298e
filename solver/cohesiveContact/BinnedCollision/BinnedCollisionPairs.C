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
#include "collisionRecordsInPlace.H"

#include <algorithm>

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
    if (!arraysMatchRecords_)
    {
        takeHistoryFromRecords();
    }
    historyTaken_ = true;

    if (debug)
    {
        label nContacts = 0;
        for (const unsigned char state : pairState_)
        {
            nContacts += (state & 1);
        }
        Info<< "    " << typeName << ": pair history of " << nContacts
            << " contacts in arrays" << (arraysMatchRecords_ ? " (kept)" : "")
            << endl;
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::takeHistoryFromRecords()
{
    const label nParcels = parcels_.size();
    const label nPairs = pairNeighbours_.size();

    pairSpring_.setSize(nPairs);
    pairSpring_ = Zero;
    pairState_.setSize(nPairs);
    pairState_ = 0;
    pairRoot_.setSize(nPairs);
    pairRoot_ = 0;

    // Local parcels by their global identity (origProc, origId): a table
    // by origId for those of this processor's origin (dense: the ids a
    // processor gives), a hash for the others; any other partner of a
    // record is a halo copy, whose pair stays in the records
    const label myProc = Pstream::myProcNo();
    label maxId = -1;
    for (label i = 0; i < nParcels; ++i)
    {
        if (parcels_[i]->origProc() == myProc)
        {
            maxId = max(maxId, origIds_[i]);
        }
    }
    const bool dense = (maxId < 4*nParcels + 1024);
    localById_.setSize(dense ? maxId + 1 : 0);
    localById_ = -1;
    HashTable<label, labelPair, Hash<labelPair>> local;
    for (label i = 0; i < nParcels; ++i)
    {
        const label proc = parcels_[i]->origProc();
        if (dense && proc == myProc)
        {
            localById_[origIds_[i]] = i;
        }
        else
        {
            local.insert(labelPair(proc, origIds_[i]), i);
        }
    }
    auto localIndex = [&](const label proc, const label id)
    {
        if (dense && proc == myProc)
        {
            return id >= 0 && id <= maxId ? localById_[id] : label(-1);
        }
        return local.lookup(labelPair(proc, id), -1);
    };

    DynamicList<label> keep;
    for (label i = 0; i < nParcels; ++i)
    {
        collisionRecordList& records =
            parcels_[i]->collisionRecords();
        const auto& pairRecords = records.pairRecords();
        if (pairRecords.empty())
        {
            continue;
        }

        keep.clear();
        forAll(pairRecords, r)
        {
            const auto& rec = pairRecords[r];
            const label k =
                localIndex(rec.origProcOfOther(), rec.origIdOfOther());

            // The pair's entry in the lower parcel's sorted row
            label slot = -1;
            if (k >= 0 && k != i)
            {
                const label a = min(i, k);
                const label b = max(i, k);
                const label* first = pairNeighbours_.cdata() + pairStart_[a];
                const label* last =
                    pairNeighbours_.cdata() + pairStart_[a + 1];
                const label* it = std::lower_bound(first, last, b);
                if (it != last && *it == b)
                {
                    slot = pairStart_[a] + label(it - first);
                }
            }

            if (slot < 0)
            {
                keep.append(r);
                continue;
            }

            pairState_[slot] = 1;
            if (i < k)
            {
                pairSpring_[slot] = rec.collisionData();
            }
        }

        if (keep.size() < pairRecords.size())
        {
            // The records left: those of pairs outside the arrays (keep
            // is in record order)
            label q = 0;
            collisionRecordsInPlace::keepIf
            (
                pairRecords,
                [&](const label r)
                {
                    if (q < keep.size() && keep[q] == r)
                    {
                        ++q;
                        return true;
                    }
                    return false;
                }
            );
        }
    }

}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::returnHistory()
{
    const label nParcels = parcels_.size();
    for (label i = 0; i < nParcels; ++i)
    {
        parcelType& pA = *parcels_[i];
        for (label s = pairStart_[i]; s < pairStart_[i + 1]; ++s)
        {
            if (!(pairState_[s] & 1))
            {
                continue;
            }
            parcelType& pB = *parcels_[pairNeighbours_[s]];

            auto& recA =
                pA.collisionRecords().matchPairRecord
                (
                    pB.origProc(),
                    pB.origId()
                );
            recA.collisionData() = pairSpring_[s];
            recA.setUnaccessed();

            auto& recB =
                pB.collisionRecords().matchPairRecord
                (
                    pA.origProc(),
                    pA.origId()
                );
            recB.collisionData() = -pairSpring_[s];
            recB.setUnaccessed();
        }
    }

    for (label i = 0; i < nParcels; ++i)
    {
        collisionRecordsInPlace::sortByPartner
        (
            parcels_[i]->collisionRecords().pairRecords()
        );
    }

    historyTaken_ = false;
    arraysMatchRecords_ = true;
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

    if (historyTaken_)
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
            arrays, pairStart_, pairNeighbours_, rangeSqr,
            pairSpring_, pairState_, pairRoot_
        );

        for (label i = 0; i < nParcels; ++i)
        {
            parcelType& p = *parcels_[i];
            p.f() = parcelF_[i];
            p.torque() = parcelTorque_[i];
        }
    }

    for (label i = 0; !historyTaken_ && i < nParcels; ++i)
    {
        const point& x = positions_[i];
        parcelType& pA = *parcels_[i];

        for (label s = pairStart_[i]; s < pairStart_[i + 1]; ++s)
        {
            const label j = pairNeighbours_[s];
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
    if (haloStart_.size() == nParcels + 1)
    {
        for (label i = 0; i < nParcels; ++i)
        {
            const point& x = positions_[i];
            parcelType& pA = *parcels_[i];

            for (label s = haloStart_[i]; s < haloStart_[i + 1]; ++s)
            {
                const label h = haloNeighbours_[s];
                if (magSqr(haloPositions_[h] - x) <= rangeSqr)
                {
                    if (fastPairPtr)
                    {
                        fastPairPtr->evaluatePair
                        (
                            pA, halo_[h], x, haloPositions_[h]
                        );
                    }
                    else
                    {
                        pairModel.evaluatePair(pA, halo_[h]);
                    }
                }
            }
        }
    }
}


// ************************************************************************* //
