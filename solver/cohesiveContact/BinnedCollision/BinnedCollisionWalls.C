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

#include "BinnedCollision.H"
#include "WallModel.H"
#include "wallSites.H"
#include "wallPolyPatch.H"
#include "analyticWallMotion.H"
#include "wallDisplacementBound.H"
#include "volFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::BinnedCollision<CloudType>::updateWallMotion()
{
    const polyMesh& mesh = this->owner().mesh();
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


template<class CloudType>
void Foam::BinnedCollision<CloudType>::buildWallLists
(
    const binnedCollisionDetail::binGrid& grid,
    const labelList& binStart,
    const labelList& binParcels,
    const boundBox& parcelBb
)
{
    using binnedCollisionDetail::nearestOnFace;

    const polyMesh& mesh = this->owner().mesh();
    const label nParcels = parcels_.size();

    const labelList& patchID = mesh.boundaryMesh().patchID();

    // Wall faces as pairCollision takes them, and those of the
    // particleWalls (open to the gas, solid to the particles)
    wallFaces_.clear();
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (isA<wallPolyPatch>(patch) || particleWall_[patch.index()])
        {
            const scalarField areaFraction(patch.areaFraction());
            forAll(areaFraction, facei)
            {
                if (areaFraction[facei] > 0.5)
                {
                    wallFaces_.append(facei + patch.start());
                }
            }
        }
    }

    // Envelope of each wall face, the distance its points may move
    // from where this build sees them before the lists must be renewed:
    // 2A for the faces of a vibrating patch (the analytic offset), and
    // twice the largest displacement the mesh motion gives the face's
    // points (where the motion solver bounds it, as ultrasonicWallMotion
    // does: the edges of the vibrating plate, walls sliding along with
    // it); with another motion solver,
    // 2A for every face that shares a point with a vibrating patch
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
    wallFaceEnvelope_.setSize(wallFaces_.size());
    buildWallPoints_.clear();
    forAll(wallFaces_, w)
    {
        const label facei = wallFaces_[w];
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
            buildWallPoints_.append
            (
                mesh.points()[pointi] + patchOffset_[patchi]
            );
        }
        wallFaceEnvelope_[w] = e;
    }

    // Candidate wall faces of each parcel: within its effective radius
    // plus the skin and the face's envelope at the build
    scalarList reach(nParcels);
    scalar reachMax = 0;
    forAll(parcels_, i)
    {
        reach[i] = wallModel_->pREff(*parcels_[i]) + skin_;
        reachMax = max(reachMax, reach[i]);
    }

    DynamicList<labelPair> candidates;
    forAll(wallFaces_, w)
    {
        const label facei = wallFaces_[w];
        const face& f = mesh.faces()[facei];
        const scalar envelope = wallFaceEnvelope_[w];
        const vector& offset =
            patchOffset_[patchID[facei - mesh.nInternalFaces()]];
        boundBox fbb(mesh.points(), f, false);
        const point lo =
            fbb.min() + offset - vector::uniform(reachMax + envelope);
        const point hi =
            fbb.max() + offset + vector::uniform(reachMax + envelope);
        if (!parcelBb.overlaps(boundBox(lo, hi)))
        {
            continue;
        }

        const label k1 = grid.index(hi.z(), 2);
        for (label k = grid.index(lo.z(), 2); k <= k1; ++k)
        {
            const label j1 = grid.index(hi.y(), 1);
            for (label j = grid.index(lo.y(), 1); j <= j1; ++j)
            {
                for
                (
                    label ii = grid.index(lo.x(), 0);
                    ii <= grid.index(hi.x(), 0);
                    ++ii
                )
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
                                positions_[i] - offset,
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

    wallStart_.setSize(nParcels + 1);
    wallStart_ = 0;
    for (const labelPair& c : candidates)
    {
        ++wallStart_[c.first() + 1];
    }
    for (label i = 0; i < nParcels; ++i)
    {
        wallStart_[i + 1] += wallStart_[i];
    }
    wallNeighbours_.setSize(candidates.size());
    {
        labelList cursor(SubList<label>(wallStart_, nParcels));
        // The faces were visited in ascending order, so each row is sorted
        for (const labelPair& c : candidates)
        {
            wallNeighbours_[cursor[c.first()]++] = c.second();
        }
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::wallInteraction()
{
    using namespace binnedCollisionDetail;

    const polyMesh& mesh = this->owner().mesh();
    const faceList& faces = mesh.faces();
    const pointField& points = mesh.points();
    const vectorField& faceAreas = mesh.faceAreas();
    const vectorField& faceCentres = mesh.faceCentres();
    const labelList& patchID = mesh.boundaryMesh().patchID();
    const volVectorField& U = mesh.lookupObject<volVectorField>(UName_);

    // A wall model with the Cartesian fast path takes these positions
    const CartesianWallModel<CloudType>* fastWallPtr = fastWall_;

    DynamicList<point> flatSitePoints;
    DynamicList<scalar> flatSiteExclusionDistancesSqr;
    DynamicList<WallSiteData<vector>> flatSiteData;
    DynamicList<point> otherSitePoints;
    DynamicList<scalar> otherSiteDistances;
    DynamicList<WallSiteData<vector>> otherSiteData;
    DynamicList<point> sharpSitePoints;
    DynamicList<scalar> sharpSiteExclusionDistancesSqr;
    DynamicList<WallSiteData<vector>> sharpSiteData;

    const label nParcels = parcels_.size();
    for (label i = 0; i < nParcels; ++i)
    {
        if (wallStart_[i] == wallStart_[i + 1])
        {
            continue;
        }

        parcelType& p = *parcels_[i];
        const point& pos = positions_[i];
        const scalar r = wallModel_->pREff(p);

        flatSitePoints.clear();
        flatSiteExclusionDistancesSqr.clear();
        flatSiteData.clear();
        otherSitePoints.clear();
        otherSiteDistances.clear();
        otherSiteData.clear();
        sharpSitePoints.clear();
        sharpSiteExclusionDistancesSqr.clear();
        sharpSiteData.clear();

        for (label s = wallStart_[i]; s < wallStart_[i + 1]; ++s)
        {
            const label facei = wallNeighbours_[s];
            const label patchi = patchID[facei - mesh.nInternalFaces()];

            // A vibrating wall sits at its offset from the mesh faces
            const vector& offset = patchOffset_[patchi];
            const vector normal(normalised(faceAreas[facei]));

            // Most candidates are out of reach of their face's plane: no
            // nearest point needed
            if
            (
                faceDistanceBound
                (
                    faces[facei], faceCentres[facei], normal, pos - offset,
                    points
                ) >= r
            )
            {
                continue;
            }

            const pointHit nearest =
                nearestOnFace
                (
                    faces[facei], faceCentres[facei], pos - offset, points
                );

            if (nearest.distance() >= r)
            {
                continue;
            }

            const point nearPt(nearest.rawPoint() + offset);
            const vector pW(normalised(nearPt - pos));
            const scalar alignment = normal & pW;

            const label patchFacei =
                facei - mesh.boundaryMesh()[patchi].start();

            const WallSiteData<vector> data
            (
                patchi,
                patchVibrating_[patchi]
              ? patchVelocity_[patchi]
              : U.boundaryField()[patchi][patchFacei]
            );

            if (alignment > cosPhiMinFlatWall)
            {
                // A flat contact on the edge of two faces counts once
                if
                (
                    !nearDuplicate
                    (
                        flatSitePoints,
                        nearPt,
                        sqr(r*flatWallDuplicateExclusion)
                    )
                )
                {
                    flatSitePoints.append(nearPt);
                    flatSiteExclusionDistancesSqr.append
                    (
                        sqr(r) - sqr(nearest.distance())
                    );
                    flatSiteData.append(data);
                }
            }
            else
            {
                otherSitePoints.append(nearPt);
                otherSiteDistances.append(nearest.distance());
                otherSiteData.append(data);
            }
        }

        // The other sites, nearest first: sharp unless within reach of a
        // flat site or of a sharp site already taken
        const labelList order(sortedOrder(otherSiteDistances));

        for (const label k : order)
        {
            const point& otherPt = otherSitePoints[k];

            if
            (
                !nearDuplicate
                (
                    flatSitePoints,
                    otherPt,
                    flatSiteExclusionDistancesSqr
                )
             && !nearDuplicate
                (
                    sharpSitePoints,
                    otherPt,
                    sharpSiteExclusionDistancesSqr
                )
            )
            {
                sharpSitePoints.append(otherPt);
                sharpSiteExclusionDistancesSqr.append
                (
                    sqr(r) - sqr(otherSiteDistances[k])
                );
                sharpSiteData.append(otherSiteData[k]);
            }
        }

        if (fastWallPtr)
        {
            fastWallPtr->evaluateWall
            (
                p,
                pos,
                flatSitePoints,
                flatSiteData,
                sharpSitePoints,
                sharpSiteData
            );
        }
        else
        {
            wallModel_->evaluateWall
            (
                p,
                flatSitePoints,
                flatSiteData,
                sharpSitePoints,
                sharpSiteData
            );
        }
    }
}


template<class CloudType>
bool Foam::BinnedCollision<CloudType>::nearDuplicate
(
    const UList<point>& points,
    const point& pt,
    const scalar rangeSqr
)
{
    for (const point& q : points)
    {
        if (magSqr(q - pt) < rangeSqr)
        {
            return true;
        }
    }
    return false;
}


template<class CloudType>
bool Foam::BinnedCollision<CloudType>::nearDuplicate
(
    const UList<point>& points,
    const point& pt,
    const UList<scalar>& rangeSqr
)
{
    forAll(points, i)
    {
        if (magSqr(points[i] - pt) < rangeSqr[i])
        {
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
