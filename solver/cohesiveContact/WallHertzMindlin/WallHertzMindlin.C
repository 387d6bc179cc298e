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

#include "WallHertzMindlin.H"
#include "JKRContactLaw.H"
#include "contactCoeffs.H"
#include "wordRes.H"
#include "analyticWallMotion.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::vector Foam::WallHertzMindlin<CloudType>::wallVelocity
(
    const WallSiteData<vector>& data
) const
{
    const label patchi = data.patchIndex();

    if (patchi >= 0 && patchi < moving_.size() && moving_[patchi])
    {
        return data.wallData();
    }

    return Zero;
}


template<class CloudType>
void Foam::WallHertzMindlin<CloudType>::evaluateSite
(
    typename CloudType::parcelType& p,
    const point& x,
    const point& site,
    const WallSiteData<vector>& data
) const
{
    const scalar r = 0.5*p.d();
    const vector r_PW = x - site;
    const scalar dist = mag(r_PW);
    const scalar delta = r - dist;

    const bool edem = (convention_ == JKRContactLaw::convention::edem);

    if (delta < 0)
    {
        if
        (
            gamma_ <= 0
         || delta
         <= JKRContactLaw::releaseOverlap(convention_, r, Estar_, gamma_)
         || (!edem && !p.collisionRecords().checkWallRecord(-r_PW, pREff(p)))
        )
        {
            return;
        }
    }

    const vector n = r_PW/(dist + VSMALL);
    const vector U_PW = p.U() - wallVelocity(data);
    const scalar m = p.mass();
    const scalar deltaT = this->owner().mesh().time().deltaTValue();

    const scalar a = JKRContactLaw::contactRadius(delta, r, Estar_, gamma_);
    const scalar FJKR = JKRContactLaw::normalForce(a, r, Estar_, gamma_);

    // Stiffness radius as PairHertzMindlinJKR: Hertz's for edem, the JKR
    // contact radius for hysteretic
    const scalar rS = edem ? sqrt(r*max(delta, scalar(0))) : a;

    const scalar dampCoeff = 2.0*sqrt(5.0/6.0)*mag(beta_);
    const scalar etaN = dampCoeff*sqrt(2.0*Estar_*rS*m);

    const vector fN = (FJKR - etaN*(U_PW & n))*n;

    vector& spring =
        p.collisionRecords().matchWallRecord(-r_PW, pREff(p)).collisionData();

    const vector Ut = U_PW - (U_PW & n)*n + (p.omega() ^ (-r*n));

    const scalar St = 8.0*Gstar_*rS;
    const scalar etaT = dampCoeff*sqrt(St*m);
    const scalar load =
        JKRContactLaw::frictionLoad(convention_, FJKR, r, gamma_);

    const vector fT =
        JKRContactLaw::contactTangentialForce
        (
            convention_, delta, spring, n, Ut, St, etaT, mu_*load, deltaT
        );

    vector w = p.omega();
    w -= (w & n)*n;
    const vector tR =
        JKRContactLaw::rollingTorque
        (
            w, muR_, load, r, p.momentOfInertia(), deltaT
        );

    p.f() += fN + fT;
    p.torque() += ((-r*n) ^ fT) + tR;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::WallHertzMindlin<CloudType>::WallHertzMindlin
(
    const dictionary& dict,
    CloudType& cloud
)
:
    WallModel<CloudType>(dict, cloud, typeName),
    Estar_(0),
    Gstar_(0),
    beta_(0),
    mu_(0),
    muR_(0),
    gamma_(0),
    convention_(JKRContactLaw::convention::edem),
    collisionResolutionSteps_(1),
    moving_(cloud.mesh().boundaryMesh().size(), false)
{
    using namespace contactCoeffs;
    const dictionary& coeffs = this->coeffDict();

    const scalar Ew =
        readBounded(coeffs, "youngsModulus", 0, false, VGREAT, true);
    const scalar nuw =
        readBounded(coeffs, "poissonsRatio", -1, false, 0.5, false);
    const scalar e = readBounded(coeffs, "restitution", 0, false, 1, true);
    mu_ = readBounded(coeffs, "frictionCoefficient", 0, true, VGREAT, true);
    muR_ = readBounded(coeffs, "rollingFriction", 0, true, VGREAT, true);
    gamma_ =
        readBoundedOrDefault
        (
            coeffs, "surfaceEnergy", 0, 0, true, VGREAT, true
        );
    if (gamma_ > 0 || coeffs.found("convention"))
    {
        convention_ = readConvention(coeffs);
    }
    collisionResolutionSteps_ =
        readBounded(coeffs, "collisionResolutionSteps", 0, false, VGREAT, true);

    // The particle's moduli, checked in the cloud's constantProperties
    const dictionary& constProps =
        this->owner().particleProperties().subDict("constantProperties");
    const scalar Ep =
        readBounded(constProps, "youngsModulus", 0, false, VGREAT, true);
    const scalar nup =
        readBounded(constProps, "poissonsRatio", -1, false, 0.5, false);

    Estar_ = JKRContactLaw::Estar(Ep, nup, Ew, nuw);
    Gstar_ = JKRContactLaw::Gstar(Ep, nup, Ew, nuw);
    beta_ = JKRContactLaw::beta(e);

    // The sites carry the values of the field named by pairCollisionCoeffs
    // entry U: a wall-velocity field (e.g. the solver's Uwall) is the wall
    // velocity everywhere; the gas velocity only on the movingWalls
    const word UName(dict.lookupOrDefault<word>("U", word("U")));
    const bool wallVelocityField = (UName != cloud.U().name());

    const wordRes movingNames
    (
        coeffs.lookupOrDefault<wordRes>("movingWalls", wordRes())
    );
    const polyBoundaryMesh& patches = cloud.mesh().boundaryMesh();
    forAll(patches, patchi)
    {
        moving_[patchi] =
            wallVelocityField || movingNames.match(patches[patchi].name());
    }

    Info<< "    " << typeName << ": E* = " << Estar_ << " Pa, G* = " << Gstar_
        << " Pa, beta = " << beta_ << ", wall surfaceEnergy = " << gamma_
        << " J/m2";
    if (gamma_ > 0)
    {
        Info<< " (convention " << JKRContactLaw::conventionName(convention_)
            << ")";
    }
    Info<< ", wall velocity from field " << UName
        << (wallVelocityField ? " on every wall" : " on the movingWalls ")
        << (wallVelocityField ? wordRes() : movingNames) << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::WallHertzMindlin<CloudType>::pREff
(
    const typename CloudType::parcelType& p
) const
{
    const scalar r = 0.5*p.d();

    if (gamma_ <= 0)
    {
        return r;
    }

    return r - JKRContactLaw::releaseOverlap(convention_, r, Estar_, gamma_);
}


template<class CloudType>
Foam::label Foam::WallHertzMindlin<CloudType>::nSubCycles() const
{
    if (!this->owner().size())
    {
        return 1;
    }

    scalar rMin = VGREAT;
    scalar rhoMax = 0;
    scalar UMagMax = 0;

    for (const typename CloudType::parcelType& p : this->owner())
    {
        const scalar r = 0.5*p.d();
        rMin = min(r, rMin);
        rhoMax = max(p.rho(), rhoMax);
        UMagMax = max(mag(p.U()) + mag(p.omega())*r, UMagMax);
    }

    // A vibrating wall striking a resting particle: the impact speed is the
    // wall's (the same "fastest mover on a resting target" bound as the
    // particles' speed), once the step (ending now) reaches its start time
    const polyMesh& mesh = this->owner().mesh();
    const scalar tEnd = this->owner().time().value();
    forAll(mesh.boundaryMesh(), patchi)
    {
        const analyticWallMotion* wallPtr =
            analyticWallMotion::find(mesh, patchi);
        if (wallPtr && tEnd > wallPtr->startTime())
        {
            UMagMax = max(UMagMax, wallPtr->speedBound());
        }
    }

    // Hertz impact of the smallest, densest particle on the wall
    // (m* = m, R* = r), resolved in collisionResolutionSteps sub-steps
    const scalar m = 4.0/3.0*constant::mathematical::pi*pow3(rMin)*rhoMax;
    const scalar dtHertz =
        JKRContactLaw::hertzImpactTime(m, rMin, Estar_, UMagMax)
       /collisionResolutionSteps_;

    return ceil(this->owner().time().deltaTValue()/dtHertz);
}


template<class CloudType>
void Foam::WallHertzMindlin<CloudType>::evaluateWall
(
    typename CloudType::parcelType& p,
    const List<point>& flatSitePoints,
    const List<WallSiteData<vector>>& flatSiteData,
    const List<point>& sharpSitePoints,
    const List<WallSiteData<vector>>& sharpSiteData
) const
{
    evaluateWall
    (
        p,
        p.position(),
        flatSitePoints,
        flatSiteData,
        sharpSitePoints,
        sharpSiteData
    );
}


template<class CloudType>
void Foam::WallHertzMindlin<CloudType>::evaluateWall
(
    typename CloudType::parcelType& p,
    const point& x,
    const List<point>& flatSitePoints,
    const List<WallSiteData<vector>>& flatSiteData,
    const List<point>& sharpSitePoints,
    const List<WallSiteData<vector>>& sharpSiteData
) const
{
    forAll(flatSitePoints, i)
    {
        evaluateSite(p, x, flatSitePoints[i], flatSiteData[i]);
    }

    forAll(sharpSitePoints, i)
    {
        evaluateSite(p, x, sharpSitePoints[i], sharpSiteData[i]);
    }
}


// ************************************************************************* //
