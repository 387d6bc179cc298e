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
    Foam::JKRContactLaw

Group
    fbald cohesiveContact

Description
    The scalar Hertz-Mindlin + JKR contact law shared by the pair and the
    wall models, free of any cloud so that it can be tested on its own.

    Paper: Li et al., Int. J. Extreme Manuf. 4 (2022) 025101, section 2.2:

        F_n(a)  = 4 E* a^3/(3 R*) - 4 sqrt(pi gamma E*) a^(3/2)      (eq 11)
        delta_n = a^2/R* - sqrt(4 pi gamma a/E*)                      (eq 17)
        S_n = 2 E* a,  S_t = 8 G* a                                (eqs 15, 16)
        F_dn = -2 sqrt(5/6) beta sqrt(S_n m*) v_n,
        beta = ln e / sqrt(ln^2 e + pi^2)                          (eqs 13, 14)

    F_n is positive when repulsive. gamma is the "surfaceEnergy" entry as
    eq 11 prints it, so the largest tension (the minimum of eq 11 over a) is
    3 pi gamma R*, and the contact separates where d(delta)/da = 0:

        a_sep = (pi gamma R*^2/(4 E*))^(1/3),  F(a_sep) = -5/3 pi gamma R*.

    The stiffnesses are the Hertz ones written with the contact radius,
    S_n = 2 E* a (equal to eq 15 when gamma = 0, since then a^2 = R* delta).
    Unlike the slope of the JKR force they never turn negative, so the
    damping built on them stays real on the whole tensile branch.

    Contact radius from the overlap (the method): with x = sqrt(a), eq 17 is
    g(x) = x^4/R* - c x - delta = 0, c = 2 sqrt(pi gamma/E*). g is convex
    for x > 0 with its minimum at x_m = (c R* / 4)^(1/3) (the separation
    radius is x_m^2); its largest root is the stable JKR branch
    (a >= a_sep). The start x0 = ((c R*)^(4/3) + R* max(delta, 0))^(1/4)
    is right of x_m (x0 >= (c R*)^(1/3), the root at delta = 0, where the
    slope is 3c > 0) and within a few per cent of the root. The iteration
    is Halley's (Newton's with the curvature g'' = 12 x^2/R*: cubic
    convergence, 2 to 4 steps; one from the pair's root of the last
    sub-step); the equation is self-similar, so its
    denominator 2 g'^2 - g g'' stays positive from this start down to
    the separation overlap for any E*, R*, gamma (Newton's step is the
    fallback). The iteration stops after a step below 3e-5 x: the error
    left, about 3 (dx/x)^3 x on the stable branch, is below 1e-13 x; when
    delta is below the separation overlap there is no root, and the caller
    must not ask (the pair and wall models check the overlap first). With gamma = 0, a = sqrt(R* delta).

    Where the force ends (the two conventions of pairHertzMindlinJKR):
    - hysteretic: at the separation overlap above (the minimum of eq 17);
    - edem: at EDEM's largest attraction gap (Altair EDEM help, "Hertz-
      Mindlin with JKR Model"), eq 17 at

        a_c = (9 pi gamma R*^2/(2 E*) (3/4 - 1/sqrt(2)))^(1/3),

      delta_c = a_c^2/R* - sqrt(4 pi gamma a_c/E*). delta_c lies 0.3 %
      above the separation overlap (eq 17 is flat near its minimum), so
      the stable branch has a root there and the force is eq 11 on it.

SourceFiles
    JKRContactLaw.C
    JKRContactLawI.H

\*---------------------------------------------------------------------------*/

#ifndef JKRContactLaw_H
#define JKRContactLaw_H

#include "scalar.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class JKRContactLaw Declaration
\*---------------------------------------------------------------------------*/

class JKRContactLaw
{
public:

    //- Where a cohesive contact carries force (see Description)
    enum class convention
    {
        edem,           //!< one curve, attraction from EDEM's gap on
        hysteretic      //!< formed on touching, broken at separation
    };

        //- The entry name of a convention
        static const char* conventionName(convention c);

        //- Overlap at or below which a cohesive contact carries no
        //  force: separationOverlap (hysteretic) or edemGapOverlap (edem)
        static scalar releaseOverlap
        (
            convention c,
            scalar Rstar,
            scalar Estar,
            scalar gamma
        );


    // Static Member Functions

        //- Equivalent modulus 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (eq 18)
        static scalar Estar(scalar E1, scalar nu1, scalar E2, scalar nu2);

        //- Equivalent shear modulus 1/G* = 2(2-nu1)(1+nu1)/E1 + (same, 2)
        static scalar Gstar(scalar E1, scalar nu1, scalar E2, scalar nu2);

        //- Damping factor beta of eqs 13-14 from the restitution e
        static scalar beta(scalar e);

        //- Contact radius on the stable JKR branch for overlap delta
        static scalar contactRadius
        (
            scalar delta,
            scalar Rstar,
            scalar Estar,
            scalar gamma
        );

        //- The same for gamma > 0 with c = 2 sqrt(pi gamma/E*) and
        //  u = (c R*)^(1/3) given (a model caches them per R*)
        static scalar contactRadiusCohesive
        (
            scalar delta,
            scalar Rstar,
            scalar c,
            scalar u
        );

        //- The root x = sqrt(a) of the same equation, Halley's iteration
        //  from xStart where the equation rises there (a root close by:
        //  the pair's root of the last sub-step), else from the start
        //  above; xStart <= 0 for that start
        static scalar contactRootCohesive
        (
            scalar delta,
            scalar Rstar,
            scalar c,
            scalar u,
            scalar xStart
        );

        //- The same with 1/R* given (a model caches it per R*)
        static scalar contactRootCohesive
        (
            scalar delta,
            scalar Rstar,
            scalar invR,
            scalar c,
            scalar u,
            scalar xStart
        );

        //- Normal force of eq 11 (positive: repulsive) at contact radius a
        static scalar normalForce
        (
            scalar a,
            scalar Rstar,
            scalar Estar,
            scalar gamma
        );

        //- Overlap of eq 17 at contact radius a
        static scalar overlap
        (
            scalar a,
            scalar Rstar,
            scalar Estar,
            scalar gamma
        );

        //- Contact radius at separation, where d(delta)/da = 0
        static scalar separationRadius
        (
            scalar Rstar,
            scalar Estar,
            scalar gamma
        );

        //- Overlap at separation (<= 0); zero when gamma = 0
        static scalar separationOverlap
        (
            scalar Rstar,
            scalar Estar,
            scalar gamma
        );

        //- Contact radius of EDEM's largest attraction gap (see above)
        static scalar edemGapRadius
        (
            scalar Rstar,
            scalar Estar,
            scalar gamma
        );

        //- EDEM's largest attraction gap as an overlap (<= 0): eq 17 at
        //  edemGapRadius; zero when gamma = 0
        static scalar edemGapOverlap
        (
            scalar Rstar,
            scalar Estar,
            scalar gamma
        );

        //- Largest tension of eq 11: 3 pi gamma R*
        static scalar pullOffForce(scalar Rstar, scalar gamma);

        //- Duration of an elastic Hertz impact at normal speed v of bodies
        //  of reduced mass mStar, reduced radius Rstar and modulus Estar:
        //  2 x 1.4716 of the largest overlap over v, the largest overlap
        //  (15 m* v^2/(16 E* sqrt(R*)))^(2/5) from the energy balance
        static scalar hertzImpactTime
        (
            scalar mStar,
            scalar Rstar,
            scalar Estar,
            scalar v
        );

        //- Rayleigh time step of a particle of radius R
        //  pi R sqrt(rho/G)/(0.1631 nu + 0.8766), G = E/(2(1 + nu))
        static scalar rayleighTime
        (
            scalar R,
            scalar rho,
            scalar E,
            scalar nu
        );

        //- Tangential force of a Mindlin spring with a Coulomb limit.
        //  spring is the tangential overlap (updated: rotated into the
        //  tangent plane of n, advanced by Ut*deltaT, and shortened to the
        //  Coulomb limit while sliding); Ut the tangential velocity of the
        //  contact point; returns the force on the first body.
        static vector tangentialForce
        (
            vector& spring,
            const vector& n,
            const vector& Ut,
            scalar St,
            scalar etaT,
            scalar limit,
            scalar deltaT
        );

        //- The normal load that bounds friction and rolling: the positive
        //  repulsive part of F_JKR (edem), F_JKR + 2 F_c (hysteretic, as
        //  LAMMPS), never below zero
        static scalar frictionLoad
        (
            convention c,
            scalar FJKR,
            scalar Rstar,
            scalar gamma
        );

        //- tangentialForce while the surfaces touch; across an edem gap
        //  (delta <= 0) no tangential stick: zero force, spring reset
        static vector contactTangentialForce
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
        );

        //- Constant directional torque on the first body (rolling
        //  resistance, model A of Ai et al. 2011): -muR N R* w/|w|, w the
        //  relative rolling angular velocity, capped at the torque that
        //  stops w within deltaT for the rolling inertia Istar.
        static vector rollingTorque
        (
            const vector& omegaRel,
            scalar muR,
            scalar N,
            scalar Rstar,
            scalar Istar,
            scalar deltaT
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "JKRContactLawI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
