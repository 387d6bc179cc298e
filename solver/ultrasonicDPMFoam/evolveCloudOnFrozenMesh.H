// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// Evolve the cloud on the start-of-step mesh, held still (particleTracking
// frozenMesh, createParticleTracking.H).
//
// Why: on a moving mesh OpenFOAM interpolates every tet between the old and
// the new points, rebuilding two cell centres from their faces for each
// parcel position it asks for; a vibrating smoke step cost 19 times a
// static one, 71 % of it there. The wall moves a small fraction of its cell
// per step (maxCellFraction), and binnedCollision puts a vibrating wall at
// its analytic position at each sub-step whatever the mesh, so the parcels
// lose nothing by being tracked on the mesh as it stands. Parcels pushed by
// the advancing wall end at least a contact radius in front of the wall's
// end-of-step position, so they stay inside the mesh after the update.
{
    const bool wasMoving = mesh.moving(false);

    #include "evolveCloud.H"

    // Global positions to keep over the mesh update (relocateCloud.H), and
    // upstream's copy for a topology change
    cloudPositions.setCapacity(kinematicCloud.size());
    for (const auto& p : kinematicCloud)
    {
        cloudPositions.append(p.position());
    }
    kinematicCloud.storeGlobalPositions();

    mesh.moving(wasMoving);
}
