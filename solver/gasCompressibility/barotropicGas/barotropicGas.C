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

#include "barotropicGas.H"
#include "boundedEntry.H"
#include "fvMatrices.H"
#include "fvmDdt.H"
#include "fvcDdt.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace gasCompressibilities
{
    defineTypeNameAndDebug(barotropic, 0);
    addToRunTimeSelectionTable(gasCompressibility, barotropic, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gasCompressibilities::barotropic::barotropic
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    gasCompressibility(mesh, dict),
    n_(readBounded(coeffs_, "polytropicIndex", 1, true, 5.0/3.0, true)),
    R_(readBounded(coeffs_, "R", 0, false, VGREAT, true)),
    T_(readBounded(coeffs_, "T", 0, false, VGREAT, true)),
    pReference_
    (
        "pReference",
        sqr(dimVelocity),
        coeffs_.get<scalar>("pReference")
    ),
    psi_("psi", sqr(dimTime/dimLength), 1.0/(n_*R_*T_)),
    psiField_
    (
        IOobject
        (
            "psi.gas",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        psi_
    )
{
    Info<< "    polytropic index " << n_ << ", sound speed " << soundSpeed()
        << " m/s" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::gasCompressibilities::barotropic::soundSpeed() const
{
    return Foam::sqrt(n_*R_*T_);
}


Foam::tmp<Foam::volScalarField>
Foam::gasCompressibilities::barotropic::relativeDensity
(
    const volScalarField& p
) const
{
    return tmp<volScalarField>::New("rhoByRho0", 1.0 + psi_*(p - pReference_));
}


Foam::tmp<Foam::fvScalarMatrix>
Foam::gasCompressibilities::barotropic::storage
(
    const volScalarField& alphac,
    volScalarField& p
) const
{
    // Linear in p, so the time scheme's discrete balance of
    // alphac*rho/rho0 holds exactly: d(alphac p) less pReference d(alphac)
    return psi_*(fvm::ddt(alphac, p) - pReference_*fvc::ddt(alphac));
}


// ************************************************************************* //
