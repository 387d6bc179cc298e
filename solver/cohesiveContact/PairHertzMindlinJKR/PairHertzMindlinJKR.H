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
    Foam::PairHertzMindlinJKR

Group
    fbald cohesiveContact

Description
    Particle-particle Hertz-Mindlin contact with JKR cohesion, after the
    paper's section 2.2 (eqs 11-20); the scalar law is JKRContactLaw.
    Positive surfaceEnergy gives cohesion; zero gives plain Hertz-Mindlin
    (the two conventions below are then the same model).

    Normal force: eq 11 with the contact radius a from eq 17 (Halley on
    the stable branch, see JKRContactLaw.H), plus the damping of eq 13.
    The entry convention chooses where the cohesive force acts and which
    stiffnesses the damping, the tangential spring and the friction take:

    - edem: EDEM 2020's "Hertz-Mindlin with JKR Cohesion" (Altair EDEM
      help, "Hertz-Mindlin with JKR Model"), the model the paper names.
      One force curve for loading and unloading: eq 11 acts wherever the
      overlap is above EDEM's largest attraction gap delta_c (< 0, see
      JKRContactLaw.H), on approach as on separation, whatever the pair's
      history; zero below it. Damping (eqs 13, 14) and the tangential
      spring are Hertz-Mindlin's, S_n = 2 E* sqrt(R* delta) and
      S_t = 8 G* sqrt(R* delta) (eqs 15, 16); the friction limit is
      mu max(F_JKR, 0), the positive repulsive part of the elastic JKR
      force. Where EDEM's documentation is silent this model takes:
        - delta <= 0 (a gap, inside delta_c): S_n = S_t = 0, so the gap
          carries the elastic eq 11 only, no damping, no tangential
          force; the tangential spring is reset to zero there (surfaces
          apart hold no tangential stick);
        - under tension (F_JKR <= 0, also at small positive overlap):
          the Coulomb limit is zero (the contact slides freely) and the
          rolling torque's load is the same positive part, so it is
          zero too.
      The only dissipation is the damping: with e = 1 an impact returns
      with its approach speed.
    - hysteretic: the classical JKR loop. A contact forms when the
      surfaces touch (delta >= 0) and from then on carries tension at
      negative overlap until delta falls below the JKR separation overlap
      (the minimum of eq 17); the force there jumps from -5/9 of the
      largest tension to zero, so a contact dissipates that work even with
      e = 1. "In contact" is the existence of the pair's collision record.
      The stiffnesses are written with the contact radius, S_n = 2 E* a,
      S_t = 8 G* a (equal to eqs 15, 16 when gamma = 0), real on the
      whole tensile branch. The friction and rolling load is
      N = F_JKR + 2 F_c (as LAMMPS's granular JKR), F_c = 3 pi gamma R*
      the largest tension; N > 0 on the whole JKR branch.

    Both conventions:
    - Tangential: Mindlin spring on the record's tangential overlap
      (eq 12), damping of eq 14, Coulomb limit mu N.
    - Rolling friction: constant directional torque -mu_r N R* w/|w| on the
      relative rolling angular velocity w (model A of Ai et al., Powder
      Technol. 2011), capped so that it cannot reverse w in one step.
    - Contact state (the tangential spring; for hysteretic also "in
      contact") lives in the pair's collision records, so it follows the
      particles across cells and processors and is written and read with
      the cloud (restarts).
    - E*, R*, m* per pair (eqs 18-20); one material per cloud (E, nu below).
    - Time step: the number of collision sub-cycles resolves the Hertz
      impact of the fastest particle with collisionResolutionSteps steps
      and keeps the sub-step below rayleighFraction times the Rayleigh time
      of the smallest particle (a resting cohesive bed needs the latter).
    - Range: a pair interacts up to rA + rB + |delta_c| (edem) or
      rA + rB + |separation overlap| (hysteretic) between centres; the
      collision model's maxInteractionDistance must cover it.

    The surface-energy convention: surfaceEnergy is gamma as eq 11 prints
    it, so the largest tension is 3 pi gamma R* (twice the 1.5 pi gamma R*
    of classical JKR with work of adhesion w = 2 gamma; EDEM prints the
    same eq 11 and a 1.5 pi gamma R* pull-out force). The constructor
    prints that force and its ratio to the weight of the cloud's particle
    of diameter referenceDiameter.

Usage
    In constant/kinematicCloudProperties:
    \verbatim
    subModels
    {
        collisionModel  pairCollision;

        pairCollisionCoeffs
        {
            maxInteractionDistance  4.2e-5;  // >= largest diameter
            writeReferredParticleCloud no;

            pairModel   pairHertzMindlinJKR;

            pairHertzMindlinJKRCoeffs
            {
                youngsModulus       1e5;    // E [Pa], > 0
                poissonsRatio       0.3;    // nu, in (-1, 0.5)
                restitution         0.9;    // e, in (0, 1]
                frictionCoefficient 0.3;    // mu, >= 0
                rollingFriction     0.01;   // mu_r, >= 0
                surfaceEnergy       4e-5;   // gamma of eq 11 [J/m2], >= 0;
                                            // max tension 3 pi gamma R*
                convention          edem;   // edem or hysteretic
                collisionResolutionSteps 12; // Hertz impact, > 0
                rayleighFraction    0.2;    // optional, sub-step/t_Rayleigh
                referenceDiameter   4e-5;   // optional, for the printed
                                            // cohesion/weight ratio
            }

            wallModel   wallHertzMindlin;
            ...
        }
    }
    \endverbatim

SourceFiles
    PairHertzMindlinJKR.C

\*---------------------------------------------------------------------------*/

#ifndef PairHertzMindlinJKR_H
#define PairHertzMindlinJKR_H

#include "PairModel.H"
#include "CartesianPairModel.H"
#include "JKRContactLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class PairHertzMindlinJKR Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class PairHertzMindlinJKR
:
    public PairModel<CloudType>,
    public CartesianPairModel<CloudType>
{
    // Private data

        //- Young's modulus and Poisson's ratio of the particles
        scalar E_;
        scalar nu_;

        //- Equivalent moduli of a pair (eq 18 and its shear analogue)
        scalar Estar_;
        scalar Gstar_;

        //- Restitution and its damping factor beta (eqs 13-14)
        scalar e_;
        scalar beta_;

        //- Sliding and rolling friction coefficients
        scalar mu_;
        scalar muR_;

        //- Surface energy gamma of eq 11
        scalar gamma_;

        //- Where the cohesive force acts, which stiffnesses damp it
        JKRContactLaw::convention convention_;

        //- Steps per Hertz impact for the sub-cycle count
        scalar collisionResolutionSteps_;

        //- Largest collision sub-step as a fraction of the Rayleigh time
        scalar rayleighFraction_;

        //- c = 2 sqrt(pi gamma/E*) of the contact-radius equation
        scalar c_;

        //- Last R* asked, its release overlap (edem: delta_c; hysteretic:
        //  the JKR separation overlap) and (c R*)^(1/3) (a monodisperse
        //  bed asks for one R* only, so the roots are taken once)
        mutable scalar sepRstar_;
        mutable scalar sepOverlap_;
        mutable scalar cbrtcR_;

        //- 1/R*, 4 E*/(3 R*) for that R*, and 4 sqrt(pi gamma E*) (the
        //  terms of eq 11 with a = x^2: 4 E* x^6/(3 R*) - 4 sqrt(...) x^3)
        mutable scalar invRstar_;
        mutable scalar hertzCoeff_;
        scalar cohesionCoeff_;

        //- A value made of the two parcels' values a, b, kept for the last
        //  pair asked (a monodisperse bed asks for one pair only: no
        //  division or root per contact for it)
        class lastPair
        {
            scalar a_ = -1;
            scalar b_ = -1;
            scalar value_ = 0;

        public:

            template<class Make>
            scalar operator()(const scalar a, const scalar b, const Make& make)
            {
                if (a != a_ || b != b_)
                {
                    a_ = a;
                    b_ = b;
                    value_ = make();
                }
                return value_;
            }
        };

        //- R* = rA rB/(rA + rB), sqrt(2 E* m*) of the normal damping and
        //  I* = IA IB/(IA + IB) of the rolling resistance
        mutable lastPair RStar_;
        mutable lastPair sqrtTwoEstarMStar_;
        mutable lastPair IStar_;

        //- 2 sqrt(5/6) |beta| of eqs 13-14, and sqrt(S_t/S_n) =
        //  sqrt(4 G*/E*), so that eta_t = eta_n sqrt(S_t/S_n)
        scalar dampCoeff_;
        scalar sqrtStSn_;


    // Private Member Functions

        //- Smallest radius, largest density, largest speed in the cloud
        void findMinMaxProperties
        (
            scalar& rMin,
            scalar& rhoMax,
            scalar& UMagMax
        ) const;

        //- Sub-cycles for the Hertz impact of the smallest, densest pair
        //  at UMagMax and for the Rayleigh bound
        label nSubCycles
        (
            const scalar rMin,
            const scalar rhoMax,
            const scalar UMagMax
        ) const;

        //- Cache the R*-dependent constants for R*
        void cacheRstar(const scalar Rstar) const;

        //- Overlap (<= 0) at or below which a pair of reduced radius R*
        //  carries no force
        scalar releaseOverlap(const scalar Rstar) const;

        //- The contact law of a pair at Cartesian positions xA, xB, the
        //  parcels' values where Pair reads them, the pair's history
        //  (whether in contact, the tangential spring) where History
        //  keeps it
        template<class Pair, class History>
        inline void evaluateContact
        (
            const Pair& pair,
            const point& xA,
            const point& xB,
            History& history
        ) const;

        //- The parcels of a pair: their own fields, or the engine's arrays
        class parcelPair;
        class flatPair;

        //- History in the collision records of both parcels
        class recordHistory;

        //- History in the caller's arrays
        class flatHistory;


public:

    //- Runtime type information
    TypeName("pairHertzMindlinJKR");


    // Constructors

        //- Construct from dictionary
        PairHertzMindlinJKR(const dictionary& dict, CloudType& cloud);


    //- Destructor
    virtual ~PairHertzMindlinJKR() = default;


    // Member Functions

        //- Surface energy gamma of eq 11
        scalar surfaceEnergy() const
        {
            return gamma_;
        }

        //- The model sub-cycles the collision step
        virtual bool controlsTimestep() const
        {
            return true;
        }

        //- Sub-cycles for the Hertz impact of the fastest particle and
        //  the Rayleigh bound
        virtual label nSubCycles() const;

        //- Sub-cycles for a Hertz impact at speed UMagMax (a collision
        //  model that knows which particles can touch in the step gives
        //  the fastest of those) and the Rayleigh bound
        virtual label nSubCycles(const scalar UMagMax) const;

        //- The JKR convention
        JKRContactLaw::convention convention() const
        {
            return convention_;
        }

        //- Largest centre gap beyond rA + rB at which a pair of the cloud
        //  still interacts: minus the release overlap of the largest
        //  reduced radius
        virtual scalar separationDistance() const;

        //- Evaluate the contact of a pair of parcels
        virtual void evaluatePair
        (
            typename CloudType::parcelType& pA,
            typename CloudType::parcelType& pB
        ) const;

        //- Evaluate the contact of a pair of parcels whose Cartesian
        //  positions xA, xB the caller has computed (binnedCollision does
        //  so once a sub-step); the same arithmetic as evaluatePair(pA, pB)
        virtual void evaluatePair
        (
            typename CloudType::parcelType& pA,
            typename CloudType::parcelType& pB,
            const point& xA,
            const point& xB
        ) const;

        //- As evaluatePair(pA, pB, xA, xB) with the pair's history in the
        //  caller's arrays instead of the collision records: the tangential
        //  spring as pA's record holds it, and the state (bit 1: in
        //  contact, as a record's existence; bit 2: touched this sub-step,
        //  as a record's access), and the root sqrt(a) of the contact
        //  radius of the last sub-step (0: none), from which the contact
        //  radius is iterated: the same law and the same history, the
        //  contact radius the same up to round-off; the caller expires
        //  untouched contacts after each sub-step
        virtual void evaluatePair
        (
            typename CloudType::parcelType& pA,
            typename CloudType::parcelType& pB,
            const point& xA,
            const point& xB,
            vector& spring,
            unsigned char& state,
            scalar& root
        ) const;

        //- Every listed pair of a sub-step from the engine's arrays, as
        //  the previous function pair by pair (the same arithmetic)
        virtual void evaluatePairs
        (
            const CartesianParcels<typename CloudType::parcelType>& parcels,
            const UList<label>& start,
            const UList<label>& neighbours,
            const scalar rangeSqr,
            UList<vector>& spring,
            UList<unsigned char>& state,
            UList<scalar>& root
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "PairHertzMindlinJKR.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
