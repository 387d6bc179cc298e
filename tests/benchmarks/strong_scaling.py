#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): strong scaling of ultrasonicDPMFoam on 1 and 2
MPI ranks, and the projected time of the paper case on 16 and 64 cores.

Method
    The paper's box and mesh (3 x 0.4 x 20 mm, 15 x 2 x 100 cells) with a
    packed bed of --particles particles (lattice gaps of 2 % of d, so
    cohesive contacts form as in the paper's settled bed), the paper's fluid
    step 5e-6 s (10 steps per period at 20 kHz), JKR pair model,
    binnedCollision. Three configurations, as the paper case's phases:
      static     staticFvMesh (the library's base case);
      still      dynamicMotionSolverFvMesh, A = 0 from t = 0 (the moving
                 mesh's own cost; before its vibrationStart a vibrating case
                 does not move the mesh, so 0 to 0.5 s of the paper case
                 costs a static step);
      vibrating  dynamicMotionSolverFvMesh, 20 um at 20 kHz (0.5 to 0.7 s).
    Ranks are laid out by fbald.decomposition (2 ranks: split in x, each
    holds about half of the bed). The cost of a step is the difference
    between a long and a short run of the same case divided by the steps
    between them, so start-up, decomposition and the first steps drop out;
    wall time by the clock, CPU time of all the solver's processes from
    getrusage(RUSAGE_CHILDREN). Particle-DEM-steps per fluid step =
    particles x the DEM sub-cycles the solver logs ("DEM step: ... (k
    sub-cycles)").
    The machine is shared with other work, and a rank whose core another
    job holds stalls every exchange, so: the 1- and 2-rank runs take turns
    in rounds; a round waits (up to 60 s) for other work under --quiet
    cores and is clean if it stayed under that; the rounds go on until
    --repeats are clean or --budget s have passed (medians over the clean
    rounds, else over all, marked contended). Each round also runs the same
    pair with every rank on one core (taskset, Open MPI yielding while it
    waits): its CPU time is the ranks' total work, from which, with the
    ranks' particle balance, the 2-rank efficiency is estimated when no
    round was clean.
    The projection to the paper case on 16 and 64 cores is written to the
    .md with its assumptions (see project()); --from-csv rewrites the .md
    from the CSV.

Usage
    python tests/benchmarks/strong_scaling.py [--particles N] [--repeats N]
        [--configs static,still,vibrating] [--quiet CORES] [--budget S] [--from-csv]
Writes tests/benchmarks/results/strong_scaling.csv and strong_scaling.md.
"""
from __future__ import annotations

import argparse
import csv
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))

from fbald.decomposition import layout, write_decomposition  # noqa: E402
from fbald.foam import foam_env, run_app  # noqa: E402
from fbald.parameters import set_parameters  # noqa: E402
from fbald.post import readers  # noqa: E402

TEMPLATE = ROOT / "templates" / "fluidizedBed"
RESULTS = HERE / "results"
SOLVER = "ultrasonicDPMFoam"
DT = 5e-6
# name: caseParameters; steps of the (short, long) runs
CONFIGS = {
    "static": (dict(meshMotion="staticFvMesh", amplitude=0), (10, 110)),
    "still": (dict(meshMotion="dynamicMotionSolverFvMesh", amplitude=0), (4, 24)),
    "vibrating": (dict(meshMotion="dynamicMotionSolverFvMesh", amplitude=20e-6), (4, 24)),
}
_SUB = re.compile(r"^DEM step: .*\((\d+) sub-cycles\)", re.M)

# The serial cost of a particle-DEM-step: the 1-rank run's CPU time (a
# one-process run's CPU time is its wall time on a core of its own, and it
# does not grow when other work shares the core, as its wall time does)
SERIAL_COST = "cpu_per_particle_dem_step"
# The paper case (templates/library.toml, fidelity.paper)
PAPER = dict(particles=43_000, end=0.7, vibration_start=0.5, dt=DT,
             cells=(15, 2, 100), bed_cells_z=14)
#: The paper library's vibrating cases (templates/library.toml: 10/20/40 kHz
#: at 20 um, 10 and 30 um at 20 kHz)
LIBRARY_VIBRATING = 5


def make_case(root: Path, config: str, particles: int, nprocs: int, steps: int) -> Path:
    params, _ = CONFIGS[config]
    case = root / f"{config}_np{nprocs}_{steps}"
    shutil.copytree(TEMPLATE, case)
    set_parameters(case, nParticles=particles, packingGap=0.02, frequency=20e3,
                   vibrationStart=0, deltaT=DT, endTime=steps * DT,
                   writeInterval=steps * DT, **params)
    run_app("blockMesh", case)
    run_app("fbald", case, "packing", ".", log="log.packing")
    if nprocs > 1:
        write_decomposition(case, nprocs)
        run_app("decomposePar", case, "-force")
    return case


def busy_seconds() -> float:
    """CPU seconds the whole machine has spent busy since boot (/proc/stat)."""
    fields = Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]
    user, nice, system, idle, iowait, irq, softirq, steal = map(int, fields[:8])
    return (user + nice + system + irq + softirq + steal) / os.sysconf("SC_CLK_TCK")


def wait_quiet(limit: float, cores: float) -> float:
    """Wait (at most ``limit`` s) until other work uses under ``cores`` cores;
    return the cores it used in the last 2 s sample."""
    start = time.monotonic()
    while True:
        b0 = busy_seconds()
        time.sleep(2.0)
        used = (busy_seconds() - b0) / 2.0
        if used < cores or time.monotonic() - start > limit:
            return used


def timed_solver(case: Path, nprocs: int, env: dict,
                 one_core: bool = False) -> tuple[float, float, float]:
    """(wall s, CPU s of all ranks, cores used by other work meanwhile) of
    one solver run from t = 0. ``one_core``: every rank on core 0, and a
    waiting rank yields the core, so the wall time is the ranks' total work."""
    cmd = [SOLVER] if nprocs == 1 else ["mpirun", "-np", str(nprocs), SOLVER, "-parallel"]
    if one_core:
        if nprocs > 1:
            cmd[1:1] = ["--bind-to", "none"]
        cmd = ["taskset", "-c", "0", *cmd]
        env = dict(env, OMPI_MCA_mpi_yield_when_idle="1")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    busy0 = busy_seconds()
    t0 = time.perf_counter()
    with open(case / f"log.{SOLVER}", "wb") as log:
        rc = subprocess.run(cmd, cwd=case, stdout=log, stderr=subprocess.STDOUT,
                            env=env).returncode
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    text = (case / f"log.{SOLVER}").read_text(errors="replace")
    if rc != 0 or "FOAM FATAL" in text:
        raise RuntimeError(f"{case}: {SOLVER} exited {rc}:\n" + "\n".join(text.splitlines()[-20:]))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    others = max(0.0, busy_seconds() - busy0 - cpu) / wall
    return wall, cpu, others


def sub_cycles(case: Path) -> float:
    found = [int(k) for k in _SUB.findall((case / f"log.{SOLVER}").read_text(errors="replace"))]
    return statistics.mean(found) if found else float("nan")


def fresh(case: Path, nprocs: int) -> None:
    """Remove what a previous run wrote, keeping mesh, packing and decomposition."""
    folders = [case] + sorted(case.glob("processor*"))
    for folder in folders:
        for p in folder.iterdir():
            try:
                if p.is_dir() and float(p.name) > 0:
                    shutil.rmtree(p)
            except ValueError:
                pass
    shutil.rmtree(case / "postProcessing", ignore_errors=True)


def measure(root: Path, config: str, particles: int, ranks: list[int], repeats: int,
            env: dict, quiet: float, budget: float) -> list[dict]:
    """Per-step costs of one configuration on each rank count.

    The machine is shared: a rank whose core another job holds stalls every
    exchange, and a 2-rank step then costs several times a serial one. So
    the rank counts take turns (one round = one run pair per rank count),
    each round starts when other work uses under ``quiet`` cores, and a
    round counts as clean when other work stayed under ``quiet`` cores in
    every run of it. Rounds go on until ``repeats`` are clean or ``budget``
    seconds have passed; the medians are over the clean rounds (over all
    rounds, marked, if none was clean).
    """
    short, long = CONFIGS[config][1]
    cases = {(n, k): make_case(root, config, particles, n, k) for n in ranks for k in (short, long)}
    rounds = []
    started = time.monotonic()
    while (sum(r["clean"] for r in rounds) < repeats
           and (time.monotonic() - started < budget or not rounds)):
        wait_quiet(limit=60.0, cores=quiet)
        one = dict(clean=True)
        for nprocs in ranks:
            got = {}
            for k in (short, long):
                fresh(cases[(nprocs, k)], nprocs)
                got[k] = timed_solver(cases[(nprocs, k)], nprocs, env)
            others = max(got[short][2], got[long][2])
            one[nprocs] = dict(wall=(got[long][0] - got[short][0]) / (long - short),
                               cpu=(got[long][1] - got[short][1]) / (long - short),
                               sub=sub_cycles(cases[(nprocs, long)]), others=others)
            one["clean"] &= others < quiet
            # the same pair with every rank on one core: the total work
            pinned = {}
            for k in (short, long):
                fresh(cases[(nprocs, k)], nprocs)
                pinned[k] = timed_solver(cases[(nprocs, k)], nprocs, env, one_core=True)
            # CPU time: the ranks' work (a waiting rank gives the core to its peer)
            one[nprocs]["work"] = (pinned[long][1] - pinned[short][1]) / (long - short)
            one[nprocs]["work_wall"] = (pinned[long][0] - pinned[short][0]) / (long - short)
            print(f"  {config:9s} np {nprocs} round {len(rounds) + 1}: {one[nprocs]['wall']:.4f} s "
                  f"wall, {one[nprocs]['cpu']:.4f} s CPU per step ({one[nprocs]['sub']:.2f} "
                  f"sub-cycles; other work {others:.2f} cores); on one core "
                  f"{one[nprocs]['work']:.4f} s CPU, {one[nprocs]['work_wall']:.4f} s wall",
                  file=sys.stderr, flush=True)
        rounds.append(one)
    clean = [r for r in rounds if r["clean"]]
    used = clean or rounds
    rows = []
    for nprocs in ranks:
        m = [r[nprocs] for r in used]
        sub = statistics.median(x["sub"] for x in m)
        wall = statistics.median(x["wall"] for x in m)
        cpu = statistics.median(x["cpu"] for x in m)
        work = statistics.median(r[nprocs]["work"] for r in rounds)
        rows.append(dict(config=config, ranks=nprocs, particles=particles,
                         steps=f"{short}/{long}", sub_cycles=round(sub, 3),
                         wall_per_step=wall, cpu_per_step=cpu,
                         clean_rounds=len(clean), rounds=len(rounds),
                         wall_runs=" ".join(f"{x['wall']:.4f}" for x in m),
                         cpu_runs=" ".join(f"{x['cpu']:.4f}" for x in m),
                         other_cores=" ".join(f"{x['others']:.2f}" for x in m),
                         all_wall_runs=" ".join(f"{r[nprocs]['wall']:.4f}" for r in rounds),
                         all_other_cores=" ".join(f"{r[nprocs]['others']:.2f}" for r in rounds),
                         wall_per_particle_dem_step=wall / (particles * sub),
                         cpu_per_particle_dem_step=cpu / (particles * sub),
                         one_core_per_step=work,
                         one_core_runs=" ".join(f"{r[nprocs]['work']:.4f}" for r in rounds),
                         particle_balance=particle_balance(cases[(nprocs, long)], nprocs)))
    return rows


def particle_balance(case: Path, nprocs: int) -> float:
    """Mean over largest particle count of the ranks at the end of a run."""
    if nprocs == 1:
        return 1.0
    counts = []
    for k in range(nprocs):
        folder = case / f"processor{k}"
        t = readers.cloud_times(folder)[-1]
        counts.append(len(readers.read_list(folder / t / "lagrangian" / readers.CLOUD
                                            / "positions", 4)))
    return statistics.mean(counts) / max(counts)


def efficiency(one: dict, two: dict) -> tuple[float, str]:
    """The 2-rank parallel efficiency and where it comes from: the wall
    times of clean rounds if both rank counts had some; otherwise the
    estimate from the one-core runs, E2 = particle balance / (work of 2
    ranks / work of 1 rank), which leaves out the latency of the exchanges
    (microseconds each in shared memory)."""
    if one["clean_rounds"] and two["clean_rounds"]:
        return one["wall_per_step"] / (2 * two["wall_per_step"]), "measured"
    return two["particle_balance"] * one["one_core_per_step"] / two["one_core_per_step"], \
        "estimated"


def halo_fraction(n: tuple[int, int, int], mesh: tuple[int, int, int]) -> float:
    """Processor faces per cell of the busiest rank, for ranks n on mesh cells."""
    per = [m / k for m, k in zip(mesh, n)]
    # an inner rank has a processor plane on both sides along an axis split in 3 or more
    faces = sum(min(2, n[i] - 1) * per[(i + 1) % 3] * per[(i + 2) % 3] for i in range(3))
    return faces / (per[0] * per[1] * per[2])


def project(rows: list[dict]) -> tuple[list[dict], list[str]]:
    """The paper case's time on 16 and 64 cores from the measured costs."""
    by = {(r["config"], r["ranks"]): r for r in rows}
    out, notes = [], []
    steps_total = round(PAPER["end"] / PAPER["dt"])
    steps_vib = round((PAPER["end"] - PAPER["vibration_start"]) / PAPER["dt"])
    phases = {  # case: [(config, fluid steps)]
        "base (static mesh, 0.7 s)": [("static", steps_total)],
        # the solver leaves the mesh unmoved until the wall starts
        # (moveMesh.H), so the fluidization before it costs a static step
        "vibrating case (static mesh to 0.5 s, vibrating to 0.7 s)":
            [("static", steps_total - steps_vib), ("vibrating", steps_vib)],
        # fbald run starts a vibrating case from the base's state at 0.5 s
        "vibrating case from the shared fluidized state (0.5-0.7 s)":
            [("vibrating", steps_vib)],
        # the library's six cases, each on all the cores in turn
        f"library: base, then {LIBRARY_VIBRATING} vibrating cases from its state":
            [("static", steps_total), ("vibrating", LIBRARY_VIBRATING * steps_vib)],
    }
    for case, parts in phases.items():
        if not all((c, 1) in by and (c, 2) in by for c, _ in parts):
            continue
        serial = sum(n * by[(c, 1)][SERIAL_COST] * PAPER["particles"]
                     * by[(c, 1)]["sub_cycles"] for c, n in parts)
        eff2 = {c: efficiency(by[(c, 1)], by[(c, 2)])[0] for c, _ in parts}
        for cores in (16, 64):
            n = layout(cores, *PAPER["cells"])
            # the ranks that hold bed: fbald.decomposition cuts z between
            # cell layers on the particles' work, so at the start every layer
            # of ranks holds part of the packed bed (an even z split would
            # leave it, the bottom bed_cells_z cells, on the lowest layer)
            bed_share = 1.0
            # A: the measured 2-rank efficiency holds at this core count
            held = sum(n_s * by[(c, 1)][SERIAL_COST] * PAPER["particles"]
                       * by[(c, 1)]["sub_cycles"] / (cores * eff2[c]) for c, n_s in parts)
            # B: the 2-rank loss (1/eff - 1) grows with the halo per cell, and
            # only the ranks holding the bed share the particle work
            h2 = halo_fraction(layout(2, *PAPER["cells"]), PAPER["cells"])
            hN = halo_fraction(n, PAPER["cells"])
            bounded = 0.0
            for c, n_s in parts:
                loss = (1 / eff2[c] - 1) * hN / h2
                bounded += (n_s * by[(c, 1)][SERIAL_COST] * PAPER["particles"]
                            * by[(c, 1)]["sub_cycles"]) * (1 + loss) / (cores * bed_share)
            out.append(dict(case=case, cores=cores, layout="x".join(map(str, n)),
                            serial_h=serial / 3600, ideal_h=serial / cores / 3600,
                            held_h=held / 3600, bounded_h=bounded / 3600,
                            eff_held=serial / (cores * held), eff_bounded=serial / (cores * bounded),
                            halo_ratio=hN / h2, bed_share=bed_share))
    notes.append(f"fluid steps: {steps_total} (0.7 s / 5e-6 s), {steps_vib} of them vibrating")
    return out, notes


def write(rows: list[dict], proj: list[dict], notes: list[str], args) -> None:
    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / "strong_scaling.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    by = {(r["config"], r["ranks"]): r for r in rows}
    lines = ["# Strong scaling (strong_scaling.py)", "",
             f"The paper's box and mesh (15 x 2 x 100 cells), {rows[0]['particles']} packed particles, "
             f"deltaT {DT:g} s, binnedCollision, JKR; per fluid step from the difference of a "
             "long and a short run (steps in the table). This 2-core machine is shared: a "
             "round (one run pair per rank count, in turn) is clean when other work used under "
             f"{args.quiet:g} cores in each of its runs; medians over the clean rounds "
             f"(up to {args.repeats}); where none was clean, over all rounds, marked *contended*. "
             "CPU: all solver processes (getrusage; Open MPI ranks poll while they wait, so "
             "waiting counts as CPU). Efficiency = t1 / (2 t2) on wall time; CPU ratio = "
             "CPU(2 ranks) / CPU(1 rank). One core: CPU per step of the same pair run with every "
             "rank on core 0 (taskset, mpi_yield_when_idle: a waiting rank gives the core to its "
             "peer), the ranks' total work, which other work does not inflate; particle balance = mean / largest "
             "particle count of the ranks; E2 used = the clean rounds' efficiency where there are "
             "clean rounds (measured), else balance x one-core work(1 rank) / work(2 ranks) "
             "(estimated; it leaves out the latency of the exchanges).", "",
             "| config | ranks | steps | DEM sub-cycles | wall s/step | CPU s/step | "
             "wall us/particle-DEM-step | CPU us/particle-DEM-step | efficiency | CPU ratio | "
             "one core s/step | particle balance | E2 used | "
             "clean/all rounds | wall, clean rounds | other work (cores), clean rounds | "
             "wall, all rounds | other work, all rounds |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        one = by.get((r["config"], 1))
        eff = (one["wall_per_step"] / (r["ranks"] * r["wall_per_step"])) if one else float("nan")
        ratio = r["cpu_per_step"] / one["cpu_per_step"] if one else float("nan")
        mark = "" if r["clean_rounds"] else " *contended*"
        used = ("-" if r["ranks"] == 1 or not one else
                "{:.2f} ({})".format(*efficiency(one, r)))
        lines.append(f"| {r['config']}{mark} | {r['ranks']} | {r['steps']} | {r['sub_cycles']:.2f} | "
                     f"{r['wall_per_step']:.4f} | {r['cpu_per_step']:.4f} | "
                     f"{1e6 * r['wall_per_particle_dem_step']:.3f} | "
                     f"{1e6 * r['cpu_per_particle_dem_step']:.3f} | {eff:.2f} | {ratio:.2f} | "
                     f"{r['one_core_per_step']:.4f} | {r['particle_balance']:.3f} | {used} | "
                     f"{r['clean_rounds']}/{r['rounds']} | {r['wall_runs']} | {r['other_cores']} | "
                     f"{r['all_wall_runs']} | {r['all_other_cores']} |")
    if proj:
        lines += ["", "## Projected time of the paper case (43,000 particles, 0.7 s)", "",
                  "Cost = fluid steps x 43,000 particles x the measured DEM sub-cycles per step "
                  "x the measured 1-rank CPU time per particle-DEM-step of the matching "
                  "configuration (static; static before the wall starts and vibrating after it for a "
                  "vibrating case). "
                  + " ".join(notes) + ".", "",
                  "- **A (efficiency held)**: the 2-rank parallel efficiency measured here holds "
                  "at 16 and 64 cores.",
                  "- **B (bounded)**: the 2-rank loss 1/E2 - 1 grows in proportion to the "
                  "processor faces per cell of a rank (surface to volume of the decomposition "
                  "fbald picks); fbald cuts the slabs between cell layers on the work, so "
                  "every rank starts with part of the bed (bed share 1; an even z split "
                  "would leave the packed bed, its bottom 14 cells, on the lowest layer of "
                  "ranks; as the bed expands in a run the balance of the start fades): "
                  "time = serial x (1 + loss) / (cores x bed share).", "",
                  "| case | cores | layout | serial (h) | ideal, E = 1 (h) | A (h) | A: efficiency | "
                  "B (h) | B: efficiency | halo per cell vs 2 ranks | ranks holding bed |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for p in proj:
            lines.append(f"| {p['case']} | {p['cores']} | {p['layout']} | {p['serial_h']:.1f} "
                         f"| {p['ideal_h']:.2f} | {p['held_h']:.2f} | {p['eff_held']:.2f} | "
                         f"{p['bounded_h']:.1f} | {p['eff_bounded']:.2f} | "
                         f"{p['halo_ratio']:.1f}x | {100 * p['bed_share']:.0f} % |")
        lines += ["", "The cost per particle-DEM-step includes the gas (3000 cells shared by "
                  f"{rows[0]['particles']} particles); with 43,000 particles the gas's share per "
                  f"particle is {PAPER['particles'] / rows[0]['particles']:.1f} times smaller, so the "
                  "serial figure is high by that share. A is optimistic "
                  "where the ranks get few cells (16 ranks: ~190 cells each, 64: ~47); B is a "
                  "pessimistic bound (all of the 2-rank loss taken as halo work)."]
    (RESULTS / "strong_scaling.md").write_text("\n".join(lines) + "\n")


def read_rows(path: Path) -> list[dict]:
    """The CSV's rows with their numbers as numbers."""
    def value(v: str):
        for kind in (int, float):
            try:
                return kind(v)
            except ValueError:
                pass
        return v
    with open(path, newline="") as f:
        return [{k: (value(v) if k not in ("steps",) and " " not in v else v)
                 for k, v in row.items()} for row in csv.DictReader(f)]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--particles", type=int, default=4000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--configs", default=",".join(CONFIGS))
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--quiet", type=float, default=0.3,
                    help="a clean round: other work under this many cores (default 0.3)")
    ap.add_argument("--from-csv", action="store_true",
                    help="rewrite the .md (and projection) from the CSV of an earlier run")
    ap.add_argument("--budget", type=float, default=600.0,
                    help="seconds per configuration to look for clean rounds (default 600)")
    args = ap.parse_args()
    if args.from_csv:
        rows = read_rows(RESULTS / "strong_scaling.csv")
        proj, notes = project(rows)
        write(rows, proj, notes, args)
        print((RESULTS / "strong_scaling.md").read_text())
        return 0
    env = foam_env()
    rows = []
    with tempfile.TemporaryDirectory(prefix="fbald-scaling-") as tmp:
        for config in args.configs.split(","):
            rows += measure(Path(tmp), config, args.particles,
                            [int(n) for n in args.ranks.split(",")], args.repeats, env,
                            args.quiet, args.budget)
    proj, notes = project(rows)
    write(rows, proj, notes, args)
    print((RESULTS / "strong_scaling.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
