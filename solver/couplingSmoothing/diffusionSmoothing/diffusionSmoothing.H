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
    Foam::couplingSmoothings::diffusion

Description
    Gaussian smoothing of the coupling fields by diffusion: the density q
    is advanced over a pseudo-time with unit diffusivity,

        dq/dtau = laplacian(q),   tau from 0 to T = b^2/2,

    whose solution in free space is q convolved with the Gaussian of
    standard deviation b in each direction. The bandwidth b is a physical
    length, so the kernel is the same on every mesh; the discrete second
    moment grows by exactly b^2 on a uniform mesh, and the shape tends to
    the Gaussian as the cells shrink below b.

    explicit (the default) covers the pseudo-time with forward Euler steps
    one direction at a time (a face carries direction d with the weight
    n_d^2 of its normal; on a tensor-product mesh the split is exact). The
    step is about h^2/6, which in 1-D cancels the scheme's leading error,
    and each face's pseudo-time adds h^2/12 for the two cell boxes that
    the cell field of the kernel holds (the deposit's and the cell
    average's), so the field is the cell average of the kernel around the
    deposit's cell: within 1.5 % of its peak at one cell per bandwidth,
    0.1 % at 2, and its second moment that of the kernel's cell field,
    b^2 + h^2/6 per direction. At most half of a cell's content leaves it
    in a step, so the field stays positive, and the total changes only
    by round-off. implicit is the alternative for meshes much finer than
    b: nSteps steps, one backward Euler then BDF2, each a symmetric
    linear solve with the unsplit Laplacian (second order in the
    pseudo-time and L-stable; backward Euler alone overshoots a single
    particle's peak by about 15/(8 nSteps) in 3-D, Crank-Nicolson lets the
    cell-sized jumps ring); its shape error is the mesh's, 1.8 % of the
    peak at 5 cells per bandwidth. BDF2 is not positive by construction:
    8 steps kept a single particle's field positive at 1-5 cells per
    bandwidth in the tests, 4 did not.

    The working field is zero-gradient on every boundary, so nothing
    crosses a wall, the distributor or the outlet (the field at a plane
    wall is the kernel reflected in it, the method of images). Processor
    patches couple the ranks like any other face, so a parallel
    run smooths the same field as a serial one.

    Why diffusion rather than a kernel sum over neighbour cells: it needs
    no neighbour search, works on any mesh (graded, gmsh), respects walls
    without image bookkeeping, and crosses processor boundaries through
    OpenFOAM's own coupled patches (Sun and Xiao 2015, Int. J. Multiphase
    Flow 77, 142-157; Capecelatro and Desjardins 2013, J. Comput. Phys.
    238, 1-31, for the kernel view).

Usage
    constant/couplingProperties:
    \verbatim
    smoothing   diffusion;

    diffusionCoeffs
    {
        bandwidth   120e-6;     // kernel standard deviation b [m], > 0
        integration explicit;   // explicit | implicit
        nSteps      8;          // implicit: pseudo-time steps, 1..100
        tolerance   1e-14;      // implicit: linear solver tolerance
    }
    \endverbatim

SourceFiles
    diffusionSmoothing.C

\*---------------------------------------------------------------------------*/

#ifndef diffusionSmoothing_H
#define diffusionSmoothing_H

#include "couplingSmoothing.H"
#include "volFieldsFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingSmoothings
{

/*---------------------------------------------------------------------------*\
                         Class diffusion Declaration
\*---------------------------------------------------------------------------*/

class diffusion
:
    public couplingSmoothing
{
    // Private Data

        //- Kernel standard deviation [m]
        const scalar bandwidth_;

        //- Implicit (BDF2) rather than explicit pseudo-time steps
        bool implicit_;

        //- Number of implicit pseudo-time steps
        const label nSteps_;

        //- Linear solver controls of each step
        dictionary solverControls_;


    // Private Member Functions

        //- Smooth one cell density field in place
        template<class Type>
        void smoothenField(Field<Type>& density) const;

        //- Advance q over the pseudo-time by explicit steps, direction by
        //  direction
        template<class Type>
        void integrateExplicit
        (
            GeometricField<Type, fvPatchField, volMesh>& q
        ) const;

        //- Advance q over the pseudo-time by implicit steps
        template<class Type>
        void integrateImplicit
        (
            GeometricField<Type, fvPatchField, volMesh>& q
        ) const;


public:

    //- Runtime type information
    TypeName("diffusion");


    // Constructors

        //- Construct from the mesh and the couplingProperties dictionary
        diffusion(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~diffusion() = default;


    // Member Functions

        //- Always active
        virtual bool active() const
        {
            return true;
        }

        //- Smooth a cell density field in place
        virtual void smoothen(scalarField& density) const;

        //- Smooth a cell density field in place
        virtual void smoothen(vectorField& density) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace couplingSmoothings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
