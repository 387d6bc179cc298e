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
#include "profiling.H"
#include "WallModel.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::BinnedCollision<CloudType>::sortIntoBinOrder(labelList& binParcels)
{
    const label n = parcels_.size();

    // The per-parcel arrays gathered this sub-step (the history is back in
    // the records before a build)
    using binnedCollisionDetail::reorder;
    reorder(binParcels, parcels_);
    reorder(binParcels, origIds_);
    reorder(binParcels, positions_);
    reorder(binParcels, parcelU_);
    reorder(binParcels, parcelOmega_);
    reorder(binParcels, parcelR_);
    reorder(binParcels, parcelMass_);
    reorder(binParcels, parcelI_);

    labelList newIndex(n);
    forAll(binParcels, s)
    {
        newIndex[binParcels[s]] = s;
        binParcels[s] = s;
    }
    for (label& i : engineIndex_)
    {
        i = newIndex[i];
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::buildLists
(
    const bool pairs,
    const bool walls
)
{
    using binnedCollisionDetail::binGrid;

    checkSizes();

    const label nParcels = parcels_.size();
    const scalar listRange = maxInteractionDistance_ + skin_;

    // Bins over the parcels only (a bed fills a small part of its column);
    // wall faces outside these bins have no candidates
    boundBox bb;
    if (nParcels)
    {
        bb.add(positions_);
    }
    else
    {
        bb.add(point::zero);
    }
    const boundBox parcelBb(bb);
    addProfiling(bins, "binnedCollision::lists::bins");
    const binGrid grid(bb, binSize_, max(label(64)*nParcels, label(100000)));
    const label nBins = grid.size();

    labelList binStart;
    labelList binParcels;
    binnedCollisionDetail::sortIntoBins(grid, positions_, binStart, binParcels);
    if (pairs)
    {
        sortIntoBinOrder(binParcels);
    }
    endProfiling(bins);

    if (pairs)
    {
        addProfiling(pairList, "binnedCollision::lists::pairs");
        history_.invalidate();
        pairList_.build(grid, binStart, binParcels, positions_, listRange);
    }

    if (walls)
    {
        addProfiling(wallList, "binnedCollision::lists::walls");

        // A parcel's reach: its effective radius plus the skin
        scalarList reach(nParcels);
        forAll(parcels_, i)
        {
            reach[i] = wallModel_->pREff(*parcels_[i]) + skin_;
        }
        walls_.build
        (
            this->owner().mesh(), grid, binStart, binParcels, parcelBb,
            positions_, reach
        );
    }

    if (pairs && Pstream::parRun())
    {
        addProfiling(sendList, "binnedCollision::lists::send");
        halo_.buildSendLists(this->owner().mesh(), positions_, listRange);
    }

    valid_ = true;
    if (pairs)
    {
        ++nBuilds_;
    }

    if (debug)
    {
        Info<< "    " << typeName << ": " << (pairs ? "" : "wall ")
            << "list build " << nBuilds_ << " at sub-step " << nSteps_
            << ": " << nParcels << " parcels, "
            << pairList_.size() << " listed pairs, "
            << walls_.neighbours().size() << " parcel-wall face candidates, "
            << nBins << " bins" << endl;
    }
}


// ************************************************************************* //
