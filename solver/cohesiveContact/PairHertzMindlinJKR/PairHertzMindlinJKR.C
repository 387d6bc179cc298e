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

#include "PairHertzMindlinJKR.H"
#include "JKRContactLaw.H"
#include "contactCoeffs.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::PairHertzMindlinJKR<CloudType>::findMinMaxProperties
(
    scalar& rMin,
    scalar& rhoMax,
    scalar& UMagMax
) const
{
    rMin = VGREAT;
    rhoMax = -VGREAT;
    UMagMax = 0;

    for (const typename CloudType::parcelType& p : this->owner())
    {
        const scalar r = 0.5*p.d();
        rMin = min(r, rMin);
        rhoMax = max(p.rho(), rhoMax);
        UMagMax = max(mag(p.U()) + mag(p.omega())*r, UMagMax);
    }
}


template<class CloudType>
void Foam::PairHertzMindlinJKR<CloudType>::cacheRstar
(
    const scalar Rstar
) const
{
    if (Rstar != sepRstar_)
    {
        sepRstar_ = Rstar;
        sepOverlap_ =
            JKRContactLaw::releaseOverlap(convention_, Rstar, Estar_, gamma_);
        cbrtcR_ = cbrt(c_*Rstar);
        invRstar_ = 1.0/Rstar;
        hertzCoeff_ = 4.0*Estar_/(3.0*Rstar);
    }
}


template<class CloudType>
Foam::scalar Foam::PairHertzMindlinJKR<CloudType>::releaseOverlap
(
    const scalar Rstar
) const
{
    cacheRstar(Rstar);
    return sepOverlap_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PairHertzMindlinJKR<CloudType>::PairHertzMindlinJKR
(
    const dictionary& dict,
    CloudType& cloud
)
:
    PairModel<CloudType>(dict, cloud, typeName),
    E_(0),
    nu_(0),
    Estar_(0),
    Gstar_(0),
    e_(1),
    beta_(0),
    mu_(0),
    muR_(0),
    gamma_(0),
    convention_(JKRContactLaw::convention::edem),
    collisionResolutionSteps_(1),
    rayleighFraction_(0.2),
    c_(0),
    sepRstar_(-1),
    sepOverlap_(0),
    cbrtcR_(0),
    invRstar_(0),
    hertzCoeff_(0),
    cohesionCoeff_(0),
    dampCoeff_(0),
    sqrtStSn_(0)
{
    using namespace contactCoeffs;
    const dictionary& coeffs = this->coeffDict();

    E_ = readBounded(coeffs, "youngsModulus", 0, false, VGREAT, true);
    nu_ = readBounded(coeffs, "poissonsRatio", -1, false, 0.5, false);
    e_ = readBounded(coeffs, "restitution", 0, false, 1, true);
    mu_ = readBounded(coeffs, "frictionCoefficient", 0, true, VGREAT, true);
    muR_ = readBounded(coeffs, "rollingFriction", 0, true, VGREAT, true);
    gamma_ = readBounded(coeffs, "surfaceEnergy", 0, true, VGREAT, true);
    convention_ = readConvention(coeffs);
    collisionResolutionSteps_ =
        readBounded(coeffs, "collisionResolutionSteps", 0, false, VGREAT, true);
    rayleighFraction_ =
        readBoundedOrDefault
        (
            coeffs, "rayleighFraction", 0.2, 0, false, VGREAT, true
        );

    Estar_ = JKRContactLaw::Estar(E_, nu_, E_, nu_);
    Gstar_ = JKRContactLaw::Gstar(E_, nu_, E_, nu_);
    beta_ = JKRContactLaw::beta(e_);
    c_ = 2.0*sqrt(constant::mathematical::pi*gamma_/Estar_);
    cohesionCoeff_ = 4.0*sqrt(constant::mathematical::pi*gamma_*Estar_);
    dampCoeff_ = 2.0*sqrt(5.0/6.0)*mag(beta_);
    sqrtStSn_ = sqrt(4.0*Gstar_/Estar_);

    Info<< "    " << typeName << ": E* = " << Estar_ << " Pa, G* = " << Gstar_
        << " Pa, beta = " << beta_ << ", surfaceEnergy gamma = " << gamma_
        << " J/m2 (eq 11 as printed: largest tension 3 pi gamma R*), "
        << "convention " << JKRContactLaw::conventionName(convention_) << nl;

    if (coeffs.found("referenceDiameter"))
    {
        const scalar d =
            readBounded(coeffs, "referenceDiameter", 0, false, VGREAT, true);
        const scalar Rstar = 0.25*d;
        const scalar weight =
            this->owner().constProps().rho0()
           *constant::mathematical::pi*pow3(d)/6.0
           *mag(this->owner().g().value());
        const scalar Fc = JKRContactLaw::pullOffForce(Rstar, gamma_);

        Info<< "    " << typeName << ": for d = " << d << " m, R* = " << Rstar
            << " m: largest tension 3 pi gamma R* = " << Fc << " N"
            << ", cohesion/weight = ";
        if (weight > 0)
        {
            Info<< Fc/weight;
        }
        else
        {
            Info<< "(no gravity)";
        }
        Info<< ", separation overlap = "
            << JKRContactLaw::separationOverlap(Rstar, Estar_, gamma_)
            << " m, EDEM attraction gap delta_c = "
            << JKRContactLaw::edemGapOverlap(Rstar, Estar_, gamma_)
            << " m, Rayleigh time = "
            << JKRContactLaw::rayleighTime
               (
                   0.5*d, this->owner().constProps().rho0(), E_, nu_
               )
            << " s" << nl;
    }
}


// * * * * * * * * * * * * * * * * Parcels of a pair * * * * * * * * * * * //

template<class CloudType>
class Foam::PairHertzMindlinJKR<CloudType>::parcelPair
{
    typedef typename CloudType::parcelType parcelType;

    parcelType& pA_;
    parcelType& pB_;

public:

    parcelPair(parcelType& pA, parcelType& pB)
    :
        pA_(pA),
        pB_(pB)
    {}

    parcelType& pA() const { return pA_; }
    parcelType& pB() const { return pB_; }
    scalar rA() const { return 0.5*pA_.d(); }
    scalar rB() const { return 0.5*pB_.d(); }
    vector UA() const { return pA_.U(); }
    vector UB() const { return pB_.U(); }
    vector omegaA() const { return pA_.omega(); }
    vector omegaB() const { return pB_.omega(); }
    scalar mA() const { return pA_.mass(); }
    scalar mB() const { return pB_.mass(); }
    scalar IA() const { return pA_.momentOfInertia(); }
    scalar IB() const { return pB_.momentOfInertia(); }

    void add(const vector& f_AB, const vector& tA, const vector& tB) const
    {
        pA_.f() += f_AB;
        pB_.f() -= f_AB;
        pA_.torque() += tA;
        pB_.torque() += tB;
    }
};


template<class CloudType>
class Foam::PairHertzMindlinJKR<CloudType>::flatPair
{
    typedef typename CloudType::parcelType parcelType;

    const CartesianParcels<parcelType>& p_;
    const label a_;
    const label b_;

public:

    flatPair(const CartesianParcels<parcelType>& p, label a, label b)
    :
        p_(p),
        a_(a),
        b_(b)
    {}

    parcelType& pA() const { return *p_.parcel[a_]; }
    parcelType& pB() const { return *p_.parcel[b_]; }
    scalar rA() const { return p_.r[a_]; }
    scalar rB() const { return p_.r[b_]; }
    const vector& UA() const { return p_.U[a_]; }
    const vector& UB() const { return p_.U[b_]; }
    const vector& omegaA() const { return p_.omega[a_]; }
    const vector& omegaB() const { return p_.omega[b_]; }
    scalar mA() const { return p_.mass[a_]; }
    scalar mB() const { return p_.mass[b_]; }
    scalar IA() const { return p_.I[a_]; }
    scalar IB() const { return p_.I[b_]; }

    void add(const vector& f_AB, const vector& tA, const vector& tB) const
    {
        p_.f[a_] += f_AB;
        p_.f[b_] -= f_AB;
        p_.torque[a_] += tA;
        p_.torque[b_] += tB;
    }
};


// * * * * * * * * * * * * * * * History of a pair * * * * * * * * * * * * //

template<class CloudType>
class Foam::PairHertzMindlinJKR<CloudType>::recordHistory
{
    typename CloudType::parcelType& pA_;
    typename CloudType::parcelType& pB_;
    vector* springBA_;

public:

    recordHistory
    (
        typename CloudType::parcelType& pA,
        typename CloudType::parcelType& pB
    )
    :
        pA_(pA),
        pB_(pB),
        springBA_(nullptr)
    {}

    bool inContact() const
    {
        return pA_.collisionRecords().checkPairRecord
        (
            pB_.origProc(),
            pB_.origId()
        );
    }

    //- The spring as A's record holds it (both records accessed)
    vector& spring()
    {
        vector& springAB =
            pA_.collisionRecords().matchPairRecord
            (
                pB_.origProc(),
                pB_.origId()
            ).collisionData();

        springBA_ =
            &pB_.collisionRecords().matchPairRecord
            (
                pA_.origProc(),
                pA_.origId()
            ).collisionData();

        return springAB;
    }

    void setSpring(const vector& springAB)
    {
        *springBA_ = -springAB;
    }

    //- No root kept: the contact radius from its cold start
    scalar root() const
    {
        return 0;
    }

    void setRoot(const scalar)
    {}
};


template<class CloudType>
class Foam::PairHertzMindlinJKR<CloudType>::flatHistory
{
    vector& spring_;
    unsigned char& state_;
    scalar& root_;

public:

    flatHistory(vector& spring, unsigned char& state, scalar& root)
    :
        spring_(spring),
        state_(state),
        root_(root)
    {}

    bool inContact() const
    {
        return state_ & 1;
    }

    vector& spring()
    {
        state_ = 3;
        return spring_;
    }

    void setSpring(const vector&)
    {}

    //- The root sqrt(a) of the last sub-step (0: none)
    scalar root() const
    {
        return root_;
    }

    void setRoot(const scalar x)
    {
        root_ = x;
    }
};


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::PairHertzMindlinJKR<CloudType>::nSubCycles() const
{
    if (!this->owner().size())
    {
        return 1;
    }

    scalar rMin, rhoMax, UMagMax;
    findMinMaxProperties(rMin, rhoMax, UMagMax);

    return nSubCycles(rMin, rhoMax, UMagMax);
}


template<class CloudType>
Foam::label Foam::PairHertzMindlinJKR<CloudType>::nSubCycles
(
    const scalar UMagMax
) const
{
    if (!this->owner().size())
    {
        return 1;
    }

    scalar rMin, rhoMax, UMagAll;
    findMinMaxProperties(rMin, rhoMax, UMagAll);

    return nSubCycles(rMin, rhoMax, UMagMax);
}


template<class CloudType>
Foam::label Foam::PairHertzMindlinJKR<CloudType>::nSubCycles
(
    const scalar rMin,
    const scalar rhoMax,
    const scalar UMagMax
) const
{
    // Hertz impact of the smallest, densest pair (m* = m/2, R* = rMin/2)
    // at UMagMax, resolved in collisionResolutionSteps sub-steps
    const scalar m = 4.0/3.0*constant::mathematical::pi*pow3(rMin)*rhoMax;
    const scalar dtHertz =
        JKRContactLaw::hertzImpactTime(0.5*m, 0.5*rMin, Estar_, UMagMax)
       /collisionResolutionSteps_;

    const scalar dtRayleigh =
        rayleighFraction_*JKRContactLaw::rayleighTime(rMin, rhoMax, E_, nu_);

    return ceil
    (
        this->owner().time().deltaTValue()/min(dtHertz, dtRayleigh)
    );
}


template<class CloudType>
Foam::scalar Foam::PairHertzMindlinJKR<CloudType>::separationDistance() const
{
    scalar rMax = 0;
    for (const typename CloudType::parcelType& p : this->owner())
    {
        rMax = max(rMax, 0.5*p.d());
    }

    if (rMax <= 0)
    {
        return 0;
    }

    // The release overlap grows in magnitude with R*; R* <= rMax/2
    return
        -JKRContactLaw::releaseOverlap(convention_, 0.5*rMax, Estar_, gamma_);
}


template<class CloudType>
void Foam::PairHertzMindlinJKR<CloudType>::evaluatePair
(
    typename CloudType::parcelType& pA,
    typename CloudType::parcelType& pB
) const
{
    evaluatePair(pA, pB, pA.position(), pB.position());
}


template<class CloudType>
void Foam::PairHertzMindlinJKR<CloudType>::evaluatePair
(
    typename CloudType::parcelType& pA,
    typename CloudType::parcelType& pB,
    const point& xA,
    const point& xB
) const
{
    parcelPair pair(pA, pB);
    recordHistory history(pA, pB);
    evaluateContact(pair, xA, xB, history);
}


template<class CloudType>
void Foam::PairHertzMindlinJKR<CloudType>::evaluatePair
(
    typename CloudType::parcelType& pA,
    typename CloudType::parcelType& pB,
    const point& xA,
    const point& xB,
    vector& spring,
    unsigned char& state,
    scalar& root
) const
{
    parcelPair pair(pA, pB);
    flatHistory history(spring, state, root);
    evaluateContact(pair, xA, xB, history);
}


// The contact law inlined into the loop (GCC keeps evaluateContact and
// tangentialForce out of line otherwise: a call per listed pair)
template<class CloudType>
__attribute__((flatten))
void Foam::PairHertzMindlinJKR<CloudType>::evaluatePairs
(
    const CartesianParcels<typename CloudType::parcelType>& parcels,
    const UList<label>& start,
    const UList<label>& neighbours,
    const scalar rangeSqr,
    UList<vector>& spring,
    UList<unsigned char>& state,
    UList<scalar>& root
) const
{
    const label nParcels = start.size() - 1;
    for (label i = 0; i < nParcels; ++i)
    {
        const point& x = parcels.x[i];

        for (label s = start[i]; s < start[i + 1]; ++s)
        {
            const label j = neighbours[s];
            if (magSqr(parcels.x[j] - x) <= rangeSqr)
            {
                flatPair pair(parcels, i, j);
                flatHistory history(spring[s], state[s], root[s]);
                evaluateContact(pair, x, parcels.x[j], history);
            }
        }
    }
}


template<class CloudType>
template<class Pair, class History>
inline void Foam::PairHertzMindlinJKR<CloudType>::evaluateContact
(
    const Pair& pair,
    const point& xA,
    const point& xB,
    History& history
) const
{
    const vector r_AB = xA - xB;
    const scalar rA = pair.rA();
    const scalar rB = pair.rB();
    const scalar rSum = rA + rB;
    const scalar Rstar = RStar_(rA, rB, [&]{ return rA*rB/rSum; });
    const scalar distSqr = magSqr(r_AB);

    // Separated pairs, most of the candidates, leave on the squared
    // distance, before any root: beyond (rA + rB)^2 without cohesion, beyond
    // (rA + rB - delta_release)^2 with it
    if (distSqr > sqr(rSum))
    {
        if (gamma_ <= 0 || distSqr >= sqr(rSum - releaseOverlap(Rstar)))
        {
            return;
        }
    }

    const bool edem = (convention_ == JKRContactLaw::convention::edem);
    const scalar dist = sqrt(distSqr);
    const scalar delta = rSum - dist;

    if (delta < 0)
    {
        // Force at negative overlap above the release overlap: always for
        // edem, only for an existing contact for hysteretic (otherwise the
        // records are left untouched and expire)
        if
        (
            gamma_ <= 0
         || delta <= releaseOverlap(Rstar)
         || (
                !edem
             && !history.inContact()
            )
        )
        {
            return;
        }
    }

    const scalar forceCoeff = this->forceCoeff(pair.pA(), pair.pB());
    const vector n = r_AB*(1.0/(dist + VSMALL));
    const vector U_AB = pair.UA() - pair.UB();
    const scalar mA = pair.mA();
    const scalar mB = pair.mB();
    const scalar sqrtTwoEstarMStar =
        sqrtTwoEstarMStar_
        (
            mA, mB, [&]{ return sqrt(2.0*Estar_*mA*mB/(mA + mB)); }
        );
    const scalar deltaT = this->owner().mesh().time().deltaTValue();

    // Eq 11 (with gamma > 0 in the root x = sqrt(a), x^3 = a^(3/2))
    cacheRstar(Rstar);
    scalar a = 0;
    scalar x = 0;
    scalar FJKR = 0;
    if (gamma_ > 0)
    {
        x =
            JKRContactLaw::contactRootCohesive
            (
                delta, Rstar, invRstar_, c_, cbrtcR_, history.root()
            );
        history.setRoot(x);
        a = x*x;
        const scalar x3 = a*x;
        FJKR = hertzCoeff_*x3*x3 - cohesionCoeff_*x3;
    }
    else
    {
        a = sqrt(Rstar*max(delta, scalar(0)));
        FJKR = hertzCoeff_*a*a*a;
    }

    // Radius of the stiffnesses S_n = 2 E* r_s, S_t = 8 G* r_s: Hertz's
    // sqrt(R* delta) for edem (eqs 15, 16; zero across a gap), the JKR
    // contact radius for hysteretic
    const scalar rS =
        edem ? sqrt(Rstar*max(delta, scalar(0))) : a;

    // Damping (eq 13), sqrt(S_n m*) = sqrt(2 E* m*) sqrt(r_s), with
    // sqrt(r_s) the root x itself when r_s = a = x^2
    const scalar sqrtRS = (!edem && gamma_ > 0) ? x : sqrt(rS);
    const scalar etaN = dampCoeff_*sqrtTwoEstarMStar*sqrtRS;

    const vector fN_AB = (FJKR - etaN*(U_AB & n))*n;

    // Tangential (eqs 12, 14, 16), spring as A's record keeps it
    vector& spring_AB = history.spring();

    const vector Ut =
        U_AB - (U_AB & n)*n - ((rA*pair.omegaA() + rB*pair.omegaB()) ^ n);

    const scalar St = 8.0*Gstar_*rS;
    const scalar etaT = etaN*sqrtStSn_;

    const scalar load =
        JKRContactLaw::frictionLoad(convention_, FJKR, Rstar, gamma_);

    const vector fT_AB =
        JKRContactLaw::contactTangentialForce
        (
            convention_, delta, spring_AB, n, Ut, St, etaT, mu_*load, deltaT
        );
    history.setSpring(spring_AB);

    // Rolling resistance on the relative rolling angular velocity
    vector wRel = pair.omegaA() - pair.omegaB();
    wRel -= (wRel & n)*n;
    const scalar IA = pair.IA();
    const scalar IB = pair.IB();
    const vector tR_AB =
        JKRContactLaw::rollingTorque
        (
            wRel, muR_, load, Rstar,
            IStar_(IA, IB, [&]{ return IA*IB/(IA + IB); }), deltaT
        );

    const vector f_AB = forceCoeff*(fN_AB + fT_AB);

    pair.add
    (
        f_AB,
        forceCoeff*(((-rA*n) ^ fT_AB) + tR_AB),
        forceCoeff*(((rB*n) ^ -fT_AB) - tR_AB)
    );
}


// ************************************************************************* //
