# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The barotropic gas of ultrasonicDPMFoam (gasModel barotropic), gas only.

Expected values are computed here, not taken from a run:
- a closed, still column with a pressure pulse: the pulse travels at the
  equation of state's own speed, sqrt(n R T) (adiabatic n = gamma, 419 m/s;
  isothermal n = 1, 354 m/s), and the gas mass stays what it was;
- the vibrating wall at 20 kHz against rhoPimpleFoam (an ideal gas with its
  energy equation) on the same mesh, wall motion, step and outlet, with
  walls that pass no heat (so both gases lose sound to the walls' viscous
  layers only): the pressure and the near-wall velocity at f agree in
  amplitude and phase, along the column too;
- 1-D acoustics of the same column: a source spread over the vibrating
  height above a rigid bottom sends out |sin(k Hv)/(k Hv)| of the swept
  rate, damped by the walls' viscous layers on the way up (Kirchhoff);
- the incompressible gas on the moving mesh passes the swept volume rate
  through the outlet, once (the moving cells' continuity takes the flux
  relative to the mesh).
"""
import math
import re

import numpy as np
import pytest

import gas_cases as cg
from fbald.parameters import read_parameters
from fbald.post import acoustics, readers

pytestmark = pytest.mark.foam

F = 20e3
SETUP = cg.Setup(F, periods=6, analysed=3, ramp=2, outlet="waveTransmissive",
                 wall_heat="adiabatic")


def log_table(case):
    """(time, gas mass, net outflow, step imbalance) of each step of the log."""
    rows, t = [], None
    for line in (case / "log.ultrasonicDPMFoam").read_text().splitlines():
        if line.startswith("Time = "):
            t = float(line.split("=")[1])
        m = re.match(r"Gas mass = (\S+) kg, outflow = (\S+) kg/s, step imbalance = (\S+)$", line)
        if m:
            rows.append((t, *map(float, m.groups())))
    return np.array(rows)


# ------------------------------------------------------------ closed column

@pytest.fixture(scope="module", params=[1.4, 1.0], ids=["adiabatic", "isothermal"])
def pulse(request, tmp_path_factory):
    pulse = cg.Pulse(polytropic_index=request.param)
    case = cg.closed_column(tmp_path_factory.mktemp("pulse") / "case", pulse)
    cg.run(case)
    return case, pulse


def peak_time(t, y):
    """Time of the largest value, refined by a parabola through 5 samples."""
    i = int(np.argmax(y))
    a, b, _ = np.polyfit(t[i - 2:i + 3], y[i - 2:i + 3], 2)
    return -b / (2 * a)


def test_pulse_travels_at_the_equation_of_states_speed(pulse):
    """Arrival of the up-going half of the pulse at two axis probes 7 mm
    apart: speed within 2 % of sqrt(n R T). The two laws differ by 18 %,
    so a solver that used the other index fails."""
    case, pl = pulse
    p = read_parameters(case)
    c = math.sqrt(pl.polytropic_index * p["RGas"] * p["TGas"])
    tab = readers.read_dat(case, "pulseProbes", "p").to_numpy()
    t = tab[:, 0]
    arrivals = [peak_time(t, tab[:, 1 + k]) for k in range(2)]
    speed = (pl.probes[1] - pl.probes[0]) / (arrivals[1] - arrivals[0])
    print(f"n = {pl.polytropic_index}: pulse speed {speed:.1f} m/s, sqrt(n R T) {c:.1f} m/s "
          f"({speed / c - 1:+.2%})")
    assert speed == pytest.approx(c, rel=0.02)
    # the pulse arrived: its peak is well inside the run, not at its end
    assert arrivals[1] < 0.9 * t[-1]


def test_closed_column_keeps_its_gas_mass(pulse):
    """Walls all round: the gas mass at every step is the first step's to
    1e-8, and each step's balance closes to round-off."""
    case, _ = pulse
    tab = log_table(case)
    assert len(tab) == round(read_parameters(case)["endTime"] / read_parameters(case)["deltaT"])
    drift = np.max(np.abs(tab[:, 1] / tab[0, 1] - 1))
    print(f"mass drift {drift:.2e}, largest step imbalance {np.max(np.abs(tab[:, 3])):.2e}")
    assert drift < 1e-8
    assert np.max(np.abs(tab[:, 2])) * read_parameters(case)["deltaT"] < 1e-12 * tab[0, 1]
    assert np.max(np.abs(tab[:, 3])) < 1e-10


# ------------------------------------------------------------ vibrating wall

@pytest.fixture(scope="module")
def vibrating(tmp_path_factory):
    root = tmp_path_factory.mktemp("barotropic")
    cases = {}
    for model in ("barotropic", "compressible"):
        cases[model] = cg.build(root / model, model, SETUP)
        cg.run(cases[model])
    return cases


def test_pressure_and_wall_velocity_match_rhoPimpleFoam(vibrating):
    """At f: the inlet-outlet pressure difference, the pressure and the
    wall-normal gas velocity at the near-wall probes, complex relative
    difference (amplitude and phase) under 5 %. At 20 kHz: the reference's
    vibrating wall takes a zero pressure gradient, which drops the wall's
    rho a_wall, 0.25 Pa at 20 kHz but 4 times that at 40 kHz, where the two
    gases part by 8-11 % next to the wall."""
    sig = {m: acoustics.signals(c) for m, c in vibrating.items()}
    e = acoustics.compare(sig["barotropic"], sig["compressible"], F, SETUP.start)
    print({k: round(v, 4) for k, v in e.items()})
    a = acoustics.amplitudes(sig["barotropic"], F, SETUP.start)
    b = acoustics.amplitudes(sig["compressible"], F, SETUP.start)
    assert acoustics.relative_error(a["dp"], b["dp"]) < 0.05
    assert acoustics.relative_error(a["p_wall"], b["p_wall"]) < 0.05
    assert e["ux_wall_error"] < 0.05


def test_pressure_along_the_column_matches_rhoPimpleFoam(vibrating):
    """The complex pressure amplitude at f at the axis probes above the
    vibrating section (z = 0.3-0.9 Lz), each within 5 % of rhoPimpleFoam's
    there (the barotropic pressure is kinematic: times rho0)."""
    amp = {}
    for model, case in vibrating.items():
        p = read_parameters(case)
        scale = 1.0 if model == "compressible" else p["pGas"] / (p["RGas"] * p["TGas"])
        loc = readers.probe_locations(case, "axisProbes", "p")
        z, a = acoustics.axis_amplitudes(loc[:, 2], readers.read_dat(case, "axisProbes", "p")
                                         .to_numpy(), F, SETUP.start, 1.25 * p["vibratingHeight"])
        amp[model] = (z, scale * a)
    z, ours = amp["barotropic"]
    assert np.array_equal(z, amp["compressible"][0]) and len(z) >= 6
    err = np.abs(ours - amp["compressible"][1]) / np.abs(amp["compressible"][1])
    print("z (mm)", np.round(z * 1e3, 1), "error", np.round(err, 4))
    assert np.max(err) < 0.05


def test_sound_leaves_as_1d_acoustics_says(vibrating):
    """The axis pressure fitted by an up-going and a reflected plane wave:
    speed between Kirchhoff's viscous-layer speed and sqrt(gamma R T), the
    outlet reflecting under 20 %; the outflow at f against 1-D acoustics
    (the source over Hv above a rigid bottom, viscous damping on the way
    up) within 10 %: the 0.2 mm cells do not resolve the 0.1 mm Stokes
    layer, so the walls' damping is known to its order (it takes 9 % of the
    wave over the column here)."""
    case = vibrating["barotropic"]
    p = read_parameters(case)
    c = math.sqrt(p["gammaGas"] * p["RGas"] * p["TGas"])
    omega = 2 * math.pi * F
    rho = p["pGas"] / (p["RGas"] * p["TGas"])
    nu = p["muGas"] / rho
    alpha = math.sqrt(omega * nu / 2) / (p["Lx"] * c)
    w = acoustics.axis_waves(case, F, SETUP.start)
    print(f"c {w.speed:.1f} m/s (sqrt(gamma R T) {c:.1f}), damping {w.attenuation:.3g} 1/m "
          f"(viscous Kirchhoff {alpha:.3g}), reflection {w.reflection:.3f}")
    assert 0.99 * c / (1 + alpha * c / omega) < w.speed < 1.01 * c
    assert w.reflection < 0.2
    tab = log_table(case)
    win = tab[:, 0] > SETUP.start
    out = abs(acoustics.harmonic(tab[win, 0], tab[win, 2], F))
    swept = rho * p["vibratingHeight"] * p["Ly"] * omega * p["amplitude"]
    kh = omega / c * p["vibratingHeight"]
    theory = abs(math.sin(kh) / kh) * math.exp(-alpha * (p["Lz"] - p["vibratingHeight"] / 2))
    print(f"outflow {out / swept:.3f} of the swept rate; 1-D acoustics {theory:.3f}")
    assert out / swept == pytest.approx(theory, rel=0.10)
    # mass: each step's balance closes to round-off while the wall moves
    assert np.max(np.abs(tab[:, 3])) < 1e-10


@pytest.fixture(scope="module")
def incompressible(tmp_path_factory):
    case = cg.build(tmp_path_factory.mktemp("incompressible") / "case", "incompressible",
                    cg.Setup(F, periods=4, analysed=2, ramp=1))
    cg.add_flux_monitors(case)
    cg.run(case)
    return case


def test_incompressible_outflow_is_the_swept_rate_once(incompressible):
    """outlet + inlet volume flux = the rate the wall sweeps, A_wall (s(t) -
    s(t - dt))/dt, to 1 % of its amplitude (twice it if the moving cells'
    volume change were counted with the absolute flux)."""
    case = incompressible
    p = read_parameters(case)
    out = readers.read_dat(case, "outletFlux", "surfaceFieldValue.dat").to_numpy()
    inl = readers.read_dat(case, "inletFlux", "surfaceFieldValue.dat").to_numpy()
    t, dt = out[:, 0], p["deltaT"]
    ramp = p["rampCycles"] / F

    def s(tt):
        env = np.where(tt < ramp, np.sin(0.5 * np.pi * np.clip(tt, 0, None) / ramp) ** 2, 1.0)
        return p["amplitude"] * env * np.sin(2 * np.pi * F * tt)
    area = p["vibratingHeight"] * p["Ly"]
    swept = area * (s(t) - s(t - dt)) / dt
    scale = area * 2 * np.pi * F * p["amplitude"]
    err = np.max(np.abs(out[:, 1] + inl[:, 1] - swept)) / scale
    print(f"max |outflow - swept| = {err:.2e} of the swept amplitude")
    assert err < 0.01
