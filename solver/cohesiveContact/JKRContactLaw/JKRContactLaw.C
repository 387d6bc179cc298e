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


Foam::scalar Foam::JKRContactLaw::contactRootCohesive
(
    scalar delta,
    scalar Rstar,
    scalar c,
    scalar u,
    scalar xStart
)
{
    const scalar invR = 1.0/Rstar;

    // From the given start where g(x) = x^4/R* - c x - delta rises there
    // (right of its minimum: the iteration stays on the stable branch);
    // else right of the minimum of the convex g, at
    // x0 = ((c R*)^(4/3) + R* max(delta, 0))^(1/4) >= (c R*)^(1/3)
    scalar x = xStart;
    if (!(x > 0) || 4.0*x*x*x*invR - c <= 0)
    {
        const scalar u2 = u*u;
        x = sqrt(sqrt(u2*u2 + Rstar*max(delta, scalar(0))));
    }

    for (int iter = 0; iter < 100; ++iter)
    {
        const scalar x2 = x*x;
        const scalar x3 = x2*x;
        const scalar g = x3*x*invR - c*x - delta;
        const scalar dg = 4.0*x3*invR - c;

        if (dg <= 0)
        {
            // Only reached below the separation overlap (no root)
            break;
        }

        // Halley's step (Newton's with the curvature g'' = 12 x^2/R*); its
        // denominator stays positive from this start on the JKR branch
        // (g g''/(2 g'^2) <= 0.31 there), else Newton's step
        const scalar den = 2.0*dg*dg - 12.0*g*x2*invR;
        const scalar dx = (den > 0) ? 2.0*g*dg/den : g/dg;
        x -= dx;

        if (mag(dx) <= 1e-15*x)
        {
            break;
        }
    }

    return x;
}


Foam::scalar Foam::JKRContactLaw::normalForce
(
    scalar a,
    scalar Rstar,
    scalar Estar,
    scalar gamma
)
{
    return
        4.0*Estar*a*a*a/(3.0*Rstar)
      - 4.0*sqrt(pi*gamma*Estar)*a*sqrt(a);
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


Foam::scalar Foam::JKRContactLaw::pullOffForce(scalar Rstar, scalar gamma)
{
    return 3.0*pi*gamma*Rstar;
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


Foam::scalar Foam::JKRContactLaw::frictionLoad
(
    convention c,
    scalar FJKR,
    scalar Rstar,
    scalar gamma
)
{
    return
        c == convention::edem
      ? max(FJKR, scalar(0))
      : max(FJKR + 2.0*pullOffForce(Rstar, gamma), scalar(0));
}


Foam::vector Foam::JKRContactLaw::contactTangentialForce
(
    convention c,
    scalar delta,
    vector& spring,
    const vector& n,
    const vector& Ut,
    scalar St,
    scalar etaT,
    scalar limit,
    scalar deltaT
)
{
    if (c == convention::edem && delta <= 0)
    {
        spring = Zero;
        return Zero;
    }

    return tangentialForce(spring, n, Ut, St, etaT, limit, deltaT);
}


Foam::vector Foam::JKRContactLaw::tangentialForce
(
    vector& spring,
    const vector& n,
    const vector& Ut,
    scalar St,
    scalar etaT,
    scalar limit,
    scalar deltaT
)
{
    // Keep the spring in the current tangent plane, with its length
    const scalar len0 = mag(spring);
    spring -= (spring & n)*n;
    const scalar len1 = mag(spring);
    if (len1 > VSMALL)
    {
        spring *= len0/len1;
    }

    spring += Ut*deltaT;

    vector fT = -St*spring - etaT*Ut;

    const scalar fTMag = mag(fT);

    if (fTMag > limit)
    {
        // Sliding: the force sits on the Coulomb limit along the trial
        // force, and the spring holds what the elastic part can carry
        fT *= limit/fTMag;

        if (St > VSMALL)
        {
            spring = -(fT + etaT*Ut)/St;
        }
        else
        {
            spring = Zero;
        }
    }

    return fT;
}


Foam::vector Foam::JKRContactLaw::rollingTorque
(
    const vector& omegaRel,
    scalar muR,
    scalar N,
    scalar Rstar,
    scalar Istar,
    scalar deltaT
)
{
    const scalar wMag = mag(omegaRel);

    if (muR <= 0 || N <= 0 || wMag < VSMALL)
    {
        return Zero;
    }

    const scalar T = min(muR*N*Rstar, Istar*wMag/deltaT);

    return -T*omegaRel/wMag;
}


// ************************************************************************* //
