#!/usr/bin/env python
"""Benchmark (not a test): particle-steps per second of the contact engines,
binnedCollision against stock pairCollision (issue 5), DEM only.

Method
    tests/contactDriver: the real colliding cloud (basicKinematicCollidingCloud)
    with no gas coupling, gravity -9.81 z, pairHertzMindlinJKR +
    wallHertzMindlin, paper properties (d = 40 um, rho = 276 kg/m3,
    E = 100 kPa, nu = 0.3, e = 0.9, mu = 0.3, mu_r = 0.01, gamma = 4e-5 J/m2,
    walls gamma = 0). The paper's box, 3 x 0.4 x 20 mm, walls all round, on
    the issue's mesh of 0.2 mm cells (15 x 2 x 100), where pairCollision was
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

from fbald.foam import foam_command  # noqa: E402
from contact_tools import bed_case, set_collision_model, set_end_time  # noqa: E402

BOX = (3e-3, 4e-4, 20e-3)
CELLS = (15, 2, 100)
DT = 1e-7
# LIGGGHTS 3.8, Hertz-Mindlin + rolling friction, one core (issue 5)
LIGGGHTS = {5000: 4.4e6, 20000: 3.6e6}
# (engine, label, particles, steps)
RUNS = [
    ("pairCollision", "same steps", 5000, 200),
    ("binnedCollision", "same steps", 5000, 200),
    ("binnedCollision", "settled", 5000, 3000),
    ("pairCollision", "same steps", 20000, 60),
    ("binnedCollision", "same steps", 20000, 60),
    ("binnedCollision", "settled", 20000, 800),
]


def timed_run(case: Path, steps: int) -> tuple[float, float, int]:
    """Run contactDriver for `steps` steps; wall time (s), peak RSS (MiB),
    list builds (binnedCollision's debug lines)."""
    set_end_time(case, steps * DT)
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
    ap.add_argument("--scale", type=float, default=1.0,
                    help="multiply every step count (a quick look: 0.1)")
    args = ap.parse_args(argv)
    runs = [(e, l, n, max(2, int(s * args.scale))) for e, l, n, s in RUNS]
    rows = []
    t_start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        cases = {}
        for engine, label, n, steps in runs:
            if n not in cases:
                cases[n] = bed_case(
                    Path(tmp) / f"bed_{n}", n, BOX, CELLS,
                    dict(deltaT=DT, endTime=DT, pairModel="pairHertzMindlinJKR"))
            case = cases[n]
            set_collision_model(case, engine, debug=(engine == "binnedCollision"))
            loops, rss, builds = [], [], 0
            for _ in range(args.repeats):
                full, mem, builds = timed_run(case, steps)
                startup, _, _ = timed_run(case, 1)
                loops.append(full - startup)
                rss.append(mem)
                print(f"{engine:15s} {label:10s} n={n:6d} steps={steps:5d}:"
                      f" run {full:.2f} s, start-up {startup:.2f} s,"
                      f" peak {mem:.0f} MiB, {builds} list builds", flush=True)
            med = statistics.median(loops)
            rows.append(dict(engine=engine, label=label, particles=n, steps=steps,
                             loops=[round(v, 3) for v in loops], median_s=med,
                             rate=n * (steps - 1) / med, peak_MiB=max(rss),
                             builds=builds))
    for r in rows:
        stock = next(s for s in rows if s["engine"] == "pairCollision"
                     and s["particles"] == r["particles"])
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
    md = ["| engine | run | particles | steps | median loop (s) | particle-steps/s |"
          " peak RSS (MiB) | list builds | x pairCollision | / LIGGGHTS |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['engine']} | {r['label']} | {r['particles']} | {r['steps']} |"
                  f" {r['median_s']:.3f} | {r['rate']:.3g} | {r['peak_MiB']:.0f} |"
                  f" {r['builds'] if r['engine'] == 'binnedCollision' else '-'} |"
                  f" {r['speedup']:.1f} | {r['vs_liggghts']:.3f} |")
    md.append("")
    md.append("LIGGGHTS 3.8 (issue 5, Hertz-Mindlin + rolling, one core): "
              "4.4e6 (5,000) and 3.6e6 (20,000) particle-steps/s; "
              "the goal is 1.5 x that, the floor 30 x pairCollision.")
    (out / "contact_engine.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    print(f"total benchmark time {time.perf_counter() - t_start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
