#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): particle-steps per second of the contact engines,
binnedCollision against stock pairCollision, DEM only.

Method
    tests/contactDriver: the real colliding cloud (basicKinematicCollidingCloud)
    with no gas coupling, gravity -9.81 z, pairHertzMindlinJKR +
    wallHertzMindlin, paper properties (d = 40 um, rho = 276 kg/m3,
    E = 100 kPa, nu = 0.3, e = 0.9, mu = 0.3, mu_r = 0.01, gamma = 4e-5 J/m2,
    walls gamma = 0). The paper's box, 3 x 0.4 x 20 mm, walls all round, on
    the paper's mesh of 0.2 mm cells (15 x 2 x 100), where pairCollision was
    measured in DPMFoam. Start: fbald.packing.lattice_bed (gap 0.001 = 40 nm,
    seed 1) with seeded normal velocities (sd 0.01 m/s per component), the
    same for both engines, so the bed is in contact within a few tens of
    steps and settling. deltaT = 1e-7 s: one collision sub-cycle a step for
    both (see contact_speed.py), so particle-steps = particles x steps.
    Loop time = wall time of the run minus that of a one-step run of the
    same case (start-up: parcels, mesh, interaction lists / first list
    build); median of 3. Peak memory: the largest resident set of the run
    (/usr/bin/time -v). binnedCollision with its defaults (skin 0.1 x
    maxInteractionDistance = 4.2 um, bins of maxInteractionDistance + skin).
    Both engines run the same number of steps; a longer binned run
    ("settled", more steps) shows the rate with list rebuilds included as
    the bed settles.

    Sub-cycled: the same bed with a step of 1e-6 s and ten DEM sub-cycles of
    1e-7 s (rayleighFraction 0.0174), as a coupled run sub-cycles: stock
    pairCollision and binnedCollision in upstream's cloud, which tracks every
    parcel through the mesh at every sub-cycle, and binnedCollision with
    Cartesian sub-cycles (cartesianSubCycles yes), one track a step.

    Coupled: ultrasonicDPMFoam on tests/cases/contactGuard turned into the
    same box and mesh (static mesh, gas at rest in a closed box with a top
    outlet, two-way coupled cloud, fluid step 5e-6 s as the paper), the bed
    injected at the lattice positions at rest, with and without Cartesian
    sub-cycles. The DEM step is the
    solver's: its guard line gives the collision sub-cycles of each fluid
    step, particle-steps = particles x sum of sub-cycles; the loop time
    subtracts a one-fluid-step run as above.

Usage
    python tests/benchmarks/contact_engine.py [--repeats 3]
Writes tests/benchmarks/results/contact_engine.csv and contact_engine.md.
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
sys.path.insert(0, str(ROOT / "tests"))

from fbald.foam import foam_command, run_app  # noqa: E402
from fbald.packing import lattice_bed, write_positions  # noqa: E402
from contact_tools import (bed_case, set_collision_model, set_end_time,  # noqa: E402
                           set_solution)

BOX = (3e-3, 4e-4, 20e-3)
CELLS = (15, 2, 100)
DT = 1e-7
# LIGGGHTS 3.8, Hertz-Mindlin + rolling friction, one core, this kind of machine
LIGGGHTS = {5000: 4.4e6, 20000: 3.6e6}
# (engine, label, particles, DEM steps, sub-cycles per step, Cartesian)
RUNS = [
    ("pairCollision", "same steps", 5000, 200, 1, False),
    ("binnedCollision", "same steps", 5000, 200, 1, False),
    ("binnedCollision", "settled", 5000, 3000, 1, False),
    ("pairCollision", "same steps", 20000, 60, 1, False),
    ("binnedCollision", "same steps", 20000, 60, 1, False),
    ("binnedCollision", "settled", 20000, 800, 1, False),
    # ten DEM sub-cycles a step, as in a coupled run: upstream's cloud tracks
    # every parcel at every sub-cycle, the Cartesian cloud once a step
    ("pairCollision", "10 sub-cycles", 5000, 200, 10, False),
    ("binnedCollision", "10 sub-cycles", 5000, 400, 10, False),
    ("binnedCollision", "10 sub-cycles, Cartesian", 5000, 400, 10, True),
    ("pairCollision", "10 sub-cycles", 20000, 60, 10, False),
    ("binnedCollision", "10 sub-cycles", 20000, 100, 10, False),
    ("binnedCollision", "10 sub-cycles, Cartesian", 20000, 100, 10, True),
]
# coupled: (engine, particles, fluid steps, Cartesian)
COUPLED = [
    ("pairCollision", 5000, 8, False),
    ("binnedCollision", 5000, 60, False),
    ("binnedCollision", 5000, 60, True),
    ("pairCollision", 20000, 3, False),
    ("binnedCollision", 20000, 20, False),
    ("binnedCollision", 20000, 20, True),
]
# DEM step of the sub-cycled runs: 1e-7 s = 0.0174 x the Rayleigh time
RAYLEIGH_FRACTION_10 = 0.0174
FLUID_DT = 5e-6


def coupled_case(dest: Path, n: int) -> Path:
    shutil.copytree(ROOT / "tests" / "cases" / "contactGuard", dest)
    bm = dest / "system" / "blockMeshDict"
    text = bm.read_text()
    old = ("(0 0 0) (0.4 0 0) (0.4 0.2 0) (0 0.2 0)\n"
           "    (0 0 0.2) (0.4 0 0.2) (0.4 0.2 0.2) (0 0.2 0.2)")
    assert old in text and "(4 2 2) simpleGrading" in text
    lx, ly, lz = (v / 1e-3 for v in BOX)
    text = text.replace(old, f"(0 0 0) ({lx:g} 0 0) ({lx:g} {ly:g} 0) (0 {ly:g} 0)\n"
                        f"    (0 0 {lz:g}) ({lx:g} 0 {lz:g}) ({lx:g} {ly:g} {lz:g})"
                        f" (0 {ly:g} {lz:g})")
    text = text.replace("(4 2 2) simpleGrading", "({} {} {}) simpleGrading".format(*CELLS))
    bm.write_text(text)
    # the case has no fixed inlet speed, no vibrating wall and a gas gravity
    # of zero (constant/g), so the cloud health guard's default reference
    # speed is 0: give it a limit far above a settling bed's mm/s
    cd = dest / "system" / "controlDict"
    cd.write_text(cd.read_text().rstrip() + "\n\nmaxParticleSpeed 1;\n")
    dm = dest / "constant" / "dynamicMeshDict"
    text = dm.read_text()
    text = re.sub(r"dynamicFvMesh\s+\w+;", "dynamicFvMesh   staticFvMesh;", text)
    dm.write_text(text)
    kc = dest / "constant" / "kinematicCloudProperties"
    text = kc.read_text()
    text, k = re.subn(r"coupled\s+false;", "coupled         true;", text)
    assert k == 1
    kc.write_text(text)
    write_positions(dest / "constant" / "kinematicCloudPositions",
                    lattice_bed(n, 40e-6, BOX, 0.001, 1))
    run_app("blockMesh", dest)
    return dest


def coupled_run(case: Path, steps: int) -> tuple[float, float, int]:
    """ultrasonicDPMFoam for `steps` fluid steps: wall time, peak RSS (MiB),
    total collision sub-cycles."""
    cp = case / "system" / "caseParameters"
    cp.write_text(re.sub(r"^endTime\s+[^;]*;", f"endTime {steps * FLUID_DT!r};",
                         cp.read_text(), flags=re.M))
    for t in case.glob("[0-9]*"):
        if t.name != "0":
            shutil.rmtree(t)
    t0 = time.perf_counter()
    proc = foam_command("/usr/bin/time -v ultrasonicDPMFoam > log.run 2> log.time",
                        cwd=case)
    wall = time.perf_counter() - t0
    log = (case / "log.run").read_text()
    if proc.returncode != 0 or "\nEnd" not in log:
        raise RuntimeError(f"ultrasonicDPMFoam failed in {case}:\n{log[-2000:]}")
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)",
                    (case / "log.time").read_text())
    subcycles = sum(int(m) for m in re.findall(r"\((\d+) sub-cycles\)", log))
    return wall, int(rss.group(1)) / 1024, subcycles


def timed_run(case: Path, steps: int, dt: float = DT) -> tuple[float, float, int]:
    """Run contactDriver for `steps` steps of dt; wall time (s), peak RSS
    (MiB), list builds (binnedCollision's debug lines)."""
    set_end_time(case, steps * dt)
    for t in case.glob("[0-9]*"):
        if t.name != "0":
            shutil.rmtree(t)
    t0 = time.perf_counter()
    proc = foam_command("/usr/bin/time -v contactDriver > log.contactDriver"
                        " 2> log.time", cwd=case)
    wall = time.perf_counter() - t0
    log = (case / "log.contactDriver").read_text()
    if proc.returncode != 0 or "End" not in log:
        raise RuntimeError(f"contactDriver failed in {case}:\n{log[-2000:]}")
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)",
                    (case / "log.time").read_text())
    builds = len(re.findall(r"binnedCollision: list build", log))
    return wall, int(rss.group(1)) / 1024, builds


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--no-coupled", dest="coupled", action="store_false")
    ap.add_argument("--scale", type=float, default=1.0,
                    help="multiply every step count (a quick look: 0.1)")
    args = ap.parse_args(argv)
    runs = [(e, l, n, max(2 * k, int(s * args.scale) // k * k), k, c)
            for e, l, n, s, k, c in RUNS]
    rows = []
    t_start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        cases = {}
        for engine, label, n, steps, sub, cartesian in runs:
            key = (n, sub, cartesian)
            if key not in cases:
                dt = DT * sub
                case = bed_case(
                    Path(tmp) / f"bed_{n}_{sub}_{int(cartesian)}", n, BOX, CELLS,
                    dict(deltaT=dt, endTime=dt, pairModel="pairHertzMindlinJKR"))
                if sub > 1:
                    kc = case / "constant" / "kinematicCloudProperties"
                    kc.write_text(re.sub(r"rayleighFraction\s+[^;]+;",
                                         f"rayleighFraction {RAYLEIGH_FRACTION_10};",
                                         kc.read_text()))
                if cartesian:
                    set_solution(case, "cartesianSubCycles yes;")
                cases[key] = case
            case = cases[key]
            set_collision_model(case, engine, debug=(engine == "binnedCollision"))
            loops, rss, builds = [], [], 0
            for _ in range(args.repeats):
                full, mem, builds = timed_run(case, steps // sub, DT * sub)
                startup, _, _ = timed_run(case, 1, DT * sub)
                loops.append(full - startup)
                rss.append(mem)
                print(f"{engine:15s} {label:26s} n={n:6d} steps={steps:5d}:"
                      f" run {full:.2f} s, start-up {startup:.2f} s,"
                      f" peak {mem:.0f} MiB, {builds} list builds", flush=True)
            med = statistics.median(loops)
            rows.append(dict(engine=engine, label=label, particles=n, steps=steps,
                             loops=[round(v, 3) for v in loops], median_s=med,
                             rate=n * (steps - sub) / med, peak_MiB=max(rss),
                             builds=builds, family=f"DEM x{sub}"))
    if args.coupled:
        with tempfile.TemporaryDirectory() as tmp:
            cases = {}
            for engine, n, steps, cartesian in COUPLED:
                steps = max(2, int(steps * args.scale))
                key = (n, cartesian)
                if key not in cases:
                    cases[key] = coupled_case(Path(tmp) / f"coupled_{n}_{int(cartesian)}", n)
                    if cartesian:
                        set_solution(cases[key], "cartesianSubCycles yes;")
                case = cases[key]
                set_collision_model(case, engine)
                loops, rss = [], []
                for _ in range(args.repeats):
                    full, mem, sub_full = coupled_run(case, steps)
                    startup, _, sub_one = coupled_run(case, 1)
                    loops.append(full - startup)
                    rss.append(mem)
                    print(f"coupled {engine:15s} n={n:6d} fluid steps={steps:4d}:"
                          f" run {full:.2f} s, start-up {startup:.2f} s,"
                          f" {sub_full} sub-cycles, peak {mem:.0f} MiB", flush=True)
                med = statistics.median(loops)
                rows.append(dict(engine=engine,
                                 label="coupled, Cartesian" if cartesian else "coupled",
                                 particles=n, family="coupled",
                                 steps=sub_full - sub_one,
                                 loops=[round(v, 3) for v in loops], median_s=med,
                                 rate=n * (sub_full - sub_one) / med,
                                 peak_MiB=max(rss), builds=0))
    for r in rows:
        stock = next(s for s in rows if s["engine"] == "pairCollision"
                     and s["particles"] == r["particles"]
                     and s["family"] == r["family"])
        r["speedup"] = r["rate"] / stock["rate"]
        r["vs_liggghts"] = r["rate"] / LIGGGHTS[r["particles"]]
    out = HERE / "results"
    out.mkdir(exist_ok=True)
    with open(out / "contact_engine.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["engine", "run", "particles", "steps", "repeats_loop_s",
                    "median_loop_s", "particle_steps_per_s", "peak_rss_MiB",
                    "list_builds", "speedup_vs_pairCollision", "fraction_of_LIGGGHTS"])
        for r in rows:
            w.writerow([r["engine"], r["label"], r["particles"], r["steps"],
                        " ".join(map(str, r["loops"])), f"{r['median_s']:.4f}",
                        f"{r['rate']:.4g}", f"{r['peak_MiB']:.0f}", r["builds"],
                        f"{r['speedup']:.2f}", f"{r['vs_liggghts']:.3f}"])
    md = ["| engine | run | particles | DEM steps | median loop (s) | particle-steps/s |"
          " peak RSS (MiB) | list builds | x pairCollision | / LIGGGHTS |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['engine']} | {r['label']} | {r['particles']} | {r['steps']} |"
                  f" {r['median_s']:.3f} | {r['rate']:.3g} | {r['peak_MiB']:.0f} |"
                  f" {r['builds'] if r['engine'] == 'binnedCollision' and r['family'] != 'coupled' else '-'} |"
                  f" {r['speedup']:.1f} | {r['vs_liggghts']:.3f} |")
    md.append("")
    md.append("LIGGGHTS 3.8 (Hertz-Mindlin + rolling, one core): "
              "4.4e6 (5,000) and 3.6e6 (20,000) particle-steps/s; "
              "the goal is 1.5 x that, the floor 30 x pairCollision.")
    (out / "contact_engine.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    print(f"total benchmark time {time.perf_counter() - t_start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
