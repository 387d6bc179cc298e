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
#include "PairModel.H"
#include "WallModel.H"
#include "CartesianPairModel.H"
#include "CartesianWallModel.H"
#include "wallPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "PstreamBuffers.H"
#include "vectorTensorTransform.H"
#include "ultrasonicWallDisplacementPointPatchVectorField.H"
#include "ultrasonicWallMotionSolver.H"
#include "volFields.H"
#include "contactCoeffs.H"

#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace binnedCollisionDetail
{

//- pairCollision's rules for flat sites: a site whose wall normal is
//  aligned within this cosine is flat; flat duplicates are discarded
//  within this fraction of the radius
static const scalar cosPhiMinFlatWall = 1 - SMALL;
static const scalar flatWallDuplicateExclusion = sqrt(3*SMALL);

//- A uniform grid of bins over a box
struct binGrid
{
    point origin;
    vector width;
    label n[3];

    binGrid(const boundBox& bb, const scalar minWidth, const label maxBins)
    :
        origin(bb.min())
    {
        const vector span = bb.span();
        scalar w = minWidth;
        for (;;)
        {
            label total = 1;
            for (direction d = 0; d < 3; ++d)
            {
                n[d] = max(label(1), label(span[d]/w));
                total *= n[d];
            }
            if (total <= maxBins)
            {
                break;
            }
            w *= 1.25;
        }
        for (direction d = 0; d < 3; ++d)
        {
            width[d] = max(span[d]/n[d], w);
        }
    }

    label index(const scalar x, const direction d) const
    {
        const label i = label(floor((x - origin[d])/width[d]));
        return min(max(i, label(0)), n[d] - 1);
    }

    label size() const
    {
        return n[0]*n[1]*n[2];
    }

    label bin(const label i, const label j, const label k) const
    {
        return i + n[0]*(j + n[1]*k);
    }

    label bin(const point& x) const
    {
        return bin(index(x.x(), 0), index(x.y(), 1), index(x.z(), 2));
    }
};

//- Sort points into the bins of a grid: the points of bin b are
//  members[binStart[b]] .. members[binStart[b + 1] - 1], in ascending order
inline void sortIntoBins
(
    const binGrid& grid,
    const UList<point>& points,
    labelList& binStart,
    labelList& members
)
{
    const label nBins = grid.size();
    labelList pointBin(points.size());
    binStart.setSize(nBins + 1);
    binStart = 0;
    forAll(points, i)
    {
        pointBin[i] = grid.bin(points[i]);
        ++binStart[pointBin[i] + 1];
    }
    for (label b = 0; b < nBins; ++b)
    {
        binStart[b + 1] += binStart[b];
    }
    members.setSize(points.size());
    labelList cursor(SubList<label>(binStart, nBins));
    forAll(pointBin, i)
    {
        members[cursor[pointBin[i]]++] = i;
    }
}

//- Nearest point of a mesh face to p: the fan of triangles about the face
//  centre, as face::nearestPoint, but with the mesh's stored centre c
//  (face::nearestPoint recomputes the centre from the points at every call)
inline pointHit nearestOnFace
(
    const face& f,
    const point& c,
    const point& p,
    const UList<point>& points
)
{
    if (f.size() == 3)
    {
        return triPointRef
        (
            points[f[0]], points[f[1]], points[f[2]]
        ).nearestPoint(p);
    }

    pointHit nearest(p);
    forAll(f, i)
    {
        const pointHit h =
            triPointRef
            (
                points[f[i]], points[f[f.fcIndex(i)]], c
            ).nearestPoint(p);

        if (mag(h.distance()) < mag(nearest.distance()))
        {
            nearest = h;
        }
    }
    return nearest;
}

//- Squared distance of a point from a box (zero inside)
inline scalar distanceSqr(const boundBox& bb, const point& x)
{
    scalar d2 = 0;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar below = bb.min()[d] - x[d];
        const scalar above = x[d] - bb.max()[d];
        d2 += sqr(max(max(below, above), scalar(0)));
    }
    return d2;
}

} // End namespace binnedCollisionDetail
} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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


template<class CloudType>
void Foam::BinnedCollision<CloudType>::checkSizes() const
{
    scalar dMax = 0;
    for (const parcelType* pPtr : parcels_)
    {
        dMax = max(dMax, pPtr->d());
    }

    // A JKR pair interacts up to its release gap beyond touching (edem:
    // attraction from delta_c on approach)
    const CartesianPairModel<CloudType>* fastPtr = fastPair_;
    const scalar gap = fastPtr ? fastPtr->separationDistance() : 0;

    if (dMax + gap > maxInteractionDistance_)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Entry 'maxInteractionDistance' = " << maxInteractionDistance_
            << " is below the largest particle diameter " << dMax
            << " plus the JKR interaction gap " << gap
            << " in " << this->coeffDict().name() << exit(FatalIOError);
    }
}


template<class CloudType>
bool Foam::BinnedCollision<CloudType>::gatherParcels()
{
    const label n = this->owner().size();
    bool same = (parcels_.size() == n);

    // With the fast-path pair loop, what it reads, in the same pass
    const bool flat = useFlatHistory();
    if (flat)
    {
        parcelU_.setSize(n);
        parcelOmega_.setSize(n);
        parcelR_.setSize(n);
        parcelMass_.setSize(n);
        parcelI_.setSize(n);
    }

    auto take = [&](parcelType& p, const label i)
    {
        positions_[i] =
            externalPositions_ ? (*externalPositions_)[i] : p.position();
        p.f() = Zero;
        p.torque() = Zero;
        if (flat)
        {
            parcelU_[i] = p.U();
            parcelOmega_[i] = p.omega();
            parcelR_[i] = 0.5*p.d();
            parcelMass_[i] = p.mass();
            parcelI_[i] = p.momentOfInertia();
        }
    };

    label i = 0;
    if (same)
    {
        for (parcelType& p : this->owner())
        {
            if (parcels_[i] != &p || origIds_[i] != p.origId())
            {
                same = false;
                break;
            }
            take(p, i);
            ++i;
        }
    }

    if (!same)
    {
        parcels_.setSize(n);
        origIds_.setSize(n);
        positions_.setSize(n);

        i = 0;
        for (parcelType& p : this->owner())
        {
            parcels_[i] = &p;
            origIds_[i] = p.origId();
            take(p, i);
            ++i;
        }
    }

    return same;
}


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
        vector offset(Zero);
        vector velocity(Zero);
        patchVibrating_[patchi] =
            analyticWallMotion_
         && isA<wallPolyPatch>(mesh.boundaryMesh()[patchi])
         && ultrasonicWallDisplacementPointPatchVectorField::wallMotion
            (
                mesh, patchi, t, offset, velocity
            );
        patchOffset_[patchi] = offset;
        patchVelocity_[patchi] = velocity;

        // The analytic wall stays within +-A of its rest position, so it
        // moves at most 2A from where any build saw it
        patchEnvelope_[patchi] = 0;
        if (patchVibrating_[patchi])
        {
            patchEnvelope_[patchi] =
                2*ultrasonicWallDisplacementPointPatchVectorField::find
                (
                    mesh, patchi
                )->amplitude();
        }
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::staleLists
(
    bool& pairs,
    bool& walls
) const
{
    scalar maxDispSqr = 0;
    scalar maxWallBuildDispSqr = 0;
    forAll(positions_, i)
    {
        maxDispSqr =
            max(maxDispSqr, magSqr(positions_[i] - buildPositions_[i]));
        maxWallBuildDispSqr =
            max
            (
                maxWallBuildDispSqr,
                magSqr(positions_[i] - wallBuildPositions_[i])
            );
    }

    // Walls: each face point where the DEM sees it now (mesh point plus its
    // patch's analytic offset) against the build, less the envelope the
    // build already covered for that face. A vibrating wall's own motion
    // stays inside its envelope, so only other wall motion renews the lists
    const polyMesh& mesh = this->owner().mesh();
    const pointField& points = mesh.points();
    const labelList& patchID = mesh.boundaryMesh().patchID();
    scalar maxWallDisp = 0;
    label fp = 0;
    forAll(wallFaces_, w)
    {
        const label facei = wallFaces_[w];
        const vector& offset =
            patchOffset_[patchID[facei - mesh.nInternalFaces()]];
        scalar faceDispSqr = 0;
        for (const label pointi : mesh.faces()[facei])
        {
            faceDispSqr =
                max
                (
                    faceDispSqr,
                    magSqr(points[pointi] + offset - buildWallPoints_[fp++])
                );
        }
        maxWallDisp =
            max(maxWallDisp, sqrt(faceDispSqr) - wallFaceEnvelope_[w]);
    }

    pairs = sqrt(maxDispSqr) > 0.5*skin_;
    walls = sqrt(maxWallBuildDispSqr) + maxWallDisp > 0.5*skin_;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::buildLists
(
    const bool pairs,
    const bool walls
)
{
    using binnedCollisionDetail::binGrid;
    using binnedCollisionDetail::nearestOnFace;

    checkSizes();

    const polyMesh& mesh = this->owner().mesh();
    const label nParcels = parcels_.size();
    const scalar listRange = maxInteractionDistance_ + skin_;
    const scalar listRangeSqr = sqr(listRange);

    if (pairs)
    {
        buildPositions_ = positions_;
    }
    if (walls)
    {
        wallBuildPositions_ = positions_;
    }

    // Bins over the parcels only (a bed fills a small part of its column);
    // wall faces outside these bins have no candidates
    boundBox bb;
    if (nParcels)
    {
        bb.add(positions_);
    }
    else
    {
        bb.add(point::zero);
    }
    const boundBox parcelBb(bb);
    const binGrid grid(bb, binSize_, max(label(64)*nParcels, label(100000)));
    const label nBins = grid.size();

    labelList binStart;
    labelList binParcels;
    binnedCollisionDetail::sortIntoBins(grid, positions_, binStart, binParcels);

    // Half neighbour list: j > i within the list range
    if (pairs)
    {
        pairStart_.setSize(nParcels + 1);
        pairNeighbours_.clear();
        forAll(positions_, i)
        {
            pairStart_[i] = pairNeighbours_.size();
            const point& x = positions_[i];
            const label bi = grid.index(x.x(), 0);
            const label bj = grid.index(x.y(), 1);
            const label bk = grid.index(x.z(), 2);

            for (label k = max(bk - 1, 0); k <= min(bk + 1, grid.n[2] - 1); ++k)
            {
                for
                (
                    label j = max(bj - 1, 0);
                    j <= min(bj + 1, grid.n[1] - 1);
                    ++j
                )
                {
                    for
                    (
                        label ii = max(bi - 1, 0);
                        ii <= min(bi + 1, grid.n[0] - 1);
                        ++ii
                    )
                    {
                        const label b = grid.bin(ii, j, k);
                        for (label s = binStart[b]; s < binStart[b + 1]; ++s)
                        {
                            const label other = binParcels[s];
                            if
                            (
                                other > i
                             && magSqr(positions_[other] - x) < listRangeSqr
                            )
                            {
                                pairNeighbours_.append(other);
                            }
                        }
                    }
                }
            }

            // Ascending order: the parcels are visited in memory order
            SubList<label> row
            (
                pairNeighbours_,
                pairNeighbours_.size() - pairStart_[i],
                pairStart_[i]
            );
            std::sort(row.begin(), row.end());
        }
        pairStart_[nParcels] = pairNeighbours_.size();
    }

    if (walls)
    {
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
        // points (ultrasonicWallMotion knows it: the edges of the vibrating
        // plate, walls sliding along with it); with another motion solver,
        // 2A for every face that shares a point with a vibrating patch
        const label nPatches = mesh.boundaryMesh().size();
        const ultrasonicWallMotionSolver* motionPtr =
            mesh.findObject<ultrasonicWallMotionSolver>("dynamicMeshDict");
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

    if (pairs && Pstream::parRun())
    {
        buildSendLists();
    }

    valid_ = true;
    if (pairs)
    {
        ++nBuilds_;
    }

    if (debug)
    {
        Info<< "    " << typeName << ": " << (pairs ? "" : "wall ")
            << "list build " << nBuilds_ << " at sub-step " << nSteps_
            << ": " << nParcels << " parcels, "
            << pairNeighbours_.size() << " listed pairs, "
            << wallNeighbours_.size() << " parcel-wall face candidates, "
            << nBins << " bins" << endl;
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::buildSendLists()
{
    const label nProcs = Pstream::nProcs();
    const label myProc = Pstream::myProcNo();

    procBounds_.setSize(nProcs);
    procBounds_[myProc] = boundBox(this->owner().mesh().points(), false);
    Pstream::gatherList(procBounds_);
    Pstream::scatterList(procBounds_);

    // Within range now, and still within range after moving skin/2
    const scalar rangeSqr = sqr(maxInteractionDistance_ + skin_);

    sendLists_.setSize(nProcs);
    forAll(sendLists_, proci)
    {
        sendLists_[proci].clear();
        if (proci == myProc)
        {
            continue;
        }
        forAll(positions_, i)
        {
            if
            (
                binnedCollisionDetail::distanceSqr
                (
                    procBounds_[proci],
                    positions_[i]
                ) < rangeSqr
            )
            {
                sendLists_[proci].append(i);
            }
        }
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::exchangeHalo()
{
    const polyMesh& mesh = this->owner().mesh();
    const label myProc = Pstream::myProcNo();
    const vectorTensorTransform identity;

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);

    forAll(sendLists_, proci)
    {
        if (proci == myProc)
        {
            continue;
        }
        UOPstream toProc(proci, pBufs);
        const labelList& send = sendLists_[proci];
        toProc << send.size();
        for (const label i : send)
        {
            // A copy with its position stored in place of the barycentric
            // coordinates, as pairCollision refers particles
            autoPtr<particle> copy(parcels_[i]->clone());
            parcelType& q = refCast<parcelType>(copy());
            q.prepareForInteractionListReferral(identity);
            // The position this sub-step sees (Cartesian sub-cycles move
            // parcels without updating their barycentric coordinates)
            toProc << q << positions_[i];
        }
    }

    pBufs.finishedSends();

    halo_.clear();
    haloPositions_.clear();

    DynamicList<parcelType*> received;
    forAll(sendLists_, proci)
    {
        if (proci == myProc)
        {
            continue;
        }
        UIPstream fromProc(proci, pBufs);
        label n = 0;
        fromProc >> n;
        for (label k = 0; k < n; ++k)
        {
            parcelType* qPtr =
                typename parcelType::iNew(mesh)(fromProc).ptr();
            point x;
            fromProc >> x;
            haloPositions_.append(x);
            qPtr->correctAfterInteractionListReferral(0);
            received.append(qPtr);
        }
    }

    halo_.setSize(received.size());
    forAll(received, h)
    {
        halo_.set(h, received[h]);
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::buildHaloLists()
{
    const scalar listRangeSqr = sqr(maxInteractionDistance_ + skin_);
    const label nParcels = parcels_.size();

    // Only parcels that other processors see can meet their halo copies
    boolList nearBoundary(nParcels, false);
    forAll(sendLists_, proci)
    {
        for (const label i : sendLists_[proci])
        {
            nearBoundary[i] = true;
        }
    }

    haloStart_.setSize(nParcels + 1);
    haloNeighbours_.clear();
    for (label i = 0; i < nParcels; ++i)
    {
        haloStart_[i] = haloNeighbours_.size();
        if (!nearBoundary[i])
        {
            continue;
        }
        const point& x = positions_[i];
        forAll(haloPositions_, h)
        {
            if (magSqr(haloPositions_[h] - x) < listRangeSqr)
            {
                haloNeighbours_.append(h);
            }
        }
    }
    haloStart_[nParcels] = haloNeighbours_.size();

    if (debug)
    {
        Pout<< "    " << typeName << ": " << halo_.size()
            << " halo copies, " << haloNeighbours_.size()
            << " listed real-halo pairs" << endl;
    }
}


template<class CloudType>
bool Foam::BinnedCollision<CloudType>::useFlatHistory() const
{
    return
        flatHistoryEnabled_
     && externalPositions_
     && fastPair_;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::takeHistory()
{
    const label nParcels = parcels_.size();
    const label nPairs = pairNeighbours_.size();

    pairSpring_.setSize(nPairs);
    pairSpring_ = Zero;
    pairState_.setSize(nPairs);
    pairState_ = 0;
    pairRoot_.setSize(nPairs);
    pairRoot_ = 0;

    // Local parcels by their global identity (origProc, origId): a table
    // by origId for those of this processor's origin (dense: the ids a
    // processor gives), a hash for the others; any other partner of a
    // record is a halo copy, whose pair stays in the records
    const label myProc = Pstream::myProcNo();
    label maxId = -1;
    for (label i = 0; i < nParcels; ++i)
    {
        if (parcels_[i]->origProc() == myProc)
        {
            maxId = max(maxId, origIds_[i]);
        }
    }
    const bool dense = (maxId < 4*nParcels + 1024);
    localById_.setSize(dense ? maxId + 1 : 0);
    localById_ = -1;
    HashTable<label, labelPair, Hash<labelPair>> local;
    for (label i = 0; i < nParcels; ++i)
    {
        const label proc = parcels_[i]->origProc();
        if (dense && proc == myProc)
        {
            localById_[origIds_[i]] = i;
        }
        else
        {
            local.insert(labelPair(proc, origIds_[i]), i);
        }
    }
    auto localIndex = [&](const label proc, const label id)
    {
        if (dense && proc == myProc)
        {
            return id >= 0 && id <= maxId ? localById_[id] : label(-1);
        }
        return local.lookup(labelPair(proc, id), -1);
    };

    DynamicList<label> keep;
    for (label i = 0; i < nParcels; ++i)
    {
        collisionRecordList& records =
            parcels_[i]->collisionRecords();
        const auto& pairRecords = records.pairRecords();
        if (pairRecords.empty())
        {
            continue;
        }

        keep.clear();
        forAll(pairRecords, r)
        {
            const auto& rec = pairRecords[r];
            const label k =
                localIndex(rec.origProcOfOther(), rec.origIdOfOther());

            // The pair's entry in the lower parcel's sorted row
            label slot = -1;
            if (k >= 0 && k != i)
            {
                const label a = min(i, k);
                const label b = max(i, k);
                const label* first = pairNeighbours_.cdata() + pairStart_[a];
                const label* last =
                    pairNeighbours_.cdata() + pairStart_[a + 1];
                const label* it = std::lower_bound(first, last, b);
                if (it != last && *it == b)
                {
                    slot = pairStart_[a] + label(it - first);
                }
            }

            if (slot < 0)
            {
                keep.append(r);
                continue;
            }

            pairState_[slot] = 1;
            if (i < k)
            {
                pairSpring_[slot] = rec.collisionData();
            }
        }

        if (keep.size() == pairRecords.size())
        {
            continue;
        }

        labelField accessed(keep.size());
        labelField origProc(keep.size());
        labelField origId(keep.size());
        vectorField data(keep.size());
        forAll(keep, q)
        {
            const auto& rec = pairRecords[keep[q]];
            accessed[q] = rec.accessed();
            origProc[q] = rec.origProcOfOther();
            origId[q] = rec.origIdOfOther();
            data[q] = rec.collisionData();
        }

        records =
            collisionRecordList
            (
                accessed,
                origProc,
                origId,
                data,
                records.wallAccessed(),
                records.wallPRel(),
                records.wallData()
            );
    }

    historyTaken_ = true;

    if (debug)
    {
        label nContacts = 0;
        for (const unsigned char state : pairState_)
        {
            nContacts += (state & 1);
        }
        Info<< "    " << typeName << ": pair history of " << nContacts
            << " contacts in arrays" << endl;
    }
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::returnHistory()
{
    const label nParcels = parcels_.size();
    for (label i = 0; i < nParcels; ++i)
    {
        parcelType& pA = *parcels_[i];
        for (label s = pairStart_[i]; s < pairStart_[i + 1]; ++s)
        {
            if (!(pairState_[s] & 1))
            {
                continue;
            }
            parcelType& pB = *parcels_[pairNeighbours_[s]];

            auto& recA =
                pA.collisionRecords().matchPairRecord
                (
                    pB.origProc(),
                    pB.origId()
                );
            recA.collisionData() = pairSpring_[s];
            recA.setUnaccessed();

            auto& recB =
                pB.collisionRecords().matchPairRecord
                (
                    pA.origProc(),
                    pA.origId()
                );
            recB.collisionData() = -pairSpring_[s];
            recB.setUnaccessed();
        }
    }

    historyTaken_ = false;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::pairInteraction()
{
    const scalar rangeSqr = sqr(maxInteractionDistance_);
    const PairModel<CloudType>& pairModel = pairModel_();

    // A model with the Cartesian fast path takes the positions computed
    // here; any other recomputes them from the barycentric coordinates
    const CartesianPairModel<CloudType>* fastPairPtr = fastPair_;

    const label nParcels = parcels_.size();

    if (historyTaken_)
    {
        // The parcels' values in arrays (gatherParcels), one loop of the
        // model over the list, the forces added to the parcels (zero
        // before: the same sums in the same order)
        parcelF_.setSize(nParcels);
        parcelTorque_.setSize(nParcels);
        parcelF_ = Zero;
        parcelTorque_ = Zero;

        const CartesianParcels<parcelType> arrays
        {
            parcels_.cdata(),
            positions_.cdata(),
            parcelU_.cdata(),
            parcelOmega_.cdata(),
            parcelR_.cdata(),
            parcelMass_.cdata(),
            parcelI_.cdata(),
            parcelF_.data(),
            parcelTorque_.data()
        };
        fastPairPtr->evaluatePairs
        (
            arrays, pairStart_, pairNeighbours_, rangeSqr,
            pairSpring_, pairState_, pairRoot_
        );

        for (label i = 0; i < nParcels; ++i)
        {
            parcelType& p = *parcels_[i];
            p.f() = parcelF_[i];
            p.torque() = parcelTorque_[i];
        }
    }

    for (label i = 0; !historyTaken_ && i < nParcels; ++i)
    {
        const point& x = positions_[i];
        parcelType& pA = *parcels_[i];

        for (label s = pairStart_[i]; s < pairStart_[i + 1]; ++s)
        {
            const label j = pairNeighbours_[s];
            if (magSqr(positions_[j] - x) <= rangeSqr)
            {
                if (fastPairPtr)
                {
                    fastPairPtr->evaluatePair(pA, *parcels_[j], x, positions_[j]);
                }
                else
                {
                    pairModel.evaluatePair(pA, *parcels_[j]);
                }
            }
        }
    }

    // Real parcels against the halo copies from other processors
    if (haloStart_.size() == nParcels + 1)
    {
        for (label i = 0; i < nParcels; ++i)
        {
            const point& x = positions_[i];
            parcelType& pA = *parcels_[i];

            for (label s = haloStart_[i]; s < haloStart_[i + 1]; ++s)
            {
                const label h = haloNeighbours_[s];
                if (magSqr(haloPositions_[h] - x) <= rangeSqr)
                {
                    if (fastPairPtr)
                    {
                        fastPairPtr->evaluatePair
                        (
                            pA, halo_[h], x, haloPositions_[h]
                        );
                    }
                    else
                    {
                        pairModel.evaluatePair(pA, halo_[h]);
                    }
                }
            }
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
            const vector normal(normalised(faceAreas[facei]));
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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::BinnedCollision<CloudType>::BinnedCollision
(
    const dictionary& dict,
    CloudType& owner
)
:
    CollisionModel<CloudType>(dict, owner, typeName),
    pairModel_(nullptr),
    wallModel_(nullptr),
    fastPair_(nullptr),
    fastWall_(nullptr),
    maxInteractionDistance_(0),
    skin_(0),
    binSize_(0),
    UName_(this->coeffDict().template lookupOrDefault<word>("U", word("U"))),
    analyticWallMotion_
    (
        this->coeffDict().template lookupOrDefault<bool>
        (
            "analyticWallMotion",
            true
        )
    ),
    flatHistoryEnabled_
    (
        this->coeffDict().template lookupOrDefault<bool>("flatHistory", true)
    ),
    historyTaken_(false),
    valid_(false),
    nSteps_(0),
    nBuilds_(0),
    externalPositions_(nullptr)
{
    using namespace contactCoeffs;
    const dictionary& coeffs = this->coeffDict();

    for (const polyPatch& patch : owner.mesh().boundaryMesh())
    {
        if (isA<cyclicPolyPatch>(patch))
        {
            FatalErrorInFunction
                << typeName << " does not support cyclic (periodic) patches"
                << " such as " << patch.name() << ": use pairCollision"
                << exit(FatalError);
        }
    }

    maxInteractionDistance_ =
        readBounded(coeffs, "maxInteractionDistance", 0, false, VGREAT, true);
    skin_ =
        readBoundedOrDefault
        (
            coeffs, "skin", 0.1*maxInteractionDistance_, 0, true, VGREAT, true
        );

    const scalar minBin = maxInteractionDistance_ + skin_;
    binSize_ = minBin;
    if (coeffs.found("binSize"))
    {
        binSize_ = coeffs.get<scalar>("binSize");
        if (binSize_ < minBin)
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'binSize' = " << binSize_ << " is below "
                << "maxInteractionDistance + skin = " << minBin
                << " (itself at least the particle diameter): the bins "
                << "around a parcel would miss neighbours, in "
                << coeffs.name() << exit(FatalIOError);
        }
    }

    // Patches that are walls for the particles whatever their type (a gas
    // distributor): every name must be a patch of the mesh
    const polyBoundaryMesh& patches = owner.mesh().boundaryMesh();
    particleWall_.setSize(patches.size(), false);
    const wordList particleWalls
    (
        coeffs.template lookupOrDefault<wordList>("particleWalls", wordList())
    );
    for (const word& name : particleWalls)
    {
        const label patchi = patches.findPatchID(name);
        if (patchi < 0 || isA<processorPolyPatch>(patches[patchi]))
        {
            DynamicList<word> allowed;
            for (const polyPatch& patch : patches)
            {
                if (!isA<processorPolyPatch>(patch))
                {
                    allowed.append(patch.name());
                }
            }
            FatalIOErrorInFunction(coeffs)
                << "Entry 'particleWalls' names " << name
                << ", not a patch of the mesh; allowed patch names: "
                << allowed << " in " << coeffs.name() << exit(FatalIOError);
        }
        particleWall_[patchi] = true;
    }

    pairModel_.reset(PairModel<CloudType>::New(coeffs, this->owner()).ptr());
    wallModel_.reset(WallModel<CloudType>::New(coeffs, this->owner()).ptr());
    fastPair_ =
        dynamic_cast<const CartesianPairModel<CloudType>*>(&pairModel_());
    fastWall_ =
        dynamic_cast<const CartesianWallModel<CloudType>*>(&wallModel_());

    Info<< "    " << typeName << ": maxInteractionDistance = "
        << maxInteractionDistance_ << " m, skin = " << skin_
        << " m, bin size >= " << binSize_ << " m, wall data from field "
        << UName_ << ", particle walls beyond the wall patches "
        << particleWalls << ", pair history in "
        << (
               flatHistoryEnabled_
             ? "arrays during Cartesian sub-cycles"
             : "the records"
           )
        << nl;
}


template<class CloudType>
Foam::BinnedCollision<CloudType>::BinnedCollision
(
    const BinnedCollision<CloudType>& cm
)
:
    CollisionModel<CloudType>(cm),
    pairModel_(nullptr),
    wallModel_(nullptr),
    fastPair_(nullptr),
    fastWall_(nullptr),
    maxInteractionDistance_(cm.maxInteractionDistance_),
    skin_(cm.skin_),
    binSize_(cm.binSize_),
    UName_(cm.UName_),
    analyticWallMotion_(cm.analyticWallMotion_),
    particleWall_(cm.particleWall_),
    flatHistoryEnabled_(cm.flatHistoryEnabled_),
    historyTaken_(false),
    valid_(false),
    nSteps_(0),
    nBuilds_(0),
    externalPositions_(nullptr)
{
    // The pair and wall models cannot be cloned
    NotImplemented;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::BinnedCollision<CloudType>::~BinnedCollision()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::BinnedCollision<CloudType>::nSubCycles() const
{
    label nSubCycles = 1;

    if (pairModel_->controlsTimestep())
    {
        const CartesianPairModel<CloudType>* fastPairPtr = fastPair_;

        // A fast-path model resolves the fastest particle that can touch
        // another in this step; other models, the fastest particle
        label nPair = 1;
        if (fastPairPtr)
        {
            const scalar separation =
                returnReduce(fastPairPtr->separationDistance(), maxOp<scalar>());
            nPair = fastPairPtr->nSubCycles(contactSpeed(separation));
        }
        else
        {
            nPair = pairModel_->nSubCycles();
        }

        nSubCycles =
            max(nSubCycles, returnReduce(nPair, maxOp<label>()));
    }

    if (wallModel_->controlsTimestep())
    {
        nSubCycles =
            max
            (
                nSubCycles,
                returnReduce(wallModel_->nSubCycles(), maxOp<label>())
            );
    }

    return nSubCycles;
}


template<class CloudType>
bool Foam::BinnedCollision<CloudType>::cartesianModels() const
{
    return
        fastPair_ && fastWall_;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::setPositions
(
    const UList<point>* positions
)
{
    if (!positions && historyTaken_)
    {
        returnHistory();
    }
    externalPositions_ = positions;
}


template<class CloudType>
Foam::scalar Foam::BinnedCollision<CloudType>::contactSpeed
(
    const scalar separation
) const
{
    using binnedCollisionDetail::binGrid;
    using binnedCollisionDetail::distanceSqr;

    const polyMesh& mesh = this->owner().mesh();
    const scalar dt = this->owner().time().deltaTValue();

    // Each parcel's position, radius, travel speed |U| and contact speed
    // |U| + |omega| r (what the Hertz bound takes), then those of other
    // processors' parcels near this one
    DynamicList<point> x(this->owner().size());
    DynamicList<scalar> r(this->owner().size());
    DynamicList<scalar> u(this->owner().size());
    DynamicList<scalar> s(this->owner().size());
    scalar uMax = 0;
    scalar rMax = 0;
    for (const parcelType& p : this->owner())
    {
        x.append(p.position());
        r.append(0.5*p.d());
        u.append(mag(p.U()));
        s.append(u.last() + mag(p.omega())*r.last());
        uMax = max(uMax, u.last());
        rMax = max(rMax, r.last());
    }
    const label nLocal = x.size();
    reduce(uMax, maxOp<scalar>());
    reduce(rMax, maxOp<scalar>());

    // Two parcels can touch within the step if their centre distance is
    // below the sum of their radii and the JKR separation distance plus
    // twice the distance both travel at their present speeds (twice: the
    // speeds change in the step)
    const scalar rangeMax = 2*rMax + separation + 4*uMax*dt;

    if (Pstream::parRun())
    {
        const label nProcs = Pstream::nProcs();
        const label myProc = Pstream::myProcNo();
        List<boundBox> bounds(nProcs);
        bounds[myProc] = boundBox(mesh.points(), false);
        Pstream::gatherList(bounds);
        Pstream::scatterList(bounds);

        PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
        for (label proci = 0; proci < nProcs; ++proci)
        {
            if (proci == myProc)
            {
                continue;
            }
            DynamicList<point> sx;
            DynamicList<scalar> sr, su;
            for (label i = 0; i < nLocal; ++i)
            {
                if (distanceSqr(bounds[proci], x[i]) < sqr(rangeMax))
                {
                    sx.append(x[i]);
                    sr.append(r[i]);
                    su.append(u[i]);
                }
            }
            UOPstream toProc(proci, pBufs);
            toProc << sx << sr << su;
        }
        pBufs.finishedSends();
        for (label proci = 0; proci < nProcs; ++proci)
        {
            if (proci == myProc)
            {
                continue;
            }
            UIPstream fromProc(proci, pBufs);
            List<point> rx;
            List<scalar> rr, ru;
            fromProc >> rx >> rr >> ru;
            x.append(rx);
            r.append(rr);
            u.append(ru);
        }
    }

    if (!nLocal)
    {
        return 0;
    }

    // Local bounds (no reduction: a processor without parcels has left)
    const boundBox bb(x, false);
    const binGrid grid(bb, rangeMax, max(label(64)*x.size(), label(100000)));
    labelList binStart;
    labelList binMembers;
    binnedCollisionDetail::sortIntoBins(grid, x, binStart, binMembers);

    // Whether parcel i can touch another one (local or not) in the step
    auto touchesAnother = [&](const label i)
    {
        const label bi = grid.index(x[i].x(), 0);
        const label bj = grid.index(x[i].y(), 1);
        const label bk = grid.index(x[i].z(), 2);
        for (label k = max(bk - 1, 0); k <= min(bk + 1, grid.n[2] - 1); ++k)
        {
            for (label j = max(bj - 1, 0); j <= min(bj + 1, grid.n[1] - 1); ++j)
            {
                const label i0 = max(bi - 1, 0);
                const label i1 = min(bi + 1, grid.n[0] - 1);
                for (label ii = i0; ii <= i1; ++ii)
                {
                    const label b = grid.bin(ii, j, k);
                    for (label m = binStart[b]; m < binStart[b + 1]; ++m)
                    {
                        const label other = binMembers[m];
                        const scalar reach =
                            r[i] + r[other] + separation
                          + 2*(u[i] + u[other])*dt;

                        if
                        (
                            other != i
                         && magSqr(x[other] - x[i]) < sqr(reach)
                        )
                        {
                            return true;
                        }
                    }
                }
            }
        }
        return false;
    };

    // Fastest local parcel that can touch another one
    scalar speed = 0;
    for (label i = 0; i < nLocal; ++i)
    {
        if (s[i] > speed && touchesAnother(i))
        {
            speed = s[i];
        }
    }

    return speed;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::collide()
{
    const bool sameParcels = gatherParcels();

    if (historyTaken_ && !sameParcels)
    {
        // The arrays refer to the parcels of the fluid step's start
        FatalErrorInFunction
            << "the parcels changed within the Cartesian sub-cycles of a"
            << " fluid step" << abort(FatalError);
    }

    updateWallMotion();

    bool rebuild = true;
    bool rebuildWalls = true;
    if (valid_ && sameParcels)
    {
        staleLists(rebuild, rebuildWalls);
    }
    if (Pstream::parRun())
    {
        // Pair lists together (the halo copies follow them); wall lists
        // are local
        reduce(rebuild, orOp<bool>());
    }
    rebuildWalls = rebuildWalls || rebuild;

    if (rebuildWalls)
    {
        if (rebuild && historyTaken_)
        {
            // The arrays follow the pair list's order
            returnHistory();
        }
        buildLists(rebuild, rebuildWalls);
    }

    if (Pstream::parRun())
    {
        exchangeHalo();
        if (rebuild)
        {
            buildHaloLists();
        }
    }

    if (!historyTaken_ && useFlatHistory())
    {
        takeHistory();
    }

    pairInteraction();

    wallInteraction();

    // Contacts not touched this sub-step expire, as in pairCollision
    if (historyTaken_)
    {
        forAll(pairState_, s)
        {
            if (pairState_[s] == 1)
            {
                pairState_[s] = 0;
                pairSpring_[s] = Zero;
                pairRoot_[s] = 0;
            }
            else
            {
                pairState_[s] &= 1;
            }
        }
    }
    for (parcelType& p : this->owner())
    {
        collisionRecordList& records =
            p.collisionRecords();
        if (records.pairRecords().size() || records.wallRecords().size())
        {
            records.update();
        }
    }

    ++nSteps_;
}


// ************************************************************************* //
