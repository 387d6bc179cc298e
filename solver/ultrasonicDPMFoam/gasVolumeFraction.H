// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// The gas volume fraction from the particles' positions, through the
// coupling smoothing, and its face values and flux
{
    volScalarField theta(kinematicCloud.theta());
    smoothing.smoothen(theta.primitiveFieldRef());
    alphac = max(1.0 - theta, alphacMin);
}
alphac.correctBoundaryConditions();
alphacf = fvc::interpolate(alphac);
alphaPhic = alphacf*phic;
