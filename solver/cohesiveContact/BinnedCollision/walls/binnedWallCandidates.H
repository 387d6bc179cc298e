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
    Foam::binnedWallCandidates

Group
    fbald cohesiveContact

Description
    binnedCollision's wall faces and each parcel's candidates among them.

    - Wall faces: those of wall patches with an area fraction above 0.5
      (as pairCollision takes them) and of the patches named particleWalls,
      whatever their type (a distributor: open to the gas, solid to the
      particles).
    - Wall motion: a patch whose pointDisplacement condition has a known
      law (analyticWallMotion) sits at that law's offset from where the
      mesh last moved its faces and moves at its velocity, at the sub-step
      time.
    - Envelopes: how far a face's points may move from where a build saw
      them before the candidates must be renewed: 2A on a vibrating patch,
      twice the mesh motion's bound at its points where the motion solver
      gives one (wallDisplacementBound), else 2A on every face sharing a
      point with a vibrating patch.
    - Candidates: the faces within a parcel's reach (its effective radius
      plus the skin) and the face's envelope at the build, found through the
      bins, in compressed rows (each row ascending).

SourceFiles
    binnedWallCandidates.C

\*---------------------------------------------------------------------------*/

#ifndef binnedWallCandidates_H
#define binnedWallCandidates_H

#include "binGrid.H"
#include "DynamicList.H"
#include "boolList.H"
#include "scalarList.H"
#include "vectorList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyMesh;

/*---------------------------------------------------------------------------*\
                    Class binnedWallCandidates Declaration
\*---------------------------------------------------------------------------*/

class binnedWallCandidates
{
    // Private data

        //- Vibrating walls at their law's position and velocity
        bool analyticWallMotion_;

        //- Per patch: a wall for the particles though not a wall patch
        boolList particleWall_;

        //- Per patch: vibrating, the offset of the wall from its mesh faces
        //  and its velocity at this sub-step, the envelope (2A) of its law
        boolList patchVibrating_;
        List<vector> patchOffset_;
        List<vector> patchVelocity_;
        scalarList patchEnvelope_;

        //- Wall faces (mesh face labels), the envelope of each and their
        //  points where the DEM saw them at the build, face by face
        DynamicList<label> faces_;
        scalarList faceEnvelope_;
        DynamicList<point> buildPoints_;

        //- The patches' offsets at the build
        List<vector> buildOffset_;

        //- The parcels' positions at the build
        DynamicList<point> buildPositions_;

        //- Candidate faces of each parcel in compressed rows
        DynamicList<label> start_;
        DynamicList<label> neighbours_;


public:

    // Constructors

        //- Construct from the analytic-motion switch and the per-patch
        //  particle walls
        binnedWallCandidates
        (
            const bool analyticWallMotion,
            const boolList& particleWall
        );


    // Member Functions

        //- The vibrating walls' offsets and velocities at the mesh's time
        void updateMotion(const polyMesh& mesh);

        //- Build the faces, their envelopes and the candidates of parcels
        //  at the given positions sorted into the grid's bins, each within
        //  its reach of a face plus the face's envelope
        void build
        (
            const polyMesh& mesh,
            const binnedCollisionDetail::binGrid& grid,
            const labelUList& binStart,
            const labelUList& binParcels,
            const boundBox& parcelBounds,
            const UList<point>& positions,
            const UList<scalar>& reach
        );

        //- How far the candidates have moved out of date: the largest
        //  parcel displacement since the build plus the largest wall-point
        //  displacement beyond its face's envelope
        scalar staleness
        (
            const polyMesh& mesh,
            const UList<point>& positions
        ) const;

        //- Row starts, one per parcel and the end
        const labelUList& start() const
        {
            return start_;
        }

        //- The candidate faces, row by row
        const labelUList& neighbours() const
        {
            return neighbours_;
        }

        //- Whether a patch is vibrating (its law's position and velocity)
        bool vibrating(const label patchi) const
        {
            return patchVibrating_[patchi];
        }

        //- A patch's offset from its mesh faces
        const vector& offset(const label patchi) const
        {
            return patchOffset_[patchi];
        }

        //- A vibrating patch's velocity
        const vector& velocity(const label patchi) const
        {
            return patchVelocity_[patchi];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
