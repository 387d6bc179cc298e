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
    Foam::gasCompressibility

Description
    How the gas of ultrasonicDPMFoam responds to pressure. The solver's
    pressure is kinematic (p/rho0, rho0 the transport density rho.gas);
    a model gives the gas density relative to rho0 as a function of it, and
    the storage term the pressure equation gains from it:

        d/dt(alphac rho/rho0) + div(alphac U) = 0

    incompressible: rho = rho0, no storage (upstream DPMFoam);
    barotropic: rho/rho0 = 1 + (p - pReference)/c^2, c^2 = n R T, the
    ideal gas linearized about the bed's pressure (the acoustic limit).

    Selected by the keyword gas in constant/gasProperties; the file is
    optional and its absence means incompressible.

Usage
    constant/gasProperties:
    \verbatim
    gas         barotropic;     // incompressible | barotropic

    barotropicCoeffs
    {
        polytropicIndex 1.4;    // 1 isothermal, gamma adiabatic
        R           296.8;      // specific gas constant [J/kg/K]
        T           423;        // temperature [K]
        pReference  -0.24;      // kinematic p where rho = rho0 [m2/s2]
    }
    \endverbatim

SourceFiles
    gasCompressibility.C

\*---------------------------------------------------------------------------*/

#ifndef gasCompressibility_H
#define gasCompressibility_H

#include "fvMesh.H"
#include "volFields.H"
#include "fvMatricesFwd.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class gasCompressibility Declaration
\*---------------------------------------------------------------------------*/

class gasCompressibility
{
protected:

    // Protected Data

        //- The gas mesh
        const fvMesh& mesh_;

        //- The model's coefficients (<type>Coeffs)
        const dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("gasCompressibility");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            gasCompressibility,
            dictionary,
            (const fvMesh& mesh, const dictionary& dict),
            (mesh, dict)
        );


    // Constructors

        //- Construct from the mesh and the gasProperties dictionary
        gasCompressibility(const fvMesh& mesh, const dictionary& dict);

        //- No copy construct
        gasCompressibility(const gasCompressibility&) = delete;

        //- No copy assignment
        void operator=(const gasCompressibility&) = delete;


    // Selectors

        //- The model named in constant/gasProperties (incompressible if
        //- the file is absent)
        static autoPtr<gasCompressibility> New(const fvMesh& mesh);

        //- The model named by the gas entry of dict
        static autoPtr<gasCompressibility> New
        (
            const fvMesh& mesh,
            const dictionary& dict
        );


    //- Destructor
    virtual ~gasCompressibility() = default;


    // Member Functions

        //- False where the density is rho0 whatever the pressure
        virtual bool compressible() const = 0;

        //- Speed of sound [m/s] (VGREAT when incompressible)
        virtual scalar soundSpeed() const = 0;

        //- The gas density over rho0 at the kinematic pressure p
        virtual tmp<volScalarField> relativeDensity
        (
            const volScalarField& p
        ) const = 0;

        //- The pressure equation's storage term, d/dt(alphac (rho - rho0)/rho0)
        //- as a matrix in p (zero when incompressible)
        virtual tmp<fvScalarMatrix> storage
        (
            const volScalarField& alphac,
            volScalarField& p
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
