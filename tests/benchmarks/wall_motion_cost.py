#!/usr/bin/env python
"""Benchmark (not a test): cost per fluid step of the vibrating wall's mesh
motion (issue 4, bar: a vibrating smoke case at most 1.5x the same static
case per fluid step, JKR contacts unchanged).

Method
    The base template (templates/fluidizedBed) at its smoke size (3 x 0.4 x
    20 mm, 15 x 2 x 100 cells, 1000 particles, JKR pair model and
    wallHertzMindlin), 20 kHz, deltaT = 5e-6 s (10 steps per period), the
    vibration on from t = 0, five configurations:
      static   staticFvMesh (the wall never moves);
      still    dynamicMotionSolverFvMesh with A = 0: the mesh is "changing"
               in every step (motion solve, geometry) but nothing moves, so
               the DEM sub-cycles match the static run;
      vibrating dynamicMotionSolverFvMesh, A = 20 um;
    each moving one with particleTracking frozenMesh (the default: the DEM
    on the start-of-step mesh held still) and movingMesh (upstream's
    moving-tet tracking). The cost per DEM sub-cycle separates the wall's
    effect on the sub-cycle count (its speed shortens the Hertz time).
    Cost per fluid step: the solver's ExecutionTime from the end of the
    second step to the end of the run, over the steps in between; each
    configuration run 3 times, the median of the three is reported.
    With --perf (and `perf` installed), one more vibrating run is sampled (perf record
    --call-graph dwarf) and the share of samples under
    InteractionLists::buildInteractionLists (the "Mesh changing, rebuilding
    InteractionLists from scratch" rebuild), under particle::movingTetGeometry
    (a parcel's position on a moving mesh, recomputed from old and new
    points at every call) and under the motion solver is given.

Usage
    python tests/benchmarks/wall_motion_cost.py [--steps N] [--repeats N] [--perf]
Writes tests/benchmarks/results/wall_motion_cost.csv and wall_motion_cost.md.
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
# name: (caseParameters, controlDict particleTracking)
CONFIGS = {
    "static": (dict(meshMotion="staticFvMesh", amplitude=20e-6), "frozenMesh"),
    "still": (dict(meshMotion="dynamicMotionSolverFvMesh", amplitude=0), "frozenMesh"),
    "vibrating": (dict(meshMotion="dynamicMotionSolverFvMesh", amplitude=20e-6),
                  "frozenMesh"),
    "still, movingMesh tracking": (dict(meshMotion="dynamicMotionSolverFvMesh",
                                        amplitude=0), "movingMesh"),
    "vibrating, movingMesh tracking": (dict(meshMotion="dynamicMotionSolverFvMesh",
                                            amplitude=20e-6), "movingMesh"),
}
PERF_GROUPS = {
    "InteractionLists rebuild": "InteractionLists<.*>::buildInteractionLists",
    "moving-mesh parcel position": r"particle::movingTetGeometry",
    "mesh motion solve": r"displacementLaplacianFvMotionSolver::solve",
    "collision (PairCollision::collide)": r"PairCollision<.*>::collide\b",
}


def make_case(root: Path, name: str, steps: int, params: dict,
              tracking: str) -> Path:
    case = root / name.replace(",", "").replace(" ", "_")
    shutil.copytree(TEMPLATE, case)
    set_parameters(case, frequency=20e3, vibrationStart=0, deltaT=DT,
                   endTime=steps * DT, writeInterval=steps * DT, **params)
    set_control(case, particleTracking=tracking)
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
    rebuilds = text.count("rebuilding InteractionLists")
    return {
        # ExecutionTime has 0.01 s resolution: the mean step after the second
        "per_step": float((t[-1] - t[1]) / (t.size - 2)),
        "subcycles": float(np.mean(sub)) if sub else 1.0,
        "rebuilds_per_step": rebuilds / max(steps, 1),
    }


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
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--perf", action="store_true",
                    help="also sample one vibrating run with perf")
    args = ap.parse_args()

    rows = []
    with tempfile.TemporaryDirectory(prefix="wall_motion_cost_") as tmp:
        root = Path(tmp)
        cases = {name: make_case(root, name, args.steps, *conf)
                 for name, conf in CONFIGS.items()}
        for name, case in cases.items():
            runs = []
            for k in range(args.repeats):
                clean(case)
                log = run_app("ultrasonicDPMFoam", case, log=f"log.run{k}")
                runs.append(step_costs(log))
                print(f"{name} run {k}: {runs[-1]}", flush=True)
            rows.append({
                "config": name,
                "steps": args.steps,
                "median_step_s": statistics.median(r["per_step"] for r in runs),
                "runs_step_s": " ".join(f"{r['per_step']:.4f}" for r in runs),
                "subcycles_per_step": runs[0]["subcycles"],
                "rebuilds_per_step": runs[0]["rebuilds_per_step"],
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
    with open(RESULTS / "wall_motion_cost.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    lines = [
        "# Cost per fluid step of the vibrating wall (wall_motion_cost.py)",
        "",
        f"Base template at smoke size (1000 particles, 3000 cells), 20 kHz,"
        f" deltaT {DT:g} s, {args.steps} steps, median of {args.repeats} runs"
        " (per run: mean step after the second). Bar: vibrating <= 1.5x static.",
        "",
        "| config | median s/step | runs | DEM sub-cycles/step | list rebuilds/step | x static | x static per sub-cycle |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['config']} | {r['median_step_s']:.4f} | {r['runs_step_s']} |"
                     f" {r['subcycles_per_step']:.1f} | {r['rebuilds_per_step']:.1f} |"
                     f" {r['ratio_to_static']:.2f} | {r['ratio_per_subcycle']:.2f} |")
    lines.append("")
    if shares:
        lines += ["Share of the vibrating run's samples (perf, inclusive):", "",
                  "| part | share of run |", "|---|---|"]
        lines += [f"| {k} | {v:.1f} % |" for k, v in shares.items()]
    else:
        lines.append("perf not available: no split of the vibrating cost.")
    (RESULTS / "wall_motion_cost.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
