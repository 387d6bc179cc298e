// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// The cloud's step. With smoothing (and smoothGasVelocity, its default) the
// parcels see the gas velocity through the kernel that spreads their forces
// on the gas: the diffusion kernel is symmetric, so smoothing the velocity
// and interpolating it is the adjoint of depositing and smoothing the
// force, and the exchange is consistent both ways. The gas keeps its own
// velocity: the smoothed one lives only for the cloud's step.
//
// The old time is smoothed with it: the pressure-gradient force's DUc/Dt
// is then the smoothed gas's acceleration, not the smoothing's change of
// the field over the step. The old time is stored before the smoothing
// touches the field (on the first step of a run it is otherwise first
// asked for by that force, and would be a copy of the smoothed field that
// the gas then keeps as its own old time).
{
    autoPtr<volVectorField> UcHeld;
    if (smoothing.smoothsGasVelocity())
    {
        Uc.oldTime();
        UcHeld.reset(new volVectorField(Uc.name() + ":unsmoothed", Uc));
        smoothing.smoothen(Uc.primitiveFieldRef());
        Uc.correctBoundaryConditions();
        smoothing.smoothen(Uc.oldTime().primitiveFieldRef());
        Uc.oldTime().correctBoundaryConditions();
    }

    Info<< "Evolving " << kinematicCloud.name() << endl;
    kinematicCloud.evolve();

    if (UcHeld.valid())
    {
        Uc == UcHeld();
        Uc.oldTime() == UcHeld().oldTime();
    }
}
