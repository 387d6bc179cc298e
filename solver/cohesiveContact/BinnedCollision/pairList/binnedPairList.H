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
    Foam::binnedPairList

Group
    fbald cohesiveContact

Description
    binnedCollision's half neighbour list: the pairs i < j of parcels whose
    centres were within the list range (maxInteractionDistance + skin) at
    the build, found through the 27 bins around each parcel's bin, in
    compressed rows with each row ascending (the partners are visited in
    memory order), and the positions of that build, against which the list
    is judged stale.

SourceFiles
    binnedPairList.C

\*---------------------------------------------------------------------------*/

#ifndef binnedPairList_H
#define binnedPairList_H

#include "binGrid.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class binnedPairList Declaration
\*---------------------------------------------------------------------------*/

class binnedPairList
{
    // Private data

        //- Row starts (one per parcel, and the end) and the partners
        DynamicList<label> start_;
        DynamicList<label> neighbours_;

        //- The parcels' positions at the build
        DynamicList<point> buildPositions_;


public:

    // Member Functions

        //- Build from the parcels' positions sorted into the grid's bins
        //  (sortIntoBins), the grid's bins no smaller than listRange
        void build
        (
            const binnedCollisionDetail::binGrid& grid,
            const labelUList& binStart,
            const labelUList& binParcels,
            const UList<point>& positions,
            const scalar listRange
        );

        //- Largest squared displacement of a parcel since the build
        scalar maxDisplacementSqr(const UList<point>& positions) const;

        //- The entry of the pair (a, b), a < b, or -1 if not listed
        label slot(const label a, const label b) const;

        //- Row starts, one per parcel and the end
        const labelUList& start() const
        {
            return start_;
        }

        //- The partners, row by row
        const labelUList& neighbours() const
        {
            return neighbours_;
        }

        //- Number of listed pairs
        label size() const
        {
            return neighbours_.size();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
