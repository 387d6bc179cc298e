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
    Foam::ultrasonicWallDisplacementPointPatchVectorField

Group
    fbald boundary conditions

Description
    Point displacement of an ultrasonically vibrating wall, for a motion
    solver (ultrasonicWallMotion or displacementLaplacian) of a
    dynamicMotionSolverFvMesh.

    The wall moves as a rigid plate along a fixed unit direction d
    (the paper's section 2.3):

        s(t) = A r(t - t0) sin(2 pi f (t - t0))     t >= t0
        s(t) = 0                                     t <  t0

    with A the amplitude, f the frequency and t0 the start of the
    vibration. The envelope r rises smoothly over the first N = rampCycles
    periods, r(tau) = sin^2(pi f tau/(2 N)), and is 1 afterwards; N = 0
    (the default) is the paper's sudden start.

    Unless given, d is the inward unit normal of the patch (the mean of its
    face area vectors, reversed), so that s > 0 moves the wall into the
    fluid: on the x = 0 wall of the base case that is +x, the paper's s.

    The analytic displacement and velocity at any time are public, so that
    a DEM wall model can ask where the wall is, and how fast it moves, at a
    collision sub-step time between two fluid steps. The static wallMotion()
    is that question in one call for a wall-model site on any patch: the
    offset from the face position the mesh has now (the displacement it was
    last moved with, at meshTime()) to the wall at time t, and the wall's
    velocity at t; it answers false on patches that do not vibrate, and on a
    static mesh (no pointDisplacement field).

    Two guards:
    - the amplitude may not exceed maxCellFraction times the thinnest
      wall-adjacent cell (cell volume over face area); larger amplitudes
      stop the run before the first step, since the motion solver would
      then fold cells;
    - a warning is printed when the fluid time step resolves one period
      with fewer than minStepsPerPeriod steps.

Usage
    In 0/pointDisplacement:
    \verbatim
    vibratingWall
    {
        type            ultrasonicWallDisplacement;
        amplitude       20e-6;      // A [m], >= 0
        frequency       20e3;       // f [Hz], > 0
        startTime       0.5;        // t0 [s]
        direction       (1 0 0);    // optional; default: inward patch normal
        rampCycles      0;          // optional; default 0
        maxCellFraction 0.5;        // optional; default 0.5
        minStepsPerPeriod 10;       // optional; default 10
        value           uniform (0 0 0);
    }
    \endverbatim

    The gas sees the motion through movingWallVelocity on U.

SourceFiles
    ultrasonicWallDisplacementPointPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef ultrasonicWallDisplacementPointPatchVectorField_H
#define ultrasonicWallDisplacementPointPatchVectorField_H

#include "fixedValuePointPatchField.H"
#include "mathematicalConstants.H"
#include "analyticWallMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyMesh;

/*---------------------------------------------------------------------------*\
          Class ultrasonicWallDisplacementPointPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class ultrasonicWallDisplacementPointPatchVectorField
:
    public fixedValuePointPatchField<vector>,
    public analyticWallMotion
{
    // Private data

        //- Amplitude A [m]
        scalar amplitude_;

        //- Frequency f [Hz]
        scalar frequency_;

        //- Start of the vibration t0 [s]
        scalar startTime_;

        //- Unit direction of the motion
        vector direction_;

        //- Number of periods of the smooth onset
        scalar rampCycles_;

        //- Largest amplitude, as a fraction of the wall-cell thickness
        scalar maxCellFraction_;

        //- Fewest fluid steps per period before a warning
        scalar minStepsPerPeriod_;

        //- Time step last warned about (warn once per time-step value)
        mutable scalar warnedDeltaT_;

        //- Time whose displacement the patch values (and so the mesh) hold
        scalar meshTime_;


    // Private Member Functions

        //- Read and check the entries; stop naming a bad one
        void readEntries(const dictionary& dict);

        //- Stop when the amplitude exceeds the safe part of the wall cell
        void checkAmplitude(const dictionary& dict) const;

        //- Envelope r(tau) and its derivative
        void envelope(const scalar tau, scalar& r, scalar& drdt) const;


public:

    //- Runtime type information
    TypeName("ultrasonicWallDisplacement");


    // Constructors

        //- Construct from patch and internal field
        ultrasonicWallDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&
        );

        //- Construct from patch, internal field and dictionary
        ultrasonicWallDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        ultrasonicWallDisplacementPointPatchVectorField
        (
            const ultrasonicWallDisplacementPointPatchVectorField&,
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const pointPatchFieldMapper&
        );

        //- Construct as copy setting internal field reference
        ultrasonicWallDisplacementPointPatchVectorField
        (
            const ultrasonicWallDisplacementPointPatchVectorField&,
            const DimensionedField<vector, pointMesh>&
        );

        //- Construct and return a clone
        virtual autoPtr<pointPatchField<vector>> clone() const
        {
            return autoPtr<pointPatchField<vector>>
            (
                new ultrasonicWallDisplacementPointPatchVectorField(*this)
            );
        }

        //- Construct and return a clone setting internal field reference
        virtual autoPtr<pointPatchField<vector>> clone
        (
            const DimensionedField<vector, pointMesh>& iF
        ) const
        {
            return autoPtr<pointPatchField<vector>>
            (
                new ultrasonicWallDisplacementPointPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        // Access

            virtual scalar amplitude() const { return amplitude_; }
            scalar frequency() const { return frequency_; }
            virtual scalar startTime() const { return startTime_; }
            scalar rampCycles() const { return rampCycles_; }
            const vector& direction() const { return direction_; }

            //- Signed displacement s(t) along direction [m]
            scalar displacement(const scalar t) const;

            //- Signed velocity ds/dt along direction [m/s]
            scalar velocity(const scalar t) const;

            //- Displacement vector s(t) d
            vector displacementVector(const scalar t) const
            {
                return displacement(t)*direction_;
            }

            //- Velocity vector (ds/dt) d
            virtual vector velocityVector(const scalar t) const
            {
                return velocity(t)*direction_;
            }

            //- Upper bound of |ds/dt| at any time: 2 pi f A, and with the
            //  sin^2 ramp r over N cycles A (dr/dt + 2 pi f) <= 2 pi f A
            //  (1 + 1/(4N))
            virtual scalar speedBound() const
            {
                const scalar omegaA =
                    constant::mathematical::twoPi*frequency_*amplitude_;
                return
                    rampCycles_ > 0
                  ? omegaA*(1 + 0.25/rampCycles_)
                  : omegaA;
            }

            //- Time whose displacement s(meshTime) d the patch values hold:
            //  the wall position of the mesh's faces after the motion solve
            scalar meshTime() const { return meshTime_; }

            //- Offset from the mesh's wall faces to the wall at time t,
            //  (s(t) - s(meshTime)) d
            virtual vector offsetVector(const scalar t) const
            {
                return (displacement(t) - displacement(meshTime_))*direction_;
            }

            //- Thinnest wall-adjacent cell (volume over face area) [m]
            scalar wallCellThickness() const;

            //- The condition on patch patchi of the mesh's pointDisplacement
            //  field, or nullptr when that patch has another condition
            static const ultrasonicWallDisplacementPointPatchVectorField*
            find
            (
                const polyMesh& mesh,
                const label patchi,
                const word& fieldName = "pointDisplacement"
            );


            //- The vibrating wall of patch patchi at time t, for a DEM wall
            //  site on that patch: offset from the site's mesh position to
            //  the wall at t, and the wall velocity at t. Returns false,
            //  leaving both untouched, where the patch does not vibrate
            //  (another condition, or a static mesh).
            static bool wallMotion
            (
                const polyMesh& mesh,
                const label patchi,
                const scalar t,
                vector& offset,
                vector& velocity,
                const word& fieldName = "pointDisplacement"
            );


        // Evaluation functions

            //- Set the patch displacement to s(t) d at the current time
            virtual void updateCoeffs();


        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
