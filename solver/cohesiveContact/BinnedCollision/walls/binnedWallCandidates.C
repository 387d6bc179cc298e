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

#include "binnedWallCandidates.H"
#include "wallSites.H"
#include "polyMesh.H"
#include "wallPolyPatch.H"
#include "analyticWallMotion.H"
#include "wallDisplacementBound.H"
#include "labelPair.H"
#include "Map.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::binnedWallCandidates::binnedWallCandidates
(
    const bool analyticWallMotion,
    const boolList& particleWall
)
:
    analyticWallMotion_(analyticWallMotion),
    particleWall_(particleWall)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::binnedWallCandidates::updateMotion(const polyMesh& mesh)
{
    const label nPatches = mesh.boundaryMesh().size();
    const scalar t = mesh.time().value();

    patchVibrating_.setSize(nPatches, false);
    patchOffset_.setSize(nPatches, Zero);
    patchVelocity_.setSize(nPatches, Zero);
    patchEnvelope_.setSize(nPatches, Zero);

    for (label patchi = 0; patchi < nPatches; ++patchi)
    {
        const analyticWallMotion* motionPtr =
            analyticWallMotion_
         && isA<wallPolyPatch>(mesh.boundaryMesh()[patchi])
          ? analyticWallMotion::find(mesh, patchi)
          : nullptr;
        patchVibrating_[patchi] = (motionPtr != nullptr);
        patchOffset_[patchi] = Zero;
        patchVelocity_[patchi] = Zero;

        // The analytic wall stays within +-A of its rest position, so it
        // moves at most 2A from where any build saw it
        patchEnvelope_[patchi] = 0;
        if (motionPtr)
        {
            patchOffset_[patchi] = motionPtr->offsetVector(t);
            patchVelocity_[patchi] = motionPtr->velocityVector(t);
            patchEnvelope_[patchi] = 2*motionPtr->amplitude();
        }
    }
}


void Foam::binnedWallCandidates::build
(
    const polyMesh& mesh,
    const binnedCollisionDetail::binGrid& grid,
    const labelUList& binStart,
    const labelUList& binParcels,
    const boundBox& parcelBounds,
    const UList<point>& positions,
    const UList<scalar>& reach
)
{
    using binnedCollisionDetail::nearestOnFace;

    const label nParcels = positions.size();
    const labelList& patchID = mesh.boundaryMesh().patchID();

    buildPositions_ = positions;
    buildOffset_ = patchOffset_;

    faces_.clear();
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (isA<wallPolyPatch>(patch) || particleWall_[patch.index()])
        {
            const scalarField areaFraction(patch.areaFraction());
            forAll(areaFraction, facei)
            {
                if (areaFraction[facei] > 0.5)
                {
                    faces_.append(facei + patch.start());
                }
            }
        }
    }

    // The envelopes: the motion solver's bound where it gives one, else
    // the vibrating patches' 2A on every face sharing a point with them
    const label nPatches = mesh.boundaryMesh().size();
    const wallDisplacementBound* motionPtr = wallDisplacementBound::find(mesh);
    const bool haveBound = motionPtr;
    scalarField pointBound;
    if (haveBound)
    {
        pointBound = motionPtr->displacementBound();
    }
    Map<scalar> pointEnvelope;
    for (label patchi = 0; !haveBound && patchi < nPatches; ++patchi)
    {
        if (patchEnvelope_[patchi] > 0)
        {
            const labelList& patchPoints =
                mesh.boundaryMesh()[patchi].meshPoints();
            for (const label pointi : patchPoints)
            {
                scalar& e = pointEnvelope(pointi, 0);
                e = max(e, patchEnvelope_[patchi]);
            }
        }
    }
    faceEnvelope_.setSize(faces_.size());
    buildPoints_.clear();
    forAll(faces_, w)
    {
        const label facei = faces_[w];
        const label patchi = patchID[facei - mesh.nInternalFaces()];
        scalar e = patchEnvelope_[patchi];
        for (const label pointi : mesh.faces()[facei])
        {
            e =
                max
                (
                    e,
                    haveBound
                  ? 2*pointBound[pointi]
                  : pointEnvelope.lookup(pointi, 0)
                );
            buildPoints_.append(mesh.points()[pointi] + patchOffset_[patchi]);
        }
        faceEnvelope_[w] = e;
    }

    scalar reachMax = 0;
    for (const scalar r : reach)
    {
        reachMax = max(reachMax, r);
    }

    DynamicList<labelPair> candidates;
    forAll(faces_, w)
    {
        const label facei = faces_[w];
        const face& f = mesh.faces()[facei];
        const scalar envelope = faceEnvelope_[w];
        const vector& offset =
            patchOffset_[patchID[facei - mesh.nInternalFaces()]];
        boundBox fbb(mesh.points(), f, false);
        const point lo =
            fbb.min() + offset - vector::uniform(reachMax + envelope);
        const point hi =
            fbb.max() + offset + vector::uniform(reachMax + envelope);
        if (!parcelBounds.overlaps(boundBox(lo, hi)))
        {
            continue;
        }

        const label k1 = grid.index(hi.z(), 2);
        for (label k = grid.index(lo.z(), 2); k <= k1; ++k)
        {
            const label j1 = grid.index(hi.y(), 1);
            for (label j = grid.index(lo.y(), 1); j <= j1; ++j)
            {
                const label i1 = grid.index(hi.x(), 0);
                for (label ii = grid.index(lo.x(), 0); ii <= i1; ++ii)
                {
                    const label b = grid.bin(ii, j, k);
                    for (label s = binStart[b]; s < binStart[b + 1]; ++s)
                    {
                        const label i = binParcels[s];
                        const pointHit nearest =
                            nearestOnFace
                            (
                                f,
                                mesh.faceCentres()[facei],
                                positions[i] - offset,
                                mesh.points()
                            );
                        if (nearest.distance() < reach[i] + envelope)
                        {
                            candidates.append(labelPair(i, facei));
                        }
                    }
                }
            }
        }
    }

    start_.setSize(nParcels + 1);
    start_ = 0;
    for (const labelPair& c : candidates)
    {
        ++start_[c.first() + 1];
    }
    for (label i = 0; i < nParcels; ++i)
    {
        start_[i + 1] += start_[i];
    }
    neighbours_.setSize(candidates.size());
    labelList cursor(SubList<label>(start_, nParcels));
    // The faces were visited in ascending order, so each row is sorted
    for (const labelPair& c : candidates)
    {
        neighbours_[cursor[c.first()]++] = c.second();
    }
}


Foam::scalar Foam::binnedWallCandidates::staleness
(
    const polyMesh& mesh,
    const UList<point>& positions
) const
{
    scalar parcelDispSqr = 0;
    forAll(positions, i)
    {
        parcelDispSqr =
            max(parcelDispSqr, magSqr(positions[i] - buildPositions_[i]));
    }

    // Mesh points that never moved (polyMesh::moving() stays set once they
    // have) and offsets as at the build: every face point is where the
    // build saw it, bit for bit, so the loop below would give 0
    if (!mesh.moving() && patchOffset_ == buildOffset_)
    {
        return sqrt(parcelDispSqr);
    }

    // Each face point where the DEM sees it now (mesh point plus its
    // patch's offset) against the build, less the envelope the build
    // covered for that face: a vibrating wall's own motion stays inside its
    // envelope, so only other wall motion counts
    const pointField& points = mesh.points();
    const labelList& patchID = mesh.boundaryMesh().patchID();
    scalar wallDisp = 0;
    label fp = 0;
    forAll(faces_, w)
    {
        const label facei = faces_[w];
        const vector& offset =
            patchOffset_[patchID[facei - mesh.nInternalFaces()]];
        scalar faceDispSqr = 0;
        for (const label pointi : mesh.faces()[facei])
        {
            faceDispSqr =
                max
                (
                    faceDispSqr,
                    magSqr(points[pointi] + offset - buildPoints_[fp++])
                );
        }
        wallDisp = max(wallDisp, sqrt(faceDispSqr) - faceEnvelope_[w]);
    }

    return sqrt(parcelDispSqr) + wallDisp;
}


// ************************************************************************* //
