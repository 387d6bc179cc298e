/*---------------------------------------------------------------------------*\
    fbald: ultrasonic-vibration-assisted fluidized-bed CFD-DEM
-------------------------------------------------------------------------------
Description
    Reading and range checks of contact-model coefficients: a missing entry
    or one out of its range stops with FatalIOError naming the entry.

\*---------------------------------------------------------------------------*/

#ifndef contactCoeffs_H
#define contactCoeffs_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactCoeffs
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
            << " in " << dict.name() << exit(FatalIOError);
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

} // End namespace contactCoeffs
} // End namespace Foam

#endif

// ************************************************************************* //
