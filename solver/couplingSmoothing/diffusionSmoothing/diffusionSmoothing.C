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

#include "diffusionSmoothing.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "fvmSup.H"
#include "fvmLaplacian.H"
#include "fvcLaplacian.H"
#include "zeroGradientFvPatchFields.H"
#include "boundedEntry.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingSmoothings
{
    defineTypeNameAndDebug(diffusion, 0);
    addToRunTimeSelectionTable(couplingSmoothing, diffusion, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingSmoothings::diffusion::diffusion
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    couplingSmoothing(mesh, dict),
    bandwidth_(readBounded(coeffs_, "bandwidth", 0, false, 1, true)),
    implicit_(false),
    nSteps_(coeffs_.getOrDefault<label>("nSteps", 8)),
    stepFraction_
    (
        coeffs_.found("stepFraction")
      ? readBounded(coeffs_, "stepFraction", 0, false, 1, true)
      : 0.5
    ),
    solverControls_()
{
    const word integration
    (
        coeffs_.getOrDefault<word>("integration", "explicit")
    );
    if (integration == "implicit")
    {
        implicit_ = true;
    }
    else if (integration != "explicit")
    {
        FatalIOErrorInFunction(coeffs_)
            << "Unknown integration " << integration
            << "; allowed: explicit implicit" << exit(FatalIOError);
    }

    if (nSteps_ < 1 || nSteps_ > 100)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry nSteps = " << nSteps_
            << " is out of range; allowed: 1 <= nSteps <= 100"
            << exit(FatalIOError);
    }

    solverControls_.add("solver", "PCG");
    solverControls_.add("preconditioner", "DIC");
    solverControls_.add
    (
        "tolerance",
        coeffs_.found("tolerance")
      ? readBounded(coeffs_, "tolerance", 0, false, 1e-3, true)
      : 1e-14
    );
    solverControls_.add("relTol", 0.0);
    solverControls_.add("maxIter", 1000);

    Info<< "    bandwidth " << bandwidth_ << " m, " << integration
        << " pseudo-time steps" << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
void Foam::couplingSmoothings::diffusion::smoothenField
(
    Field<Type>& density
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;

    fieldType q
    (
        IOobject
        (
            "smoothed" + word(pTraits<Type>::typeName),
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensioned<Type>(dimless, Zero),
        zeroGradientFvPatchField<Type>::typeName
    );
    q.primitiveFieldRef() = density;
    q.correctBoundaryConditions();

    if (implicit_)
    {
        integrateImplicit(q);
    }
    else
    {
        integrateExplicit(q);
    }

    density = q.primitiveField();
}


template<class Type>
void Foam::couplingSmoothings::diffusion::integrateExplicit
(
    GeometricField<Type, fvPatchField, volMesh>& q
) const
{
    // Forward Euler in the pseudo-time: q_i gains dtau/V_i times the sum of
    // the face fluxes, so the total changes only by round-off. The step is
    // stepFraction of the largest step that keeps every new value a
    // positive mix of old ones, dtau*lambda_i <= 1, lambda_i the sum of the
    // cell's face coefficients |Sf|/|d| over its volume (walls carry none)
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceScalarField& deltaCoeffs = mesh_.nonOrthDeltaCoeffs();
    const surfaceScalarField& magSf = mesh_.magSf();

    scalarField lambda(mesh_.nCells(), Zero);
    forAll(own, facei)
    {
        const scalar w = magSf[facei]*deltaCoeffs[facei];
        lambda[own[facei]] += w;
        lambda[nei[facei]] += w;
    }
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& patch = mesh_.boundary()[patchi];
        if (patch.coupled())
        {
            const labelUList& cells = patch.faceCells();
            forAll(cells, i)
            {
                lambda[cells[i]] +=
                    magSf.boundaryField()[patchi][i]
                   *deltaCoeffs.boundaryField()[patchi][i];
            }
        }
    }
    lambda /= mesh_.V();

    const scalar T(0.5*sqr(bandwidth_));
    const label nSteps
    (
        max(label(1), label(ceil(T*gMax(lambda)/stepFraction_)))
    );
    const dimensionedScalar dtau("dtau", dimArea, T/nSteps);

    for (label step = 0; step < nSteps; ++step)
    {
        q.primitiveFieldRef() += (dtau*fvc::laplacian(q))().primitiveField();
        q.correctBoundaryConditions();
    }
}


template<class Type>
void Foam::couplingSmoothings::diffusion::integrateImplicit
(
    GeometricField<Type, fvPatchField, volMesh>& q
) const
{
    // Pseudo-time of unit diffusivity, as an area: T = b^2/2 in all.
    // BDF2 steps after one backward Euler step: second order in the
    // pseudo-time (backward Euler alone overshoots the peak by about
    // 15/(8 n) in 3-D) and L-stable, so the cell-sized jumps of the
    // deposit are damped at once, where Crank-Nicolson would let them ring
    const scalar dtau(0.5*sqr(bandwidth_)/nSteps_);
    const dimensionedScalar one("one", dimless, 1);

    // The two matrices depend on the mesh only: assembled once a call, the
    // steps change only their sources (q^n V, then (4 q^n - q^n-1) V/3)
    fvMatrix<Type> eulerEqn
    (
        fvm::Sp(one, q)
      - fvm::laplacian(dimensionedScalar("dtau", dimArea, dtau), q)
    );
    fvMatrix<Type> bdf2Eqn
    (
        fvm::Sp(one, q)
      - fvm::laplacian(dimensionedScalar("dtau", dimArea, 2*dtau/3), q)
    );
    const scalarField& V = mesh_.V();

    Field<Type> qOld(q.primitiveField());
    eulerEqn.source() = V*qOld;
    eulerEqn.solve(solverControls_);

    for (label step = 1; step < nSteps_; ++step)
    {
        Field<Type> q0(q.primitiveField());
        bdf2Eqn.source() = V*(4*q0 - qOld)/3;
        bdf2Eqn.solve(solverControls_);
        qOld.transfer(q0);
    }

}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingSmoothings::diffusion::smoothen(scalarField& density) const
{
    smoothenField(density);
}


void Foam::couplingSmoothings::diffusion::smoothen(vectorField& density) const
{
    smoothenField(density);
}


// ************************************************************************* //
