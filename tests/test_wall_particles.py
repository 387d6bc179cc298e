"""Vibrating wall and particles (tests/cases/wallParticleRebound): one
resting 40 um particle, no gas forces, is struck by the wall starting at t0
with its largest speed v_w = 2 pi f A (1 kHz: the wall speed changes by
< 0.5 % during the contact). ultrasonicDPMFoam gives the collision model the
wall's velocity (ultrasonicWallVelocity.H through the Uwall field).

References are computed here: the stock wallSpringSliderDashpot normal force
law, m x'' = kN d^b - etaN (x' - w'), kN = 4/3 sqrt(R) E*, etaN = alpha
sqrt(m kN) d^(1/4), integrated with scipy at a step far below the DEM's,
once against the moving wall and once against a static wall (restitution e).
"""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from fbald.foam import run_app
from wall_cases import parameters, prepare, read_points


def contact_ode(par, moving, u0=0.0):
    A, f, t0 = par["amplitude"], par["frequency"], par["t0"]
    R = par["d"] / 2
    E, nu = 1e5, 0.3                       # particle and wall (kinematicCloudProperties)
    Estar = 1 / (2 * (1 - nu**2) / E)
    m = 276 * np.pi * par["d"]**3 / 6
    kN = 4 / 3 * np.sqrt(R) * Estar
    w = 2 * np.pi * f

    def wall(t):
        if not moving:
            return 0.0, 0.0
        tau = max(t - t0, 0.0)
        return A * np.sin(w * tau), A * w * np.cos(w * tau)

    def rhs(t, y):
        x, u = y
        xw, uw = wall(t)
        d = R - (x - xw)
        if d <= 0:
            return [u, 0.0]
        etaN = par["alpha"] * np.sqrt(m * kN) * d**0.25
        return [u, (kN * d**1.5 - etaN * (u - uw)) / m]

    sol = solve_ivp(rhs, (t0, par["endTime"]), [R, u0], method="RK45",
                    max_step=2e-9, rtol=1e-10, atol=1e-16)
    return sol.y[1, -1]


@pytest.fixture(scope="module")
def rebound(tmp_path_factory):
    case = prepare(tmp_path_factory.mktemp("rebound") / "case", name="wallParticleRebound")
    log = run_app("ultrasonicDPMFoam", case)
    par = parameters(case)
    end = f"{par['endTime']:g}"
    U = read_points(case / end / "lagrangian" / "kinematicCloud" / "U")
    return par, U, log


def test_struck_particle_leaves_at_one_plus_e_wall_speed(rebound):
    par, U, _ = rebound
    assert U.shape == (1, 3)
    vw = 2 * np.pi * par["frequency"] * par["amplitude"]
    e = contact_ode(par, moving=False, u0=-vw) / vw    # static-wall restitution
    assert 0.3 < e < 0.95
    u_ref = contact_ode(par, moving=True)
    err_1pe = U[0, 0] / ((1 + e) * vw) - 1
    err_ode = U[0, 0] / u_ref - 1
    print(f"e = {e:.4f}, v_w = {vw:.5f} m/s, u_out = {U[0, 0]:.5f} m/s,"
          f" (1+e) v_w = {(1 + e) * vw:.5f} (err {err_1pe:+.3%}),"
          f" ODE {u_ref:.5f} (err {err_ode:+.3%})")
    assert abs(err_1pe) < 0.02
    assert abs(err_ode) < 0.02
    assert np.all(np.abs(U[0, 1:]) < 1e-6 * vw)
