#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): do the study library's windows settle if the wall
vibrates longer?

Method
    The study library run on past its endTime: set endTime in
    templates/library.toml's [fidelity.study] (and in each case's
    system/caseParameters where the cases already hold results) and run
    ./Allrun -fidelity study; every case resumes from its latest written
    time, and fbald run accepts an endTime past it. This reads the saved
    results folder of that run (fbald results save: results/study/) and
    tabulates, per case, the monitors' bed height and the written times'
    mean CN in 10 ms means from the wall's start, and the report's
    stationarity verdicts (when each quantity became steady, the window's
    start) and the claims' verdicts. --against, a results folder of the
    shorter run, checks that the longer one reproduces it up to its end
    (every written time's statistics).

Usage
    python tests/benchmarks/study_long_window.py --from RESULTS [--against results/study]
        [--bin 0.01]
Writes tests/benchmarks/results/study_long_window.md and .png.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from fbald.parameters import read_parameters  # noqa: E402
from fbald.post.case import bed_height_series  # noqa: E402

RESULTS = HERE / "results"
QUANTITIES = {"dp": "Δp", "bed": "bed height", "cn": "mean CN"}


def bed_height(case: Path) -> pd.DataFrame:
    """The bedHeight monitor as the report reads it, mm."""
    bed = bed_height_series(case, read_parameters(case))
    return bed.assign(height=bed["height"] * 1e3)


def binned(t: np.ndarray, y: np.ndarray, edges: np.ndarray) -> list[float]:
    return [float(np.mean(y[(t >= a) & (t < b)])) if np.any((t >= a) & (t < b)) else float("nan")
            for a, b in zip(edges[:-1], edges[1:])]


def reproduces(long: Path, short: Path) -> str:
    """Whether the longer run's per-time statistics equal the shorter run's up
    to the shorter's end, case by case."""
    out = []
    for case in sorted(p for p in short.iterdir() if (p / "series.csv").is_file()):
        a = pd.read_csv(case / "series.csv")
        b = pd.read_csv(long / case.name / "series.csv")
        b = b[b["time"] <= a["time"].max() * (1 + 1e-12)].reset_index(drop=True)
        same = a.shape == b.shape and np.array_equal(a.to_numpy(), b.to_numpy(), equal_nan=True)
        out.append(f"{case.name} {'identical' if same else 'DIFFERS'} ({len(a)} times)")
    return "; ".join(out)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--from", dest="src", type=Path, required=True,
                    help="the saved results folder of the longer run")
    ap.add_argument("--against", type=Path, help="the shorter run's results folder")
    ap.add_argument("--bin", type=float, default=0.01, help="bin width, s (default 0.01)")
    args = ap.parse_args()
    if not (args.src / "claims.md").is_file():
        print(f"study_long_window: {args.src} has no claims.md; allowed: a folder written by "
              f"fbald results save and fbald report", file=sys.stderr)
        return 2

    cases = sorted(p for p in args.src.iterdir() if (p / "analysis.json").is_file())
    start = min(float(read_parameters(c)["vibrationStart"]) for c in cases)
    end = max(json.loads((c / "analysis.json").read_text())["time"] for c in cases)
    edges = np.arange(start, end + 0.5 * args.bin, args.bin)
    labels = [f"{a * 1e3:.0f}" for a in edges[:-1]]

    rows_h, rows_cn, rows_v = [], [], []
    curves = {}
    for case in cases:
        a = json.loads((case / "analysis.json").read_text())
        bed = bed_height(case)
        series = pd.read_csv(case / "series.csv")
        curves[case.name] = bed
        rows_h.append(f"| {case.name} | " + " | ".join(
            f"{v:.2f}" for v in binned(bed["time"].to_numpy(), bed["height"].to_numpy(), edges)) + " |")
        rows_cn.append(f"| {case.name} | " + " | ".join(
            f"{v:.2f}" for v in binned(series["time"].to_numpy(), series["mean_cn"].to_numpy(),
                                       edges)) + " |")
        since = a["window"]["since"]
        span = a["window"]["span_start"]
        cells = [("-" if since.get(k) is None else f"{since[k]:.3f}") for k in QUANTITIES]
        win = a["window"]["start"]
        span_text = "0 (still wall)" if not np.isfinite(span) else f"{span:.3f}"
        rows_v.append(f"| {case.name} | {span_text} | " + " | ".join(cells)
                      + f" | {'not steady' if win is None else f'{win:.3f}'} |")

    claims = (args.src / "claims.md").read_text()
    verdicts = re.findall(r"\| (agrees|disagrees|cannot tell) \|", claims)
    counts = {v: verdicts.count(v) for v in ("agrees", "disagrees", "cannot tell")}
    steady = sum("not steady" not in r for r in rows_v)

    lines = [
        "# The study library with a longer vibration (study_long_window.py)",
        "",
        f"The study library (templates/library.toml, fidelity study) run on to {end:g} s: "
        f"the wall from {start:g} s, so {1e3 * (end - start):.0f} ms of vibration. Read from "
        f"`{args.src}`. Bed height (mm): the bedHeight monitor (top of the highest cell above "
        f"solid fraction 0.1), mean CN: the written times', both in {args.bin * 1e3:g} ms means "
        "from the wall's start (columns: the bin's start, ms).",
        "",
        "## Bed height (mm)",
        "",
        "| case | " + " | ".join(labels) + " |",
        "|---|" + "---|" * len(labels),
        *rows_h,
        "",
        "## Mean CN",
        "",
        "| case | " + " | ".join(labels) + " |",
        "|---|" + "---|" * len(labels),
        *rows_cn,
        "",
        "## Stationarity (doc/statistics.md), per case",
        "",
        "Span judged from (s), each quantity steady from (s; - not steady), the statistics "
        "window's start.",
        "",
        "| case | span from | " + " | ".join(QUANTITIES.values()) + " | window from |",
        "|---|---|---|---|---|---|",
        *rows_v,
        "",
        f"Steady windows: {steady} of {len(rows_v)}. Claims: {counts['agrees']} agree, "
        f"{counts['disagrees']} disagree, {counts['cannot tell']} cannot tell.",
    ]
    if args.against:
        lines += ["", f"Against `{args.against}` (the shorter run, every written time's "
                  f"statistics): {reproduces(args.src, args.against)}."]
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "study_long_window.md").write_text("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, bed in curves.items():
        t = bed["time"].to_numpy()
        keep = t >= start - 0.02
        # 1 ms means: the monitor is quantized to the cell height
        tb = np.arange(t[keep][0], t[keep][-1], 1e-3)
        ax.plot(tb[:-1] * 1e3, binned(t, bed["height"].to_numpy(), tb), label=name, lw=1)
    ax.axvline(start * 1e3, color="k", lw=0.8, ls="--")
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("bed height (mm), 1 ms means")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(RESULTS / "study_long_window.png", dpi=110)
    print(f"study_long_window: wrote {RESULTS / 'study_long_window.md'} and .png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
