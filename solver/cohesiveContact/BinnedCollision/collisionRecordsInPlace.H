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

Namespace
    Foam::collisionRecordsInPlace

Description
    In-place forms of the collision-record list operations the engine runs
    every sub-step. CollisionRecordList::update() copies both lists into new
    ones on every call, and rebuilding a list to drop the records taken into
    arrays allocates four fields; these keep the lists' storage (and so the
    capacity the records grow back into), with the same records in the same
    order as a result. The lists are reached through their read-only
    accessors: the record list owns no other state that this bypasses.

\*---------------------------------------------------------------------------*/

#ifndef collisionRecordsInPlace_H
#define collisionRecordsInPlace_H

#include "DynamicList.H"

#include <algorithm>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace collisionRecordsInPlace
{

//- The writable list behind a record list's read-only accessor
template<class Record>
inline DynamicList<Record>& writable(const DynamicList<Record>& records)
{
    return const_cast<DynamicList<Record>&>(records);
}


//- Keep the records whose pred(k) holds, in order, in the same storage
template<class Record, class Pred>
inline void keepIf(const DynamicList<Record>& readOnly, Pred pred)
{
    DynamicList<Record>& records = writable(readOnly);
    label kept = 0;
    forAll(records, k)
    {
        if (pred(k))
        {
            if (kept != k)
            {
                records[kept] = records[k];
            }
            ++kept;
        }
    }
    records.setSize(kept);
}


//- Records accessed in this sub-step stay, marked unaccessed; the others
//  expire
template<class Record>
inline void keepAccessed(const DynamicList<Record>& readOnly)
{
    keepIf(readOnly, [&](const label k){ return readOnly[k].accessed(); });
    for (Record& record : writable(readOnly))
    {
        record.setUnaccessed();
    }
}


//- CollisionRecordList::update() in place
template<class RecordList>
inline void expire(RecordList& list)
{
    keepAccessed(list.pairRecords());
    keepAccessed(list.wallRecords());
}


//- Pair records in their partners' order (origin processor, then id): the
//  written records are then a function of the contacts alone, not of the
//  order the engine happened to visit the pairs in, so a restart writes
//  what an uninterrupted run writes
template<class Record>
inline void sortByPartner(const DynamicList<Record>& readOnly)
{
    if (readOnly.size() < 2)
    {
        return;
    }
    DynamicList<Record>& records = writable(readOnly);
    std::sort
    (
        records.begin(),
        records.end(),
        [](const Record& a, const Record& b)
        {
            return
                a.origProcOfOther() < b.origProcOfOther()
             || (
                    a.origProcOfOther() == b.origProcOfOther()
                 && a.origIdOfOther() < b.origIdOfOther()
                );
        }
    );
}

} // End namespace collisionRecordsInPlace
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
