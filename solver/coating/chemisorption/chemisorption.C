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

#include "chemisorption.H"
#include "addToRunTimeSelectionTable.H"
#include "boundedEntry.H"
#include "kineticTheory.H"
#include "couplingSmoothing.H"
#include "fvm.H"
#include "fvc.H"
#include "EulerDdtScheme.H"
#include "convectionScheme.H"
#include "laplacianScheme.H"
#include "fixedValueFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"
#include "IOField.H"
#include "IStringStream.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace coatingModels
{
    defineTypeNameAndDebug(chemisorption, 0);
    addToRunTimeSelectionTable(coatingModel, chemisorption, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- 0/pPrecursor where the case has it; otherwise p0 inside, the inlet
//  patches fixed, constraint patches as their type, zeroGradient elsewhere
tmp<volScalarField> precursorField
(
    const fvMesh& mesh,
    const labelList& inletPatches,
    const scalar p0
)
{
    IOobject io
    (
        "pPrecursor",
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (io.typeHeaderOk<volScalarField>(true))
    {
        Info<< "    precursor from " << io.objectPath() << endl;
        return tmp<volScalarField>::New(io, mesh);
    }

    wordList types
    (
        mesh.boundary().size(),
        zeroGradientFvPatchScalarField::typeName
    );
    forAll(mesh.boundary(), patchi)
    {
        const word& patchType = mesh.boundary()[patchi].type();
        if (polyPatch::constraintType(patchType))
        {
            types[patchi] = patchType;
        }
    }
    for (const label patchi : inletPatches)
    {
        types[patchi] = fixedValueFvPatchScalarField::typeName;
    }

    io.readOpt() = IOobject::NO_READ;
    return tmp<volScalarField>::New
    (
        io,
        mesh,
        dimensionedScalar("p0", dimPressure, p0),
        types
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::labelList Foam::coatingModels::chemisorption::patchLabels
(
    const word& key,
    const wordList& deflt
) const
{
    wordRes names(deflt.size());
    forAll(deflt, i)
    {
        names[i] = wordRe(deflt[i]);
    }
    coeffs_.readIfPresent(key, names);
    const labelList ids
    (
        mesh_.boundaryMesh().patchSet(names, false, true).sortedToc()
    );
    if (ids.empty())
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry '" << key << "' " << names
            << " names no patch; patches: " << mesh_.boundaryMesh().names()
            << exit(FatalIOError);
    }
    return ids;
}


Foam::scalar Foam::coatingModels::chemisorption::inletPressure
(
    scalar t
) const
{
    const scalar s = t - pulseStart_;
    if (s < 0)
    {
        return 0;
    }
    const scalar period = pulseDuration_ + purgeDuration_;
    const scalar k = std::floor(s/period);
    if (k >= pulses_)
    {
        return 0;
    }
    return (s - k*period < pulseDuration_) ? pIn_ : 0;
}


Foam::scalar Foam::coatingModels::chemisorption::exposedFraction
(
    const parcelType& p
) const
{
    const collisionRecordList& records = p.collisionRecords();
    const label nContacts =
        records.pairRecords().size() + records.wallRecords().size();

    if (!nContacts || capRadius_ <= 0)
    {
        return 1;
    }

    const scalar sinSqr = min(1.0, sqr(2*capRadius_/p.d()));
    const scalar cap = 0.5*(1 - Foam::sqrt(1 - sinSqr));

    return max(0.0, 1 - nContacts*cap);
}


Foam::tmp<Foam::scalarField> Foam::coatingModels::chemisorption::uptake
(
    cloudType& cloud,
    const volScalarField& alphac,
    const couplingSmoothing& smoothing
)
{
    const scalar dt = mesh_.time().deltaTValue();
    const scalar kT = kineticTheory::kB()*T_;
    const scalar Ns = Ns_*NsScale_;
    // k = rate*p_i*f
    const scalar rate = s0_*kineticTheory::impingementFlux(1, T_, M_)/Ns;

    const scalarField& pI = pPrecursor_.primitiveField();
    const scalarField& V = mesh_.V();

    // Molecules each parcel and each cell would take up
    DynamicList<scalar> dTheta(cloud.size());
    tmp<scalarField> tTaken(new scalarField(mesh_.nCells(), 0));
    scalarField& taken = tTaken.ref();

    for (const parcelType& p : cloud)
    {
        const label celli = p.cell();
        const scalar k = rate*max(pI[celli], 0.0)*exposedFraction(p);
        const scalar dth = (1 - coverage(p))*(-std::expm1(-k*dt));
        dTheta.append(dth);
        taken[celli] +=
            Ns*constant::mathematical::pi*sqr(p.d())*p.nParticle()*dth;
    }

    // Never more than the cell holds
    scalarField limit(mesh_.nCells(), 1);
    forAll(taken, celli)
    {
        const scalar held = alphac[celli]*max(pI[celli], 0.0)*V[celli]/kT;
        if (taken[celli] > held)
        {
            limit[celli] = held/taken[celli];
            taken[celli] = held;
        }
    }

    label i = 0;
    for (parcelType& p : cloud)
    {
        coverage(p) += dTheta[i++]*limit[p.cell()];
    }

    // Sink rate density [Pa/s]
    taken *= kT/(dt*V);

    if (smoothing.active())
    {
        const scalar before = gSum(taken*V);
        smoothing.smoothen(taken);
        const scalar after = gSum(taken*V);
        if (after > 0)
        {
            // exactly what the particles took
            taken *= before/after;
        }
    }

    return tTaken;
}


void Foam::coatingModels::chemisorption::writeCoverage
(
    const cloudType& cloud
) const
{
    IOField<scalar> theta
    (
        cloud.fieldIOobject("coverage", IOobject::NO_READ),
        cloud.size()
    );
    label i = 0;
    for (const parcelType& p : cloud)
    {
        theta[i++] = coverage(p);
    }
    // as the cloud's own fields: nothing where a rank holds no parcel
    theta.write(cloud.size() > 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coatingModels::chemisorption::chemisorption
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    coatingModel(mesh, dict),
    T_(readBoundedOrDefault(coeffs_, "temperature", 423, 0, false, 5000, true)),
    pGas_(readBoundedOrDefault(coeffs_, "pressure", 1000, 0, false, 1e7, true)),
    M_(readBoundedOrDefault(coeffs_, "molarMass", 0.07209, 0, false, 1, true)),
    d_
    (
        readBoundedOrDefault
        (
            coeffs_, "collisionDiameter", 5.4e-10, 1e-10, true, 2e-9, true
        )
    ),
    Mc_
    (
        readBoundedOrDefault
        (
            coeffs_, "carrierMolarMass", 0.0280134, 0, false, 1, true
        )
    ),
    dc_
    (
        readBoundedOrDefault
        (
            coeffs_, "carrierCollisionDiameter", 3.798e-10,
            1e-10, true, 2e-9, true
        )
    ),
    s0_
    (
        readBoundedOrDefault
        (
            coeffs_, "stickingProbability", 1e-3, 0, false, 1, true
        )
    ),
    Ns_(readBoundedOrDefault(coeffs_, "siteDensity", 5.7e18, 0, false, 1e20, true)),
    NsScale_
    (
        readBoundedOrDefault(coeffs_, "siteDensityScale", 1, 0, false, 1, true)
    ),
    capRadius_(readBoundedOrDefault(coeffs_, "capRadius", 0, 0, true, 1, true)),
    inletPatches_(patchLabels("inletPatches", wordList(1, "inlet"))),
    pIn_
    (
        readBoundedOrDefault
        (
            coeffs_, "partialPressure", 10, 0, true, pGas_, false
        )
    ),
    pulseStart_
    (
        readBoundedOrDefault(coeffs_, "pulseStart", 0, 0, true, GREAT, true)
    ),
    pulseDuration_
    (
        readBoundedOrDefault
        (
            coeffs_, "pulseDuration", 1, 0, false, GREAT, true
        )
    ),
    purgeDuration_
    (
        readBoundedOrDefault
        (
            coeffs_, "purgeDuration", 0, 0, true, GREAT, true
        )
    ),
    pulses_(coeffs_.getOrDefault<label>("pulses", 1)),
    convection_(coeffs_.getOrDefault<string>("convection", "Gauss vanLeer")),
    solverDict_
    (
        coeffs_.subOrEmptyDict("solver").empty()
      ? dictionary
        (
            IStringStream
            (
                "solver PBiCGStab; preconditioner DILU;"
                " tolerance 1e-15; relTol 0;"
            )()
        )
      : coeffs_.subDict("solver")
    ),
    D_(kineticTheory::binaryDiffusivity(pGas_, T_, M_, d_, Mc_, dc_)),
    pPrecursor_
    (
        IOobject
        (
            "pPrecursor",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        precursorField
        (
            mesh,
            inletPatches_,
            readBoundedOrDefault
            (
                coeffs_, "initialPartialPressure", 0, 0, true, pGas_, false
            )
        )
    ),
    fed_(0),
    left_(0),
    taken_(0),
    held0_(0),
    started_(false)
{
    if (pulses_ < 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'pulses' = " << pulses_
            << " must be at least 1, in " << coeffs_.name()
            << exit(FatalIOError);
    }

    pPrecursor_.oldTime();
    mesh.setFluxRequired(pPrecursor_.name());

    Info<< "    precursor M = " << M_ << " kg/mol, d = " << d_
        << " m; carrier M = " << Mc_ << " kg/mol, d = " << dc_ << " m" << nl
        << "    binary diffusion coefficient at " << pGas_ << " Pa, "
        << T_ << " K: " << D_ << " m2/s" << nl
        << "    sticking probability " << s0_ << ", site density "
        << Ns_ << " 1/m2 times " << NsScale_ << ", contact cap radius "
        << capRadius_ << " m" << nl
        << "    inlet " << pIn_ << " Pa from " << pulseStart_ << " s for "
        << pulseDuration_ << " s, purge " << purgeDuration_ << " s, "
        << pulses_ << " pulse(s)" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coatingModels::chemisorption::correct
(
    cloudType& cloud,
    const volScalarField& alphac,
    const surfaceScalarField& alphaPhi,
    const couplingSmoothing& smoothing
)
{
    if (!started_ && cloud.dispersion().active())
    {
        FatalErrorInFunction
            << "The coating keeps each parcel's coverage in its tTurb slot,"
            << " which the dispersion model "
            << cloud.dispersion().type() << " uses: select none"
            << exit(FatalError);
    }

    const Time& runTime = mesh_.time();
    const scalar dt = runTime.deltaTValue();
    const scalar toKg = M_/(kineticTheory::kB()*kineticTheory::NA()*T_);

    // Uptake from the precursor of the step's start
    volScalarField::Internal sink
    (
        IOobject("pPrecursorSink", runTime.timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimPressure/dimTime, Zero)
    );
    sink.field() = uptake(cloud, alphac, smoothing);

    // The inlet at the step's end (Euler); stores the old level first
    const scalar pIn = inletPressure(runTime.value());
    for (const label patchi : inletPatches_)
    {
        pPrecursor_.boundaryFieldRef()[patchi] == pIn;
    }

    // The volumes Euler's old level takes
    const scalarField V0
    (
        mesh_.moving() ? mesh_.Vsc0()().field() : mesh_.V().field()
    );
    const scalar heldOld =
        gSum
        (
            alphac.oldTime().primitiveField()
           *pPrecursor_.oldTime().primitiveField()*V0
        );
    if (!started_)
    {
        held0_ = heldOld*toKg;
        started_ = true;
    }

    const surfaceScalarField alphaD
    (
        "alphaD",
        fvc::interpolate(alphac)*dimensionedScalar("D", dimViscosity, D_)
    );

    IStringStream convectionIs(convection_);
    IStringStream laplacianIs("Gauss linear corrected");

    fvScalarMatrix eqn
    (
        fv::EulerDdtScheme<scalar>(mesh_).fvmDdt(alphac, pPrecursor_)
      + fv::convectionScheme<scalar>::New(mesh_, alphaPhi, convectionIs)
            ->fvmDiv(alphaPhi, pPrecursor_)
      - fv::laplacianScheme<scalar, scalar>::New(mesh_, laplacianIs)
            ->fvmLaplacian(alphaD, pPrecursor_)
      + fvm::Su(sink, pPrecursor_)
    );
    eqn.solve(solverDict_);

    // The step's balance from the solved equation's own fluxes
    const surfaceScalarField flux(eqn.flux());
    scalar inRate = 0;
    scalar outRate = 0;
    forAll(flux.boundaryField(), patchi)
    {
        const fvsPatchScalarField& fp = flux.boundaryField()[patchi];
        if (fp.coupled())
        {
            continue;
        }
        if (inletPatches_.found(patchi))
        {
            inRate -= sum(fp);
        }
        else
        {
            outRate += sum(fp);
        }
    }
    reduce(inRate, sumOp<scalar>());
    reduce(outRate, sumOp<scalar>());

    const scalar held =
        gSum(alphac.primitiveField()*pPrecursor_.primitiveField()*mesh_.V());
    const scalar takenStep = gSum(sink.field()*mesh_.V())*dt;

    fed_ += inRate*dt*toKg;
    left_ += outRate*dt*toKg;
    taken_ += takenStep*toKg;

    const scalar scale = max(held0_ + fed_, VSMALL);
    Info<< "Precursor fed = " << fed_ << " kg, left = " << left_
        << " kg, taken up = " << taken_ << " kg, in gas = " << held*toKg
        << " kg, at start = " << held0_ << " kg, balance error = "
        << (held0_ + fed_ - left_ - taken_ - held*toKg)/scale
        << ", step imbalance = "
        << (held - heldOld + (outRate - inRate)*dt + takenStep)*toKg/scale
        << endl;

    // Coverage over the particles
    scalar sumTheta = 0;
    scalar minTheta = GREAT;
    scalar maxTheta = -GREAT;
    label n = 0;
    for (const parcelType& p : cloud)
    {
        sumTheta += coverage(p);
        minTheta = min(minTheta, coverage(p));
        maxTheta = max(maxTheta, coverage(p));
        ++n;
    }
    reduce(sumTheta, sumOp<scalar>());
    reduce(minTheta, minOp<scalar>());
    reduce(maxTheta, maxOp<scalar>());
    reduce(n, sumOp<label>());
    if (n)
    {
        Info<< "Coverage mean = " << sumTheta/n << ", min = " << minTheta
            << ", max = " << maxTheta << " over " << n << " parcels"
            << endl;
    }

    if (runTime.writeTime())
    {
        writeCoverage(cloud);
    }
}


// ************************************************************************* //
