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
    A scalar dictionary entry that must lie within bounds: a missing entry
    or one out of range stops with FatalIOError naming the entry and the
    range allowed. Header only; the model libraries share it.

\*---------------------------------------------------------------------------*/

#ifndef boundedEntry_H
#define boundedEntry_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Read a scalar that must lie in (lower, upper), bounds open or closed
inline scalar readBounded
(
    const dictionary& dict,
    const word& name,
    scalar lower,
    bool lowerClosed,
    scalar upper,
    bool upperClosed
)
{
    const scalar value = dict.get<scalar>(name);

    const bool aboveLower = lowerClosed ? value >= lower : value > lower;
    const bool belowUpper = upperClosed ? value <= upper : value < upper;

    if (!aboveLower || !belowUpper)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << name << "' = " << value << " is outside "
            << (lowerClosed ? "[" : "(") << lower << ", "
            << upper << (upperClosed ? "]" : ")")
            << ", the range allowed, in " << dict.name() << exit(FatalIOError);
    }

    return value;
}


//- As readBounded, with a default when the entry is absent
inline scalar readBoundedOrDefault
(
    const dictionary& dict,
    const word& name,
    scalar deflt,
    scalar lower,
    bool lowerClosed,
    scalar upper,
    bool upperClosed
)
{
    if (!dict.found(name))
    {
        return deflt;
    }
    return readBounded(dict, name, lower, lowerClosed, upper, upperClosed);
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
