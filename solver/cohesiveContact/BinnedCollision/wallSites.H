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

Description
    binnedCollision's wall geometry: pairCollision's rules for flat wall
    sites, and the nearest point of a mesh face with the mesh's stored
    face centre.

\*---------------------------------------------------------------------------*/

#ifndef wallSites_H
#define wallSites_H

#include "face.H"
#include "triPointRef.H"
#include "pointHit.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace binnedCollisionDetail
{

//- pairCollision's rules for flat sites: a site whose wall normal is
//  aligned within this cosine is flat; flat duplicates are discarded
//  within this fraction of the radius
static const scalar cosPhiMinFlatWall = 1 - SMALL;
static const scalar flatWallDuplicateExclusion = sqrt(3*SMALL);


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

//- A lower bound of the distance from p to face f (centre c, unit normal
//  n): its distance from the face's plane less the largest distance of
//  the face's points from that plane (every point of the face's triangles,
//  which nearestOnFace searches, lies within that of the plane)
inline scalar faceDistanceBound
(
    const face& f,
    const point& c,
    const vector& n,
    const point& p,
    const UList<point>& points
)
{
    scalar warp = 0;
    for (const label pointi : f)
    {
        warp = max(warp, mag((points[pointi] - c) & n));
    }
    return mag((p - c) & n) - warp;
}

} // End namespace binnedCollisionDetail
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
