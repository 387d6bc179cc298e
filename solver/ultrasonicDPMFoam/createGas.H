// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// The gas model (constant/gasProperties; incompressible when the file is
// absent) and, for a compressible gas, its mass per rho0 and unit volume,
// alphac rho/rho0, kept over the time levels so that its balance is taken
// with the time scheme the pressure equation uses
autoPtr<gasCompressibility> gasPtr(gasCompressibility::New(mesh));
const gasCompressibility& gas = gasPtr();

volScalarField alphaRhoGas
(
    IOobject
    (
        "alphaRhoByRho0.gas",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    alphac*gas.relativeDensity(p)
);
alphaRhoGas.oldTime();

// The balance starts from the state the first step's pressure equation
// starts from (gasMassBalance.H)
bool gasBalanceStarted = false;
