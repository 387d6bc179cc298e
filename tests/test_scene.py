# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""fbald scene against values worked out by hand for the paper's parameters.

Each expected value is computed here from its own formula (or is a rounded
value derived from the paper's parameters, with the tolerance its rounding
allows), not from fbald.scene.
"""
import math

import pytest

from fbald import scene
from fbald.casegen import LIBRARY, case_parameters, load_library
from fbald.cli import main


@pytest.fixture(scope="module")
def paper():
    lib = load_library(LIBRARY)
    return case_parameters(lib, LIBRARY, "f20kHz_A20um", "paper")


def test_paper_parameters(paper):
    assert paper["nParticles"] == 43000
    assert paper["vibrationStart"] == 0.5 and paper["endTime"] == 0.7
    assert paper["deltaT"] == pytest.approx(5e-6, rel=1e-12)
    assert paper["amplitude"] == 20e-6 and paper["frequency"] == 20e3


def test_numbers_by_hand(paper):
    n, x = scene.numbers(paper)
    # the paper fidelity's bed at 800 Pa absolute (library.toml)
    assert paper["pGas"] == 800
    rho_g = 800 / (296.8 * 423)                        # 6.37e-3 kg/m3
    nu_g = 2.3e-5 / rho_g                              # 3.61e-3 m2/s
    assert x["rho_g"] == pytest.approx(6.37e-3, rel=2e-3)
    # Rayleigh step: pi R sqrt(rho/G)/(0.1631 nu + 0.8766), G = E/(2(1+nu))
    G = 1e5 / 2.6
    t_r = math.pi * 20e-6 * math.sqrt(276 / G) / (0.1631 * 0.3 + 0.8766)
    assert x["t_r"] == pytest.approx(t_r, rel=1e-12)
    assert x["t_r"] == pytest.approx(5.75e-6, rel=2e-3)
    # DEM sub-step: 5e-6 s split into ceil(5e-6/(0.2 t_r)) = 5 sub-cycles
    assert x["n_sub"] == 5
    assert n["dtDEM/t_R"].value == pytest.approx(1e-6 / t_r, rel=1e-12)
    # Knudsen: lambda = mu/p sqrt(pi R T/2) ~ 12.8 um; Kn ~ 0.32
    lam = 2.3e-5 / 800 * math.sqrt(math.pi * 296.8 * 423 / 2)
    assert n["Kn"].value == pytest.approx(lam / 40e-6, rel=1e-12)
    assert n["Kn"].value == pytest.approx(0.32, rel=0.05)
    kn = lam / 40e-6
    assert n["Cc"].value == pytest.approx(1 + kn * (2.514 + 0.8 * math.exp(-0.55 / kn)), rel=1e-12)
    assert n["Cc"].value == pytest.approx(1.85, rel=0.03)
    # Reynolds numbers (~4.4e-4 and ~0.033 at 800 Pa)
    assert n["Re_p"].value == pytest.approx(0.04 * 40e-6 / nu_g, rel=1e-12)
    assert n["Re_p"].value == pytest.approx(4.4e-4, rel=0.02)
    assert n["Re_bed"].value == pytest.approx(0.033, rel=0.05)
    # Stokes number tau_p U / d, tau_p = 276 (40e-6)^2/(18 * 2.3e-5) = 1.067e-3 s
    assert n["St"].value == pytest.approx(1.0667e-3 * 0.04 / 40e-6, rel=1e-3)
    # Cohesion: 3 pi gamma R* over the weight, ~41.6 (notes)
    m = 276 * math.pi / 6 * (40e-6) ** 3
    assert n["Bo_c"].value == pytest.approx(3 * math.pi * 4e-5 * 10e-6 / (m * 9.81), rel=1e-12)
    assert n["Bo_c"].value == pytest.approx(41.6, rel=0.005)
    # Wall Mach: 2 pi f A / sqrt(1.4 R T) ~ 2.51/419 ~ 0.006
    assert n["Ma_wall"].value == pytest.approx(2 * math.pi * 20e3 * 20e-6 / 419.2, rel=1e-3)
    assert n["Ma_wall"].value == pytest.approx(0.006, rel=0.01)
    # Stokes layer 0.24 mm against the 0.2 mm wall cell
    delta = math.sqrt(2 * nu_g / (2 * math.pi * 20e3))
    assert delta == pytest.approx(0.24e-3, rel=0.03)
    assert n["delta/dx"].value == pytest.approx(delta / 0.2e-3, rel=1e-12)
    assert n["N_period"].value == pytest.approx(10, rel=1e-12)
    assert n["dx/d"].value == pytest.approx(5, rel=1e-12)
    assert n["A/dx"].value == pytest.approx(0.1, rel=1e-12)


def test_choices(paper):
    c = {ch.topic: ch for ch in scene.choices(paper)}
    assert c["turbulence"].choice == "laminar"
    assert c["compressibility"].choice == "incompressible"
    assert c["drag"].choice == "slip correction matters"
    assert c["near-wall mesh"].choice == "under-resolved"   # 0.24 mm layer, 0.2 mm cells
    assert c["DEM step"].choice == "ok"
    assert scene.simulation_type(paper) == "laminar"
    fast = dict(paper, pGas=1e6, Uinlet=4.0)                # Re_bed = 4e3
    assert scene.simulation_type(fast) == "RAS"


def test_cli_prints_every_case(capsys):
    from fbald.foam import ROOT
    for case in sorted((ROOT / "cases").glob("*/system/caseParameters")):
        assert main(["scene", str(case.parent.parent)]) == 0
        out = capsys.readouterr().out
        for symbol in ("Re_p", "Kn", "Cc", "Bo_c", "Ma_wall", "delta/dx", "N_period",
                       "dtDEM/t_R", "dx/d", "turbulence", "compressibility", "drag"):
            assert symbol in out


def test_helmholtz_number_by_hand(paper):
    """k Lz = 2 pi f Lz / c with c = sqrt(1.4 R T) ~ 419 m/s (notes: wavelength
    ~21 mm at 20 kHz): about 2 pi x 20/21 = 6 for the paper's 20 mm column."""
    n, x = scene.numbers(paper)
    c = math.sqrt(1.4 * 296.8 * 423)
    assert c == pytest.approx(419, rel=2e-3)
    assert x["wavelength"] == pytest.approx(21e-3, rel=0.01)
    assert n["He"].value == pytest.approx(2 * math.pi * 20e3 * 20e-3 / c, rel=1e-12)
    assert n["He"].value == pytest.approx(6.0, rel=0.01)


def _row(f, outlet, u_err, dp):
    return dict(frequency_Hz=f, amplitude_m=20e-6, outlet=outlet, Lz_m=0.02,
                helmholtz_kLz=2 * math.pi * f * 0.02 / 419.3, ux_wall_error=u_err,
                ux_line_error=2 * u_err, dp_ratio=dp)


def test_gas_model_rule(paper):
    """Barotropic where the vibrating column is acoustically long: k Lz =
    2 pi f Lz / c = 2 pi 20e3 0.02 / 419.2 = 6.0 for the paper's case; at
    200 Hz (k Lz = 0.06) and without vibration, incompressible. The index:
    the thermal penetration depth sqrt(2 nu / (Pr omega)) at 800 Pa and
    20 kHz, nu = mu R T / p = 3.61e-3 m2/s, Pr = 0.72: 0.283 mm, against
    the 3 mm column, so adiabatic (gamma)."""
    assert 2 * math.pi * 20e3 * 0.02 / math.sqrt(1.4 * 296.8 * 423) == pytest.approx(6.0, rel=0.01)
    assert scene.gas_model(paper) == "barotropic"
    assert scene.gas_model(dict(paper, frequency=200.0)) == "incompressible"
    assert scene.gas_model(dict(paper, amplitude=0.0)) == "incompressible"
    nu = 2.3e-5 * 296.8 * 423 / 800
    depth = math.sqrt(2 * nu / (0.72 * 2 * math.pi * 20e3))
    assert scene.thermal_depth(paper) == pytest.approx(depth, rel=1e-9)
    assert depth == pytest.approx(0.283e-3, rel=0.01)
    c = {ch.topic: ch for ch in scene.choices(paper)}
    assert c["polytropic index"].choice == "gamma = 1.4 (adiabatic)"
    assert "0.28 mm" in c["polytropic index"].reason
    assert "polytropic index" not in {ch.topic for ch in scene.choices(dict(paper, amplitude=0.0))}


def test_acoustics_statement(paper):
    """Compact column: adequate from k Lz alone; otherwise the measured row
    nearest in frequency (waveTransmissive outlet) decides, 10 % limit."""
    he = lambda p: scene.numbers(p)[0]["He"].value        # noqa: E731
    lam = lambda p: scene.numbers(p)[1]["wavelength"]     # noqa: E731
    slow = dict(paper, frequency=200.0)                   # k Lz = 0.06
    c = scene.acoustics(slow, he(slow), lam(slow), table=[])
    assert c.choice == "incompressible adequate" and "compact" in c.reason
    c = scene.acoustics(paper, he(paper), lam(paper), table=[])
    assert c.choice == "suspect (unmeasured)"
    assert "k Lz = 6" in c.reason and "compressible_gas.py" in c.reason

    table = [_row(10e3, "waveTransmissive", 0.05, 3.7), _row(10e3, "fixedValue", 0.04, 16.0),
             _row(40e3, "waveTransmissive", 0.30, 2.0), _row(40e3, "fixedValue", 0.25, 1.5),
             _row(20e3, "other", 0.0, 1.0)]                # another outlet is not used
    near10 = dict(paper, frequency=12e3)
    c = scene.acoustics(near10, he(near10), lam(near10), table=table)
    assert c.choice == "incompressible: velocity"
    assert "measured at 10 kHz" in c.reason
    assert "adequate for the near-wall gas velocity (off by 5% in the first" in c.reason
    assert "not adequate for the pressure signal" in c.reason
    assert "3.7 x the compressible" in c.reason and "16 x with a fixed-pressure" in c.reason
    near40 = dict(paper, frequency=35e3)
    c = scene.acoustics(near40, he(near40), lam(near40), table=table)
    assert c.choice == "compressible needed" and "measured at 40 kHz" in c.reason
    good = [_row(20e3, "waveTransmissive", 0.02, 1.05)]
    c = scene.acoustics(paper, he(paper), lam(paper), table=good)
    assert c.choice == "incompressible adequate"


def test_report_has_the_acoustics_line(paper):
    text = scene.report(paper)
    assert "He " in text and "acoustics" in text
    base = dict(paper, amplitude=0)                        # no wall motion: no line
    assert "acoustics" not in scene.report(base)
