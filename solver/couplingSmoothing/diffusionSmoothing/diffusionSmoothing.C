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
#include "diffusionSweeps.H"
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
    // Forward Euler in the pseudo-time, one direction at a time (the
    // directional parts of the Laplacian commute on a tensor-product mesh,
    // so the split is exact there). A face carries direction d with the
    // weight n_d^2 of its unit normal. In 1-D the step dtau = h^2/6 cancels
    // the scheme's leading error (the discrete kernel's excess kurtosis);
    // the face's pseudo-time T_f = b^2/2 + h_f^2/12 adds the variance of
    // the two cell boxes (the deposit and the cell average) that the cell
    // field of the kernel holds. The steps are n = 6 m/(1 + 1/(120 m)),
    // m = T_f/h_f^2, rounded, which also matches the boxes' fourth
    // cumulant, so the cell field is the kernel's to within 2 % of its
    // peak from one cell per bandwidth. Each step moves dtau_f |Sf| n_d^2
    // /h_f (q_N - q_P) across a face: the total changes only by round-off,
    // and at most half of a cell's content leaves it in a step, so the
    // field stays positive.

    // The sweeps are the mesh's until it moves (diffusionSweeps); another
    // bandwidth's are replaced
    const diffusionSweeps* existing =
        mesh_.findObject<diffusionSweeps>(diffusionSweeps::typeName);
    if (existing && existing->bandwidth() != bandwidth_)
    {
        diffusionSweeps::Delete(mesh_);
    }
    const diffusionSweeps& sweeps = diffusionSweeps::New(mesh_, bandwidth_);

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const scalarField& V = mesh_.V();
    const fvBoundaryMesh& patches = mesh_.boundary();

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        const diffusionSweeps::sweep& s = sweeps[d];

        for (label step = 0; step < s.nSteps; ++step)
        {
            q.correctBoundaryConditions();
            const Field<Type>& qi = q.primitiveField();
            Field<Type> dq(qi.size(), Zero);

            forAll(s.faces, i)
            {
                const label facei = s.faces[i];
                const Type flux =
                    s.coeffs[i]*(qi[nei[facei]] - qi[own[facei]]);
                dq[own[facei]] += flux;
                dq[nei[facei]] -= flux;
            }
            forAll(patches, patchi)
            {
                if (!s.coupled.set(patchi))
                {
                    continue;
                }
                const labelUList& cells = patches[patchi].faceCells();
                const Field<Type> qNbr
                (
                    q.boundaryField()[patchi].patchNeighbourField()
                );
                const scalarField& c = s.coupled[patchi];
                forAll(cells, i)
                {
                    dq[cells[i]] += c[i]*(qNbr[i] - qi[cells[i]]);
                }
            }

            q.primitiveFieldRef() += dq/V;
        }
    }
    q.correctBoundaryConditions();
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
