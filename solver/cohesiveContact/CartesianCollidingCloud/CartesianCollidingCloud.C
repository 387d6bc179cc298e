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

#include "CartesianCollidingCloud.H"
#include "profiling.H"
#include "BinnedCollision.H"
#include "binnedCollisionLibrarySize.H"
#include "subCycleTime.H"
#include "Switch.H"
#include "meshTools.H"
#include "collisionRecordsInPlace.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
typename Foam::CartesianCollidingCloud<CloudType>::binnedType*
Foam::CartesianCollidingCloud<CloudType>::binnedEngine()
{
    binnedType* enginePtr = dynamic_cast<binnedType*>(&this->collision());

    if (enginePtr && enginePtr->cartesianModels())
    {
        return enginePtr;
    }

    return nullptr;
}


template<class CloudType>
template<class TrackCloudType>
void Foam::CartesianCollidingCloud<CloudType>::holdFluidForces
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td,
    const label i,
    const scalar dt
)
{
    // The terms of KinematicParcel::calcVelocity (no implicit non-coupled
    // force, no extra source), at this sub-cycle's velocity
    const parcelType& p = *parcels_[i];
    const typename TrackCloudType::forceType& forces = cloud.forces();

    const scalar mass = p.mass();
    const scalar Re = p.Re(td);
    const forceSuSp Fcp = forces.calcCoupled(p, td, dt, mass, Re, td.muc());
    const forceSuSp Fncp =
        forces.calcNonCoupled(p, td, dt, mass, Re, td.muc());
    const scalar massEff = forces.massEff(p, td, mass);

    const vector acp = (Fcp.Sp()*td.Uc() + Fcp.Su())/massEff;
    const vector ancp = (Fncp.Su() + vector::zero)/massEff;
    const scalar bcp = Fcp.Sp()/massEff;

    forceAlpha_[i] = acp + ancp;
    forceBeta_[i] = bcp;
    forceAlphaNonCoupled_[i] = ancp;
    massEff_[i] = massEff;
    dtEff_[i] = cloud.UIntegrator().dtEff(dt, bcp);
    Spu_[i] = dt*Fcp.Sp();
    nParticle_[i] = p.nParticle();
}


template<class CloudType>
template<class TrackCloudType>
void Foam::CartesianCollidingCloud<CloudType>::applyFluidForces
(
    TrackCloudType& cloud,
    const label i,
    const scalar dt
)
{
    parcelType& p = *parcels_[i];

    const vector deltaU =
        integrationScheme::explicitDelta
        (
            p.U(), dtEff_[i], forceAlpha_[i], forceBeta_[i]
        );
    const vector deltaUcp = deltaU - forceAlphaNonCoupled_[i]*dt;

    vector Unew = p.U() + deltaU;
    vector dUTrans = Zero;
    dUTrans -= massEff_[i]*deltaUcp;

    const polyMesh& mesh = cloud.pMesh();
    if (mesh.nSolutionD() != 3)
    {
        meshTools::constrainDirection(mesh, mesh.solutionD(), Unew);
        meshTools::constrainDirection(mesh, mesh.solutionD(), dUTrans);
    }
    p.U() = Unew;

    if (cloud.solution().coupled())
    {
        const label celli = p.cell();
        cloud.UTrans()[celli] += nParticle_[i]*dUTrans;
        cloud.UCoeff()[celli] += nParticle_[i]*Spu_[i];
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CartesianCollidingCloud<CloudType>::CartesianCollidingCloud
(
    const word& cloudName,
    const volScalarField& rho,
    const volVectorField& U,
    const volScalarField& mu,
    const dimensionedVector& g,
    bool readFields
)
:
    CloudType(cloudName, rho, U, mu, g, readFields),
    cartesianSubCycles_(false),
    holdFluidForces_(true)
{
    // This executable's copies of the engine's templates run on the
    // library's engine: both must see one class
    if (sizeof(binnedType) != binnedCollisionLibrarySize<CloudType>())
    {
        FatalErrorInFunction
            << "this executable was compiled against other binnedCollision"
            << " headers than libfbaldCohesiveContact (a BinnedCollision of "
            << sizeof(binnedType) << " bytes here, "
            << binnedCollisionLibrarySize<CloudType>()
            << " in the library): rebuild both with ./Allwmake"
            << exit(FatalError);
    }

    const dictionary& solutionDict = this->solution().dict();

    if (solutionDict.found("cartesianSubCycles"))
    {
        const word value(solutionDict.get<word>("cartesianSubCycles"));
        const Switch sw(value, true);
        if (!sw.valid())
        {
            FatalIOErrorInFunction(solutionDict)
                << "Entry 'cartesianSubCycles' = " << value << " in "
                << solutionDict.name() << " is not a switch; allowed: yes"
                << " or no (default no)" << exit(FatalIOError);
        }
        cartesianSubCycles_ = sw;
    }

    if (solutionDict.found("fluidForces"))
    {
        const word value(solutionDict.get<word>("fluidForces"));
        if (value != "fluidStep" && value != "subCycle")
        {
            FatalIOErrorInFunction(solutionDict)
                << "Entry 'fluidForces' = " << value << " in "
                << solutionDict.name() << " is not allowed; allowed:"
                << " fluidStep (coefficients held over the fluid step,"
                << " default) or subCycle (evaluated every sub-cycle)"
                << exit(FatalIOError);
        }
        holdFluidForces_ = (value == "fluidStep");
    }

    // An inactive cloud has no sub-models to check (and never moves)
    if (cartesianSubCycles_ && this->solution().active())
    {
        if (!binnedEngine())
        {
            FatalIOErrorInFunction(solutionDict)
                << "Entry 'cartesianSubCycles' = yes in "
                << solutionDict.name() << " needs collisionModel"
                << " binnedCollision with pair and wall models that take"
                << " Cartesian positions (pairModel pairHertzMindlinJKR,"
                << " wallModel wallHertzMindlin); the case has collisionModel "
                << this->collision().type() << exit(FatalIOError);
        }
        if (this->dispersion().type() != "none")
        {
            FatalIOErrorInFunction(solutionDict)
                << "Entry 'cartesianSubCycles' = yes in "
                << solutionDict.name() << " needs dispersionModel none;"
                << " the case has " << this->dispersion().type()
                << exit(FatalIOError);
        }
        Info<< "Cloud " << cloudName << ": Cartesian DEM sub-cycles, one"
            << " track through the mesh per fluid step, fluid forces "
            << (
                   holdFluidForces_
                 ? "held over the fluid step"
                 : "evaluated every sub-cycle"
               )
            << nl << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::CartesianCollidingCloud<CloudType>::evolve()
{
    if (this->solution().canEvolve())
    {
        typename parcelType::trackingData td(*this);

        this->solve(*this, td);
    }
}


template<class CloudType>
template<class TrackCloudType>
void Foam::CartesianCollidingCloud<CloudType>::motion
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td
)
{
    const label nSubCycles = this->collision().nSubCycles();
    binnedType* enginePtr = cartesianSubCycles_ ? binnedEngine() : nullptr;

    if (!enginePtr || nSubCycles <= 1 || !this->solution().transient())
    {
        CloudType::motion(cloud, td);
        return;
    }

    Info<< "    " << nSubCycles << " move-collide subCycles (Cartesian)"
        << endl;

    Time& time = const_cast<Time&>(this->db().time());
    const scalar deltaT = time.deltaTValue();

    // Positions and gas values at the start of the fluid step
    addProfiling(gather, "cartesianSubCycles::gasAtParcels");
    const label n = this->size();
    parcels_.clear();
    x0_.clear();
    Uc_.clear();
    rhoc_.clear();
    muc_.clear();
    parcels_.setCapacity(n);
    x0_.setCapacity(n);
    Uc_.setCapacity(n);
    rhoc_.setCapacity(n);
    muc_.setCapacity(n);
    for (parcelType& p : *this)
    {
        parcels_.append(&p);
        x0_.append(p.position());
        p.setCellValues(cloud, td);
        Uc_.append(td.Uc());
        rhoc_.append(td.rhoc());
        muc_.append(td.muc());
    }
    x_ = x0_;
    if (holdFluidForces_)
    {
        forceAlpha_.setSize(n);
        forceBeta_.setSize(n);
        forceAlphaNonCoupled_.setSize(n);
        massEff_.setSize(n);
        dtEff_.setSize(n);
        Spu_.setSize(n);
        nParticle_.setSize(n);
    }
    endProfiling(gather);

    enginePtr->setPositions(&x_);

    // Symplectic leapfrog as upstream's moveCollide: half kick with the
    // stored contact force, drift and fluid forces, contacts, half kick.
    // A sub-step's closing half kick runs in the same pass over the
    // parcels as the next one's opening half kick (nothing reads the
    // parcels between them): one pass fewer a sub-step
    auto halfKick = [](parcelType& p, const scalar dt)
    {
        p.U() += 0.5*dt*p.f()/p.mass();
        p.angularMomentum() += 0.5*dt*p.torque();
    };
    subCycleTime subCycle(time, nSubCycles);
    bool closeKick = false;
    scalar dtClose = 0;
    while (!(++subCycle).end())
    {
        const scalar dt = time.deltaTValue();

        addProfiling(kick, "cartesianSubCycles::driftAndFluidForces");
        forAll(parcels_, i)
        {
            parcelType& p = *parcels_[i];

            if (closeKick)
            {
                halfKick(p, dtClose);
            }
            halfKick(p, dt);

            if (p.active())
            {
                x_[i] += dt*p.U();
            }

            if (!holdFluidForces_ || subCycle.index() == 1)
            {
                td.Uc() = Uc_[i];
                td.rhoc() = rhoc_[i];
                td.muc() = muc_[i];
            }
            if (!holdFluidForces_)
            {
                p.calc(cloud, td, dt);
                continue;
            }
            if (subCycle.index() == 1)
            {
                holdFluidForces(cloud, td, i, dt);
            }
            applyFluidForces(cloud, i, dt);
        }

        endProfiling(kick);

        this->collision().collide();

        closeKick = true;
        dtClose = dt;
    }

    // The last sub-step's closing half kick
    for (parcelType* pPtr : parcels_)
    {
        halfKick(*pPtr, dtClose);
    }
    subCycle.endSubCycle();

    enginePtr->setPositions(nullptr);

    // One track from the start to the end position, forces off
    forAll(parcels_, i)
    {
        parcelType& p = *parcels_[i];
        p.UTurb() = p.U();
        p.U() = (x_[i] - x0_[i])/deltaT;
    }

    this->forces().setCalcCoupled(false);
    this->forces().setCalcNonCoupled(false);

    // With the forces off there is nothing to integrate along the track:
    // one segment per cell crossed instead of the cloud's maxCo fractions
    // (each a barycentric step, an interpolation of the gas and a force
    // call that changes nothing)
    cloudSolution& solution = this->solution();
    dictionary& solutionDict = const_cast<dictionary&>(solution.dict());
    const scalar maxCo = solution.maxCo();
    solutionDict.set("maxCo", GREAT);
    solution.read();

    td.part() = parcelType::trackingData::tpLinearTrack;
    {
        addProfiling(track, "cartesianSubCycles::track");
        CloudType::move(cloud, td, deltaT);
    }

    solutionDict.set("maxCo", maxCo);
    solution.read();

    this->forces().setCalcCoupled(true);
    this->forces().setCalcNonCoupled(true);

    for (parcelType& p : *this)
    {
        p.U() = p.UTurb();
        p.UTurb() = Zero;
    }

    parcels_.clear();

    this->updateCellOccupancy();
}


template<class CloudType>
void Foam::CartesianCollidingCloud<CloudType>::sortPairRecords() const
{
    for (const parcelType& p : *this)
    {
        collisionRecordsInPlace::sortByPartner
        (
            const_cast<parcelType&>(p).collisionRecords().pairRecords()
        );
    }
}


template<class CloudType>
void Foam::CartesianCollidingCloud<CloudType>::writeFields() const
{
    sortPairRecords();
    CloudType::writeFields();
}


// ************************************************************************* //
