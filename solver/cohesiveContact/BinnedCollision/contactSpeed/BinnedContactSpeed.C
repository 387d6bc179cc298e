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

#include "BinnedContactSpeed.H"
#include "binGrid.H"
#include "PstreamBuffers.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::BinnedContactSpeed<CloudType>::fastestToTouch
(
    const CloudType& cloud,
    const scalar separation
)
{
    using binnedCollisionDetail::binGrid;
    using binnedCollisionDetail::distanceSqr;

    const polyMesh& mesh = cloud.mesh();
    const scalar dt = cloud.time().deltaTValue();

    // Each parcel's position, radius, travel speed |U| and contact speed
    // |U| + |omega| r (what the Hertz bound takes), then those of other
    // processors' parcels near this one
    DynamicList<point> x(cloud.size());
    DynamicList<scalar> r(cloud.size());
    DynamicList<scalar> u(cloud.size());
    DynamicList<scalar> s(cloud.size());
    scalar uMax = 0;
    scalar rMax = 0;
    for (const auto& p : cloud)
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


// ************************************************************************* //
