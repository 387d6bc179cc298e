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

#include "BinnedWallContacts.H"
#include "WallModel.H"
#include "wallSites.H"
#include "volFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
bool Foam::BinnedWallContacts<CloudType>::nearDuplicate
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
bool Foam::BinnedWallContacts<CloudType>::nearDuplicate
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::BinnedWallContacts<CloudType>::evaluate
(
    const polyMesh& mesh,
    const binnedWallCandidates& candidates,
    const UList<parcelType*>& parcels,
    const UList<point>& positions,
    const WallModel<CloudType>& wallModel,
    const CartesianWallModel<CloudType>* fastWall,
    const word& UName
)
{
    using namespace binnedCollisionDetail;

    const faceList& faces = mesh.faces();
    const pointField& points = mesh.points();
    const vectorField& faceAreas = mesh.faceAreas();
    const vectorField& faceCentres = mesh.faceCentres();
    const labelList& patchID = mesh.boundaryMesh().patchID();
    const volVectorField& U = mesh.lookupObject<volVectorField>(UName);

    const labelUList& start = candidates.start();
    const labelUList& neighbours = candidates.neighbours();

    const label nParcels = parcels.size();
    for (label i = 0; i < nParcels; ++i)
    {
        if (start[i] == start[i + 1])
        {
            continue;
        }

        parcelType& p = *parcels[i];
        const point& pos = positions[i];
        const scalar r = wallModel.pREff(p);

        flatSitePoints_.clear();
        flatSiteExclusionDistancesSqr_.clear();
        flatSiteData_.clear();
        otherSitePoints_.clear();
        otherSiteDistances_.clear();
        otherSiteData_.clear();
        sharpSitePoints_.clear();
        sharpSiteExclusionDistancesSqr_.clear();
        sharpSiteData_.clear();

        for (label s = start[i]; s < start[i + 1]; ++s)
        {
            const label facei = neighbours[s];
            const label patchi = patchID[facei - mesh.nInternalFaces()];

            // A vibrating wall sits at its offset from the mesh faces
            const vector& offset = candidates.offset(patchi);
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
                candidates.vibrating(patchi)
              ? candidates.velocity(patchi)
              : U.boundaryField()[patchi][patchFacei]
            );

            if (alignment > cosPhiMinFlatWall)
            {
                // A flat contact on the edge of two faces counts once
                if
                (
                    !nearDuplicate
                    (
                        flatSitePoints_,
                        nearPt,
                        sqr(r*flatWallDuplicateExclusion)
                    )
                )
                {
                    flatSitePoints_.append(nearPt);
                    flatSiteExclusionDistancesSqr_.append
                    (
                        sqr(r) - sqr(nearest.distance())
                    );
                    flatSiteData_.append(data);
                }
            }
            else
            {
                otherSitePoints_.append(nearPt);
                otherSiteDistances_.append(nearest.distance());
                otherSiteData_.append(data);
            }
        }

        // The other sites, nearest first: sharp unless within reach of a
        // flat site or of a sharp site already taken
        const labelList order(sortedOrder(otherSiteDistances_));

        for (const label k : order)
        {
            const point& otherPt = otherSitePoints_[k];

            if
            (
                !nearDuplicate
                (
                    flatSitePoints_,
                    otherPt,
                    flatSiteExclusionDistancesSqr_
                )
             && !nearDuplicate
                (
                    sharpSitePoints_,
                    otherPt,
                    sharpSiteExclusionDistancesSqr_
                )
            )
            {
                sharpSitePoints_.append(otherPt);
                sharpSiteExclusionDistancesSqr_.append
                (
                    sqr(r) - sqr(otherSiteDistances_[k])
                );
                sharpSiteData_.append(otherSiteData_[k]);
            }
        }

        if (fastWall)
        {
            fastWall->evaluateWall
            (
                p,
                pos,
                flatSitePoints_,
                flatSiteData_,
                sharpSitePoints_,
                sharpSiteData_
            );
        }
        else
        {
            wallModel.evaluateWall
            (
                p,
                flatSitePoints_,
                flatSiteData_,
                sharpSitePoints_,
                sharpSiteData_
            );
        }
    }
}


// ************************************************************************* //
