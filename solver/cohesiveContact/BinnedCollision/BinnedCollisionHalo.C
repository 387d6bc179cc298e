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
#include "PstreamBuffers.H"
#include "vectorTensorTransform.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::BinnedCollision<CloudType>::buildSendLists()
{
    const label nProcs = Pstream::nProcs();
    const label myProc = Pstream::myProcNo();

    procBounds_.setSize(nProcs);
    procBounds_[myProc] = boundBox(this->owner().mesh().points(), false);
    Pstream::gatherList(procBounds_);
    Pstream::scatterList(procBounds_);

    // Within range now, and still within range after moving skin/2
    const scalar rangeSqr = sqr(maxInteractionDistance_ + skin_);

    sendLists_.setSize(nProcs);
    forAll(sendLists_, proci)
    {
        sendLists_[proci].clear();
        if (proci == myProc)
        {
            continue;
        }
        forAll(positions_, i)
        {
            if
            (
                binnedCollisionDetail::distanceSqr
                (
                    procBounds_[proci],
                    positions_[i]
                ) < rangeSqr
            )
            {
                sendLists_[proci].append(i);
            }
        }
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::exchangeHalo()
{
    const polyMesh& mesh = this->owner().mesh();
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
            autoPtr<particle> copy(parcels_[i]->clone());
            parcelType& q = refCast<parcelType>(copy());
            q.prepareForInteractionListReferral(identity);
            // The position this sub-step sees (Cartesian sub-cycles move
            // parcels without updating their barycentric coordinates)
            toProc << q << positions_[i];
        }
    }

    pBufs.finishedSends();

    halo_.clear();
    haloPositions_.clear();

    DynamicList<parcelType*> received;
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
            parcelType* qPtr =
                typename parcelType::iNew(mesh)(fromProc).ptr();
            point x;
            fromProc >> x;
            haloPositions_.append(x);
            qPtr->correctAfterInteractionListReferral(0);
            received.append(qPtr);
        }
    }

    halo_.setSize(received.size());
    forAll(received, h)
    {
        halo_.set(h, received[h]);
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::updateHalo()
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
            const parcelType& p = *parcels_[send[k]];
            state[3*k] = positions_[send[k]];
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
        if (h + n > halo_.size())
        {
            FatalErrorInFunction
                << "processor " << proci << " sent " << n
                << " halo states, more than the copies it sent at the build"
                << abort(FatalError);
        }
        for (label k = 0; k < n; ++k, ++h)
        {
            haloPositions_[h] = state[3*k];
            halo_[h].U() = state[3*k + 1];
            halo_[h].angularMomentum() = state[3*k + 2];
        }
    }
    if (h != halo_.size())
    {
        FatalErrorInFunction
            << "received " << h << " halo states for " << halo_.size()
            << " halo copies" << abort(FatalError);
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::buildHaloLists()
{
    const scalar listRangeSqr = sqr(maxInteractionDistance_ + skin_);
    const label nParcels = parcels_.size();

    // Only parcels that other processors see can meet their halo copies
    boolList nearBoundary(nParcels, false);
    forAll(sendLists_, proci)
    {
        for (const label i : sendLists_[proci])
        {
            nearBoundary[i] = true;
        }
    }

    haloStart_.setSize(nParcels + 1);
    haloNeighbours_.clear();
    for (label i = 0; i < nParcels; ++i)
    {
        haloStart_[i] = haloNeighbours_.size();
        if (!nearBoundary[i])
        {
            continue;
        }
        const point& x = positions_[i];
        forAll(haloPositions_, h)
        {
            if (magSqr(haloPositions_[h] - x) < listRangeSqr)
            {
                haloNeighbours_.append(h);
            }
        }
    }
    haloStart_[nParcels] = haloNeighbours_.size();

    if (debug)
    {
        Pout<< "    " << typeName << ": " << halo_.size()
            << " halo copies, " << haloNeighbours_.size()
            << " listed real-halo pairs" << endl;
    }
}


// ************************************************************************* //
