// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// The cloud's step. With smoothing (and smoothGasVelocity, its default) the
// parcels see the gas velocity through the kernel that spreads their forces
// on the gas: the diffusion kernel is symmetric, so smoothing the velocity
// and interpolating it is the adjoint of depositing and smoothing the
// force, and the exchange is consistent both ways. The gas keeps its own
// velocity: the smoothed one lives only for the cloud's step.
{
    autoPtr<volVectorField> UcHeld;
    if (smoothing.smoothsGasVelocity())
    {
        UcHeld.reset(new volVectorField(Uc.name() + ":unsmoothed", Uc));
        smoothing.smoothen(Uc.primitiveFieldRef());
        Uc.correctBoundaryConditions();
    }

    Info<< "Evolving " << kinematicCloud.name() << endl;
    kinematicCloud.evolve();

    if (UcHeld.valid())
    {
        Uc == UcHeld();
    }
}
