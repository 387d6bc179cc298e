#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): cost per fluid step of the vibrating wall's mesh
motion (bar: a vibrating smoke case at most 1.5x the same static
case per fluid step, JKR contacts unchanged).

Method
    The base template (templates/fluidizedBed) at its smoke size (3 x 0.4 x
    20 mm, 15 x 2 x 100 cells, 1000 particles, JKR pair model and
    wallHertzMindlin, binnedCollision with Cartesian sub-cycles), 20 kHz,
    deltaT = 5e-6 s (10 steps per period), the vibration on from t = 0,
    six configurations:
      static   staticFvMesh (the wall never moves);
      still    dynamicMotionSolverFvMesh (ultrasonicWallMotion) with A = 0:
               the mesh is "changing" in every step (geometry, swept
               volumes) but nothing moves, so the contacts are those of the
               static run;
      vibrating dynamicMotionSolverFvMesh, A = 20 um;
    each moving one with particleTracking frozenMesh (the default: the DEM
    on the start-of-step mesh held still) and movingMesh (upstream's
    moving-tet tracking), and the vibrating one also with cellPointWeights
    moving (upstream: the cloud's cell-to-point weights renewed at every
    motion; the default keeps those of the mesh at rest). The cost per DEM
    sub-cycle separates the wall's effect on the sub-cycle count (a wall
    impact at 2 pi f A is shorter).
    Cost per fluid step: the solver's ExecutionTime from the end of the
    second step to the end of the run, over the steps in between. The
    configurations run in turn, repeats times round (so a slow spell of the
    shared machine falls on all of them), and the median of each is
    reported. binnedCollision's debug switch counts its list builds.
    With --perf (and `perf` installed), one more vibrating run is sampled
    (perf record --call-graph dwarf) and the inclusive share of the motion
    solver, of the mesh geometry update (fvMesh::movePoints), of the
    list builds and of the collisions is given.

Usage
    python tests/benchmarks/wall_motion_cost.py [--steps N] [--repeats N]
        [--particles N] [--frozen-only] [--perf]
Writes tests/benchmarks/results/wall_motion_cost.csv and wall_motion_cost.md
(wall_motion_cost_N.* for another particle count N).
"""
from __future__ import annotations

import argparse
import csv
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from contact_tools import set_control  # noqa: E402
from fbald.foam import foam_command, run_app  # noqa: E402
from fbald.parameters import set_parameters  # noqa: E402

TEMPLATE = ROOT / "templates" / "fluidizedBed"
RESULTS = HERE / "results"
DT = 5e-6
VIBRATING = dict(meshMotion="dynamicMotionSolverFvMesh", amplitude=20e-6)
STILL = dict(meshMotion="dynamicMotionSolverFvMesh", amplitude=0)
# name: (caseParameters, controlDict entries)
CONFIGS = {
    "static": (dict(meshMotion="staticFvMesh", amplitude=20e-6), {}),
    "still": (STILL, {}),
    "vibrating": (VIBRATING, {}),
    "vibrating, cellPointWeights moving": (VIBRATING, dict(cellPointWeights="moving")),
    "still, movingMesh tracking": (STILL, dict(particleTracking="movingMesh")),
    "vibrating, movingMesh tracking": (VIBRATING, dict(particleTracking="movingMesh")),
}
PERF_GROUPS = {
    "mesh motion solve": r"(displacementLaplacianFvMotionSolver|ultrasonicWallMotionSolver)::solve",
    "mesh geometry (fvMesh::movePoints)": r"fvMesh::movePoints",
    "swept volumes (primitiveMesh::movePoints)": r"primitiveMesh::movePoints",
    "cell-to-point weights renewed": r"volPointInterpolation::movePoints",
    "GAMG agglomeration built": r"GAMGAgglomeration::New",
    "moving-mesh parcel position": r"particle::movingTetGeometry",
    "binnedCollision list builds": r"BinnedCollision<.*>::buildLists",
    "collisions (BinnedCollision::collide)": r"BinnedCollision<.*>::collide\b",
    "pressure solve": r"fvMatrix<double>::solveSegregated\b",
}


def make_case(root: Path, name: str, steps: int, params: dict,
              control: dict, particles: int) -> Path:
    case = root / name.replace(",", "").replace(" ", "_")
    shutil.copytree(TEMPLATE, case)
    set_parameters(case, frequency=20e3, vibrationStart=0, deltaT=DT,
                   nParticles=particles,
                   endTime=steps * DT, writeInterval=steps * DT, **params)
    set_control(case, **control)
    cd = case / "system" / "controlDict"
    cd.write_text(cd.read_text() + "\nDebugSwitches { binnedCollision 1; }\n")
    run_app("blockMesh", case)
    run_app("fbald", case, "packing", ".")
    return case


def clean(case: Path) -> None:
    for p in case.iterdir():
        try:
            if float(p.name) > 0:
                shutil.rmtree(p)
        except ValueError:
            pass
    shutil.rmtree(case / "postProcessing", ignore_errors=True)


def step_costs(log: Path) -> dict:
    text = log.read_text()
    t = np.array([float(v) for v in re.findall(r"^ExecutionTime = (\S+) s", text, re.M)])
    steps = len(re.findall(r"^Time = ", text, re.M))
    sub = [int(v) for v in re.findall(r"^\s+(\d+) move-collide subCycles", text, re.M)]
    builds = re.findall(r"binnedCollision: (wall )?list build", text)
    return {
        # ExecutionTime has 0.01 s resolution: the mean step after the second
        "per_step": float((t[-1] - t[1]) / (t.size - 2)),
        "subcycles": float(np.mean(sub)) if sub else 1.0,
        "pair_builds_per_step": sum(1 for b in builds if not b) / max(steps, 1),
        "wall_builds_per_step": sum(1 for b in builds if b) / max(steps, 1),
    }


def runs_in_turn(cases: dict[str, Path], repeats: int) -> dict[str, list[dict]]:
    """Run each case ``repeats`` times, the cases taking turns so that a slow
    spell of the shared machine falls on all of them; each run's
    step_costs."""
    runs = {name: [] for name in cases}
    for k in range(repeats):
        for name, case in cases.items():
            clean(case)
            log = run_app("ultrasonicDPMFoam", case, log=f"log.run{k}")
            runs[name].append(step_costs(log))
            print(f"{name} run {k + 1}/{repeats}: {runs[name][-1]['per_step']:.4f} s/step",
                  flush=True)
    return runs


def perf_shares(case: Path) -> dict | None:
    if shutil.which("perf") is None:
        return None
    clean(case)
    data = case / "perf.data"
    proc = foam_command(f"perf record -F 250 --call-graph dwarf,8192 -o {data}"
                        " ultrasonicDPMFoam > log.perf 2>&1", cwd=case)
    if proc.returncode != 0 or not data.exists():
        return None
    rep = subprocess.run(["perf", "report", "-i", str(data), "--children",
                          "--sort", "symbol", "--stdio", "-g", "none"],
                         capture_output=True, text=True).stdout
    shares = {}
    for label, pattern in PERF_GROUPS.items():
        best = 0.0
        for line in rep.splitlines():
            m = re.match(r"\s*([\d.]+)%\s+[\d.]+%\s+\[\.\]\s+(.*)", line)
            if m and re.search(pattern, m.group(2)):
                best = max(best, float(m.group(1)))
        shares[label] = best
    data.unlink()
    return shares


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--particles", type=int, default=1000,
                    help="particles in the bed (1000: the smoke size; the"
                         " paper's bed has 43,000 on this mesh)")
    ap.add_argument("--frozen-only", action="store_true",
                    help="leave out upstream's movingMesh tracking")
    ap.add_argument("--perf", action="store_true",
                    help="also sample one vibrating run with perf")
    args = ap.parse_args()

    rows = []
    with tempfile.TemporaryDirectory(prefix="wall_motion_cost_") as tmp:
        root = Path(tmp)
        configs = {k: v for k, v in CONFIGS.items()
                   if args.frozen_only is False or "movingMesh" not in k}
        cases = {name: make_case(root, name, args.steps, *conf, args.particles)
                 for name, conf in configs.items()}
        runs = runs_in_turn(cases, args.repeats)
        for name in cases:
            r = runs[name]
            rows.append({
                "config": name,
                "steps": args.steps,
                "median_step_s": statistics.median(x["per_step"] for x in r),
                "runs_step_s": " ".join(f"{x['per_step']:.4f}" for x in r),
                "subcycles_per_step": r[0]["subcycles"],
                "pair_builds_per_step": r[0]["pair_builds_per_step"],
                "wall_builds_per_step": r[0]["wall_builds_per_step"],
            })
        shares = perf_shares(cases["vibrating"]) if args.perf else None

    base = rows[0]["median_step_s"]
    base_sub = base / rows[0]["subcycles_per_step"]
    for r in rows:
        r["ratio_to_static"] = r["median_step_s"] / base
        # the wall's speed shortens the Hertz impact time, so a vibrating
        # step has more DEM sub-cycles: the cost per sub-cycle separates that
        r["ratio_per_subcycle"] = (r["median_step_s"] / r["subcycles_per_step"]) / base_sub

    RESULTS.mkdir(exist_ok=True)
    stem = "wall_motion_cost" + ("" if args.particles == 1000 else f"_{args.particles}")
    with open(RESULTS / f"{stem}.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    lines = [
        "# Cost per fluid step of the vibrating wall (wall_motion_cost.py)",
        "",
        f"Base template at smoke size ({args.particles} particles, 3000 cells), 20 kHz,"
        f" deltaT {DT:g} s, {args.steps} steps, median of {args.repeats} runs taken in turn"
        " (per run: mean step after the second; solver CPU time). Bar: vibrating <= 1.5x static.",
        "",
        "| config | median s/step | runs | DEM sub-cycles/step | list builds/step (pair, wall only) | x static | x static per sub-cycle |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['config']} | {r['median_step_s']:.4f} | {r['runs_step_s']} |"
                     f" {r['subcycles_per_step']:.1f} | {r['pair_builds_per_step']:.2f}, {r['wall_builds_per_step']:.2f} |"
                     f" {r['ratio_to_static']:.2f} | {r['ratio_per_subcycle']:.2f} |")
    lines.append("")
    if shares:
        lines += ["Share of the vibrating run's samples (perf, inclusive):", "",
                  "| part | share of run |", "|---|---|"]
        lines += [f"| {k} | {v:.1f} % |" for k, v in shares.items()]
    else:
        lines.append("perf not available: no split of the vibrating cost.")
    (RESULTS / f"{stem}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
