#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): cost per fluid step of the precursor and the
coverage (coating chemisorption) against the same run without them.

Method
    The base template on the study's mesh (3 x 0.4 x 20 mm, 15 x 2 x 100
    cells) with 1000, 4000 and 8000 particles (the smoke, quick and study
    counts; the library's contact models and engine), 20 kHz,
    deltaT = 5e-6 s, the vibration on from t = 0 at A = 20 um, without
    constant/coatingProperties and with coating chemisorption (a pulse of
    10 Pa over the whole run, the JKR contact caps). The runs take turns,
    repeats times round; per run, the solver's ExecutionTime from the end of
    the second step to the end, over the steps in between
    (wall_motion_cost.py's measure); the median of each is reported, and
    its ratio to the run without coating.

Usage
    python tests/benchmarks/coating_cost.py [--steps N] [--repeats N] [--particles N ...]
Writes tests/benchmarks/results/coating_cost.csv and coating_cost.md.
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

VIBRATING = dict(meshMotion="dynamicMotionSolverFvMesh", amplitude=20e-6)
COATING = """FoamFile { version 2.0; format ascii; class dictionary; object coatingProperties; }
coating chemisorption;
chemisorptionCoeffs { partialPressure 10; pulseDuration 1; capRadius 1.27e-6; }
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--particles", type=int, nargs="+", default=[1000, 4000, 8000])
    args = ap.parse_args()
    if args.steps < 10 or args.repeats < 1 or min(args.particles) < 1:
        ap.error("--steps must be at least 10, --repeats and --particles at least 1")

    names = ("no coating", "chemisorption")
    rows = []
    for n in args.particles:
        print(f"{n} particles", flush=True)
        with tempfile.TemporaryDirectory(prefix="coating_cost_") as tmp:
            cases = {name: make_case(Path(tmp), name, args.steps, VIBRATING, {}, n)
                     for name in names}
            (cases["chemisorption"] / "constant" / "coatingProperties").write_text(COATING)
            runs = runs_in_turn(cases, args.repeats)
        size = [{"config": name, "steps": args.steps, "particles": n,
                 "median_step_s": statistics.median(x["per_step"] for x in runs[name]),
                 "runs_step_s": " ".join(f"{x['per_step']:.4f}" for x in runs[name])}
                for name in names]
        for r in size:
            r["ratio_to_no_coating"] = r["median_step_s"] / size[0]["median_step_s"]
        rows += size

    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / "coating_cost.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = ["# Cost per fluid step of the precursor and the coverage (coating_cost.py)", "",
             "Base template on the study's mesh (3 x 0.4 x 20 mm, 15 x 2 x 100 = 3000 cells) "
             f"with {', '.join(str(n) for n in args.particles)} particles (the smoke, quick "
             "and study counts are 1000, 4000, 8000), 20 kHz / "
             f"20 um, deltaT {DT:g} s, {args.steps} steps, median of {args.repeats} runs taken "
             "in turn (per run: the mean step after the second; solver ExecutionTime, shared "
             "2-core machine, one small timing).", "",
             "| particles | config | median s/step | runs | x no coating |",
             "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['particles']} | {r['config']} | {r['median_step_s']:.4f} | "
                     f"{r['runs_step_s']} | {r['ratio_to_no_coating']:.2f} |")
    (RESULTS / "coating_cost.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
