// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// The particles' coupling fields for the gas step: the gas volume fraction
// from the particles' new positions, and the momentum source split into an
// explicit force density (cloudVolSUSu, weighted on the faces in UcEqn.H)
// and the implicit drag coefficient left in cloudSU.
//
// With smoothing, each is smoothed as a cell density. The cloud's
// semi-implicit source is F + c (U* - U), c the drag coefficient density and
// U* the gas velocity it was built with; F and c are smoothed apart, so the
// total force on the gas is the particles' total F whatever U is.

#include "gasVolumeFraction.H"

fvVectorMatrix cloudSU(kinematicCloud.SU(Uc));
volVectorField cloudVolSUSu
(
    IOobject("cloudVolSUSu", runTime.timeName(), mesh),
    mesh,
    dimensionedVector(cloudSU.dimensions()/dimVolume, Zero),
    zeroGradientFvPatchVectorField::typeName
);
cloudVolSUSu.primitiveFieldRef() = -cloudSU.source()/mesh.V();

if (smoothing.active())
{
    scalarField dragCoeff(-cloudSU.diag()/mesh.V());
    vectorField force
    (
        cloudVolSUSu.primitiveField() - dragCoeff*Uc.primitiveField()
    );
    smoothing.smoothen(dragCoeff);
    smoothing.smoothen(force);
    cloudVolSUSu.primitiveFieldRef() = force + dragCoeff*Uc.primitiveField();
    cloudSU.diag() = -dragCoeff*mesh.V();
}

cloudVolSUSu.correctBoundaryConditions();
cloudSU.source() = Zero;
