#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): cost per fluid step of the smoothed coupling
against the unsmoothed one, on the same bed in one run.

Method
    The base template at smoke size (3 x 0.4 x 20 mm, 1000 particles, the
    library's contact models and engine), vibrating at 20 kHz / 20 um from
    t = 0 with the barotropic gas (the library's vibrating cases), deltaT
    5e-6 s, on the template's cells (0.2 mm, 5 particle diameters) and on
    isotropic cells of 3 d; each with couplingSmoothing none and diffusion
    at each bandwidth asked for (default 3 and 6 d, the parcels seeing the
    smoothed gas velocity: the explicit sweeps per direction grow as the
    bandwidth squared over the cell size squared). The runs
    take turns, repeats times round; per run the solver's ExecutionTime
    from the end of the second step to the end over the steps between
    (wall_motion_cost.py's measure); medians, and each diffusion median over
    the none median on the same mesh.

Usage
    python tests/benchmarks/smoothing_cost.py [--steps N] [--repeats N] [--bandwidths 3 6]
Writes tests/benchmarks/results/smoothing_cost.csv and smoothing_cost.md.
"""
from __future__ import annotations

import argparse
import csv
import statistics
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from wall_motion_cost import DT, RESULTS, make_case, runs_in_turn  # noqa: E402

D = 40e-6
VIBRATING = dict(meshMotion="dynamicMotionSolverFvMesh", amplitude=20e-6,
                 gasModel="barotropic")
MESHES = {"cells 5 d (15 x 2 x 20+80)": {},
          "cells 3 d (25 x 3 x 33+134)": dict(nx=25, ny=3, nzVibrating=33, nzAbove=134)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--bandwidths", type=float, nargs="+", default=[3.0, 6.0],
                    help="diffusion bandwidths in particle diameters")
    args = ap.parse_args()
    if args.steps < 10 or args.repeats < 1:
        ap.error("--steps must be at least 10 and --repeats at least 1")
    if min(args.bandwidths) <= 0:
        ap.error("--bandwidths must be positive (particle diameters)")
    smoothing = {"none": dict(couplingSmoothing="none")}
    smoothing |= {f"diffusion {b:g} d": dict(couplingSmoothing="diffusion", smoothingBandwidth=b)
                  for b in args.bandwidths}

    configs = {f"{mesh}, {name}": {**VIBRATING, **m, **s}
               for mesh, m in MESHES.items() for name, s in smoothing.items()}
    with tempfile.TemporaryDirectory(prefix="smoothing_cost_") as tmp:
        cases = {name: make_case(Path(tmp), name, args.steps, params, {}, 1000)
                 for name, params in configs.items()}
        runs = runs_in_turn(cases, args.repeats)

    rows = []
    for name in configs:
        mesh, setting = name.rsplit(", ", 1)
        r = runs[name]
        rows.append({"mesh": mesh, "smoothing": setting, "steps": args.steps,
                     "median_step_s": statistics.median(x["per_step"] for x in r),
                     "runs_step_s": " ".join(f"{x['per_step']:.4f}" for x in r)})
    for r in rows:
        ref = next(x for x in rows if x["mesh"] == r["mesh"] and x["smoothing"] == "none")
        r["ratio_to_none"] = r["median_step_s"] / ref["median_step_s"]

    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / "smoothing_cost.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = [
        "# Cost per fluid step of the smoothed coupling (smoothing_cost.py)",
        "",
        f"Base template at smoke size (1000 particles), 20 kHz / 20 um from t = 0, barotropic "
        f"gas, deltaT {DT:g} s, {args.steps} steps, median of {args.repeats} runs taken in turn "
        "(per run: the mean step after the second; solver time, shared 2-core machine). "
        "Diffusion at the bandwidth its row names (kernel standard deviation), the parcels "
        "seeing the smoothed gas velocity.",
        "",
        "| mesh | smoothing | median s/step | runs | x none |",
        "|---|---|---|---|---|",
    ]
    lines += [f"| {r['mesh']} | {r['smoothing']} | {r['median_step_s']:.4f} | {r['runs_step_s']} |"
              f" {r['ratio_to_none']:.2f} |" for r in rows]
    (RESULTS / "smoothing_cost.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
