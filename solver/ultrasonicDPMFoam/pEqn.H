// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// Gas pressure corrector (replaces upstream DPMDyMFoam's pEqn.H).
//
// The continuity of the gas phase over the moving cells,
//     d/dt(alphac rho/rho0) + div(alphac (U - U_mesh)) = 0,
// with the gas model's density (gasCompressibility): a barotropic gas adds
// the storage d/dt(alphac (rho - rho0)/rho0), implicit in p; it holds its
// pressure level itself, so it takes no pressure reference.
//
// The time derivative of a moving cell is taken over the cell as it moves
// (its volume change included), so the divergence takes the flux relative
// to the mesh. Upstream's corrector pairs it with the absolute flux, which
// counts the volume a moving wall sweeps twice: the wall then pushes out
// twice the gas it displaces (seen as a mass imbalance of exactly the
// swept volume rate in a compressible run).

{
    volVectorField HbyA(constrainHbyA(rAUc*UcEqn.H(), Uc, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + alphacf*rAUcf*fvc::ddtCorr(Uc, Ucf)
    );

    const bool pinLevel = p.needReference() && !gas.compressible();

    if (pinLevel)
    {
        fvc::makeRelative(phiHbyA, Uc);
        adjustPhi(phiHbyA, Uc, p);
        fvc::makeAbsolute(phiHbyA, Uc);
    }

    phiHbyA += phicForces;

    // The flux the pressure boundary conditions must give
    constrainPressure(p, Uc, phiHbyA, rAUcf);

    surfaceScalarField phiHbyARelative(phiHbyA);
    fvc::makeRelative(phiHbyARelative, Uc);

    bool firstNonOrth = true;
    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphacf*rAUcf, p)
         ==
            fvc::ddt(alphac) + fvc::div(alphacf*phiHbyARelative)
        );

        if (gas.compressible())
        {
            pEqn -= gas.storage(alphac, p);
        }
        else
        {
            pEqn.setReference(pRefCell, pRefValue);
        }

        const scalar residual =
            pEqn.solve(mesh.solver(p.select(pFinalCorrector))).initialResidual();

        if (firstNonOrth)
        {
            pInitialResidual = residual;
            firstNonOrth = false;
        }

        if (pimple.finalNonOrthogonalIter())
        {
            phic = phiHbyA - pEqn.flux()/alphacf;

            p.relax();

            Uc = HbyA
               + rAUc
                *fvc::reconstruct((phicForces - pEqn.flux()/alphacf)/rAUcf);
            Uc.correctBoundaryConditions();

            // Face velocity: interpolated, its normal part from the flux
            {
                Ucf = fvc::interpolate(Uc);
                surfaceVectorField n(mesh.Sf()/mesh.magSf());
                Ucf += n*(phic/mesh.magSf() - (n & Ucf));
            }

            fvc::makeRelative(phic, Uc);
        }
    }
}

if (!gas.compressible())
{
    #include "continuityErrs.H"
}
