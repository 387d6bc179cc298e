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

#include "BinnedHalo.H"
#include "polyMesh.H"
#include "PstreamBuffers.H"
#include "vectorTensorTransform.H"
#include "binGrid.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
void Foam::BinnedHalo<ParcelType>::buildSendLists
(
    const polyMesh& mesh,
    const UList<point>& positions,
    const scalar listRange
)
{
    const label nProcs = Pstream::nProcs();
    const label myProc = Pstream::myProcNo();

    procBounds_.setSize(nProcs);
    procBounds_[myProc] = boundBox(mesh.points(), false);
    Pstream::gatherList(procBounds_);
    Pstream::scatterList(procBounds_);

    // Within range now, and still within range after moving skin/2
    const scalar rangeSqr = sqr(listRange);

    sendLists_.setSize(nProcs);
    forAll(sendLists_, proci)
    {
        sendLists_[proci].clear();
        if (proci == myProc)
        {
            continue;
        }
        forAll(positions, i)
        {
            if
            (
                binnedCollisionDetail::distanceSqr
                (
                    procBounds_[proci],
                    positions[i]
                ) < rangeSqr
            )
            {
                sendLists_[proci].append(i);
            }
        }
    }
}


template<class ParcelType>
void Foam::BinnedHalo<ParcelType>::exchange
(
    const polyMesh& mesh,
    const UList<ParcelType*>& parcels,
    const UList<point>& positions
)
{
    const label myProc = Pstream::myProcNo();
    const vectorTensorTransform identity;

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);

    forAll(sendLists_, proci)
    {
        if (proci == myProc)
        {
            continue;
        }
        UOPstream toProc(proci, pBufs);
        const labelList& send = sendLists_[proci];
        toProc << send.size();
        for (const label i : send)
        {
            // A copy with its position stored in place of the barycentric
            // coordinates, as pairCollision refers particles
            autoPtr<particle> copy(parcels[i]->clone());
            ParcelType& q = refCast<ParcelType>(copy());
            q.prepareForInteractionListReferral(identity);
            // The position this sub-step sees (Cartesian sub-cycles move
            // parcels without updating their barycentric coordinates)
            toProc << q << positions[i];
        }
    }

    pBufs.finishedSends();

    copies_.clear();
    positions_.clear();

    DynamicList<ParcelType*> received;
    forAll(sendLists_, proci)
    {
        if (proci == myProc)
        {
            continue;
        }
        UIPstream fromProc(proci, pBufs);
        label n = 0;
        fromProc >> n;
        for (label k = 0; k < n; ++k)
        {
            ParcelType* qPtr =
                typename ParcelType::iNew(mesh)(fromProc).ptr();
            point x;
            fromProc >> x;
            positions_.append(x);
            qPtr->correctAfterInteractionListReferral(0);
            received.append(qPtr);
        }
    }

    copies_.setSize(received.size());
    forAll(received, h)
    {
        copies_.set(h, received[h]);
    }
}


template<class ParcelType>
void Foam::BinnedHalo<ParcelType>::update
(
    const UList<ParcelType*>& parcels,
    const UList<point>& positions
)
{
    const label myProc = Pstream::myProcNo();

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);

    forAll(sendLists_, proci)
    {
        if (proci == myProc)
        {
            continue;
        }
        const labelList& send = sendLists_[proci];
        List<vector> state(3*send.size());
        forAll(send, k)
        {
            const ParcelType& p = *parcels[send[k]];
            state[3*k] = positions[send[k]];
            state[3*k + 1] = p.U();
            state[3*k + 2] = p.angularMomentum();
        }
        UOPstream toProc(proci, pBufs);
        toProc << state;
    }

    pBufs.finishedSends();

    // The copies arrive in the order of the last whole exchange
    label h = 0;
    forAll(sendLists_, proci)
    {
        if (proci == myProc)
        {
            continue;
        }
        UIPstream fromProc(proci, pBufs);
        const List<vector> state(fromProc);
        const label n = state.size()/3;
        if (h + n > copies_.size())
        {
            FatalErrorInFunction
                << "processor " << proci << " sent " << n
                << " halo states, more than the copies it sent at the build"
                << abort(FatalError);
        }
        for (label k = 0; k < n; ++k, ++h)
        {
            positions_[h] = state[3*k];
            copies_[h].U() = state[3*k + 1];
            copies_[h].angularMomentum() = state[3*k + 2];
        }
    }
    if (h != copies_.size())
    {
        FatalErrorInFunction
            << "received " << h << " halo states for " << copies_.size()
            << " halo copies" << abort(FatalError);
    }
}


template<class ParcelType>
void Foam::BinnedHalo<ParcelType>::buildPairs
(
    const UList<point>& positions,
    const scalar listRange
)
{
    const scalar listRangeSqr = sqr(listRange);
    const label nParcels = positions.size();

    // Only parcels that other processors see can meet their halo copies
    boolList nearBoundary(max(nParcels, label(0)), false);
    forAll(sendLists_, proci)
    {
        for (const label i : sendLists_[proci])
        {
            nearBoundary[i] = true;
        }
    }

    start_.setSize(nParcels + 1);
    neighbours_.clear();
    for (label i = 0; i < nParcels; ++i)
    {
        start_[i] = neighbours_.size();
        if (!nearBoundary[i])
        {
            continue;
        }
        const point& x = positions[i];
        forAll(positions_, h)
        {
            if (magSqr(positions_[h] - x) < listRangeSqr)
            {
                neighbours_.append(h);
            }
        }
    }
    start_[nParcels] = neighbours_.size();
}


// ************************************************************************* //
