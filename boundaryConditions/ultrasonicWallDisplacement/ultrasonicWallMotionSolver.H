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
    Foam::ultrasonicWallMotionSolver

Group
    fbald motion solvers

Description
    Mesh motion of ultrasonically vibrating walls by superposition of
    displacement shapes solved once, instead of a Laplace solve per step.

    displacementLaplacian with uniform diffusivity solves a linear problem
    whose only non-zero drive is the vibrating walls' s_k(t) d_k (the
    ultrasonicWallDisplacement patches of pointDisplacement); every other
    condition is homogeneous (fixedValue 0, slip, constraint types). Its
    solution is therefore

        D(x, t) = sum_k s_k(t) S_k(x)

    with S_k the Laplace solution (cell-centred, interpolated to the points)
    for the unit displacement d_k on wall k and zero drive elsewhere. The
    shapes S_k are solved once, at the first solve(), with the same
    discretisation as displacementLaplacian: fvm::laplacian on a cell field
    whose fixedValue patches are cellMotion, the solver controls of
    cellDisplacement in fvSolution, the laplacian scheme
    laplacian(diffusivity,cellDisplacement), and volPointInterpolation to
    the points. Each step then sets the points to points0 + D(x, t).

    The shapes are solved on the mesh of the first solve (points0 at the
    start of a run, the moved mesh on a restart during the vibration);
    displacementLaplacian solves on the mesh of each step. The two differ by
    O(A^2/h) for amplitude A and wall-cell size h; the vibrating patches'
    points are at points0 + s(t) d in both, exactly.

    The run stops with a FatalIOError where the premise fails: no
    ultrasonicWallDisplacement patch, a non-zero value on another fixedValue
    patch (checked at construction and every step, for time-varying
    conditions), or a condition that is not known to be linear and
    homogeneous (allowed: fixedValue types at zero, slip, fixedNormalSlip,
    zeroGradient and constraint types).

Usage
    In constant/dynamicMeshDict:
    \verbatim
    dynamicFvMesh       dynamicMotionSolverFvMesh;
    motionSolverLibs    ("libfbaldUltrasonicWall.so");
    motionSolver        ultrasonicWallMotion;
    \endverbatim

    and in system/fvSolution a solver entry matching cellDisplacement, e.g.
    \verbatim
    "cellDisplacement.*"
    {
        solver          PCG;
        preconditioner  DIC;
        tolerance       1e-12;
        relTol          0;
    }
    \endverbatim

SourceFiles
    ultrasonicWallMotionSolver.C

\*---------------------------------------------------------------------------*/

#ifndef ultrasonicWallMotionSolver_H
#define ultrasonicWallMotionSolver_H

#include "displacementMotionSolver.H"
#include "fvMotionSolver.H"
#include "wallDisplacementBound.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class ultrasonicWallDisplacementPointPatchVectorField;

/*---------------------------------------------------------------------------*\
                 Class ultrasonicWallMotionSolver Declaration
\*---------------------------------------------------------------------------*/

class ultrasonicWallMotionSolver
:
    public displacementMotionSolver,
    public fvMotionSolver,
    public wallDisplacementBound
{
    // Private data

        //- Patches of pointDisplacement with ultrasonicWallDisplacement
        labelList wallPatches_;

        //- Point displacement per unit wall displacement, one per wall
        //  (empty until the first solve, and again after a topology change)
        List<vectorField> shapes_;


    // Private Member Functions

        //- The condition of the k-th vibrating wall
        const ultrasonicWallDisplacementPointPatchVectorField& wall
        (
            const label k
        ) const;

        //- Stop where the superposition premise fails
        void checkConditions() const;

        //- Solve the Laplace problem once per vibrating wall
        void calcShapes();

        //- No copy construct
        ultrasonicWallMotionSolver(const ultrasonicWallMotionSolver&) = delete;

        //- No copy assignment
        void operator=(const ultrasonicWallMotionSolver&) = delete;


public:

    //- Runtime type information
    TypeName("ultrasonicWallMotion");


    // Constructors

        //- Construct from polyMesh and dynamicMeshDict
        ultrasonicWallMotionSolver(const polyMesh&, const IOdictionary&);


    //- Destructor
    virtual ~ultrasonicWallMotionSolver() = default;


    // Member Functions

        //- Points0 plus the displacement, 2-D corrected
        virtual tmp<pointField> curPoints() const;

        //- Set the displacement to sum_k s_k(t) shape_k at the current time
        virtual void solve();

        //- Map points0 and drop the shapes (solved again on the new mesh)
        virtual void updateMesh(const mapPolyMesh&);

        //- Earliest start time of the vibrating walls: until then every
        //  displacement is zero
        scalar startTime() const;

        //- Largest distance each mesh point moves from its rest position,
        //  sum_k A_k |shape_k| (A_k the k-th wall's amplitude): a DEM
        //  contact search can list wall faces with this margin instead of
        //  renewing its lists as the walls move. Solves the shapes if
        //  the first solve() has not yet.
        virtual tmp<scalarField> displacementBound() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
