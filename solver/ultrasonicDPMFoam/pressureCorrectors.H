// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// PISO pressure correctors.
//
// An incompressible gas takes PIMPLE's nCorrectors. A compressible one goes
// on with correctors on the final solver settings while the pressure
// equation starts with an initial residual above pCorrTolerance, up to
// maxPCorrectors: on cells whose viscous diffusion number nu dt/h^2 is of
// order one (a low-pressure gas on cells of a few particle diameters) the
// correctors converge slowly, and a step left unconverged seeds an error
// that grows from step to step until the run blows up.
//
//     PIMPLE { nCorrectors 2; pCorrTolerance 1e-3; maxPCorrectors 20; }
{
    scalar pInitialResidual = 0;
    bool pFinalCorrector = false;
    label nPCorr = 0;

    while (pimple.correct())
    {
        pFinalCorrector = pimple.finalInnerIter();
        #include "pEqn.H"
        ++nPCorr;
    }

    if (gas.compressible() && pimple.finalIter())
    {
        const dictionary& pimpleDict = pimple.dict();
        const scalar tolerance =
            readBoundedOrDefault
            (
                pimpleDict, "pCorrTolerance", 1e-3, 0, false, 1, false
            );
        const label maxCorr = label
        (
            readBoundedOrDefault
            (
                pimpleDict, "maxPCorrectors", 20, 1, true, 1000, true
            )
        );

        pFinalCorrector = true;
        while (pInitialResidual > tolerance && nPCorr < maxCorr)
        {
            #include "pEqn.H"
            ++nPCorr;
        }

        Info<< "Pressure correctors: " << nPCorr
            << ", last initial residual " << pInitialResidual;
        if (pInitialResidual > tolerance)
        {
            Info<< " (above pCorrTolerance " << tolerance
                << " after maxPCorrectors)";
        }
        Info<< endl;
    }
}
