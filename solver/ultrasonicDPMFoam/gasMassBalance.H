// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// The compressible gas's mass balance over the step: the change of the gas
// mass (alphac rho over the domain) plus what leaves through the boundary
// (alphac rho0 times the flux relative to the mesh) is the pressure
// equation's residual; logged as a fraction of the gas mass.
{
    // At a run's first step the cloud's injection or restart has just set
    // alphac, which the first pressure equation takes as its old level too
    if (!gasBalanceStarted)
    {
        alphaRhoGas.oldTime() ==
            alphac.oldTime()*gas.relativeDensity(p.oldTime());
        gasBalanceStarted = true;
    }

    alphaRhoGas = alphac*gas.relativeDensity(p);

    const scalar mass = rhocValue.value()*fvc::domainIntegrate(alphaRhoGas).value();
    const scalar massRate =
        rhocValue.value()*fvc::domainIntegrate(fvc::ddt(alphaRhoGas)).value();

    scalar outflow = 0;
    forAll(phic.boundaryField(), patchi)
    {
        const fvsPatchScalarField& phip = phic.boundaryField()[patchi];
        if (!phip.coupled())
        {
            outflow += rhocValue.value()*sum(alphacf.boundaryField()[patchi]*phip);
        }
    }
    reduce(outflow, sumOp<scalar>());

    Info<< "Gas mass = " << mass << " kg, outflow = " << outflow
        << " kg/s, step imbalance = "
        << (massRate + outflow)*runTime.deltaTValue()/mass << endl;
}
