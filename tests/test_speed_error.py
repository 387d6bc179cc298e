# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Speed against error, small version: the table's pressure drop
is the bed's weight, and it converges as the fluid step is refined.

The smoke bed of tests/benchmarks/speed_error.py (the 20 kHz / 20 um case,
1000 particles, packed start, 2 ms of fluidization, 2 vibration periods),
four runs through tests/benchmarks/sweep_runs.py: 40, 20 and 10 fluid steps per vibration
period (the fluid step is also the coupling interval: the cloud is evolved
once per fluid step), and the 10-step run with one-way coupling. Expected,
from the bed's parameters and the integrator, not from earlier output:

- momentum balance: the two-way run's steady pressure drop minus the
  one-way run's (the gas alone: it does not feel the particles) is the
  particles' weight less buoyancy over the cross-section;
- convergence: the error of the steady pressure drop against the 40-step
  run shrinks from 10 to 20 steps, and stays a small fraction of the drop.
In the test's window (1-2 ms) the bed is not yet steady and the inlet's
viscous stress carries part of its weight; the two cancel to 0.1 % with the
unsmoothed coupling, not with the smoothed one (terms measured in
tests/benchmarks/results/pressure_drop_balance_smoke.md).
The coordination numbers are not asserted here: from a second packing seed
their shift with the fluid step has no sign (seed 1: mean CN 0.646, 0.614,
0.604 at 10, 20, 40 steps; seed 2: 0.592, 0.596, 0.588), while the
pressure drop's shift repeats to 0.02 % (benchmark table).
"""
import math

import pytest

import sweep_points
from sweep_runs import run_sweep

pytestmark = pytest.mark.foam

G = 9.81
STEPS = (40, 20, 10)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    pts = [p for p in sweep_points.points("smoke")
           if (p.knob == "stepsPerPeriod" and p.value in STEPS) or
           (p.knob == "coupling")]
    assert sorted(p.label for p in pts if p.reference) == ["40 fluid steps per period",
                                                           "two-way coupling"]
    rows = run_sweep("smoke", tmp_path_factory.mktemp("speed_error"), pts,
                     progress=lambda s: None)
    assert all(not r["note"] for r in rows), [r["note"] for r in rows]
    return {(r["knob"], r["value"]): r for r in rows}


def test_pressure_drop_is_the_bed_weight(runs):
    p = sweep_points.bed_parameters("smoke", {})
    mass = p["nParticles"] * p["rhoParticle"] * math.pi / 6 * p["dParticle"] ** 3
    rho_gas = p["pGas"] / (p["RGas"] * p["TGas"])
    expected = mass * G * (1 - rho_gas / p["rhoParticle"]) / (p["Lx"] * p["Ly"])
    bed = runs["coupling", "two-way"]["steady_dp"] - runs["coupling", "one-way"]["steady_dp"]
    assert runs["coupling", "two-way"]["particles"] == p["nParticles"]   # none lost
    assert bed == pytest.approx(expected, rel=0.03)


def test_pressure_drop_converges_with_the_fluid_step(runs):
    errs = [runs["stepsPerPeriod", s]["err_steady_dp"] for s in STEPS[1:]]   # 20, 10
    assert 0 < errs[0] < errs[1] < 0.02, errs
