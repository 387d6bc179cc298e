# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The paper's claims against ours: a value, its uncertainty and a verdict.

The claims and the paper's values are data (fbald/data/paper.toml). Cases
that differ only in their packing seed are one case of several seeds
(``seed_groups``): ours is the mean over the seeds and its uncertainty the
larger of the seeds' standard error and that of the windows; a case of one
seed takes its window's batch-means standard error (fbald.post.window).

Verdict (doc/statistics.md): "cannot tell" when a case's window is not
steady, or when our sigma is larger than the effect (the paper's value; for
a direction claim, half of ours); "agrees" when ours is within 2 sigma of
the paper (sigma: ours and the paper's reading uncertainty combined), for a
direction claim when ours has the paper's sign beyond 2 sigma; else
"disagrees".
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

PAPER = Path(str(resources.files("fbald") / "data" / "paper.toml"))
#: Parameters in which the seeds of one case differ
SEED_KEYS = {"packingSeed"}
G = 9.81
AGREES, DISAGREES, CANNOT = "agrees", "disagrees", "cannot tell"
NOT_STEADY = "a window is not steady"


def load(path: Path | str = PAPER) -> dict:
    """The paper's claims and figure marks: {'claim': [...], 'mark': [...]}."""
    return tomllib.loads(Path(path).read_text())


def seed_key(params: dict) -> tuple:
    return tuple(sorted((k, repr(v)) for k, v in params.items() if k not in SEED_KEYS))


def seed_groups(cases) -> dict[str, list]:
    """{case name: the analyses of its seeds}: cases whose parameters differ
    only in the packing seed are one, named after its lowest seed."""
    by_key: dict[tuple, list] = {}
    for a in cases:
        by_key.setdefault(seed_key(a.params), []).append(a)
    out = {}
    for members in by_key.values():
        members.sort(key=lambda a: (int(a.params.get("packingSeed", 0)), a.name))
        out[members[0].name] = members
    return out


# ----------------------------------------------------------- one seed's numbers

def _value(a, key):
    return a.values.get(key, math.nan), a.errors.get(key, math.nan)


def _cn_drop(a):
    """CN at the wall's start less the lowest written after it (single
    snapshots: sigma sqrt(2) times the window's snapshot spread)."""
    s = a.series
    t0 = float(a.params.get("vibrationStart", 0))
    if s is None or a.window is None:
        return math.nan, math.nan
    t, cn = s["time"].to_numpy(), s["mean_cn"].to_numpy()
    at0 = np.isclose(t, t0, rtol=1e-9, atol=1e-15)
    end = a.window.start if a.window.steady else t[-1]
    after = (t > t0) & (t <= end + 1e-15)
    if not at0.any() or not after.any():
        return math.nan, math.nan
    sd = _spread(a)
    return float(cn[at0][0] - cn[after].min()), math.sqrt(2) * sd


def _cn_recovery(a):
    drop, _ = _cn_drop(a)
    if not math.isfinite(drop):
        return math.nan, math.nan
    s = a.series
    t, cn = s["time"].to_numpy(), s["mean_cn"].to_numpy()
    t0 = float(a.params.get("vibrationStart", 0))
    end = a.window.start if a.window.steady else t[-1]
    low = cn[(t > t0) & (t <= end + 1e-15)].min()
    mean, se = _value(a, "mean_cn")
    return float(mean - low), math.hypot(se, _spread(a))


def _spread(a) -> float:
    """Standard deviation of the mean CN of one written time in the window."""
    t = a.series["time"].to_numpy()
    cn = a.series["mean_cn"].to_numpy()[np.isin(t, a.window_times)]
    return float(cn.std(ddof=1)) if len(cn) >= 2 else math.nan


def _dp_over_weight(a):
    p = a.params
    dp, se = _value(a, "steady_dp")
    w = (float(p["nParticles"]) * float(p["rhoParticle"]) * math.pi / 6
         * float(p["dParticle"]) ** 3 * G / (float(p["Lx"]) * float(p["Ly"])))
    return dp / w, se / w


def _solid_wall_rise(a):
    (wall, s1), (dip, s2) = _value(a, "solid_wall"), _value(a, "solid_dip")
    return wall - dip, math.hypot(s1, s2)


#: Quantities made from several of a case's numbers
DERIVED = {"cn_drop": _cn_drop, "cn_recovery": _cn_recovery, "dp_over_weight": _dp_over_weight,
           "solid_wall_rise": _solid_wall_rise}


def seed_value(a, quantity: str) -> tuple[float, float]:
    return DERIVED[quantity](a) if quantity in DERIVED else _value(a, quantity)


# ----------------------------------------------------------- over the seeds

@dataclass
class Estimate:
    value: float
    sigma: float
    seeds: int
    steady: bool
    basis: str       # where sigma comes from


def estimate(members: list, quantity: str) -> Estimate:
    """Ours over a case's seeds: their mean; sigma the larger of the seeds'
    standard error and the windows' (from 2 seeds), else the window's."""
    pairs = [seed_value(a, quantity) for a in members]
    vals = np.array([v for v, _ in pairs], float)
    errs = np.array([e for _, e in pairs], float)
    ok = np.isfinite(vals)
    steady = all(a.window is not None and a.window.steady for a in members)
    if not ok.any():
        return Estimate(math.nan, math.nan, 0, steady, "")
    vals, errs = vals[ok], errs[ok]
    n = len(vals)
    window = float(math.sqrt(np.nansum(errs ** 2)) / n) if np.isfinite(errs).any() else math.nan
    if n >= 2:
        seeds = float(vals.std(ddof=1) / math.sqrt(n))
        sigma = np.nanmax([seeds, window])
        return Estimate(float(vals.mean()), float(sigma), n, steady, f"{n} seeds")
    return Estimate(float(vals[0]), window, 1, steady, "window batch means")


def combine(a: Estimate, b: Estimate, relative: bool) -> Estimate:
    """a - b (over b when relative), sigma propagated as independent."""
    value = a.value - b.value
    sigma = math.hypot(a.sigma, b.sigma)
    if relative:
        sigma = math.hypot(a.sigma / b.value, a.value * b.sigma / b.value ** 2)
        value /= b.value
    basis = a.basis if a.basis == b.basis else f"{a.basis}; {b.basis}"
    return Estimate(value, sigma, min(a.seeds, b.seeds), a.steady and b.steady, basis)


def verdict(claim: dict, ours: Estimate) -> tuple[str, str]:
    """(verdict, why) by the rule of the module's docstring."""
    if not math.isfinite(ours.value):
        return CANNOT, "no value of ours"
    if not ours.steady:
        return CANNOT, NOT_STEADY
    if not math.isfinite(ours.sigma):
        return CANNOT, "no uncertainty (one written time, one seed)"
    kind = claim["kind"]
    if kind == "direction":
        signed = claim["sign"] * ours.value
        if signed > 2 * ours.sigma:
            return AGREES, "the paper's sign beyond 2 sigma"
        if signed < -2 * ours.sigma:
            return DISAGREES, "the opposite sign beyond 2 sigma"
        return CANNOT, "sigma larger than half the effect"
    lo, hi = (claim["value"], claim["value"]) if kind == "value" else (claim["lo"], claim["hi"])
    if ours.sigma > max(abs(lo), abs(hi)):
        return CANNOT, "sigma larger than the effect"
    combined = math.hypot(ours.sigma, claim.get("reading", 0.0))
    off = max(lo - ours.value, ours.value - hi, 0.0)
    if off <= 2 * combined:
        return AGREES, f"within 2 sigma ({2 * combined:.2g}) of the paper"
    return DISAGREES, f"{off / combined:.1f} sigma from the paper"


def paper_text(claim: dict) -> str:
    kind = claim["kind"]
    if kind == "value":
        r = claim.get("reading", 0)
        return f"{claim['value']:g}" + (f" ± {r:g}" if r else "")
    if kind == "range":
        return f"{claim['lo']:g} to {claim['hi']:g}"
    return "> 0" if claim["sign"] > 0 else "< 0"


@dataclass
class Judged:
    claim: dict
    ours: Estimate | None
    verdict: str
    why: str


def judge(cases, claims: list[dict] | None = None) -> list[Judged]:
    """Every claim judged on the cases (their analyses)."""
    claims = load()["claim"] if claims is None else claims
    groups = seed_groups(cases)
    out = []
    for c in claims:
        members = groups.get(c["case"])
        if not members:
            out.append(Judged(c, None, CANNOT, f"case {c['case']} not in this report"))
            continue
        ours = estimate(members, c["quantity"])
        against = c.get("against")
        if against == "others":
            rivals = [estimate(m, c["quantity"]) for name, m in groups.items() if name != c["case"]]
            rivals = [r for r in rivals if math.isfinite(r.value)]
            if rivals:
                ours = combine(ours, max(rivals, key=lambda r: r.value), False)
            else:
                ours = Estimate(math.nan, math.nan, 0, False, "")
        elif against:
            if against not in groups:
                out.append(Judged(c, None, CANNOT, f"case {against} not in this report"))
                continue
            ours = combine(ours, estimate(groups[against], c["quantity"]), c.get("relative", False))
        v, why = verdict(c, ours)
        out.append(Judged(c, ours, v, why))
    return out
