# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The report's ALD numbers (fbald.post.coating, fbald.report's ALD section).

On synthetic data whose answer is known by hand: percentiles and the
coefficient of variation of a coverage distribution; the pulse time to 99 %
from an exact exponential (crossed in the data, or extrapolated by the
fitted first-order law); the utilization per pulse from a log of known
balance, restarted half-way; the spherical cap a contact hides; the
breakthrough of a known outlet partial pressure under a pumping flow.

On a tiny coated run (marked foam): the section appears, its utilization is
taken up over fed of the log's own last balance line, each pulse's that of
the lines at its ends, the breakthrough is the flux-weighted partial
pressure of the written outlet field, and the coverage statistics are
those the solver logs for the same times.
"""
from __future__ import annotations

import math
import re
import shutil

import numpy as np
import pytest

from fbald.post import coating
from fbald.post.coating import Schedule

SCHED = Schedule(pressure=10.0, start=1e-3, duration=2e-3, purge=1e-3, pulses=2, scale=0.25,
                 site_density=5.7e18, cap_radius=0.0)


# ------------------------------------------------------------ statistics

def test_percentiles_and_cv_of_known_distributions():
    """0, 0.01, ..., 1: 5th percentile 0.05, median 0.5, mean 0.5; two
    equal halves at 0.2 and 0.6: mean 0.4, standard deviation 0.2, CV 0.5."""
    s = coating.coverage_stats(np.linspace(0, 1, 101))
    assert s["p5"] == pytest.approx(0.05, abs=1e-12)
    assert s["p50"] == pytest.approx(0.5, abs=1e-12) and s["mean"] == pytest.approx(0.5)
    assert s["p95"] == pytest.approx(0.95, abs=1e-12)
    s = coating.coverage_stats(np.r_[np.full(50, 0.2), np.full(50, 0.6)])
    assert s["mean"] == pytest.approx(0.4) and s["cv"] == pytest.approx(0.5, rel=1e-12)
    assert s["min"] == 0.2 and s["max"] == 0.6
    # a uniform coverage has no spread
    assert coating.coverage_stats(np.full(7, 0.3))["cv"] == pytest.approx(0, abs=1e-15)


def test_pulse_on_time_skips_the_purges():
    """Pulses of 2 ms from 1 ms with 1 ms purges: on in [1, 3) and [4, 6) ms."""
    t = np.array([0.5, 1.5, 2.999, 3.5, 4.5, 7.0]) * 1e-3
    assert SCHED.inlet_on(t).tolist() == [False, True, True, False, True, False]
    assert SCHED.exposure(t) == pytest.approx(np.array([0, 0.5, 1.999, 2, 2.5, 4]) * 1e-3)
    assert SCHED.windows(8e-3) == [(1e-3, 4e-3), (4e-3, 8e-3)]


@pytest.mark.parametrize("end_tau", [2.0, 8.0])
def test_time_to_99_percent_of_an_exponential(end_tau):
    """theta = 1 - exp(-t/tau) sampled to 2 tau (never 0.99): the fitted law
    gives tau ln 100 to 1e-9, marked extrapolated; sampled to 8 tau, the
    crossing between samples is within the linear interpolation's error
    (h^2/8 of theta'' over theta' there, h the spacing), not extrapolated."""
    tau = 3.7e-3
    t = np.linspace(0, end_tau * tau, 81)
    t99, extrapolated, fitted = coating.time_to_level(t, 1 - np.exp(-t / tau))
    exact = tau * math.log(100)
    if end_tau < math.log(100):
        assert extrapolated and fitted == pytest.approx(tau, rel=1e-12)
        assert t99 == pytest.approx(exact, rel=1e-9)
    else:
        h = t[1] - t[0]
        assert not extrapolated
        assert abs(t99 - exact) <= h**2 / (8 * tau) * (1 + 1e-9)
        assert abs(t99 - exact) > 0          # interpolated, not recomputed from the law
    # nothing covered: nothing to fit
    assert coating.time_to_level(t, np.zeros_like(t))[0] is None


def test_contact_caps_are_spherical_caps():
    """A cap of base radius a on a sphere of radius R has area 2 pi R h, h =
    R - sqrt(R^2 - a^2); caps of a = R are hemispheres: two hide all."""
    d = np.full(4, 40e-6)
    R, a = 20e-6, 1.27e-6
    h = R - math.sqrt(R**2 - a**2)
    f = coating.exposed_fraction(np.array([0, 1, 3, 10]), d, a)
    assert f == pytest.approx(1 - np.array([0, 1, 3, 10]) * 2 * math.pi * R * h / (4 * math.pi * R**2),
                              rel=1e-12)
    assert coating.exposed_fraction(np.array([1, 2, 3]), d[:3], R).tolist() == [0.5, 0.0, 0.0]
    # surface-weighted: a big particle half hidden, a small one free
    assert coating.hidden_fraction(np.array([1, 0]), np.array([2.0, 1.0]), 1.0) == \
        pytest.approx(0.5 * 4 / 5)
    assert coating.hidden_fraction(np.array([5]), d[:1], 0.0) == 0.0


# ------------------------------------------------------------ the log's balance

def _log(rows, header=True) -> str:
    """A solver log holding the coating's header and balance lines."""
    out = ["Create time", ""]
    if header:
        out += ["    sticking probability 0.01, site density 5.7e+18 1/m2 times 0.25, "
                "contact cap radius 1.27e-06 m",
                "    inlet 10 Pa from 0.001 s for 0.002 s, purge 0.001 s, 2 pulse(s)"]
    for t, fed, left, taken, held in rows:
        out += [f"Time = {t:.10g}", "", f"Precursor fed = {fed:.17g} kg, left = {left:.17g} kg, "
                f"taken up = {taken:.17g} kg, in gas = {held:.17g} kg, at start = 0 kg, "
                "balance error = 0, step imbalance = 0",
                "Coverage mean = 0.1, min = 0.05, max = 0.2 over 10 parcels"]
    return "\n".join(out) + "\n"


def synthetic_balance():
    """Per step of 0.1 ms to 7 ms (a step takes the inlet of its end, as
    the solver's Euler step does): fed at 1 kg/s in pulse 1 and 0.5 kg/s in
    pulse 2, taken up at 0.3 kg/s over [1, 4) ms and 0.05 kg/s over [4, 7)
    ms, none left, the rest held. Pulse 1: fed 2e-3, taken 0.9e-3; pulse 2:
    fed 1e-3, taken 0.15e-3."""
    t = np.round(np.arange(1, 71) * 1e-4, 12)
    dt = 1e-4
    on1, on2 = (t >= 1e-3) & (t < 3e-3), (t >= 4e-3) & (t < 6e-3)
    fed = np.cumsum((1.0 * on1 + 0.5 * on2) * dt)
    taken = np.cumsum((0.3 * ((t >= 1e-3) & (t < 4e-3)) + 0.05 * ((t >= 4e-3) & (t < 7e-3))) * dt)
    assert np.array_equal(on1 | on2, SCHED.inlet_on(t))
    return [(a, f, 0.0, k, f - k) for a, f, k in zip(t, fed, taken)]


def test_utilization_per_pulse_from_a_known_balance():
    rows = synthetic_balance()
    text = _log(rows)
    sched = coating.read_schedule(text)
    assert (sched.start, sched.duration, sched.purge, sched.pulses, sched.scale) == \
        (1e-3, 2e-3, 1e-3, 2, 0.25)
    assert sched.cap_radius == 1.27e-6
    bal = coating.balance_table(text)
    u = coating.pulse_utilization(bal, sched)
    assert u["fed"].tolist() == pytest.approx([2e-3, 1e-3], rel=1e-9)
    assert u["taken"].tolist() == pytest.approx([0.9e-3, 0.15e-3], rel=1e-9)
    assert u["utilization"].tolist() == pytest.approx([0.45, 0.15], rel=1e-9)
    assert u["complete"].tolist() == [True, True]
    v = coating.summary(None, u, bal, sched)
    assert v["ald_utilization"] == pytest.approx(1.05e-3 / 3e-3, rel=1e-9)
    # a run that ends inside the second pulse (at 5 ms): that pulse is partial
    cut = coating.pulse_utilization(coating.balance_table(_log(rows[:50])), sched)
    assert cut["complete"].tolist() == [True, False]
    # its steps ending at 4.0, 4.1, ..., 5.0 ms, 11 of 0.05e-3
    assert cut["fed"].iloc[1] == pytest.approx(0.55e-3, rel=1e-9)


def test_a_resumed_log_carries_its_totals_on():
    """The run stopped at 5.3 ms having written 5 ms and resumed there: the
    second start counts from zero again and redoes 5.1-5.3 ms; the joined
    table is the uninterrupted one."""
    rows = synthetic_balance()
    t = np.array([r[0] for r in rows])
    first = [r for r in rows if r[0] <= 5.3e-3 + 1e-12]
    at = rows[int(np.flatnonzero(np.isclose(t, 5e-3))[0])]
    second = [(r[0], r[1] - at[1], r[2] - at[2], r[3] - at[3], r[4])
              for r in rows if r[0] > 5e-3 + 1e-12]
    joined = coating.balance_table(_log(first) + _log(second, header=False))
    whole = coating.balance_table(_log(rows))
    assert len(joined) == len(whole) == len(rows)
    assert joined.to_numpy() == pytest.approx(whole.to_numpy(), rel=1e-12, abs=1e-18)
    # the header of the first start still gives the schedule
    assert coating.read_schedule(_log(first) + _log(second, header=False)).pulses == 2


def test_breakthrough_averages_a_vibration_period():
    """An outlet pressure of 3 Pa swinging by 2 Pa at 20 kHz, 10 steps a
    period: one period's window gives 3 Pa at every point (0.3 of the
    inlet's 10 Pa), stamped at the windows' middles; one step's, the
    samples themselves."""
    import pandas as pd
    f, n = 20e3, 10
    t = np.arange(1, 201) / (f * n)
    p = 3.0 + 2.0 * np.sin(2 * np.pi * f * t + 0.3)
    bal = pd.DataFrame({"time": t, "fed": 0.0, "left": 0.0, "taken": 0.0, "held": 0.0,
                        "p_out": p})
    b = coating.breakthrough(bal, SCHED, window=1 / f)
    assert len(b) == len(t) - n + 1
    assert b["p_out"].to_numpy() == pytest.approx(3.0, rel=1e-12)
    assert b["breakthrough"].to_numpy() == pytest.approx(0.3, rel=1e-12)
    assert b["time"].iloc[0] == pytest.approx(0.5 * (t[0] + t[n - 1]))
    step = coating.breakthrough(bal, SCHED)
    assert step["p_out"].to_numpy() == pytest.approx(p) and step["time"].tolist() == t.tolist()
    # without the monitor: no curve
    assert coating.breakthrough(bal.drop(columns="p_out"), SCHED).empty


# ------------------------------------------------------------ the verdict

def _ald_case(name, seed, amplitude, utilization, t99):
    from fbald.post.case import CaseAnalysis
    a = CaseAnalysis(name, {"packingSeed": seed, "amplitude": amplitude, "frequency": 20e3})
    a.values = {**SCHED.as_values(), "ald_utilization": utilization, "ald_t99_p5_physical": t99,
                "ald_t99_extrapolated": False}
    return a


def test_verdict_ratios_and_their_seed_uncertainty():
    """Two seeds a side: utilization 0.20, 0.22 (base) and 0.30, 0.32;
    pulses 10, 12 s and 5, 5.5 s. Ratios of the seed means, 0.31/0.21 and
    11/5.25, each with the seeds' standard errors (0.01 and 0.01; 1 and
    0.25) combined in quadrature; one seed a side: no uncertainty."""
    from fbald.report import ald_verdicts
    cases = [_ald_case("base", 1, 0, 0.20, 10.0), _ald_case("base_seed2", 2, 0, 0.22, 12.0),
             _ald_case("vib", 1, 20e-6, 0.30, 5.0), _ald_case("vib_seed2", 2, 20e-6, 0.32, 5.5)]
    (line,) = ald_verdicts(cases)
    ru, rt = 0.31 / 0.21, 11 / 5.25
    su = ru * math.hypot(0.01 / 0.31, 0.01 / 0.21)
    st = rt * math.hypot(1 / 11, 0.25 / 5.25)
    assert line.startswith("vib against base:")
    assert f"{ru:.3g} ± {su:.2g}" in line and f"{rt:.3g} ± {st:.2g}" in line
    assert "seeds' standard error" in line and "supports the paper's claim" in line
    (one,) = ald_verdicts([cases[0], cases[2]])
    assert "one seed: no uncertainty" in one and "±" not in one
    # a vibrating case that uses less and needs longer contradicts it
    (worse,) = ald_verdicts([cases[0], _ald_case("vib", 1, 20e-6, 0.1, 20.0)])
    assert "contradicts" in worse and "different times" not in worse
    # runs of different lengths: said
    short = _ald_case("vib", 1, 20e-6, 0.30, 5.0)
    cases[0].values["ald_span"], short.values["ald_span"] = [0, 2e-3], [1e-3, 1.25e-3]
    (line,) = ald_verdicts([cases[0], short])
    assert "the runs end at different times (vib 0.00125 s, base 0.002 s)" in line


# ------------------------------------------------------------ a tiny run

FLOAT = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
# k of OpenFOAM v1912's etc/controlDict and its built-in N_A: the solver's kg per Pa m3
K_B, N_A = 1.38065e-23, 6.0221417930e23
# The small bed of tests/test_coating.py: 120 particles in a 2 mm column,
# two 0.5 ms pulses with purges, the sites halved (c = 0.5); written every 0.2 ms
TINY = dict(Lz=2e-3, vibratingHeight=1e-3, nzVibrating=5, nzAbove=5, nParticles=120,
            packingGap=0.02, frequency=20e3, deltaT=5e-6, endTime=1.2e-3, writeInterval=2e-4,
            coating="chemisorption", precursorPressure=10, pulseStart=1e-4, pulseDuration=5e-4,
            purgeDuration=5e-4, pulses=2, stickingProbability=0.01, siteDensityScale=0.5)


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    """The tiny coated bed still (base) and with its wall vibrating at
    20 kHz, 20 um, each run by fbald run."""
    from fbald import run as fbald_run
    from fbald.foam import ROOT
    from fbald.parameters import set_parameters
    root = tmp_path_factory.mktemp("ald")
    cases = {}
    for name, extra in (("base", dict(amplitude=0)),
                        ("f20kHz_A20um", dict(amplitude=20e-6,
                                              meshMotion="dynamicMotionSolverFvMesh"))):
        case = root / name
        shutil.copytree(ROOT / "templates" / "fluidizedBed", case,
                        ignore=shutil.ignore_patterns("Allrun", "Allclean"))
        set_parameters(case, **TINY, **extra)
        fbald_run.run_case(case, progress=False)
        cases[name] = case
    return cases


def _balance_lines(log):
    """{time: (fed, taken)} of every balance line of a log, read here."""
    out, t = {}, None
    for line in log.read_text().splitlines():
        if line.startswith("Time = "):
            t = float(line.split("=")[1])
        m = re.match(rf"Precursor fed = ({FLOAT}) kg, left = {FLOAT} kg, taken up = ({FLOAT})", line)
        if m:
            out[t] = (float(m.group(1)), float(m.group(2)))
    return out


@pytest.mark.foam
def test_report_ald_section_of_a_tiny_run(tiny, tmp_path):
    from foamlib import FoamFieldFile, FoamFile

    from fbald import results
    from fbald.post import readers
    from fbald.post.case import analyse
    from fbald.report import ALD_HEAD, _fmt, ald_table, ald_verdicts, write_report

    base = tiny["base"]
    a = analyse(base)
    lines = _balance_lines(base / "log.ultrasonicDPMFoam")
    fed, taken = lines[max(lines)]
    assert abs(a.values["ald_utilization"] - taken / fed) < 1e-9 and taken > 0
    # per pulse: from the line of the step before its start (the step ending
    # at the start has the inlet on) to that before the next one's, or the last
    key = lambda t: min(lines, key=lambda s: abs(s - t))  # noqa: E731
    dt = TINY["deltaT"]
    spans = [(1e-4 - dt, 1.1e-3 - dt), (1.1e-3 - dt, 1.2e-3)]
    assert len(a.values["ald_pulse_utilization"]) == 2
    for (s, e), u in zip(spans, a.values["ald_pulse_utilization"]):
        f0, k0 = lines[key(s)]
        f1, k1 = lines[key(e)]
        assert abs(u - (k1 - k0) / (f1 - f0)) < 1e-9

    # the coverage statistics are those the solver logs at the same times
    logged = {}
    t = None
    for line in (base / "log.ultrasonicDPMFoam").read_text().splitlines():
        if line.startswith("Time = "):
            t = float(line.split("=")[1])
        m = re.match(rf"Coverage mean = ({FLOAT}), min = ({FLOAT})", line)
        if m:
            logged[t] = (float(m.group(1)), float(m.group(2)))
    for row in a.coverage.itertuples():
        mean, lo = logged[key(row.time)]
        assert row.mean == pytest.approx(mean, rel=1e-8) and row.min == pytest.approx(lo, rel=1e-8)
    assert a.coverage["p5"].iloc[-1] > 0.1

    # breakthrough: the monitor is the written outlet field's area average;
    # and in the still gas its flux-weighted value (what left, from the log's
    # totals, over the written alpha phi at R T/M) is within 1e-3 of it
    from fbald.post.coating import case_breakthrough
    b = case_breakthrough(a)
    bnd = dict(FoamFile(base / "constant" / "polyMesh" / "boundary")[None])["outlet"]
    owner = readers.read_list(base / "constant" / "polyMesh" / "owner").astype(int)
    cells = owner[bnd["startFace"]:bnd["startFace"] + bnd["nFaces"]]
    n = owner.max() + 1
    steps = a.precursor["time"].to_numpy()
    left = a.precursor["left"].to_numpy()
    to_kg = 0.07209 / (K_B * N_A * 423.0)
    for time in ("0.0004", "0.0008", "0.0012"):
        p = readers.read_cell_field(base, time, "pPrecursor", n)[cells]
        alpha = readers.read_cell_field(base, time, "alpha.gas", n)[cells]
        phi = np.asarray(FoamFieldFile(base / time / "phi.gas").boundary_field["outlet"]["value"],
                         dtype=float)
        i = int(np.argmin(np.abs(b["time"] - float(time))))
        assert b["time"].iloc[i] == pytest.approx(float(time))
        assert b["p_out"].iloc[i] == pytest.approx(p.mean(), rel=1e-9)
        assert 0 < b["breakthrough"].iloc[i] < 1
        j = int(np.argmin(np.abs(steps - float(time))))
        flux_weighted = (left[j] - left[j - 1]) / (to_kg * (alpha * phi).sum() * dt)
        print(f"t {time}: outlet {p.mean():.6g} Pa, flux-weighted {flux_weighted:.6g} Pa")
        assert flux_weighted == pytest.approx(p.mean(), rel=1e-3)

    # the report's section, and the same from the saved copies
    md = write_report([base, tiny["f20kHz_A20um"]], tmp_path / "report", progress=lambda s: None)
    text = md.read_text()
    assert "## ALD: precursor and coverage" in text
    section = text.split("## ALD: precursor and coverage", 1)[1].split("\n## ", 1)[0]
    row = next(r for r in section.splitlines() if r.startswith("| base |"))
    cells_ = [c.strip() for c in row.strip("|").split("|")]
    assert cells_[ALD_HEAD.index("utilization (run)")] == _fmt(taken / fed)
    assert "Verdict: f20kHz_A20um against base" in section and "one seed: no uncertainty" in section
    for png in ("ald_breakthrough.png", "ald_coverage.png"):
        assert (tmp_path / "report" / png).stat().st_size > 10_000
    fresh = [analyse(c) for c in tiny.values()]
    saved = [results.save_case(f, c, tmp_path / "saved" / c.name) for f, c in zip(fresh, tiny.values())]
    assert (saved[0] / "coverage.csv").is_file() and not list(saved[0].rglob("coverage"))
    loaded = [results.load(s) for s in saved]
    assert ald_table(loaded) == ald_table(fresh) and ald_verdicts(loaded) == ald_verdicts(fresh)
    assert all(row in section for row in ald_verdicts(loaded))
    assert case_breakthrough(loaded[1])["breakthrough"].to_numpy() == \
        pytest.approx(case_breakthrough(fresh[1])["breakthrough"].to_numpy(), rel=1e-6)


def test_no_section_without_the_coating():
    from fbald.post.case import CaseAnalysis
    from fbald.report import ald_blocks
    assert ald_blocks([CaseAnalysis("base", {"amplitude": 0})], None) == []
