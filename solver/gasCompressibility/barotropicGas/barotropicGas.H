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

Class
    Foam::gasCompressibilities::barotropic

Description
    An ideal gas linearized about the bed's pressure: the density follows
    the pressure along a polytropic path, rho/rho0 = 1 + (p - pReference)/c^2
    with c^2 = n R T and p the kinematic pressure (p/rho0). n = 1 is the
    isothermal gas, n = gamma the adiabatic one.

    The linearization is the acoustic limit: its error is of the order of
    the pressure swing over the absolute pressure (a few Pa against the
    bed's 800-1000 Pa, under 1 %). For n = 1 the law is the exact ideal gas
    at constant temperature. The momentum equation keeps rho0, as the
    cloud's drag and buoyancy do.

    The model registers psi.gas = 1/c^2 [s2/m2], the compressibility a
    waveTransmissive outlet reads (with gamma 1, its wave speed is U + c).

Usage
    \verbatim
    gas         barotropic;

    barotropicCoeffs
    {
        polytropicIndex 1.4;    // in [1, 5/3]
        R           296.8;      // [J/kg/K], > 0
        T           423;        // [K], > 0
        pReference  -0.24;      // kinematic p at which rho = rho0 [m2/s2]
    }
    \endverbatim

SourceFiles
    barotropicGas.C

\*---------------------------------------------------------------------------*/

#ifndef barotropicGas_H
#define barotropicGas_H

#include "gasCompressibility.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace gasCompressibilities
{

/*---------------------------------------------------------------------------*\
                        Class barotropic Declaration
\*---------------------------------------------------------------------------*/

class barotropic
:
    public gasCompressibility
{
    // Private Data

        //- Polytropic index n
        const scalar n_;

        //- Specific gas constant [J/kg/K]
        const scalar R_;

        //- Temperature [K]
        const scalar T_;

        //- Kinematic pressure at which the density is rho0
        const dimensionedScalar pReference_;

        //- Compressibility 1/c^2
        const dimensionedScalar psi_;

        //- The compressibility as a registered field, for outlet conditions
        volScalarField psiField_;


public:

    //- Runtime type information
    TypeName("barotropic");


    // Constructors

        //- Construct from the mesh and the gasProperties dictionary
        barotropic(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~barotropic() = default;


    // Member Functions

        virtual bool compressible() const
        {
            return true;
        }

        //- sqrt(n R T)
        virtual scalar soundSpeed() const;

        //- 1 + (p - pReference)/c^2
        virtual tmp<volScalarField> relativeDensity
        (
            const volScalarField& p
        ) const;

        //- d/dt(alphac (p - pReference))/c^2, implicit in p
        virtual tmp<fvScalarMatrix> storage
        (
            const volScalarField& alphac,
            volScalarField& p
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace gasCompressibilities
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
