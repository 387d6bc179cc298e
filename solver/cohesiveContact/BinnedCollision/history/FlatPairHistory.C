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

#include "FlatPairHistory.H"
#include "collisionRecordsInPlace.H"
#include "CollidingParcel.H"
#include "HashTable.H"
#include "labelPair.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class ParcelType>
void Foam::FlatPairHistory<ParcelType>::takeFromRecords
(
    const UList<ParcelType*>& parcels,
    const labelUList& origIds,
    const binnedPairList& pairs
)
{
    const label nParcels = parcels.size();
    const label nPairs = pairs.size();

    spring_.setSize(nPairs);
    spring_ = Zero;
    state_.setSize(nPairs);
    state_ = 0;
    root_.setSize(nPairs);
    root_ = 0;

    // Local parcels by their global identity (origProc, origId): a table
    // by origId for those of this processor's origin (dense: the ids a
    // processor gives), a hash for the others; any other partner of a
    // record is a halo copy, whose pair stays in the records
    const label myProc = Pstream::myProcNo();
    label maxId = -1;
    for (label i = 0; i < nParcels; ++i)
    {
        if (parcels[i]->origProc() == myProc)
        {
            maxId = max(maxId, origIds[i]);
        }
    }
    const bool dense = (maxId < 4*nParcels + 1024);
    localById_.setSize(dense ? maxId + 1 : 0);
    localById_ = -1;
    HashTable<label, labelPair, Hash<labelPair>> local;
    for (label i = 0; i < nParcels; ++i)
    {
        const label proc = parcels[i]->origProc();
        if (dense && proc == myProc)
        {
            localById_[origIds[i]] = i;
        }
        else
        {
            local.insert(labelPair(proc, origIds[i]), i);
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
            parcels[i]->collisionRecords();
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
            const label slot =
                (k >= 0 && k != i) ? pairs.slot(min(i, k), max(i, k)) : -1;

            if (slot < 0)
            {
                keep.append(r);
                continue;
            }

            state_[slot] = 1;
            if (i < k)
            {
                spring_[slot] = rec.collisionData();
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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::FlatPairHistory<ParcelType>::FlatPairHistory()
:
    taken_(false),
    matchRecords_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
void Foam::FlatPairHistory<ParcelType>::take
(
    const UList<ParcelType*>& parcels,
    const labelUList& origIds,
    const binnedPairList& pairs
)
{
    if (!matchRecords_)
    {
        takeFromRecords(parcels, origIds, pairs);
    }
    taken_ = true;
}


template<class ParcelType>
void Foam::FlatPairHistory<ParcelType>::giveBack
(
    const UList<ParcelType*>& parcels,
    const binnedPairList& pairs
)
{
    const labelUList& start = pairs.start();
    const labelUList& neighbours = pairs.neighbours();
    const label nParcels = parcels.size();
    for (label i = 0; i < nParcels; ++i)
    {
        ParcelType& pA = *parcels[i];
        for (label s = start[i]; s < start[i + 1]; ++s)
        {
            if (!(state_[s] & 1))
            {
                continue;
            }
            ParcelType& pB = *parcels[neighbours[s]];

            auto& recA =
                pA.collisionRecords().matchPairRecord
                (
                    pB.origProc(),
                    pB.origId()
                );
            recA.collisionData() = spring_[s];
            recA.setUnaccessed();

            auto& recB =
                pB.collisionRecords().matchPairRecord
                (
                    pA.origProc(),
                    pA.origId()
                );
            recB.collisionData() = -spring_[s];
            recB.setUnaccessed();
        }
    }

    // (in the records' order of this pass: the cloud sorts them by
    // partner when it writes them)
    taken_ = false;
    matchRecords_ = true;
}


template<class ParcelType>
void Foam::FlatPairHistory<ParcelType>::expire()
{
    forAll(state_, s)
    {
        if (state_[s] == 1)
        {
            state_[s] = 0;
            spring_[s] = Zero;
            root_[s] = 0;
        }
        else
        {
            state_[s] &= 1;
        }
    }
}


template<class ParcelType>
Foam::label Foam::FlatPairHistory<ParcelType>::nContacts() const
{
    label n = 0;
    for (const unsigned char state : state_)
    {
        n += (state & 1);
    }
    return n;
}


// ************************************************************************* //
