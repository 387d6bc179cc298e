# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The paper's claims judged (fbald.post.claims) on synthetic analyses whose
verdicts follow from the rule by hand, the seeds of a case grouped and
their spread taken as its uncertainty, and the paper's data: its weight per
area worked out from its bed (43,000 particles of 40 µm at 276 kg/m³ over
3 x 0.4 mm: 3.25 Pa) against the ratio the data file holds."""
import math

import pandas as pd
import pytest

from fbald.post import claims
from fbald.post.case import CaseAnalysis
from fbald.post.window import Window

VALUE = dict(kind="value", value=3.8, reading=0.2)


def est(value, sigma, steady=True):
    return claims.Estimate(value, sigma, 1, steady, "window batch means")


@pytest.mark.parametrize("claim, ours, verdict", [
    (VALUE, est(3.9, 0.1), claims.AGREES),              # 0.1 off, 2 sigma = 0.45
    (VALUE, est(5.0, 0.1), claims.DISAGREES),           # 1.2 off, 5.4 sigma
    (VALUE, est(3.9, 0.1, steady=False), claims.CANNOT),
    (VALUE, est(3.9, 5.0), claims.CANNOT),              # sigma above the 3.8 itself
    (VALUE, est(3.9, math.nan), claims.CANNOT),
    (dict(kind="direction", sign=1), est(0.5, 0.1), claims.AGREES),
    (dict(kind="direction", sign=1), est(-0.5, 0.1), claims.DISAGREES),
    (dict(kind="direction", sign=-1), est(-0.5, 0.1), claims.AGREES),
    (dict(kind="direction", sign=1), est(0.15, 0.1), claims.CANNOT),
    (dict(kind="range", lo=-0.1, hi=0.0, reading=0.0), est(-0.05, 0.01), claims.AGREES),
    (dict(kind="range", lo=-0.1, hi=0.0, reading=0.0), est(0.01, 0.01), claims.AGREES),
    (dict(kind="range", lo=-0.1, hi=0.0, reading=0.0), est(-0.3, 0.01), claims.DISAGREES),
])
def test_verdict_rule(claim, ours, verdict):
    assert claims.verdict(claim, ours)[0] == verdict


def analysis(name, seed=1, amplitude=0.0, steady=True, **values):
    p = dict(amplitude=amplitude, frequency=20e3, packingSeed=seed, nParticles=43000,
             rhoParticle=276.0, dParticle=40e-6, Lx=3e-3, Ly=4e-4, vibrationStart=0.5)
    a = CaseAnalysis(name, p)
    a.values = dict(values)
    a.errors = {k: 0.01 for k in values}
    a.window = Window(span_start=0.0, since={"dp": 0.1}, start=0.1 if steady else None)
    return a


def test_seeds_are_one_case_their_spread_its_sigma():
    """Two seeds of base (P(CN=0) 0.01 and 0.03, window errors 0.01 each):
    ours 0.02; sigma the larger of the seeds' standard error |a-b|/2 = 0.01
    and the windows' sqrt(2) 0.01 / 2 = 0.0071."""
    cases = [analysis("base", p_cn0=0.01), analysis("base_seed2", seed=2, p_cn0=0.03),
             analysis("f20", amplitude=2e-5, p_cn0=0.08)]
    groups = claims.seed_groups(cases)
    assert sorted(groups) == ["base", "f20"]
    assert [a.name for a in groups["base"]] == ["base", "base_seed2"]
    e = claims.estimate(groups["base"], "p_cn0")
    assert (e.value, e.sigma, e.seeds) == (pytest.approx(0.02), pytest.approx(0.01), 2)
    cases[0].errors["p_cn0"] = 0.05
    e = claims.estimate(groups["base"], "p_cn0")
    assert e.sigma == pytest.approx(math.hypot(0.05, 0.01) / 2)


def test_differences_and_the_largest_of_the_others():
    """P(CN=0) rise 0.08 - 0.02 with sigma sqrt(0.01^2 + 0.01^2); a relative
    difference (a - b)/b; 'others' takes the fastest rival (0.05 - 0.03:
    agrees at sigma 0.0028, cannot tell at 0.02)."""
    base, f20 = analysis("base", p_cn0=0.02, mean_speed=0.01), \
        analysis("f20kHz_A20um", amplitude=2e-5, p_cn0=0.08, mean_speed=0.03)
    f30 = analysis("f20kHz_A30um", amplitude=3e-5, mean_speed=0.05, p_cn0=0.1)
    f20.errors["mean_speed"] = f30.errors["mean_speed"] = 0.002
    rise = dict(id="r", claim="", figure="10", kind="value", value=0.06, reading=0.006,
                case="f20kHz_A20um", against="base", quantity="p_cn0")
    fastest = dict(id="s", claim="", figure="7", kind="direction", sign=1,
                   case="f20kHz_A30um", against="others", quantity="mean_speed")
    rel = dict(id="c", claim="", figure="9", kind="range", lo=-0.1, hi=0.0, reading=0.0,
               case="f20kHz_A20um", against="base", relative=True, quantity="p_cn0")
    r, s, c = claims.judge([base, f20, f30], [rise, fastest, rel])
    assert r.ours.value == pytest.approx(0.06) and r.ours.sigma == pytest.approx(0.01414, rel=1e-3)
    assert r.verdict == claims.AGREES
    # 0.02 against sigma 0.0028
    assert s.ours.value == pytest.approx(0.02) and s.verdict == claims.AGREES
    f30.errors["mean_speed"] = 0.02
    assert claims.judge([base, f20, f30], [fastest])[0].verdict == claims.CANNOT
    # (0.08 - 0.02)/0.02 = 3 with sigma sqrt((0.01/0.02)^2 + (0.08 0.01/0.02^2)^2)
    assert c.ours.value == pytest.approx(3.0) and c.ours.sigma == pytest.approx(math.sqrt(4.25))
    assert c.verdict == claims.CANNOT       # sigma 2.06 above the effect 0.1
    base.errors["p_cn0"] = f20.errors["p_cn0"] = 1e-4
    assert claims.judge([base, f20, f30], [rel])[0].verdict == claims.DISAGREES
    base.window.start = None
    assert claims.judge([base, f20, f30], [rise])[0].verdict == claims.CANNOT
    missing = claims.judge([base], [rise])[0]
    assert missing.verdict == claims.CANNOT and "not in this report" in missing.why


def test_cn_drop_and_recovery_from_the_written_times():
    """Mean CN 3.0 at t0, lowest 2.0 after it, window (from 0.6 s) mean 2.5:
    drop 1.0, recovery 0.5; sigma from the window's spread of single
    written times (2.4, 2.6: sd 0.141) times sqrt 2 for the drop."""
    a = analysis("f20kHz_A20um", amplitude=2e-5, mean_cn=2.5)
    a.window.start = 0.6
    a.series = pd.DataFrame({"time": [0.5, 0.55, 0.6, 0.7], "mean_cn": [3.0, 2.0, 2.4, 2.6]})
    a.window_times = [0.6, 0.7]
    drop, s_drop = claims.seed_value(a, "cn_drop")
    rec, s_rec = claims.seed_value(a, "cn_recovery")
    sd = math.sqrt(0.02)
    assert (drop, s_drop) == (pytest.approx(1.0), pytest.approx(math.sqrt(2) * sd))
    assert (rec, s_rec) == (pytest.approx(0.5), pytest.approx(math.hypot(0.01, sd)))


def test_paper_data_is_consistent_with_the_paper_bed():
    """The paper's 3.8 Pa over its bed's weight per area (3.25 Pa) is the
    data file's 1.17; every claim names a kind the rule knows, and its
    case and quantity."""
    a = analysis("base", steady_dp=3.8)
    ratio, _ = claims.seed_value(a, "dp_over_weight")
    assert 3.8 / ratio == pytest.approx(3.25, rel=2e-3)
    data = claims.load()
    by_id = {c["id"]: c for c in data["claim"]}
    assert by_id["dp_weight"]["value"] == pytest.approx(ratio, abs=0.005)
    for c in data["claim"]:
        assert c["kind"] in ("value", "range", "direction") and c["case"] and c["quantity"]
    assert {m["figure"] for m in data["mark"]} >= {"4a", "7", "8b", "9", "10", "11"}
