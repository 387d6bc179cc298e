#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): when does the study bed's fluidization become
steady, if ever?

Method
    The study library's base cases (templates/library.toml, fidelity study;
    both packing seeds) run on with a still wall past the library's endTime:
    set endTime (and, to save disk, writeInterval) in each base case's
    system/caseParameters and rerun ultrasonicDPMFoam in it; it resumes
    from its latest written time. This analyses each case as the report
    does (fbald.post.case.analyse) and tabulates, in --bin means: the
    pressure drop, the bedHeight monitor (top of the highest cell above
    solid fraction 0.1), the particles' median and 90th-percentile heights
    (the written clouds), the mean CN and the mass elutriated; then, for
    each wall start t0 in --starts, whether the fluidization before t0
    passes the stationarity check (doc/statistics.md: from when, per
    quantity) and whether the still bed's own 50 ms window after t0 does;
    the correlation of each quantity's batch means and the heights' growth rates from
    --late on;
    and the CPU seconds per simulated millisecond (the solver logs'
    ExecutionTime against Time).

Usage
    python tests/benchmarks/study_long_fluidization.py CASE [CASE ...]
        [--bin 0.05] [--starts 0.12,0.2,0.3,0.4,0.5] [--window 0.05] [--late 0.3]
Writes tests/benchmarks/results/study_long_fluidization.md and .png.
"""
from __future__ import annotations

import argparse
import math
import os
import re
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(HERE))

import numpy as np  # noqa: E402

from fbald.post import readers  # noqa: E402
from fbald.post.case import analyse  # noqa: E402
from fbald.post.window import QUANTITIES, statistics_window  # noqa: E402
from study_long_window import binned  # noqa: E402

RESULTS = HERE / "results"
#: Batch lengths (s) whose means' correlation is tabulated: a 50, 200 and
#: 500 ms window's tenth
BATCHES = (0.005, 0.02, 0.05)
_STEP = re.compile(r"^Time = (\S+)$.*?^ExecutionTime = (\S+) s", re.M | re.S)


def heights(case: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per written cloud time: time, the particles' median and 90th-percentile
    heights (m)."""
    rows = []
    for t in readers.cloud_times(case):
        z = readers.read_list(case / t / "lagrangian" / readers.CLOUD / "positions", 4)[:, 2]
        rows.append((float(t), *np.percentile(z, [50, 90])))
    a = np.array(rows)
    return a[:, 0], a[:, 1], a[:, 2]


def cpu_per_ms(case: Path) -> list[tuple[float, float, float]]:
    """(first time, last time, CPU s per simulated ms) of each run leg of
    the solver's logs (a resumed run, appended to its log or in a log of its
    own, restarts ExecutionTime from 0)."""
    legs = []
    for log in sorted(case.glob("log.ultrasonicDPMFoam*")) + sorted(case.glob("log.long")):
        steps = [(float(t), float(c)) for t, c in _STEP.findall(log.read_text(errors="replace"))]
        cut = [0] + [i for i in range(1, len(steps)) if steps[i][1] < steps[i - 1][1]] + [len(steps)]
        for i, j in zip(cut[:-1], cut[1:]):
            if j - i > 10:
                (t0, c0), (t1, c1) = steps[i], steps[j - 1]
                legs.append((t0, t1, (c1 - c0) / ((t1 - t0) * 1e3)))
    return legs


def batch_correlation(t, y, length: float) -> float:
    """Lag-1 autocorrelation of y's means over consecutive batches of
    ``length`` s, about the means' straight-line fit: near 0 when batches of
    that length are independent, as the stationarity check assumes."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    k = np.floor((t - t[0]) / length).astype(int)
    full = k < k.max()                      # the last batch is partial
    n = np.bincount(k[full])
    tm = np.bincount(k[full], t[full])[n > 0] / n[n > 0]
    m = np.bincount(k[full], y[full])[n > 0] / n[n > 0]
    r = m - np.polyval(np.polyfit(tm, m, 1), tm)
    return float((r[1:] * r[:-1]).sum() / (r * r).sum())


def verdicts(series: dict, t0: float, window: float) -> tuple[dict, dict]:
    """The check on the span before t0 (from when each quantity is steady)
    and on [t0, t0 + window)."""
    before = statistics_window({q: (t[t < t0], y[t < t0]) for q, (t, y) in series.items()},
                               -math.inf)
    after = statistics_window({q: (t[(t >= t0) & (t < t0 + window)],
                                   y[(t >= t0) & (t < t0 + window)])
                               for q, (t, y) in series.items()}, -math.inf)
    return before.since, after.since


def fmt(v, digits=3):
    return "-" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.{digits}g}"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cases", nargs="+", type=Path)
    ap.add_argument("--bin", type=float, default=0.05, help="bin width, s (default 0.05)")
    ap.add_argument("--starts", default="0.12,0.2,0.3,0.4,0.5",
                    help="wall starts t0 to judge, s (comma-separated)")
    ap.add_argument("--late", type=float, default=0.3,
                    help="the correlation times and growth rates from this time on, s "
                    "(default 0.3)")
    ap.add_argument("--window", type=float, default=0.05,
                    help="the statistics window after t0, s (default 0.05)")
    args = ap.parse_args()
    for c in args.cases:
        if not readers.cloud_times(c):
            print(f"study_long_fluidization: {c} has no written clouds; allowed: a case "
                  "folder that ultrasonicDPMFoam has run", file=sys.stderr)
            return 2
    starts = [float(s) for s in args.starts.split(",")]

    judged, costs, taus, curves = [], [], [], {}
    end = 0.0
    print(f"study_long_fluidization: analysing {len(args.cases)} cases", file=sys.stderr, flush=True)
    # every written time's contacts: minutes a case, one core each
    with ProcessPoolExecutor(max_workers=min(len(args.cases), os.cpu_count() or 1)) as pool:
        analysed = list(pool.map(analyse, args.cases))
        heights_of = list(pool.map(heights, args.cases))
    for case, a, (tz, z50, z90) in zip(args.cases, analysed, heights_of):
        series = {"dp": (a.pressure["time"].to_numpy(), a.pressure["dp"].to_numpy()),
                  "bed": (a.bed["time"].to_numpy(), a.bed["height"].to_numpy()),
                  "cn": (a.series["time"].to_numpy(), a.series["mean_cn"].to_numpy())}
        end = max(end, float(tz[-1]))
        mass0 = float(a.cloud["mass"].max())
        curves[case.name] = dict(series=series, z=(tz, z50, z90),
                                 elu=(a.cloud["time"].to_numpy(),
                                      a.cloud["elutriated"].to_numpy() / mass0))
        for t0 in starts:
            if t0 + args.window > tz[-1] + 1e-9:
                continue
            before, after = verdicts(series, t0, args.window)
            judged.append(f"| {case.name} | {t0:g} | "
                          + " | ".join(fmt(before[q]) for q in QUANTITIES) + " | "
                          + " | ".join(fmt(after[q]) for q in QUANTITIES)
                          + " |")
        late = {q: (t[t >= args.late], y[t >= args.late]) for q, (t, y) in series.items()}
        taus.append(f"| {case.name} | " + " | ".join(
            ", ".join(f"{batch_correlation(*late[q], L):.2f}" for L in BATCHES)
            for q in QUANTITIES) + " | "
            + " | ".join(f"{v:.3g}" for v in (
                np.polyfit(*late["bed"], 1)[0] * 1e3,
                np.polyfit(tz[tz >= args.late], z90[tz >= args.late], 1)[0] * 1e3,
                np.polyfit(tz[tz >= args.late], z50[tz >= args.late], 1)[0] * 1e3)) + " |")
        costs.append(f"| {case.name} | " + "; ".join(
            f"{a0:.3f}-{a1:.3f} s: {c:.2f}" for a0, a1, c in cpu_per_ms(case)) + " |")

    edges = np.arange(0.0, end + 0.5 * args.bin, args.bin)
    labels = [f"{a * 1e3:.0f}" for a in edges[:-1]]
    head = ["| case | quantity | " + " | ".join(labels) + " |",
            "|---|---|" + "---|" * len(labels)]
    rows = []
    for name, c in curves.items():
        series, (tz, z50, z90), (te, elu) = c["series"], c["z"], c["elu"]
        for label, (t, y), scale, digits in (
                ("Δp (Pa)", series["dp"], 1.0, 3),
                ("bed height, monitor (mm)", series["bed"], 1e3, 3),
                ("median particle height (mm)", (tz, z50), 1e3, 3),
                ("90 % particle height (mm)", (tz, z90), 1e3, 3),
                ("mean CN", series["cn"], 1.0, 3),
                ("mass elutriated (fraction)", (te, elu), 1.0, 2)):
            rows.append(f"| {name} | {label} | " + " | ".join(
                fmt(v * scale, digits) for v in binned(t, y, edges)) + " |")

    lines = [
        "# The study bed's fluidization run on (study_long_fluidization.py)",
        "",
        "The study library's still cases (templates/library.toml, fidelity study: 8000 "
        "particles, 3 x 0.4 x 20 mm, 800 Pa, Uinlet 4 cm/s) run on with a still wall; "
        f"{args.bin * 1e3:g} ms means (columns: the bin's start, ms). Bed height: the "
        "bedHeight monitor; particle heights: the written clouds'. Cases: "
        + "; ".join(f"`{c}` ({len(curves[c.name]['z'][0])} written clouds, "
                    f"{curves[c.name]['z'][0][-1]:g} s)" for c in args.cases) + ".",
        "",
        *head,
        *rows,
        "",
        "## The stationarity check (doc/statistics.md) for a wall start t0",
        "",
        "Before t0: each quantity steady from (s; - not steady) over the fluidization "
        f"[0, t0). After t0: the same over the still bed's own window [t0, t0 + "
        f"{args.window * 1e3:g} ms), the check's steady part at least a quarter of it.",
        "",
        "| case | t0 (s) | " + " | ".join(f"{v} before" for v in QUANTITIES.values()) + " | "
        + " | ".join(f"{v} after" for v in QUANTITIES.values()) + " |",
        "|---|---|" + "---|" * (2 * len(QUANTITIES)),
        *judged,
        "",
        f"## Fluctuations and growth from {args.late:g} s",
        "",
        "Lag-1 autocorrelation of each quantity's batch means about their straight-line fit, "
        "for batches of " + ", ".join(f"{L * 1e3:g}" for L in BATCHES) + " ms (the check "
        "takes a tenth of the window as its batch and assumes the batch means independent: "
        "near 0), and the growth rate (mm/s, straight-line fit) of the bed height and of the "
        "particles' 90th-percentile and median heights.",
        "",
        "| case | " + " | ".join(f"{v} batches" for v in QUANTITIES.values())
        + " | bed height (mm/s) | 90 % height (mm/s) | median height (mm/s) |",
        "|---|" + "---|" * (len(QUANTITIES) + 3),
        *taus,
        "",
        "## Cost",
        "",
        "CPU seconds of the solver per simulated ms, per run leg (the two cases side by side "
        "on the two cores).",
        "",
        "| case | legs |",
        "|---|---|",
        *costs,
    ]
    RESULTS.mkdir(exist_ok=True)
    out = RESULTS / "study_long_fluidization.md"
    out.write_text("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    for name, c in curves.items():
        s = c["series"]
        fine = np.arange(0.0, end, 5e-3)
        mid = 0.5 * (fine[1:] + fine[:-1]) * 1e3
        axes[0, 0].plot(mid, binned(*s["dp"], fine), lw=1, label=name)
        axes[0, 1].plot(mid, np.array(binned(*s["bed"], fine)) * 1e3, lw=1, label=f"{name} monitor")
        tz, z50, z90 = c["z"]
        axes[0, 1].plot(tz * 1e3, z90 * 1e3, lw=1, ls="--", label=f"{name} 90 %")
        axes[0, 1].plot(tz * 1e3, z50 * 1e3, lw=1, ls=":", label=f"{name} median")
        axes[1, 0].plot(s["cn"][0] * 1e3, s["cn"][1], lw=1, label=name)
        axes[1, 1].plot(c["elu"][0] * 1e3, c["elu"][1], lw=1, label=name)
    for ax, label in zip(axes.flat, ("Δp (Pa), 5 ms means", "height (mm)", "mean CN",
                                     "mass elutriated (fraction)")):
        ax.set_ylabel(label)
        ax.legend(fontsize=6)
    for ax in axes[1]:
        ax.set_xlabel("t (ms)")
    fig.tight_layout()
    fig.savefig(RESULTS / "study_long_fluidization.png", dpi=110)
    print(f"study_long_fluidization: wrote {out} and .png", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
