#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): does the quick bed reach a steady fluidized state?

Method
    The mesh sweep's quick bed (mesh_convergence.py: 4000 particles in 1.5 x
    0.4 x 10 mm, the packed lattice with 5 % vacancies, smoothing diffusion
    at --bandwidth d) on cells of --cells d, fluidized for --span seconds
    (the wall starts after it), a cloud written every 0.2 ms. At each
    written time: the bed height (twice the median particle height), the
    mean CN, P(CN = 0) and the mean agglomerate size (particles over
    agglomerates); each series judged by the stationarity check
    (fbald.post.stationarity.steady_since) and binned in 2 ms means.

Usage
    python tests/benchmarks/quick_bed_span.py [--span 0.09] [--cells 5]
        [--seed 1] [--bandwidth 6] [--from FOLDER]
--from analyses a finished run's case folder instead of running one.
Writes tests/benchmarks/results/quick_bed_span.csv and .md.
"""
from __future__ import annotations

import argparse
import csv
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))
sys.path.insert(0, str(HERE))

import numpy as np  # noqa: E402

import mesh_convergence as mc  # noqa: E402
from speed_error import solver_id  # noqa: E402
from sweep_runs import run_sweep  # noqa: E402

from fbald.parameters import read_parameters  # noqa: E402
from fbald.post import readers, stationarity  # noqa: E402
from fbald.post.contacts import separation_overlap_of  # noqa: E402

RESULTS = HERE / "results"
SERIES = {"bed_height": "bed height (mm)", "mean_cn": "mean CN", "p_cn0": "P(CN=0)",
          "mean_agglomerate": "mean agglomerate (particles)"}
BIN = 2e-3


def run(span: float, cells: float, seed: int, bandwidth: float) -> Path:
    """The quick bed fluidized for ``span`` on cells of ``cells`` d; its folder."""
    protocol = dict(vibrationStart=span, writeInterval=2e-4, packingVacancies=0.05)
    pts = [p for p in mc.points("quick", [cells], bandwidth, ("diffusion",), protocol=protocol)
           if p.params["packingSeed"] == seed]
    scratch = Path(tempfile.mkdtemp(prefix="quick_bed_span_"))
    row = run_sweep("quick", scratch, pts, keep=True, progress=lambda s: print(s, flush=True),
                    measured=lambda f: dict.fromkeys(mc.STATS, float("nan")))[0]
    if row.get("note"):
        raise RuntimeError(row["note"])
    print(f"CPU {row['cpu_s']:.0f} s")
    return scratch / "quick_00"


def series(folder: Path) -> dict:
    """Each written time's statistics, up to the wall's start."""
    p = read_parameters(folder)
    sep = separation_overlap_of(p)
    out = {"time": [], **{k: [] for k in SERIES}}
    for t in readers.cloud_times(folder):
        if float(t) > p["vibrationStart"] + 1e-12:
            continue
        out["time"].append(float(t))
        for k, v in mc.snapshot_statistics(folder, t, sep).items():
            out[k].append(v)
    out["bed_height"] = [1e3 * h for h in out["bed_height"]]
    return {k: np.asarray(v) for k, v in out.items()}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--span", type=float, default=0.09, help="fluidization span (s)")
    ap.add_argument("--cells", type=float, default=5.0, help="cell size in particle diameters")
    ap.add_argument("--seed", type=int, default=1, help="packing seed")
    ap.add_argument("--bandwidth", type=float, default=6.0,
                    help="smoothing bandwidth in particle diameters")
    ap.add_argument("--from", dest="folder", type=Path, help="analyse this finished run")
    args = ap.parse_args()
    folder = args.folder or run(args.span, args.cells, args.seed, args.bandwidth)
    s = series(folder)
    t = s["time"]
    since = {k: stationarity.steady_since(t, s[k]) for k in SERIES}
    edges = np.arange(0.0, t[-1] + 1e-12, BIN)
    rows = []
    for a in edges[:-1]:
        w = (t >= a) & (t < a + BIN)
        rows.append({"from_ms": a * 1e3, **{k: float(s[k][w].mean()) for k in SERIES}})
    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / "quick_bed_span.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=["from_ms", *SERIES])
        w.writeheader()
        w.writerows(rows)
    p = read_parameters(folder)
    md = ["# The quick bed fluidized for a long span", "",
          f"Solver build: {solver_id()}.", "",
          f"The mesh sweep's quick bed ({p['nParticles']} particles, {p['Lx'] * 1e3:g} x "
          f"{p['Ly'] * 1e3:g} x {p['Lz'] * 1e3:g} mm, packing seed {p['packingSeed']}, "
          f"{p['nx']} x {p['ny']} x {p['nzVibrating']}+{p['nzAbove']} cells, smoothing "
          f"{p['couplingSmoothing']} at {p['smoothingBandwidth']:g} d) fluidized to "
          f"{p['vibrationStart'] * 1e3:g} ms, a cloud every {p['writeInterval'] * 1e3:g} ms. "
          "Steady from: fbald.post.stationarity.steady_since over the whole span "
          "(none: no start leaves a steady rest). 2 ms means:", "",
          "| statistic | steady from (ms) |", "|---|---|"]
    md += [f"| {name} | {'none' if since[k] is None else f'{since[k] * 1e3:.1f}'} |"
           for k, name in SERIES.items()]
    md += ["", "| from (ms) | " + " | ".join(SERIES.values()) + " |",
           "|---|" + "---|" * len(SERIES)]
    md += [f"| {r['from_ms']:g} | " + " | ".join(f"{r[k]:.4g}" for k in SERIES) + " |"
           for r in rows]
    (RESULTS / "quick_bed_span.md").write_text("\n".join(md) + "\n")
    print(f"wrote {RESULTS / 'quick_bed_span.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
