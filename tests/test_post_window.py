# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The statistics window (fbald.post.window, fbald.post.case) on synthetic
series whose steady start is known: exponential relaxations of known time
constants under unit white noise (steady once the transient is below the
noise of a batch mean, a few time constants in; fbald.post.stationarity's
own tests bound that), a drift that never settles, and a sine of known
amplitude at f whose window mean and amplitude are known exactly."""
import math

import numpy as np
import pandas as pd
import pytest

from fbald.post import window as win
from fbald.post.case import CaseAnalysis, monitor_values, snapshot_values
from fbald.post.contacts import cn_distribution

T = 1.0


def relax(t, tau, amp=20.0, seed=0, t0=0.0):
    noise = np.random.default_rng(seed).normal(0.0, 1.0, len(t))
    return amp * np.exp(-np.maximum(t - t0, 0) / tau) + noise


def test_window_starts_where_the_slowest_quantity_is_steady():
    """Three quantities relaxing with tau = T/50, T/20, T/10: each steady
    from 2-8 of its own tau (the stationarity tests' bound), the window
    from the latest of them."""
    t = np.linspace(0, T, 2000)
    taus = {"dp": T / 50, "bed": T / 20, "cn": T / 10}
    w = win.statistics_window({q: (t, relax(t, tau, seed=k)) for k, (q, tau)
                               in enumerate(taus.items())}, -math.inf)
    assert w.steady and w.reason() == ""
    for q, tau in taus.items():
        assert 2 * tau < w.since[q] < 8 * tau, (q, w.since[q] / tau)
    assert w.start == max(w.since.values()) >= w.since["dp"]


def test_a_drift_or_a_short_series_leaves_the_window_not_steady():
    t = np.linspace(0, T, 1000)
    steady = relax(t, T / 50)
    drift = np.random.default_rng(1).normal(0, 1, len(t)) + 10 * t / T
    w = win.statistics_window({"dp": (t, steady), "bed": (t, drift)}, -math.inf)
    assert not w.steady and w.start is None
    assert w.since["bed"] is None and w.since["dp"] is not None
    assert w.reason() == "not steady: bed height (not steady)"
    w = win.statistics_window({"dp": (t, steady), "cn": (t[:12], steady[:12])}, -math.inf)
    assert not w.steady and w.reason() == "not steady: mean CN (too few samples: 12)"
    assert not win.statistics_window({}, 0.0).steady


def test_a_vibrating_case_is_judged_from_the_wall_start():
    """A series that drifts before t0 and relaxes after it (tau = T/20 from
    t0 = T): judged from t0 it is steady 2-8 tau after t0; over the whole
    run it is not."""
    t = np.linspace(0, 2 * T, 4000)
    y = np.where(t < T, 30 * t / T, 0.0) + relax(t, T / 20, t0=T)
    p = dict(amplitude=2e-5, vibrationStart=T)
    assert win.span_start(p) == T
    assert win.span_start(dict(amplitude=0.0, vibrationStart=T)) == -math.inf
    w = win.statistics_window({"dp": (t, y)}, win.span_start(p))
    assert w.steady and 2 * T / 20 < w.start - T < 8 * T / 20
    assert w.samples["dp"] == (t >= T).sum()
    whole = win.statistics_window({"dp": (t, y)}, -math.inf)
    assert not whole.steady or whole.start > T


def test_mean_error_is_the_standard_error_of_the_mean():
    """Batch means of white noise: the error of the mean of n unit-variance
    samples is 1/sqrt(n), and the mean of its estimate from 5 batch means
    c4(5) = 0.940 of that; 2000 series of 1000 give it within 3 % (the
    estimate's relative spread, 0.36, over 2000 series is 0.8 %). Under
    10 samples the plain formula, exactly."""
    rng = np.random.default_rng(5)
    est = [win.mean_error(rng.normal(0, 1, 1000)) for _ in range(2000)]
    # E[s] of 5 normal samples is c4 = 0.940 of sigma
    assert np.mean(est) == pytest.approx(0.940 / math.sqrt(1000), rel=0.03)
    v = np.array([1.0, 2.0, 4.0])
    assert win.mean_error(v) == pytest.approx(v.std(ddof=1) / math.sqrt(3), rel=1e-12)
    assert math.isnan(win.mean_error([1.0]))


def synthetic_case(steady: bool):
    """A vibrating case with a pressure drop of mean 2 Pa and a 3 Pa sine at
    f after t0 (20 samples a period), a bed height that drifts unless
    ``steady``, and six written cloud times whose numbers are known."""
    f, t0 = 1000.0, 0.1
    p = dict(amplitude=2e-5, frequency=f, vibrationStart=t0, vibratingHeight=1e-3,
             nzVibrating=5, Lx=1e-3, Ly=1e-3, nx=4)
    t = np.arange(0, 0.3, 1 / (20 * f))
    dp = 2.0 + np.where(t >= t0, 3.0 * np.sin(2 * np.pi * f * (t - t0)), 0.0)
    a = CaseAnalysis("case", p)
    a.pressure = pd.DataFrame({"time": t, "dp": dp})
    a.bed = pd.DataFrame({"time": t, "height": 1e-3 + (0 if steady else 1e-3 * t)})
    times = np.array([0.1, 0.14, 0.18, 0.22, 0.26, 0.3])
    cn = [np.array([0, 1, 2, 3]) + k for k in range(6)]
    rows = []
    for k, tt in enumerate(times):
        rows.append(dict(time=tt, mean_cn=cn[k].mean(), p_cn0=float((cn[k] == 0).mean()),
                         p_cn_ge4=float((cn[k] >= 4).mean()), mean_speed=0.1 * k,
                         agglomerates=10 + k, largest=5, mean_agglomerate=2.0, max_speed_x=1.0,
                         solid_wall=0.1, solid_dip=0.2, solid_far=0.3, max_solid=0.4,
                         particles=4))
    a.series = pd.DataFrame(rows)
    prof = pd.DataFrame({"x": [0.5], "speed": [1.0], "cn": [2.0], "solid_particles": [0.3]})
    a.snapshots = [(tt, cn[k], np.array([2, 2]), prof) for k, tt in enumerate(times)]
    # the window as the check would place it on these series: from 0.18 s
    a.window = win.Window(span_start=t0, since={"dp": 0.12, "bed": 0.15 if steady else None,
                                                "cn": 0.18},
                          start=0.18 if steady else None)
    return a, p, cn


def test_statistics_are_those_of_the_window():
    """A steady window from 0.18 s: the cloud's numbers are the means over
    the four written times from there (mean CN (3.5+4.5+5.5+6.5)/4 = 5,
    the CN distribution of their 16 particles pooled), the pressure drop's
    mean 2 Pa and its amplitude at f 3 Pa (whole periods of the window)."""
    a, p, cn = synthetic_case(steady=True)
    monitor_values(p, a)
    snapshot_values(p, a)
    assert a.window_times == pytest.approx([0.18, 0.22, 0.26, 0.3])
    assert a.values["mean_cn"] == pytest.approx(5.0)
    assert a.errors["mean_cn"] == pytest.approx(np.std([3.5, 4.5, 5.5, 6.5], ddof=1) / 2)
    assert a.values["mean_speed"] == pytest.approx(0.1 * (2 + 3 + 4 + 5) / 4)
    assert a.values["agglomerates"] == 14  # (12+13+14+15)/4 = 13.5, rounded
    pooled = cn_distribution(np.concatenate(cn[2:]))
    assert a.cn_dist["probability"].tolist() == pytest.approx(pooled["probability"].tolist())
    assert a.values["steady_dp"] == pytest.approx(2.0, abs=1e-3)
    assert a.values["dp_amp_f"] == pytest.approx(3.0, rel=1e-3)
    assert a.errors["dp_amp_f"] == pytest.approx(0.0, abs=1e-2)


def test_a_window_that_is_not_steady_takes_the_fixed_rule():
    """Not steady: the latest written time alone (mean CN 6.5, no error),
    the monitors after the wall's first period."""
    a, p, _ = synthetic_case(steady=False)
    monitor_values(p, a)
    snapshot_values(p, a)
    assert a.window_times == [0.3]
    assert a.values["mean_cn"] == pytest.approx(6.5)
    assert math.isnan(a.errors["mean_cn"])
    assert a.values["dp_amp_f"] == pytest.approx(3.0, rel=1e-2)
