#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): cost per fluid step of the barotropic gas against
the incompressible gas, on the same bed in one run.

Method
    The base template at smoke size (3 x 0.4 x 20 mm, 15 x 2 x 100 cells,
    1000 particles, the library's contact models and engine), 20 kHz,
    deltaT = 5e-6 s (10 steps per period), the vibration on from t = 0 at
    A = 20 um, and the same bed at rest (staticFvMesh), each with
    gasModel incompressible and barotropic (n = gamma). The four runs take
    turns, repeats times round, so a slow spell of the shared machine falls
    on all of them; per run, the solver's ExecutionTime from the end of the
    second step to the end, over the steps in between (wall_motion_cost.py's
    measure); the median of each configuration is reported, and its ratio to
    the incompressible gas on the same mesh.

Usage
    python tests/benchmarks/gas_model_cost.py [--steps N] [--repeats N] [--particles N]
Writes tests/benchmarks/results/gas_model_cost.csv and gas_model_cost.md.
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
STATIC = dict(meshMotion="staticFvMesh", amplitude=20e-6)
GASES = {"incompressible": dict(gasModel="incompressible"),
         "barotropic": dict(gasModel="barotropic", polytropicIndex=1.4)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--particles", type=int, default=1000)
    args = ap.parse_args()
    if args.steps < 10 or args.repeats < 1:
        ap.error("--steps must be at least 10 and --repeats at least 1")

    configs = {f"{mesh}, {gas}": {**motion, **over}
               for mesh, motion in (("vibrating", VIBRATING), ("static", STATIC))
               for gas, over in GASES.items()}
    with tempfile.TemporaryDirectory(prefix="gas_model_cost_") as tmp:
        cases = {name: make_case(Path(tmp), name, args.steps, params, {}, args.particles)
                 for name, params in configs.items()}
        runs = runs_in_turn(cases, args.repeats)

    rows = []
    for name in configs:
        mesh = name.split(",")[0]
        r = runs[name]
        rows.append({"config": name, "steps": args.steps,
                     "median_step_s": statistics.median(x["per_step"] for x in r),
                     "runs_step_s": " ".join(f"{x['per_step']:.4f}" for x in r),
                     "subcycles_per_step": r[0]["subcycles"], "mesh": mesh})
    for r in rows:
        ref = next(x for x in rows if x["mesh"] == r["mesh"] and x["config"].endswith("incompressible"))
        r["ratio_to_incompressible"] = r["median_step_s"] / ref["median_step_s"]

    RESULTS.mkdir(exist_ok=True)
    stem = "gas_model_cost" + ("" if args.particles == 1000 else f"_{args.particles}")
    with open(RESULTS / f"{stem}.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = [
        "# Cost per fluid step of the barotropic gas (gas_model_cost.py)",
        "",
        f"Base template at smoke size ({args.particles} particles, 3000 cells), 20 kHz / 20 um,"
        f" deltaT {DT:g} s, {args.steps} steps, median of {args.repeats} runs taken in turn"
        " (per run: the mean step after the second; solver CPU time, shared 2-core machine).",
        "",
        "| config | median s/step | runs | DEM sub-cycles/step | x incompressible |",
        "|---|---|---|---|---|",
    ]
    lines += [f"| {r['config']} | {r['median_step_s']:.4f} | {r['runs_step_s']} |"
              f" {r['subcycles_per_step']:.1f} | {r['ratio_to_incompressible']:.2f} |" for r in rows]
    (RESULTS / f"{stem}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
