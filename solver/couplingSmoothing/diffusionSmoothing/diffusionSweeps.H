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
    Foam::couplingSmoothings::diffusionSweeps

Description
    The explicit diffusion smoothing's per-direction sweeps on a mesh: for
    each direction the faces that carry it, their coefficients per step
    (T_f |Sf| n_d^2/h_f over the step count) and the step count
    (diffusionSmoothing.H has the scheme). They depend on the geometry and
    the bandwidth only, so they are built once and shared by every field
    smoothed until the mesh moves: as a GeometricMeshObject the mesh
    deletes them on motion, and the next smoothing builds them anew.

SourceFiles
    diffusionSweeps.C

\*---------------------------------------------------------------------------*/

#ifndef diffusionSweeps_H
#define diffusionSweeps_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingSmoothings
{

/*---------------------------------------------------------------------------*\
                       Class diffusionSweeps Declaration
\*---------------------------------------------------------------------------*/

class diffusionSweeps
:
    public MeshObject<fvMesh, GeometricMeshObject, diffusionSweeps>
{
public:

    //- One direction's sweep
    struct sweep
    {
        //- Internal faces that carry the direction
        labelList faces;

        //- Their coefficients per step
        scalarField coeffs;

        //- Per coupled patch, its faces' coefficients per step (unset for
        //  the other patches)
        PtrList<scalarField> coupled;

        //- Steps (zero: no face carries the direction)
        label nSteps;
    };


private:

    // Private Data

        //- Kernel standard deviation [m] the sweeps were built for
        const scalar bandwidth_;

        //- The sweeps, per direction
        FixedList<sweep, vector::nComponents> sweeps_;


public:

    //- Runtime type information
    TypeName("diffusionSweeps");


    // Constructors

        //- Build the sweeps of the mesh for the bandwidth
        diffusionSweeps(const fvMesh& mesh, const scalar bandwidth);


    //- Destructor
    virtual ~diffusionSweeps() = default;


    // Member Functions

        //- The bandwidth they were built for
        scalar bandwidth() const
        {
            return bandwidth_;
        }

        //- Direction d's sweep
        const sweep& operator[](const direction d) const
        {
            return sweeps_[d];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace couplingSmoothings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
