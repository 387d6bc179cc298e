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
    Foam::gasCompressibilities::incompressible

Description
    The gas density is rho0 at every pressure: the pressure equation has no
    storage, and the volume the wall sweeps leaves the outlet in the same
    step (upstream DPMFoam).

Usage
    \verbatim
    gas         incompressible;
    \endverbatim

SourceFiles
    incompressibleGas.C

\*---------------------------------------------------------------------------*/

#ifndef incompressibleGas_H
#define incompressibleGas_H

#include "gasCompressibility.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace gasCompressibilities
{

/*---------------------------------------------------------------------------*\
                       Class incompressible Declaration
\*---------------------------------------------------------------------------*/

class incompressible
:
    public gasCompressibility
{
public:

    //- Runtime type information
    TypeName("incompressible");


    // Constructors

        //- Construct from the mesh and the gasProperties dictionary
        incompressible(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~incompressible() = default;


    // Member Functions

        virtual bool compressible() const
        {
            return false;
        }

        virtual scalar soundSpeed() const
        {
            return VGREAT;
        }

        //- One everywhere
        virtual tmp<volScalarField> relativeDensity
        (
            const volScalarField& p
        ) const;

        //- An empty matrix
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
