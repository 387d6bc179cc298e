# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Rolling resistance of a cohesive pair at rest: the constant torque
muR N R* and the stop.

Two equal parcels sit at the JKR overlap of zero load (eq 11 = 0) and spin
about z in opposite senses at +-w0, so their surfaces roll on each other
without slip: no tangential force, only the rolling torque acts on the
spins. With the hysteretic convention the friction load is N = F_JKR +
2 (3 pi gamma R*) = 6 pi gamma R* there, and the ODE of the relative spin
w = wA - wB under a torque -T w/|w| on A and +T w/|w| on B is
I dw/dt = -2 T, T = muR N R*: w falls linearly at 2T/I until it reaches
zero, where the resistance holds it (the torque is capped at what stops w
within a step). The reference is that ODE's solution, from the inputs.
"""
import math

import numpy as np
import pytest

from contact_tools import (D, R, MASS, GAMMA, estar, jkr_delta, jkr_force,
                           pair_at, run_driver)

pytestmark = pytest.mark.foam

W0 = 5.0
MU_R = 0.01


@pytest.fixture
def case(case_copy):
    return case_copy("contactPair")


def zero_load_overlap(Rs, Es, g):
    """Overlap where eq 11 vanishes: 4E* a^3/(3R*) = 4 sqrt(pi g E*) a^1.5."""
    a = (3 * Rs * math.sqrt(math.pi * g / Es)) ** (2 / 3)
    assert abs(jkr_force(a, Rs, Es, g)) < 1e-9 * 4 * Es * a**3 / (3 * Rs)
    return jkr_delta(a, Rs, Es, g)


def test_rolling_resistance_decelerates_at_mu_r_n_r_star_and_stops(case):
    Rs = R / 2
    delta = zero_load_overlap(Rs, estar(), GAMMA)
    parcels = pair_at(-delta, 0.0)
    parcels[0]["omega"] = (0, 0, W0)
    parcels[1]["omega"] = (0, 0, -W0)

    inertia = 0.1 * MASS * D**2
    torque = MU_R * 6 * math.pi * GAMMA * Rs * Rs
    rate = 2 * torque / inertia
    t_stop = 2 * W0 / rate

    rows = run_driver(case, dict(muR=MU_R, restitution=0.5,
                                 endTime=1.5 * t_stop), parcels)
    t = rows[0]["t"]
    w = rows[0]["w"][:, 2] - rows[1]["w"][:, 2]

    # The slope over the middle of the deceleration, against 2T/I
    mid = (t > 0.2 * t_stop) & (t < 0.8 * t_stop)
    slope = np.polyfit(t[mid], w[mid], 1)[0]
    # and the relative spin along the way, against the ODE's line
    line = 2 * W0 - rate * t[mid]
    err_line = np.abs(w[mid] - line).max() / (2 * W0)
    after = t > 1.05 * t_stop
    print(f"rolling: slope {slope:.6e} against {-rate:.6e}"
          f" ({slope / -rate - 1:+.2e}), largest departure from the line"
          f" {err_line:.2e} of 2 w0, stop at {t_stop:.3e} s,"
          f" |w| after it <= {np.abs(w[after]).max():.2e} rad/s")
    assert slope == pytest.approx(-rate, rel=0.01)
    assert err_line < 0.01
    assert np.abs(w[after]).max() < 1e-3 * 2 * W0
    # Pure rolling: the pair keeps its overlap and no sliding starts
    sep = np.linalg.norm(rows[1]["x"] - rows[0]["x"], axis=1)
    assert np.abs((D - sep) / delta - 1).max() < 0.05
