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

// The functions of every contact, inline in the pair and wall loops

#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

inline Foam::scalar Foam::JKRContactLaw::contactRootCohesive
(
    scalar delta,
    scalar Rstar,
    scalar c,
    scalar u,
    scalar xStart
)
{
    return contactRootCohesive(delta, Rstar, 1.0/Rstar, c, u, xStart);
}


inline Foam::scalar Foam::JKRContactLaw::contactRootCohesive
(
    scalar delta,
    scalar Rstar,
    scalar invR,
    scalar c,
    scalar u,
    scalar xStart
)
{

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

        // Cubic convergence, |error| ~ 3 dx^3/x^2 after this step: below
        // 1e-13 x once |dx| <= 3e-5 x (from a pair's root of the last
        // sub-step, the first step)
        if (mag(dx) <= 3e-5*x)
        {
            break;
        }
    }

    return x;
}

inline Foam::scalar Foam::JKRContactLaw::normalForce
(
    scalar a,
    scalar Rstar,
    scalar Estar,
    scalar gamma
)
{
    return
        4.0*Estar*a*a*a/(3.0*Rstar)
      - 4.0*sqrt(constant::mathematical::pi*gamma*Estar)*a*sqrt(a);
}

inline Foam::scalar Foam::JKRContactLaw::pullOffForce(scalar Rstar, scalar gamma)
{
    return 3.0*constant::mathematical::pi*gamma*Rstar;
}


inline Foam::scalar Foam::JKRContactLaw::frictionLoad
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

inline Foam::vector Foam::JKRContactLaw::contactTangentialForce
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

inline Foam::vector Foam::JKRContactLaw::tangentialForce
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
    // (squared lengths: one root)
    const scalar len0Sqr = magSqr(spring);
    spring -= (spring & n)*n;
    const scalar len1Sqr = magSqr(spring);
    if (len1Sqr > 0)
    {
        spring *= sqrt(len0Sqr/len1Sqr);
    }

    spring += Ut*deltaT;

    vector fT = -St*spring - etaT*Ut;

    const scalar fTMagSqr = magSqr(fT);

    if (fTMagSqr > sqr(limit))
    {
        // Sliding: the force sits on the Coulomb limit along the trial
        // force, and the spring holds what the elastic part can carry
        fT *= limit/sqrt(fTMagSqr);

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

inline Foam::vector Foam::JKRContactLaw::rollingTorque
(
    const vector& omegaRel,
    scalar muR,
    scalar N,
    scalar Rstar,
    scalar Istar,
    scalar deltaT
)
{
    const scalar wSqr = magSqr(omegaRel);

    if (muR <= 0 || N <= 0 || wSqr <= 0)
    {
        return Zero;
    }

    // T = min(muR N R*, I* |w|/deltaT) along -w/|w|: below the limit the
    // torque that stops w, -I* w/deltaT, needs no |w| (compared squared)
    const scalar limit = muR*N*Rstar;
    const scalar stop = Istar/deltaT;
    if (sqr(stop)*wSqr <= sqr(limit))
    {
        return -stop*omegaRel;
    }

    return (-limit/sqrt(wSqr))*omegaRel;
}


// ************************************************************************* //
