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

#include "JKRContactLaw.H"
#include "mathematicalConstants.H"

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::scalar Foam::JKRContactLaw::Estar
(
    scalar E1,
    scalar nu1,
    scalar E2,
    scalar nu2
)
{
    return 1.0/((1.0 - sqr(nu1))/E1 + (1.0 - sqr(nu2))/E2);
}


Foam::scalar Foam::JKRContactLaw::Gstar
(
    scalar E1,
    scalar nu1,
    scalar E2,
    scalar nu2
)
{
    return
        1.0
       /(
            2.0*(2.0 - nu1)*(1.0 + nu1)/E1
          + 2.0*(2.0 - nu2)*(1.0 + nu2)/E2
        );
}


Foam::scalar Foam::JKRContactLaw::beta(scalar e)
{
    const scalar lnE = log(e);
    return lnE/sqrt(sqr(lnE) + sqr(pi));
}


Foam::scalar Foam::JKRContactLaw::contactRadius
(
    scalar delta,
    scalar Rstar,
    scalar Estar,
    scalar gamma
)
{
    if (gamma <= 0)
    {
        return sqrt(Rstar*max(delta, scalar(0)));
    }

    const scalar c = 2.0*sqrt(pi*gamma/Estar);

    return contactRadiusCohesive(delta, Rstar, c, cbrt(c*Rstar));
}


Foam::scalar Foam::JKRContactLaw::contactRadiusCohesive
(
    scalar delta,
    scalar Rstar,
    scalar c,
    scalar u
)
{
    const scalar x = contactRootCohesive(delta, Rstar, c, u, 0);
    return x*x;
}


Foam::scalar Foam::JKRContactLaw::overlap
(
    scalar a,
    scalar Rstar,
    scalar Estar,
    scalar gamma
)
{
    return a*a/Rstar - sqrt(4.0*pi*gamma*a/Estar);
}


Foam::scalar Foam::JKRContactLaw::separationRadius
(
    scalar Rstar,
    scalar Estar,
    scalar gamma
)
{
    return cbrt(pi*gamma*sqr(Rstar)/(4.0*Estar));
}


Foam::scalar Foam::JKRContactLaw::separationOverlap
(
    scalar Rstar,
    scalar Estar,
    scalar gamma
)
{
    if (gamma <= 0)
    {
        return 0;
    }

    return overlap(separationRadius(Rstar, Estar, gamma), Rstar, Estar, gamma);
}


const char* Foam::JKRContactLaw::conventionName(convention c)
{
    return c == convention::edem ? "edem" : "hysteretic";
}


Foam::scalar Foam::JKRContactLaw::releaseOverlap
(
    convention c,
    scalar Rstar,
    scalar Estar,
    scalar gamma
)
{
    return
        c == convention::edem
      ? edemGapOverlap(Rstar, Estar, gamma)
      : separationOverlap(Rstar, Estar, gamma);
}


Foam::scalar Foam::JKRContactLaw::edemGapRadius
(
    scalar Rstar,
    scalar Estar,
    scalar gamma
)
{
    return
        cbrt
        (
            4.5*pi*gamma*sqr(Rstar)/Estar*(0.75 - 1.0/sqrt(2.0))
        );
}


Foam::scalar Foam::JKRContactLaw::edemGapOverlap
(
    scalar Rstar,
    scalar Estar,
    scalar gamma
)
{
    if (gamma <= 0)
    {
        return 0;
    }

    return overlap(edemGapRadius(Rstar, Estar, gamma), Rstar, Estar, gamma);
}


Foam::scalar Foam::JKRContactLaw::rayleighTime
(
    scalar R,
    scalar rho,
    scalar E,
    scalar nu
)
{
    const scalar G = E/(2.0*(1.0 + nu));
    return pi*R*sqrt(rho/G)/(0.1631*nu + 0.8766);
}


Foam::scalar Foam::JKRContactLaw::hertzImpactTime
(
    scalar mStar,
    scalar Rstar,
    scalar Estar,
    scalar v
)
{
    if (v <= 0)
    {
        return VGREAT;
    }

    // 2 int_0^1 dx/sqrt(1 - x^(5/2)) = 2 x 1.47164, times deltaMax/v
    return
        2*1.47164*pow(15*mStar/(16*Estar*sqrt(Rstar)), 0.4)*pow(v, -0.2);
}


// ************************************************************************* //
