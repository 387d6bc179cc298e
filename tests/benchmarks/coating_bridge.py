#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): the site-density scale c that brings a long
precursor pulse into a short run, against the physical sites (c = 1).

Method
    The small bed of tests/test_coating.py (a 2 mm column of 0.2 mm cells,
    120 particles, 0.04 m/s, the wall at rest), a precursor of 10 Pa fed
    from t = 0, sticking probability 0.01, the JKR contact caps. With the
    sites scaled by c the run covers c T of a pulse T: the coverage of the
    scaled run at c t stands for the physical one at t. Each c runs to c T;
    the mean, the 5th percentile and the coefficient of variation of the
    coverage, and the utilization (taken up over fed), are read at the
    scaled times s = t/T = 1/4, 1/2, 3/4, 1 and set against c = 1's.
    Where the scaled uptake time c tau (tau the free particle's, 3.8 ms)
    comes near the gas's transport times in the bed (diffusion over the
    column L^2/D = 2.3 ms), the scaled runs part from the physical one.

Usage
    python tests/benchmarks/coating_bridge.py [--end T] [--scales c1,c2,...]
Writes tests/benchmarks/results/coating_bridge.csv and coating_bridge.md.
"""
from __future__ import annotations

import argparse
import csv
import re
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"

from fbald.foam import ROOT, run_app  # noqa: E402
from fbald.parameters import set_parameters  # noqa: E402

TEMPLATE = ROOT / "templates" / "fluidizedBed"
FLOAT = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
BED = dict(Lz=2e-3, vibratingHeight=1e-3, nzVibrating=5, nzAbove=5, nParticles=120,
           amplitude=0, meshMotion="staticFvMesh", deltaT=1e-5)
COATING = ("FoamFile {{ version 2.0; format ascii; class dictionary; object coatingProperties; }}\n"
           "coating chemisorption;\nchemisorptionCoeffs {{ partialPressure 10; pulseDuration 1;"
           " stickingProbability 0.01; capRadius 1.27e-6; siteDensityScale {c}; }}\n")
FRACTIONS = (0.25, 0.5, 0.75, 1.0)


def read_list(path: Path) -> np.ndarray:
    body = path.read_text()
    body = body[body.index("}") + 1:]
    m = re.search(r"(\d+)\s*\(([^)]*)\)", body, re.S)
    return np.array(m.group(2).split(), dtype=float)


def balance(log: Path) -> dict:
    """time -> (fed, taken) from the solver log."""
    out, t = {}, None
    pat = re.compile(rf"Precursor fed = ({FLOAT}) kg, left = {FLOAT} kg, taken up = ({FLOAT}) kg")
    for line in log.read_text().splitlines():
        if line.startswith("Time = "):
            t = float(line.split("=")[1])
        m = pat.match(line)
        if m:
            out[round(t, 12)] = tuple(map(float, m.groups()))
    return out


def run_scale(root: Path, c: float, end: float) -> list[dict]:
    case = root / f"c{c:g}"
    shutil.copytree(TEMPLATE, case, ignore=shutil.ignore_patterns("Allrun", "Allclean"))
    t_end = c * end
    steps = round(t_end / BED["deltaT"])
    set_parameters(case, **BED, endTime=steps * BED["deltaT"],
                   writeInterval=steps * BED["deltaT"] / len(FRACTIONS))
    (case / "constant" / "coatingProperties").write_text(COATING.format(c=c))
    run_app("blockMesh", case)
    run_app("fbald", case, "packing", ".")
    log = run_app("ultrasonicDPMFoam", case)
    bal = balance(log)
    rows = []
    for s in FRACTIONS:
        t = round(s * steps) * BED["deltaT"]
        theta = read_list(case / f"{t:g}" / "lagrangian" / "kinematicCloud" / "coverage")
        fed, taken = bal[round(t, 12)]
        rows.append({"scale": c, "s": s, "time_s": t, "mean": theta.mean(),
                     "p5": float(np.percentile(theta, 5)),
                     "cv": theta.std() / theta.mean() if theta.mean() > 0 else float("nan"),
                     "utilization": taken / fed})
    print(f"c = {c:g}: " + ", ".join(f"s {r['s']:.2f} mean {r['mean']:.4f} p5 {r['p5']:.4f} "
                                     f"util {r['utilization']:.4f}" for r in rows), flush=True)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--end", type=float, default=8e-3, help="the physical pulse T [s]")
    ap.add_argument("--scales", default="1,0.5,0.25,0.125")
    args = ap.parse_args()
    scales = [float(v) for v in args.scales.split(",")]
    if 1.0 not in scales or any(not 0 < c <= 1 for c in scales):
        ap.error("--scales: values in (0, 1], 1 among them")
    rows = []
    with tempfile.TemporaryDirectory(prefix="coating_bridge_") as tmp:
        for c in scales:
            rows += run_scale(Path(tmp), c, args.end)
    ref = {r["s"]: r for r in rows if r["scale"] == 1.0}
    for r in rows:
        r["mean_minus_physical"] = r["mean"] - ref[r["s"]]["mean"]
        r["p5_minus_physical"] = r["p5"] - ref[r["s"]]["p5"]
        r["utilization_minus_physical"] = r["utilization"] - ref[r["s"]]["utilization"]
    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / "coating_bridge.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = ["# Site-density scale against the physical sites (coating_bridge.py)", "",
             f"Small bed (120 particles, 2 mm column, 0.04 m/s, wall at rest), 10 Pa of TMA "
             f"from t = 0, s0 = 0.01, JKR caps; physical pulse T = {args.end:g} s, each scale c "
             "run to c T; values at the scaled time s = t/(c T); one run each, shared 2-core "
             "machine.", "",
             "| c | s | mean coverage | 5th percentile | CV | utilization | mean - physical | "
             "p5 - physical | utilization - physical |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['scale']:g} | {r['s']:.2f} | {r['mean']:.4f} | {r['p5']:.4f} | "
                     f"{r['cv']:.3f} | {r['utilization']:.4f} | {r['mean_minus_physical']:+.4f} | "
                     f"{r['p5_minus_physical']:+.4f} | {r['utilization_minus_physical']:+.4f} |")
    (RESULTS / "coating_bridge.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
