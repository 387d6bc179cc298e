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

Description
    binnedCollision's bins: a uniform grid over a box with bins no smaller
    than a given edge, points sorted into them in compressed rows, and the
    distance of a point from a box (which processors' bounds a parcel is
    near).

\*---------------------------------------------------------------------------*/

#ifndef binGrid_H
#define binGrid_H

#include "boundBox.H"
#include "labelList.H"
#include "SubList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace binnedCollisionDetail
{

//- A uniform grid of bins over a box
struct binGrid
{
    point origin;
    vector width;
    label n[3];

    binGrid(const boundBox& bb, const scalar minWidth, const label maxBins)
    :
        origin(bb.min())
    {
        const vector span = bb.span();
        scalar w = minWidth;
        for (;;)
        {
            label total = 1;
            for (direction d = 0; d < 3; ++d)
            {
                n[d] = max(label(1), label(span[d]/w));
                total *= n[d];
            }
            if (total <= maxBins)
            {
                break;
            }
            w *= 1.25;
        }
        for (direction d = 0; d < 3; ++d)
        {
            width[d] = max(span[d]/n[d], w);
        }
    }

    label index(const scalar x, const direction d) const
    {
        const label i = label(floor((x - origin[d])/width[d]));
        return min(max(i, label(0)), n[d] - 1);
    }

    label size() const
    {
        return n[0]*n[1]*n[2];
    }

    label bin(const label i, const label j, const label k) const
    {
        return i + n[0]*(j + n[1]*k);
    }

    label bin(const point& x) const
    {
        return bin(index(x.x(), 0), index(x.y(), 1), index(x.z(), 2));
    }
};

//- Sort points into the bins of a grid: the points of bin b are
//  members[binStart[b]] .. members[binStart[b + 1] - 1], in ascending order
inline void sortIntoBins
(
    const binGrid& grid,
    const UList<point>& points,
    labelList& binStart,
    labelList& members
)
{
    const label nBins = grid.size();
    labelList pointBin(points.size());
    binStart.setSize(nBins + 1);
    binStart = 0;
    forAll(points, i)
    {
        pointBin[i] = grid.bin(points[i]);
        ++binStart[pointBin[i] + 1];
    }
    for (label b = 0; b < nBins; ++b)
    {
        binStart[b + 1] += binStart[b];
    }
    members.setSize(points.size());
    labelList cursor(SubList<label>(binStart, nBins));
    forAll(pointBin, i)
    {
        members[cursor[pointBin[i]]++] = i;
    }
}


//- Squared distance of a point from a box (zero inside)
inline scalar distanceSqr(const boundBox& bb, const point& x)
{
    scalar d2 = 0;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar below = bb.min()[d] - x[d];
        const scalar above = x[d] - bb.max()[d];
        d2 += sqr(max(max(below, above), scalar(0)));
    }
    return d2;
}

//- Reorder a list of the parcels' values so that entry s holds the
//  value of parcel order[s] (a list of another size is left alone)
template<class ListType>
inline void reorder(const labelUList& order, ListType& values)
{
    if (values.size() != order.size())
    {
        return;
    }
    const ListType old(values);
    forAll(order, s)
    {
        values[s] = old[order[s]];
    }
}


} // End namespace binnedCollisionDetail
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
