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

#include <algorithm>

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
    const scalar listRangeSqr = sqr(listRange);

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
        buildPositions_ = positions_;
        arraysMatchRecords_ = false;
    }
    if (walls)
    {
        wallBuildPositions_ = positions_;
    }

    // Half neighbour list: j > i within the list range
    if (pairs)
    {
        addProfiling(pairList, "binnedCollision::lists::pairs");
        pairStart_.setSize(nParcels + 1);
        pairNeighbours_.clear();
        forAll(positions_, i)
        {
            pairStart_[i] = pairNeighbours_.size();
            const point& x = positions_[i];
            const label bi = grid.index(x.x(), 0);
            const label bj = grid.index(x.y(), 1);
            const label bk = grid.index(x.z(), 2);

            for (label k = max(bk - 1, 0); k <= min(bk + 1, grid.n[2] - 1); ++k)
            {
                for
                (
                    label j = max(bj - 1, 0);
                    j <= min(bj + 1, grid.n[1] - 1);
                    ++j
                )
                {
                    for
                    (
                        label ii = max(bi - 1, 0);
                        ii <= min(bi + 1, grid.n[0] - 1);
                        ++ii
                    )
                    {
                        const label b = grid.bin(ii, j, k);
                        for (label s = binStart[b]; s < binStart[b + 1]; ++s)
                        {
                            const label other = binParcels[s];
                            if
                            (
                                other > i
                             && magSqr(positions_[other] - x) < listRangeSqr
                            )
                            {
                                pairNeighbours_.append(other);
                            }
                        }
                    }
                }
            }

            // Ascending order: the parcels are visited in memory order
            SubList<label> row
            (
                pairNeighbours_,
                pairNeighbours_.size() - pairStart_[i],
                pairStart_[i]
            );
            std::sort(row.begin(), row.end());
        }
        pairStart_[nParcels] = pairNeighbours_.size();
    }

    if (walls)
    {
        addProfiling(wallList, "binnedCollision::lists::walls");
        buildWallLists(grid, binStart, binParcels, parcelBb);
    }

    if (pairs && Pstream::parRun())
    {
        addProfiling(sendList, "binnedCollision::lists::send");
        buildSendLists();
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
            << pairNeighbours_.size() << " listed pairs, "
            << wallNeighbours_.size() << " parcel-wall face candidates, "
            << nBins << " bins" << endl;
    }
}


// ************************************************************************* //
