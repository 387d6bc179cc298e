#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): the paper fidelity's first milliseconds on this
machine, against the cost per step the strong-scaling projection assumes.

Method
    The library's paper-fidelity base case (templates/library.toml,
    fidelity.paper: 43,000 particles, 3 x 0.4 x 20 mm, 15 x 2 x 100 cells,
    5e-6 s fluid steps) as ``fbald casegen --fidelity paper`` writes it, with
    only its endTime (and writeInterval) cut to --end. Mesh, packing and
    solver run as ``fbald run`` runs them, one core. The solver's log gives
    the clock and CPU time at every fluid step and the DEM sub-cycles of
    each: the cost per step is taken over blocks of --block steps after the
    first --skip (start-up): CPU per step is the median of the blocks
    (ExecutionTime has 0.01 s steps), wall per step the whole span's clock
    after the start-up over its steps (ClockTime has whole seconds).
    The projection (strong_scaling.md) prices a static paper step at
    43,000 x sub-cycles x the 1-rank CPU time per particle-DEM-step measured
    on 20,000 particles (strong_scaling.csv, config static, 1 rank); this
    writes that price with the sub-cycles the paper case itself takes, and
    the ratio of measured to projected. The first milliseconds are the
    packed bed settling under the gas (the bed lifts later), so the ratio
    holds for the static phase's start, not for a fluidized bed's contacts.

Usage
    python tests/benchmarks/paper_first_ms.py [--end S] [--repeats N] [--block N] [--skip N]
Writes tests/benchmarks/results/paper_first_ms.{csv,md}.
"""
from __future__ import annotations

import argparse
import csv
import re
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(HERE))

from fbald import casegen  # noqa: E402
from fbald.foam import foam_env, run_app  # noqa: E402
from fbald.parameters import read_parameters, set_parameters  # noqa: E402
from strong_scaling import (PAPER, SERIAL_COST, SOLVER, fresh, read_rows,  # noqa: E402
                            timed_solver)

RESULTS = HERE / "results"
_CLOCK = re.compile(r"^ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", re.M)
_SUB = re.compile(r"^DEM step: .*\((\d+) sub-cycles\)", re.M)


def step_times(log: str) -> tuple[list[float], list[float], list[int]]:
    """CPU and clock seconds at the end of every fluid step, and its sub-cycles."""
    cpu, clock = [], []
    for m in _CLOCK.finditer(log):
        cpu.append(float(m.group(1)))
        clock.append(float(m.group(2)))
    subs = [int(k) for k in _SUB.findall(log)]
    return cpu, clock, subs


def blocks(values: list[float], skip: int, block: int) -> list[float]:
    """Per-step cost of consecutive blocks of ``block`` steps after ``skip``."""
    out = []
    for start in range(skip, len(values) - block, block):
        out.append((values[start + block] - values[start]) / block)
    return out


def solver_run(case: Path, env: dict, skip: int, block: int) -> dict:
    """One solver run from t = 0 and its per-step costs. RuntimeError if the
    solver fails (timed_solver), ValueError if it ran too few steps."""
    fresh(case, 1)
    wall, _, others = timed_solver(case, 1, env)
    cpu, clock, subs = step_times((case / f"log.{SOLVER}").read_text(errors="replace"))
    steps = len(clock)
    if steps < skip + 2 * block:
        raise ValueError(f"{steps} steps: need at least {skip + 2 * block} "
                         f"(--skip + 2 --block): raise --end")
    cpu_blocks = blocks(cpu, skip, block)
    return dict(steps=steps, blocks=cpu_blocks, cpu=statistics.median(cpu_blocks),
                wall=(clock[-1] - clock[skip]) / (steps - 1 - skip),
                sub=statistics.mean(subs[skip:]) if len(subs) > skip else float("nan"),
                solver_wall=wall, others=others)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--end", type=float, default=2e-3, help="end time, s (default 2e-3)")
    ap.add_argument("--block", type=int, default=50, help="steps per block (default 50)")
    ap.add_argument("--skip", type=int, default=20, help="start-up steps left out (default 20)")
    ap.add_argument("--repeats", type=int, default=3, help="solver runs, medians (default 3)")
    ap.add_argument("--keep", type=Path, help="keep the case in this folder")
    args = ap.parse_args()
    if args.end <= 0 or args.repeats < 1:
        print(f"paper_first_ms: --end {args.end} s, --repeats {args.repeats}: the end must be "
              f"> 0 s and the repeats at least 1", file=sys.stderr)
        return 2
    scaling = RESULTS / "strong_scaling.csv"
    if not scaling.exists():
        print(f"paper_first_ms: {scaling} is missing: run strong_scaling.py first",
              file=sys.stderr)
        return 2
    ref = next(r for r in read_rows(scaling) if r["config"] == "static" and r["ranks"] == 1)

    tmp = Path(tempfile.mkdtemp(prefix="fbald_paper_"))
    try:
        casegen.generate("paper", only=["base"], cases_dir=tmp)
        case = tmp / "base"
        p = read_parameters(case)
        dt = float(p["deltaT"])
        set_parameters(case, endTime=args.end, writeInterval=args.end)
        stages = {}
        for app, extra, log in (("blockMesh", (), None), ("fbald", ("packing", "."), "log.packing")):
            t0 = time.perf_counter()
            run_app(app, case, *extra, log=log)
            stages[log or f"log.{app}"] = time.perf_counter() - t0
        env = foam_env()
        n = int(p["nParticles"])
        runs = []
        for k in range(args.repeats):
            print(f"paper_first_ms: run {k + 1}/{args.repeats}: {SOLVER} on {n} particles to "
                  f"{args.end:g} s ({round(args.end / dt)} steps), log {case}/log.{SOLVER}",
                  file=sys.stderr, flush=True)
            try:
                runs.append(solver_run(case, env, args.skip, args.block))
            except (RuntimeError, ValueError) as err:
                print(f"paper_first_ms: {err}", file=sys.stderr)
                return 2 if isinstance(err, ValueError) else 1
        sub = statistics.median(r["sub"] for r in runs)
        projected = ref[SERIAL_COST] * n * sub
        projected_ref = ref[SERIAL_COST] * n * ref["sub_cycles"]
        row = dict(particles=n, steps=runs[0]["steps"], end=args.end, block=args.block,
                   skip=args.skip, repeats=args.repeats, sub_cycles=round(sub, 3),
                   wall_per_step=statistics.median(r["wall"] for r in runs),
                   cpu_per_step=statistics.median(r["cpu"] for r in runs),
                   cpu_runs=" ".join(f"{r['cpu']:.4f}" for r in runs),
                   cpu_blocks=" ".join(f"{x:.4f}" for x in runs[0]["blocks"]),
                   projected_per_step=projected, projected_per_step_scaling_sub=projected_ref,
                   ref_cpu_per_particle_dem_step=ref[SERIAL_COST],
                   ref_sub_cycles=ref["sub_cycles"], ref_particles=ref["particles"],
                   blockMesh_s=stages["log.blockMesh"], packing_s=stages["log.packing"],
                   solver_wall_s=statistics.median(r["solver_wall"] for r in runs),
                   other_cores=" ".join(f"{r['others']:.2f}" for r in runs))
        if args.keep:
            shutil.copytree(case, args.keep, dirs_exist_ok=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    write(row)
    print((RESULTS / "paper_first_ms.md").read_text())
    return 0


def write(r: dict) -> None:
    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / "paper_first_ms.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(r))
        w.writeheader()
        w.writerow(r)
    steps_total = round(PAPER["end"] / PAPER["dt"])
    ratio = r["cpu_per_step"] / r["projected_per_step"]
    lines = [
        "# The paper fidelity's first milliseconds (paper_first_ms.py)", "",
        f"The paper-fidelity base case as `fbald casegen --fidelity paper` writes it "
        f"({r['particles']} particles, 15 x 2 x 100 cells, 5e-6 s steps), run on one core "
        f"to {1e3 * r['end']:g} ms ({r['steps']} fluid steps), {r['repeats']} runs, medians; "
        "in a run, CPU per step = median over "
        f"blocks of {r['block']} steps after the first {r['skip']} (start-up), wall per step = "
        "the clock over all the steps after them (OpenFOAM's ClockTime counts whole seconds). "
        "Projected: the strong-scaling benchmark's "
        f"1-rank static CPU time per particle-DEM-step ({1e6 * r['ref_cpu_per_particle_dem_step']:.3f} us, "
        f"measured on {r['ref_particles']} particles) x {r['particles']} particles x the "
        "sub-cycles per step. Other work on the machine meanwhile (cores, per run): "
        f"{r['other_cores']}.", "",
        "| | per fluid step (s) | sub-cycles | paper base, 0.7 s on one core (h) |",
        "|---|---|---|---|",
        f"| measured, CPU | {r['cpu_per_step']:.4f} | {r['sub_cycles']:.2f} | "
        f"{steps_total * r['cpu_per_step'] / 3600:.1f} |",
        f"| measured, wall | {r['wall_per_step']:.4f} | {r['sub_cycles']:.2f} | "
        f"{steps_total * r['wall_per_step'] / 3600:.1f} |",
        f"| projected, this run's sub-cycles | {r['projected_per_step']:.4f} | "
        f"{r['sub_cycles']:.2f} | {steps_total * r['projected_per_step'] / 3600:.1f} |",
        f"| projected, strong_scaling's sub-cycles | {r['projected_per_step_scaling_sub']:.4f} | "
        f"{r['ref_sub_cycles']:.2f} | {steps_total * r['projected_per_step_scaling_sub'] / 3600:.1f} |",
        "",
        f"Measured CPU over projected: **{ratio:.2f}**. CPU per step, per run: {r['cpu_runs']} s; "
        f"by block, in the first run: {r['cpu_blocks']} s. Set-up: blockMesh {r['blockMesh_s']:.1f} s, packing "
        f"{r['packing_s']:.1f} s; the solver's run {r['solver_wall_s']:.0f} s in all.", "",
        "These are the packed bed's first milliseconds: it settles and starts to lift, "
        "with the lattice's contacts; a fluidized bed's contacts (fewer, shorter) and its "
        "bed height change the cost per step later in the run.",
    ]
    (RESULTS / "paper_first_ms.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    sys.exit(main())
