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
    Foam::BinnedHalo

Group
    fbald cohesiveContact

Description
    binnedCollision's halo exchange between processors. At a build every
    processor's mesh bounds are gathered and each parcel within the list
    range (maxInteractionDistance + skin) of another processor's bounds is
    listed for it; the listed parcels are sent whole (with their collision
    records, as pairCollision refers them) at a build, and between builds
    only their position, velocity and angular momentum (what a fast-path
    pair model reads that changes). The real parcels near the bounds are
    paired with the copies within the list range in compressed rows.

SourceFiles
    BinnedHalo.C

\*---------------------------------------------------------------------------*/

#ifndef BinnedHalo_H
#define BinnedHalo_H

#include "DynamicList.H"
#include "PtrList.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyMesh;

/*---------------------------------------------------------------------------*\
                         Class BinnedHalo Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
class BinnedHalo
{
    // Private data

        //- Mesh bounds of every processor at the last build
        List<boundBox> procBounds_;

        //- The parcels each processor receives as copies
        List<DynamicList<label>> sendLists_;

        //- The copies of this sub-step and their positions
        PtrList<ParcelType> copies_;
        DynamicList<point> positions_;

        //- Pairs of real parcels and copies, compressed rows
        DynamicList<label> start_;
        DynamicList<label> neighbours_;


public:

    // Member Functions

        //- At a build: choose the parcels (at these positions) to send,
        //  those within the list range of another processor's bounds
        void buildSendLists
        (
            const polyMesh& mesh,
            const UList<point>& positions,
            const scalar listRange
        );

        //- Send the listed parcels whole and receive the copies
        void exchange
        (
            const polyMesh& mesh,
            const UList<ParcelType*>& parcels,
            const UList<point>& positions
        );

        //- Between builds: send only the listed parcels' state
        void update
        (
            const UList<ParcelType*>& parcels,
            const UList<point>& positions
        );

        //- List the pairs of real parcels and copies within the list range
        void buildPairs
        (
            const UList<point>& positions,
            const scalar listRange
        );

        //- Whether the pairs match nParcels real parcels
        bool paired(const label nParcels) const
        {
            return start_.size() == nParcels + 1;
        }

        //- The copies and their positions this sub-step
        PtrList<ParcelType>& copies()
        {
            return copies_;
        }

        const UList<point>& positions() const
        {
            return positions_;
        }

        //- Row starts of the real-copy pairs, one per parcel and the end
        const labelUList& start() const
        {
            return start_;
        }

        //- The copies paired with each real parcel, row by row
        const labelUList& neighbours() const
        {
            return neighbours_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "BinnedHalo.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
