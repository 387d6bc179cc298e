# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The ALD precursor and the particles' coverage of a case run with
``coating chemisorption`` (libfbaldCoating, doc/physics.md), from what the
solver wrote; nothing here models the chemistry.

Read: the solver log's header (the pulse schedule, the site-density scale,
the contact cap radius as the model took them) and its per-step balance
lines (cumulative precursor fed, left, taken up, held in the gas, kg);
every written time's ``coverage`` and contact records of the cloud.

Derived:
- breakthrough: the precursor's area-averaged partial pressure on the
  outlet (the precursorOutlet monitor, every step) over the inlet's. A
  vibrating wall pumps the gas out of the outlet and back at its frequency,
  many times the mean flow: a flux-weighted outlet value would be the small
  difference of large flows, so the curve is the area average, over one
  period for a vibrating case;
- utilization per pulse: taken up over fed (the inlet's net flux: the
  back-diffusion through the inlet during a purge counts against it) from
  a pulse's start to the next pulse's start (the last: to the run's end),
  the step that ends at a pulse's start being its first (Euler: a step
  takes the inlet of its end);
- the coverage over the particles at each written time: mean, 5th, 50th
  and 95th percentiles (numpy's linear interpolation), coefficient of
  variation (standard deviation over the mean);
- the fraction of the particles' surface the contacts hide, by the model's
  own formula: a particle of n contacts (pair and wall records) exposes
  f = max(0, 1 - n (1 - sqrt(1 - (2 a/d)^2))/2), a the cap radius; hidden
  = 1 - f, weighted by the particles' surface;
- the pulse time that brings the 5th percentile to 99 %: on the pulse-on
  time elapsed (purges do not count), where it crossed; else extrapolated
  with 1 - exp(-t/tau) fitted to the 5th percentile; divided by the site-
  density scale c for the physical pulse (a run of t stands for t/c).
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from . import readers

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?nan|[-+]?inf"
_TIME = re.compile(r"^Time = (\S+)$")
_BALANCE = re.compile(rf"^Precursor fed = ({_NUM}) kg, left = ({_NUM}) kg, taken up = ({_NUM})"
                      rf" kg, in gas = ({_NUM}) kg, at start = ({_NUM}) kg")
_COVERAGE = re.compile(rf"^Coverage mean = ({_NUM}), min = ({_NUM}), max = ({_NUM})")
_SCALE = re.compile(rf"site density ({_NUM}) 1/m2 times ({_NUM}), contact cap radius ({_NUM}) m")
_INLET = re.compile(rf"inlet ({_NUM}) Pa from ({_NUM}) s for ({_NUM}) s, purge ({_NUM}) s,"
                    rf" (\d+) pulse")
_START = "Create time"
LEVEL = 0.99
#: The coverage table's columns (fbald.results keeps it as CSV)
COVERAGE_COLUMNS = ("time", "exposure", "particles", "mean", "p5", "p50", "p95", "min", "max",
                    "cv", "hidden")


@dataclass
class Schedule:
    """The inlet's pulses and the bridge's scale, as the solver logged them."""
    pressure: float        # partial pressure during a pulse (Pa)
    start: float           # first pulse's start (s)
    duration: float        # pulse (s)
    purge: float           # purge after each pulse (s)
    pulses: int
    scale: float = 1.0     # site-density scale c
    site_density: float = math.nan
    cap_radius: float = 0.0

    def windows(self, end: float) -> list[tuple[float, float]]:
        """Each pulse's accounting span: its start to the next one's (the
        last to ``end``)."""
        period = self.duration + self.purge
        starts = [self.start + k * period for k in range(self.pulses)]
        return [(s, starts[k + 1] if k + 1 < len(starts) else max(end, s))
                for k, s in enumerate(starts)]

    def inlet_on(self, t: np.ndarray) -> np.ndarray:
        """Whether the inlet feeds at t (the solver's own test)."""
        s = np.asarray(t, dtype=float) - self.start
        period = self.duration + self.purge
        k = np.floor(s / period)
        return (s >= 0) & (k < self.pulses) & (s - k * period < self.duration)

    def exposure(self, t: np.ndarray) -> np.ndarray:
        """The pulse-on time elapsed by t (s)."""
        t = np.asarray(t, dtype=float)
        period = self.duration + self.purge
        out = np.zeros_like(t)
        for k in range(self.pulses):
            s = self.start + k * period
            out += np.clip(t - s, 0, self.duration)
        return out

    def as_values(self) -> dict:
        return {"ald_pressure": self.pressure, "ald_pulse_start": self.start,
                "ald_pulse_duration": self.duration, "ald_purge_duration": self.purge,
                "ald_pulses": self.pulses, "ald_site_density_scale": self.scale,
                "ald_site_density": self.site_density, "ald_cap_radius": self.cap_radius}

    @classmethod
    def from_values(cls, v: dict) -> Schedule | None:
        if "ald_pulses" not in v:
            return None
        return cls(v["ald_pressure"], v["ald_pulse_start"], v["ald_pulse_duration"],
                   v["ald_purge_duration"], int(v["ald_pulses"]), v["ald_site_density_scale"],
                   v["ald_site_density"], v["ald_cap_radius"])


# ----------------------------------------------------------- the log

def read_schedule(text: str) -> Schedule | None:
    """The coating's header of a solver log (the last start's), or None
    where the solver ran without chemisorption."""
    inlet = _INLET.findall(text)
    if not inlet:
        return None
    p, start, dur, purge, n = inlet[-1]
    sched = Schedule(float(p), float(start), float(dur), float(purge), int(n))
    scale = _SCALE.findall(text)
    if scale:
        sched.site_density, sched.scale, sched.cap_radius = map(float, scale[-1])
    return sched


def _segments(text: str) -> list[str]:
    """The log of each solver start (fbald run appends a resumed run)."""
    parts = text.split(_START)
    return parts[1:] if len(parts) > 1 else parts


def _rows(segment: str, pattern: re.Pattern) -> list[tuple]:
    rows, t = [], None
    for line in segment.splitlines():
        m = _TIME.match(line)
        if m:
            t = float(m.group(1))
            continue
        m = pattern.match(line)
        if m and t is not None:
            rows.append((t, *map(float, m.groups())))
    return rows


def _join(segments: list[list[tuple]]) -> list[tuple]:
    """Rows of every start in time order: a resumed start replaces the
    rows from its first time on (steps of a stopped run redone)."""
    out: list[tuple] = []
    for rows in segments:
        if rows:
            t0 = rows[0][0]
            out = [r for r in out if r[0] < t0 * (1 - 1e-12)]
        out += rows
    return out


def balance_table(text: str) -> pd.DataFrame:
    """The per-step precursor totals of a log: time, fed, left, taken,
    held (kg). Each solver start counts from zero: a resumed start's
    totals are carried on from the rows before it."""
    segs = []
    for seg in _segments(text):
        segs.append([(t, fed, left, taken, held) for t, fed, left, taken, held, _
                     in _rows(seg, _BALANCE)])
    out: list[tuple] = []
    for rows in segs:
        if not rows:
            continue
        t0 = rows[0][0]
        out = [r for r in out if r[0] < t0 * (1 - 1e-12)]
        off = out[-1][1:4] if out else (0.0, 0.0, 0.0)
        out += [(t, fed + off[0], left + off[1], taken + off[2], held)
                for t, fed, left, taken, held in rows]
    return pd.DataFrame(out, columns=["time", "fed", "left", "taken", "held"])


def coverage_log(text: str) -> pd.DataFrame:
    """The per-step coverage the solver logs: time, mean, min, max."""
    rows = _join([_rows(seg, _COVERAGE) for seg in _segments(text)])
    return pd.DataFrame(rows, columns=["time", "mean", "min", "max"])


# ----------------------------------------------------------- statistics

def coverage_stats(theta: np.ndarray, weights: np.ndarray | None = None) -> dict:
    """Mean, 5th/50th/95th percentiles, min, max and coefficient of
    variation of the particles' coverage (each particle counts once;
    ``weights`` unused unless given, for the mean and CV)."""
    theta = np.asarray(theta, dtype=float)
    if theta.size == 0:
        return {k: math.nan for k in ("mean", "p5", "p50", "p95", "min", "max", "cv")}
    w = np.ones_like(theta) if weights is None else np.asarray(weights, dtype=float)
    mean = float(np.average(theta, weights=w))
    std = float(np.sqrt(np.average((theta - mean) ** 2, weights=w)))
    p5, p50, p95 = np.percentile(theta, [5, 50, 95])
    return {"mean": mean, "p5": float(p5), "p50": float(p50), "p95": float(p95),
            "min": float(theta.min()), "max": float(theta.max()),
            "cv": std / mean if mean > 0 else math.nan}


def exposed_fraction(contacts: np.ndarray, d: np.ndarray, cap_radius: float) -> np.ndarray:
    """The part of each particle's surface its contacts leave open
    (doc/physics.md, Exposure: disjoint caps of base radius cap_radius)."""
    contacts = np.asarray(contacts, dtype=float)
    d = np.asarray(d, dtype=float)
    if cap_radius <= 0:
        return np.ones_like(contacts)
    sin2 = np.minimum(1.0, (2 * cap_radius / d) ** 2)
    cap = 0.5 * (1 - np.sqrt(1 - sin2))
    return np.maximum(0.0, 1 - contacts * cap)


def hidden_fraction(contacts: np.ndarray, d: np.ndarray, cap_radius: float) -> float:
    """The share of the particles' total surface their contacts hide."""
    d = np.asarray(d, dtype=float)
    if d.size == 0:
        return math.nan
    area = d ** 2
    return float(np.sum(area * (1 - exposed_fraction(contacts, d, cap_radius))) / np.sum(area))


def breakthrough(balance: pd.DataFrame, schedule: Schedule, window: float = 0.0
                 ) -> pd.DataFrame:
    """The outlet's partial pressure p_out (Pa, balance['p_out']) and
    p_out/p_in against time, averaged over window (s; at least one step),
    each point stamped at its window's middle."""
    cols = ["time", "p_out", "breakthrough"]
    if len(balance) < 2 or "p_out" not in balance or not balance["p_out"].notna().all():
        return pd.DataFrame(columns=cols)
    t = balance["time"].to_numpy()
    k = max(1, int(round(window / float(np.median(np.diff(t))))))
    if len(t) < k:
        return pd.DataFrame(columns=cols)
    p = np.convolve(balance["p_out"].to_numpy(), np.full(k, 1.0 / k), mode="valid")
    mid = 0.5 * (t[k - 1:] + t[:len(t) - k + 1])
    return pd.DataFrame({"time": mid, "p_out": p, "breakthrough": p / schedule.pressure})


def case_breakthrough(a) -> pd.DataFrame:
    """A CaseAnalysis's breakthrough curve: one vibration period's window
    where its wall vibrates, one step where it does not."""
    sched = Schedule.from_values(a.values)
    if a.precursor is None or sched is None:
        return pd.DataFrame(columns=["time", "p_out", "breakthrough"])
    p = a.params
    window = 1 / float(p["frequency"]) if float(p.get("amplitude", 0)) > 0 else 0.0
    return breakthrough(a.precursor, sched, window)


def outlet_pressure(case: Path | str, times: np.ndarray) -> np.ndarray:
    """The precursorOutlet monitor's outlet partial pressure at the log's
    step times (NaN where it did not run)."""
    tab = readers.read_dat(case, "precursorOutlet", "surfaceFieldValue.dat")
    if tab is None or len(tab) < 1:
        return np.full(len(times), math.nan)
    tq, q = tab["time"].to_numpy(), tab["c1"].to_numpy()
    found = np.minimum(np.searchsorted(tq, times * (1 - 1e-12)), len(tq) - 1)
    same = np.isclose(tq[found], times, rtol=1e-9, atol=1e-15)
    return np.where(same, q[found], math.nan)


def _before(balance: pd.DataFrame, t: float) -> np.ndarray:
    """The totals (fed, left, taken, held) of the last step ending before t
    (a step ending at t already has the inlet of t: Euler); zeros where
    none does."""
    rows = balance[balance["time"] < t - 1e-9 * max(abs(t), 1e-12)]
    if rows.empty:
        return np.zeros(4)
    return rows[["fed", "left", "taken", "held"]].to_numpy()[-1]


def pulse_utilization(balance: pd.DataFrame, schedule: Schedule) -> pd.DataFrame:
    """Per pulse: its span, what was fed, left and taken up over it (kg),
    the gas's hold-up at its end, the utilization taken/fed, and whether
    the log covers the span whole."""
    rows = []
    if balance.empty:
        return pd.DataFrame(columns=["pulse", "start", "end", "fed", "left", "taken",
                                     "held_end", "utilization", "complete"])
    t = balance["time"].to_numpy()
    first, last = float(t[0]), float(t[-1])
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    for k, (s, e) in enumerate(schedule.windows(last)):
        if e <= first - dt or s >= last:
            continue
        a = _before(balance, s)
        b = balance[["fed", "left", "taken", "held"]].to_numpy()[-1] if e >= last \
            else _before(balance, e)
        d = b - a
        # a log that starts after the pulse's first step misses some of it,
        # a run that ends inside the pulse the rest
        complete = (first <= s + dt * (1 + 1e-9)
                    and max(e, s + schedule.duration) <= last * (1 + 1e-12))
        rows.append({"pulse": k + 1, "start": s, "end": min(e, last), "fed": d[0],
                     "left": d[1], "taken": d[2], "held_end": b[3],
                     "utilization": d[2] / d[0] if d[0] > 0 else math.nan,
                     "complete": bool(complete)})
    return pd.DataFrame(rows)


def time_to_level(exposure: np.ndarray, theta: np.ndarray, level: float = LEVEL
                  ) -> tuple[float | None, bool, float | None]:
    """(the exposure at which theta first reaches level, extrapolated?,
    the fitted tau): linear between the two samples that bracket the
    crossing; where theta never reaches it, from 1 - exp(-t/tau) fitted by
    least squares of -ln(1 - theta) = t/tau over the samples with t > 0
    and 0 < theta < 1. None where there is nothing to fit."""
    e = np.asarray(exposure, dtype=float)
    y = np.asarray(theta, dtype=float)
    ok = np.isfinite(e) & np.isfinite(y)
    e, y = e[ok], y[ok]
    hit = np.flatnonzero(y >= level)
    if hit.size:
        i = int(hit[0])
        if i == 0:
            return float(e[0]), False, None
        t = e[i - 1] + (level - y[i - 1]) * (e[i] - e[i - 1]) / (y[i] - y[i - 1])
        return float(t), False, None
    fit = (e > 0) & (y > 0) & (y < 1)
    if not fit.any():
        return None, True, None
    g = -np.log1p(-y[fit])
    tau = float(np.sum(e[fit] ** 2) / np.sum(e[fit] * g))
    return tau * math.log(1 / (1 - level)), True, tau


# ----------------------------------------------------------- a case

def _contacts(folder: Path, n: int) -> np.ndarray | None:
    """Per particle, its pair and wall collision records (what the model
    counts), or None where the written time has no records."""
    pair = folder / "collisionRecordsPairOrigIdOfOther"
    wall = folder / "collisionRecordsWallAccessed"
    if not pair.is_file():
        return None
    count = np.array([len(r) for r in readers.read_list_of_lists(pair)], dtype=float)
    if wall.is_file():
        count += np.array([len(r) for r in readers.read_list_of_lists(wall)], dtype=float)
    return count if len(count) == n else None


def coverage_series(case: Path | str, schedule: Schedule,
                    cloud: str = readers.CLOUD) -> pd.DataFrame:
    """The coverage over the particles at every written time that holds
    it (COVERAGE_COLUMNS); hidden is NaN where no records were written."""
    case = Path(case)
    rows = []
    for t in readers.cloud_times(case, cloud):
        folder = case / t / "lagrangian" / cloud
        if not (folder / "coverage").is_file():
            continue
        theta = readers.read_list(folder / "coverage")
        d = readers.read_list(folder / "d")
        n_c = _contacts(folder, len(theta))
        hidden = hidden_fraction(n_c, d, schedule.cap_radius) if n_c is not None else math.nan
        rows.append({"time": float(t), "exposure": float(schedule.exposure(float(t))),
                     "particles": len(theta), **coverage_stats(theta), "hidden": hidden})
    return pd.DataFrame(rows, columns=list(COVERAGE_COLUMNS))


def summary(coverage: pd.DataFrame | None, pulses: pd.DataFrame | None,
            balance: pd.DataFrame | None, schedule: Schedule) -> dict:
    """The report's numbers (``ald_*``) from the tables."""
    v = schedule.as_values()
    if balance is not None and not balance.empty:
        last = balance.iloc[-1]
        v["ald_fed"], v["ald_taken"] = float(last["fed"]), float(last["taken"])
        v["ald_left"], v["ald_held"] = float(last["left"]), float(last["held"])
        v["ald_utilization"] = (float(last["taken"] / last["fed"]) if last["fed"] > 0
                                else math.nan)
        v["ald_span"] = [float(balance["time"].iloc[0]), float(last["time"])]
    if pulses is not None and not pulses.empty:
        v["ald_pulse_utilization"] = [float(u) for u in pulses["utilization"]]
        v["ald_pulse_complete"] = [bool(c) for c in pulses["complete"]]
    if coverage is not None and not coverage.empty:
        end = coverage.iloc[-1]
        for key in ("mean", "p5", "cv", "hidden"):
            v[f"ald_{key}"] = float(end[key])
        t99, extrapolated, tau = time_to_level(coverage["exposure"], coverage["p5"])
        v["ald_t99_p5"] = t99
        v["ald_t99_extrapolated"] = extrapolated
        v["ald_tau_p5"] = tau
        v["ald_t99_p5_physical"] = None if t99 is None else t99 / schedule.scale
    return v


def analyse_case(case: Path | str, a) -> bool:
    """Fill a CaseAnalysis with the coating's tables (a.precursor,
    a.coverage, a.pulses) and numbers (a.values['ald_*']) where the
    case's solver log ran chemisorption; False where it did not."""
    log = Path(case) / "log.ultrasonicDPMFoam"
    if not log.is_file():
        return False
    text = log.read_text(errors="replace")
    schedule = read_schedule(text)
    if schedule is None:
        return False
    a.precursor = balance_table(text)
    a.precursor["p_out"] = outlet_pressure(case, a.precursor["time"].to_numpy())
    if not a.precursor.empty and a.precursor["p_out"].isna().any():
        a.notes.append("no precursorOutlet monitor for every step: no breakthrough curve")
    a.pulses = pulse_utilization(a.precursor, schedule)
    a.coverage = coverage_series(case, schedule)
    a.values.update(summary(a.coverage, a.pulses, a.precursor, schedule))
    b = case_breakthrough(a)["breakthrough"].to_numpy(dtype=float)
    a.values["ald_breakthrough_max"] = float(np.nanmax(b)) if np.isfinite(b).any() else None
    t = a.precursor["time"].to_numpy()
    if len(t) > 1 and t[0] - (t[1] - t[0]) > schedule.start * (1 + 1e-9) + 1e-15:
        a.notes.append(f"precursor accounted from this case's own start, "
                       f"{float(a.precursor['time'].iloc[0]):.4g} s (its first pulse from "
                       f"{schedule.start:g} s)")
    return True
