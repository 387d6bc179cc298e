// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// The acoustic Courant number c dt/dx of a compressible gas: the implicit
// pressure equation is stable at any value, but a sound wave is resolved
// only where it is below about 1
if (gas.compressible())
{
    const scalarField faceAreaPerVolume
    (
        fvc::surfaceSum(mesh.magSf())().primitiveField()/mesh.V().field()
    );

    Info<< "Acoustic Courant Number max: "
        << 0.5*gas.soundSpeed()*gMax(faceAreaPerVolume)*runTime.deltaTValue()
        << endl;
}
