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
    Foam::couplingSmoothing

Description
    Spreads the particle-to-gas coupling fields of an unresolved CFD-DEM
    step (the particle volume fraction, the explicit force density and the
    implicit drag coefficient) over a kernel whose width is a physical
    length, the same on every mesh. Without it each particle's volume and
    force sit in the one cell holding its centre, so the fields jump when a
    particle crosses a face and grow noisier as the cells shrink.

    The fields are cell densities (per unit volume); a model must keep
    sum(density*V) unchanged and let nothing through the boundary.

    Selected by the keyword smoothing in constant/couplingProperties; the
    file is optional and its absence means none.

Usage
    constant/couplingProperties:
    \verbatim
    smoothing   diffusion;      // none | diffusion

    // The parcels see the gas velocity through the same kernel (default)
    smoothGasVelocity   yes;

    diffusionCoeffs
    {
        bandwidth   120e-6;     // kernel standard deviation [m]
    }
    \endverbatim

SourceFiles
    couplingSmoothing.C

\*---------------------------------------------------------------------------*/

#ifndef couplingSmoothing_H
#define couplingSmoothing_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class couplingSmoothing Declaration
\*---------------------------------------------------------------------------*/

class couplingSmoothing
{
protected:

    // Protected Data

        //- The gas mesh
        const fvMesh& mesh_;

        //- The model's coefficients (<type>Coeffs)
        const dictionary coeffs_;

        //- Whether the parcels see the gas velocity through the smoothing
        const bool smoothGasVelocity_;


public:

    //- Runtime type information
    TypeName("couplingSmoothing");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            couplingSmoothing,
            dictionary,
            (const fvMesh& mesh, const dictionary& dict),
            (mesh, dict)
        );


    // Constructors

        //- Construct from the mesh and the couplingProperties dictionary
        couplingSmoothing(const fvMesh& mesh, const dictionary& dict);

        //- No copy construct
        couplingSmoothing(const couplingSmoothing&) = delete;

        //- No copy assignment
        void operator=(const couplingSmoothing&) = delete;


    // Selectors

        //- The model named in constant/couplingProperties (none if absent)
        static autoPtr<couplingSmoothing> New(const fvMesh& mesh);

        //- The model named by the smoothing entry of dict
        static autoPtr<couplingSmoothing> New
        (
            const fvMesh& mesh,
            const dictionary& dict
        );


    //- Destructor
    virtual ~couplingSmoothing() = default;


    // Member Functions

        //- False where the fields are left as they are
        virtual bool active() const = 0;

        //- True where the parcels see the gas velocity smoothed
        bool smoothsGasVelocity() const
        {
            return active() && smoothGasVelocity_;
        }

        //- Smooth a cell density field in place
        virtual void smoothen(scalarField& density) const = 0;

        //- Smooth a cell density field in place
        virtual void smoothen(vectorField& density) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
