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
    cartesianSubCycles_(false)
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
            << " track through the mesh per fluid step" << nl << endl;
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
    endProfiling(gather);

    enginePtr->setPositions(&x_);

    // Symplectic leapfrog as upstream's moveCollide: half kick with the
    // stored contact force, drift and fluid forces, contacts, half kick
    subCycleTime subCycle(time, nSubCycles);
    while (!(++subCycle).end())
    {
        const scalar dt = time.deltaTValue();

        addProfiling(kick, "cartesianSubCycles::driftAndFluidForces");
        forAll(parcels_, i)
        {
            parcelType& p = *parcels_[i];

            p.U() += 0.5*dt*p.f()/p.mass();
            p.angularMomentum() += 0.5*dt*p.torque();

            if (p.active())
            {
                x_[i] += dt*p.U();
            }

            td.Uc() = Uc_[i];
            td.rhoc() = rhoc_[i];
            td.muc() = muc_[i];
            p.calc(cloud, td, dt);
        }

        endProfiling(kick);

        this->collision().collide();

        for (parcelType* pPtr : parcels_)
        {
            parcelType& p = *pPtr;
            p.U() += 0.5*dt*p.f()/p.mass();
            p.angularMomentum() += 0.5*dt*p.torque();
        }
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


// ************************************************************************* //
