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
    Reading and range checks of contact-model coefficients: a missing entry
    or one out of its range stops with FatalIOError naming the entry.

\*---------------------------------------------------------------------------*/

#ifndef contactCoeffs_H
#define contactCoeffs_H

#include "dictionary.H"
#include "boundedEntry.H"
#include "JKRContactLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactCoeffs
{

// The bounded reads every model library shares (boundedEntry.H)
using Foam::readBounded;
using Foam::readBoundedOrDefault;


//- Read the JKR convention entry (edem or hysteretic)
inline JKRContactLaw::convention readConvention
(
    const dictionary& dict,
    const word& name = "convention"
)
{
    if (!dict.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << name << "' is missing in " << dict.name()
            << ": allowed values are edem (EDEM's one-curve JKR) and"
            << " hysteretic" << exit(FatalIOError);
    }

    const word value(dict.get<word>(name));

    typedef JKRContactLaw::convention convention;
    if (value == JKRContactLaw::conventionName(convention::edem))
    {
        return convention::edem;
    }
    if (value == JKRContactLaw::conventionName(convention::hysteretic))
    {
        return convention::hysteretic;
    }

    FatalIOErrorInFunction(dict)
        << "Entry '" << name << "' = " << value << " in " << dict.name()
        << " is not one of the allowed values edem, hysteretic"
        << exit(FatalIOError);

    return JKRContactLaw::convention::edem;
}

} // End namespace contactCoeffs
} // End namespace Foam

#endif

// ************************************************************************* //
