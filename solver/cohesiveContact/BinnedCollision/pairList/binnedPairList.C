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

#include "binnedPairList.H"

#include <algorithm>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::binnedPairList::build
(
    const binnedCollisionDetail::binGrid& grid,
    const labelUList& binStart,
    const labelUList& binParcels,
    const UList<point>& positions,
    const scalar listRange
)
{
    const scalar listRangeSqr = sqr(listRange);
    const label nParcels = positions.size();

    buildPositions_ = positions;
    start_.setSize(nParcels + 1);
    neighbours_.clear();

    forAll(positions, i)
    {
        start_[i] = neighbours_.size();
        const point& x = positions[i];
        const label bi = grid.index(x.x(), 0);
        const label bj = grid.index(x.y(), 1);
        const label bk = grid.index(x.z(), 2);

        for (label k = max(bk - 1, 0); k <= min(bk + 1, grid.n[2] - 1); ++k)
        {
            for (label j = max(bj - 1, 0); j <= min(bj + 1, grid.n[1] - 1); ++j)
            {
                const label i0 = max(bi - 1, 0);
                const label i1 = min(bi + 1, grid.n[0] - 1);
                for (label ii = i0; ii <= i1; ++ii)
                {
                    const label b = grid.bin(ii, j, k);
                    for (label s = binStart[b]; s < binStart[b + 1]; ++s)
                    {
                        const label other = binParcels[s];
                        if
                        (
                            other > i
                         && magSqr(positions[other] - x) < listRangeSqr
                        )
                        {
                            neighbours_.append(other);
                        }
                    }
                }
            }
        }

        // Ascending order: the partners are visited in memory order
        SubList<label> row
        (
            neighbours_,
            neighbours_.size() - start_[i],
            start_[i]
        );
        std::sort(row.begin(), row.end());
    }
    start_[nParcels] = neighbours_.size();
}


Foam::scalar Foam::binnedPairList::maxDisplacementSqr
(
    const UList<point>& positions
) const
{
    scalar dispSqr = 0;
    forAll(positions, i)
    {
        dispSqr = max(dispSqr, magSqr(positions[i] - buildPositions_[i]));
    }
    return dispSqr;
}


Foam::label Foam::binnedPairList::slot(const label a, const label b) const
{
    const label* first = neighbours_.cdata() + start_[a];
    const label* last = neighbours_.cdata() + start_[a + 1];
    const label* it = std::lower_bound(first, last, b);
    return (it != last && *it == b) ? start_[a] + label(it - first) : -1;
}


// ************************************************************************* //
