# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The fluid forces of Cartesian DEM sub-cycles (CartesianCollidingCloud):
held over the fluid step (fluidForces fluidStep, the default) or evaluated
at every sub-cycle (subCycle).

One paper particle (40 um, 276 kg/m3) is released from rest in the gas at
rest (the contactGuard box stretched to 3 mm, one-way coupled, Ergun-Wen-Yu
drag and gravity, binnedCollision with Cartesian sub-cycles: about 87 of
1.15 us in each fluid step of 0.1 ms). Its velocity at 1-4 ms is checked
against the ODE m dv/dt = m g (1 - rho_c/rho_p) - Sp(v) v from its velocity
at 0.5 ms, integrated here by scipy with Wen-Yu's Sp of
tests/test_slip_drag.py, within 0.5 %: the drag has to act on every
sub-cycle's velocity in both modes (a drag force held as a number over
each 0.1 ms step, 9 % of the relaxation time v_t/g = 1.1 ms, misses the
ODE by more than 1 % at 1 ms; computed here).
Holding the coefficients freezes only the drag's Reynolds number (here
~1e-4) over a step, so the two modes agree to 1e-5.
"""
import math
import re

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from contact_tools import set_collision_model, set_solution
from fbald.foam import FoamError, run_app
from test_slip_drag import CELL, D, G, MU_C, RHO_C, RHO_P
from wall_cases import prepare, read_points

pytestmark = pytest.mark.foam

TIMES = (5e-4, 1e-3, 2e-3, 4e-3)


def acceleration(v):
    """dv/dt of the downward speed v, Wen-Yu drag in a cell of gas fraction
    1 - V_p/CELL^3."""
    m = RHO_P * math.pi * D**3 / 6
    alpha = 1 - (math.pi * D**3 / 6) / CELL**3
    re = RHO_C * abs(v) * D / MU_C
    sp = (m / RHO_P) * 0.75 * 24 * (1 + 0.15 * (alpha * re)**0.687) * MU_C \
        * alpha**-2.65 / (alpha * D**2)
    return G * (1 - RHO_C / RHO_P) - sp * v / m


def ode_velocity(t0, v0, times):
    sol = solve_ivp(lambda _, v: [acceleration(v[0])], (t0, max(times)), [v0],
                    t_eval=times, rtol=1e-10, atol=1e-14)
    return sol.y[0]


def force_held_as_a_number(t0, v0, t, step=1e-4):
    """The speed at t from v0 at t0 with the whole fluid force fixed over
    each step."""
    v = v0
    for _ in range(round((t - t0) / step)):
        v += step * acceleration(v)
    return v


def falling_particle(tmp_path, mode):
    case = prepare(tmp_path / mode, name="contactGuard", mesh=False,
                   deltaT=1e-4, endTime=max(TIMES))
    bm = case / "system" / "blockMeshDict"
    text = bm.read_text().replace(
        "(0 0 0.2) (0.4 0 0.2) (0.4 0.2 0.2) (0 0.2 0.2)",
        "(0 0 3) (0.4 0 3) (0.4 0.2 3) (0 0.2 3)")
    text, n = re.subn(r"\(4 2 2\) simpleGrading", "(4 2 30) simpleGrading", text)
    assert n == 1
    bm.write_text(text)
    (case / "constant" / "g").write_text(
        (case / "constant" / "g").read_text().replace("(0 0 0)", "(0 0 -9.81)"))
    (case / "constant" / "kinematicCloudPositions").write_text(
        "FoamFile { version 2.0; format ascii; class vectorField;"
        " object kinematicCloudPositions; }\n((2.5e-4 1.25e-4 2.85e-3))\n")
    kc = case / "constant" / "kinematicCloudProperties"
    kc.write_text(kc.read_text().replace(
        "particleForces {}",
        "particleForces { ErgunWenYuDrag { alphac alpha.air; } gravity; }"))
    cd = case / "system" / "controlDict"
    cd.write_text(cd.read_text().replace("writeInterval   $endTime;",
                                         "writeInterval   5e-4;"))
    set_collision_model(case, "binnedCollision")
    set_solution(case, "cartesianSubCycles yes;")
    if mode != "default":
        set_solution(case, f"fluidForces {mode};")
    run_app("blockMesh", case)
    log = run_app("ultrasonicDPMFoam", case)
    text = log.read_text()
    sub = [int(v) for v in re.findall(r"(\d+) move-collide subCycles \(Cartesian\)", text)]
    assert len(sub) == round(max(TIMES) / 1e-4) and min(sub) > 50
    held = "fluid forces held over the fluid step" in text
    assert held == (mode in ("default", "fluidStep"))
    speeds = []
    for t in TIMES:
        U = read_points(case / f"{t:g}" / "lagrangian" / "kinematicCloud" / "U")
        assert U.shape == (1, 3)
        speeds.append(-U[0, 2])
    return np.array(speeds)


def test_held_and_every_sub_cycle_follow_the_drag_ode(tmp_path):
    held = falling_particle(tmp_path, "default")
    every = falling_particle(tmp_path, "subCycle")
    # from the run's own state at the first written time: the first fluid
    # step (injection) is not what this checks
    expected = np.concatenate([[held[0]], ode_velocity(TIMES[0], held[0], TIMES[1:])])
    rel_ode = np.abs(held / expected - 1)
    rel_modes = np.abs(held / every - 1)
    print("t (ms), ODE, held, every sub-cycle (m/s): " + "; ".join(
        f"{t * 1e3:g}: {e:.6e} {h:.6e} {s:.6e}"
        for t, e, h, s in zip(TIMES, expected, held, every)))
    print(f"held against the ODE: max rel {rel_ode.max():.2e}; held against every"
          f" sub-cycle: max rel {rel_modes.max():.2e}")
    assert rel_ode.max() < 5e-3
    assert abs(force_held_as_a_number(TIMES[0], held[0], TIMES[1]) / expected[1] - 1) > 1e-2
    assert np.abs(every / expected - 1).max() < 5e-3
    assert rel_modes.max() < 1e-5


def test_bad_fluid_forces_entry_names_it(tmp_path):
    case = prepare(tmp_path / "bad", name="contactGuard", mesh=False)
    set_collision_model(case, "binnedCollision")
    set_solution(case, "cartesianSubCycles yes;")
    set_solution(case, "fluidForces sometimes;")
    run_app("blockMesh", case)
    with pytest.raises(FoamError) as err:
        run_app("ultrasonicDPMFoam", case)
    text = str(err.value)
    assert "fluidForces" in text and "sometimes" in text and "subCycle" in text
