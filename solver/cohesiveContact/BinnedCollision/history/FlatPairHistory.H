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
    Foam::FlatPairHistory

Group
    fbald cohesiveContact

Description
    binnedCollision's pair history in arrays during Cartesian sub-cycles:
    the contact history of the listed real-real pairs (binnedPairList),
    taken out of the parcels' collision records in neighbour-list order
    once a fluid step (and after a list build), used and expired there
    sub-step by sub-step by pairCollision's rules, and written back into
    the records at the end of the fluid step (before a list build); the
    cloud sorts each parcel's records by partner when it writes them, so
    that the written state depends on the contacts alone.
    When the next fluid step has the same parcels in the same order and no
    list build came between, the arrays are kept as they were written back
    (the records they wrote expire untouched after the first sub-step).

    Per pair: the tangential spring as the lower parcel's record holds it,
    the state (bit 1 in contact, bit 2 touched this sub-step) and the root
    sqrt(a) of the JKR contact radius of the last sub-step (the start of
    the next one's iteration).

SourceFiles
    FlatPairHistory.C

\*---------------------------------------------------------------------------*/

#ifndef FlatPairHistory_H
#define FlatPairHistory_H

#include "binnedPairList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class FlatPairHistory Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
class FlatPairHistory
{
    // Private data

        //- Per listed pair: spring, state and JKR root
        DynamicList<vector> spring_;
        DynamicList<unsigned char> state_;
        DynamicList<scalar> root_;

        //- Parcel index by origId of the parcels of this processor's
        //  origin (-1: none), while reading the records
        DynamicList<label> localById_;

        //- The history is in the arrays (not in the records)
        bool taken_;

        //- The arrays still hold what the records got at the last return
        bool matchRecords_;


    // Private Member Functions

        //- Read the arrays from the records (those of pairs in the list
        //  leave the records; pairs with halo copies stay there)
        void takeFromRecords
        (
            const UList<ParcelType*>& parcels,
            const labelUList& origIds,
            const binnedPairList& pairs
        );


public:

    // Constructors

        FlatPairHistory();


    // Member Functions

        //- Whether the history is in the arrays
        bool taken() const
        {
            return taken_;
        }

        //- Whether a take keeps the arrays as the last return left them
        bool kept() const
        {
            return matchRecords_;
        }

        //- The parcels or the pair list changed: the next take reads the
        //  records
        void invalidate()
        {
            matchRecords_ = false;
        }

        //- Take the history of the listed pairs into the arrays
        void take
        (
            const UList<ParcelType*>& parcels,
            const labelUList& origIds,
            const binnedPairList& pairs
        );

        //- Write the arrays back into the collision records (both parcels
        //  of a pair, unaccessed as after a sub-step)
        void giveBack
        (
            const UList<ParcelType*>& parcels,
            const binnedPairList& pairs
        );

        //- End of a sub-step: contacts not touched in it expire
        void expire();

        //- Number of pairs in contact
        label nContacts() const;

        //- The arrays, in pair-list order
        UList<vector>& spring()
        {
            return spring_;
        }

        UList<unsigned char>& state()
        {
            return state_;
        }

        UList<scalar>& root()
        {
            return root_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "FlatPairHistory.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
