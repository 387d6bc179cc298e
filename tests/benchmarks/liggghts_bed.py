#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): particle-steps per second of fbald's contact
engine and of LIGGGHTS on the same settled bed, both codes in one run.

Method
    Bed: LIGGGHTS (Debian's ``liggghts``, installed by this script's setup
    step when missing) places n particles of the paper (d = 40 um,
    rho = 276 kg/m3) at random, non-overlapping, at solid fraction 0.30 in
    the lower part of the 3 x 0.4 x 20 mm box (height n V_p / (0.30 A)),
    walls all round, and settles them for 40,000 steps of 5e-7 s of
    Hertz-Mindlin (E = 100 kPa, nu = 0.3, e = 0.9, mu = 0.3, mu_r = 0.01)
    under gravity; then the velocities and spins are set to zero: both
    codes start from the positions it writes (17 digits), at rest.

    Timed runs, 5,000 DEM steps of 5e-7 s each, interleaved (every
    configuration once, then again, three times):
    - LIGGGHTS: Hertz-Mindlin with tangential history and CDT rolling
      friction, walls the same model; and the same plus cohesion sjkr
      (cohesionEnergyDensity below: there for the cost of the cohesion
      term). Neighbour skin 4.2 um, binned, rebuilt when needed. Loop time:
      LIGGGHTS's own "Loop time" of the run (start-up excluded); with
      --clock cpu, the run's CPU time less that of a one-step run.
    - fbald: tests/contactDriver (the colliding cloud, no gas coupling,
      gravity), binnedCollision with pairHertzMindlinJKR + wallHertzMindlin
      (gamma = 4e-5 J/m2 between particles, none at the walls) on the
      paper's mesh (15 x 2 x 100 cells), skin 4.2 um: (a) steps of 5e-7 s,
      one collision sub-cycle a step (upstream's tracking each step);
      (b) fluid steps of 5e-6 s with ten Cartesian sub-cycles of 5e-7 s
      (cartesianSubCycles yes), as the coupled solver runs; (c) as (b)
      with the pair history in the collision records at every sub-step
      (flatHistory no), the engine's other path. Loop time: the
      run's wall time (--clock cpu: CPU time) less that of a one-step
      run of the same case.
    In (b) and (c) the Rayleigh bound asks for ten sub-cycles a fluid step,
    the Hertz bound of a fast parcel for more in some steps; the DEM steps
    are those run (the sub-cycles of the log).
    Particle-steps per second = n x DEM steps / loop time; the figure is the
    median of three; peak memory is the largest resident set
    (/usr/bin/time -v). Ratios are against LIGGGHTS Hertz-Mindlin of the
    same size and the same run.

Usage
    python tests/benchmarks/liggghts_bed.py [--sizes 5000 20000]
        [--steps 5000] [--repeats 3] [--name liggghts_bed] [--beds DIR]
        [--configs ...] [--clock wall|cpu]
--beds keeps the settled beds there (made when absent, reused otherwise, so
a later run times the same beds). Writes tests/benchmarks/results/<name>.md
and <name>.csv.
"""
from __future__ import annotations

import argparse
import csv
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from fbald.foam import foam_command  # noqa: E402
from contact_tools import (D, RHO, E, NU, bed_case, set_collision_model,  # noqa: E402
                           set_end_time, set_solution, write_case)

BOX = (3e-3, 4e-4, 20e-3)
CELLS = (15, 2, 100)
DT = 5e-7
SETTLE_STEPS = 40000
SOLID_FRACTION = 0.30
SKIN = 4.2e-6
RESTITUTION, FRICTION, ROLLING = 0.9, 0.3, 0.01
# sjkr cohesion energy density (J/m3): the cost of the cohesion term
COHESION_ENERGY_DENSITY = 1e3
FLUID_SUBCYCLES = 10

CONFIGS = {
    "liggghts_hm": "LIGGGHTS 3.8, Hertz-Mindlin, tangential history, CDT rolling",
    "liggghts_sjkr": "LIGGGHTS 3.8, same + cohesion sjkr",
    "fbald_1": "fbald contactDriver, binnedCollision, pairHertzMindlinJKR +"
               " wallHertzMindlin, one sub-cycle a step",
    "fbald_cart": "same, fluid step 5e-6 s with 10 Cartesian sub-cycles of 5e-7 s",
    "fbald_cart_records": "same, pair history in the collision records at every"
                          " sub-step (flatHistory no)",
}


# ------------------------------------------------------------------ setup
def liggghts_binary() -> str:
    """The LIGGGHTS executable; installs Debian's package when missing."""
    for name in ("liggghts", "lmp_liggghts"):
        if shutil.which(name):
            return name
    cmd = ["apt-get", "install", "-y", "liggghts"]
    if os.geteuid() != 0:
        cmd.insert(0, "sudo")
    print("installing LIGGGHTS:", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    for name in ("liggghts", "lmp_liggghts"):
        if shutil.which(name):
            return name
    raise SystemExit("liggghts_bed.py: Debian package liggghts installed no"
                     " liggghts or lmp_liggghts on PATH")


def rayleigh_time(r=D / 2, rho=RHO, e=E, nu=NU) -> float:
    g = e / (2 * (1 + nu))
    return math.pi * r * math.sqrt(rho / g) / (0.1631 * nu + 0.8766)


# --------------------------------------------------------------- LIGGGHTS
def _liggghts_common(cohesion: bool) -> str:
    lx, ly, lz = BOX
    model = "model hertz tangential history rolling_friction cdt"
    # LIGGGHTS takes the cohesion keyword before the rolling one
    pair = ("pair_style gran model hertz tangential history"
            + (" cohesion sjkr" if cohesion else "") + " rolling_friction cdt")
    walls = "\n".join(
        f"fix w{k} all wall/gran {model} primitive type 1 {plane} {v!r}"
        for k, (plane, v) in enumerate([("xplane", 0.0), ("xplane", lx),
                                        ("yplane", 0.0), ("yplane", ly),
                                        ("zplane", 0.0), ("zplane", lz)]))
    coh = (f"fix m6 all property/global cohesionEnergyDensity peratomtypepair 1"
           f" {COHESION_ENERGY_DENSITY!r}\n" if cohesion else "")
    return f"""atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block 0 {lx!r} 0 {ly!r} 0 {lz!r} units box
"""  , f"""neighbor {SKIN!r} bin
neigh_modify delay 0
soft_particles yes
fix m1 all property/global youngsModulus peratomtype {E!r}
fix m2 all property/global poissonsRatio peratomtype {NU!r}
fix m3 all property/global coefficientRestitution peratomtypepair 1 {RESTITUTION!r}
fix m4 all property/global coefficientFriction peratomtypepair 1 {FRICTION!r}
fix m5 all property/global coefficientRollingFriction peratomtypepair 1 {ROLLING!r}
{coh}{pair}
pair_coeff * *
timestep {DT!r}
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
{walls}
fix integr all nve/sphere
"""


def liggghts_settle(exe: str, n: int, work: Path) -> np.ndarray:
    """Random non-overlapping positions at SOLID_FRACTION in the lower box,
    SETTLE_STEPS of Hertz-Mindlin under gravity; the positions (n x 3)."""
    work.mkdir(parents=True, exist_ok=True)
    lx, ly, _ = BOX
    height = n * math.pi * D**3 / 6 / (SOLID_FRACTION * lx * ly)
    head, models = _liggghts_common(False)
    text = head + "create_box 1 box\n" + models + f"""
fix pts all particletemplate/sphere 15485863 atom_type 1 volume_limit 1e-20 density constant {RHO!r} radius constant {D / 2!r}
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
region bed block 0 {lx!r} 0 {ly!r} 0 {height!r} units box
fix ins all insert/pack seed 86028157 distributiontemplate pdd insert_every once maxattempt 2000 overlapcheck yes all_in yes particles_in_region {n} region bed
thermo 5000
run 1
unfix ins
run {SETTLE_STEPS}
dump bed all custom 1 bed.dump id x y z
dump_modify bed format "%d %.17g %.17g %.17g"
run 0
"""
    (work / "in.settle").write_text(text)
    t0 = time.perf_counter()
    # screen output to a file: LIGGGHTS's insertion writes to it
    proc = subprocess.run([exe, "-in", "in.settle", "-log", "log.settle",
                           "-echo", "none", "-screen", "screen.settle"], cwd=work)
    if proc.returncode != 0:
        raise RuntimeError(f"LIGGGHTS settling failed in {work}:\n"
                           + (work / "log.settle").read_text(errors="replace")[-3000:])
    rows = _read_dump(work / "bed.dump")
    if len(rows) != n:
        raise RuntimeError(f"LIGGGHTS inserted {len(rows)} of {n} particles"
                           f" (see {work / 'log.settle'})")
    print(f"settled bed n={n}: {time.perf_counter() - t0:.0f} s", flush=True)
    return rows[:, 1:4]


def _read_dump(path: Path) -> np.ndarray:
    lines = path.read_text().splitlines()
    k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    rows = np.array([l.split() for l in lines[k + 1:] if l.strip()], dtype=float)
    return rows[np.argsort(rows[:, 0])]


def liggghts_case(n: int, xyz: np.ndarray, work: Path, cohesion: bool,
                  steps: int) -> Path:
    """The settled bed at rest as a data file and a timed input."""
    work.mkdir(parents=True, exist_ok=True)
    lx, ly, lz = BOX
    atoms = "\n".join(f"{i + 1} 1 {D!r} {RHO!r} {x:.17g} {y:.17g} {z:.17g}"
                      for i, (x, y, z) in enumerate(xyz))
    (work / "bed.data").write_text(
        f"LIGGGHTS data file\n\n{n} atoms\n1 atom types\n\n"
        f"0 {lx!r} xlo xhi\n0 {ly!r} ylo yhi\n0 {lz!r} zlo zhi\n\n"
        f"Atoms\n\n{atoms}\n")
    head, models = _liggghts_common(cohesion)
    (work / "in.run").write_text(head + "read_data bed.data\n" + models
                                 + f"thermo {steps}\nrun {steps}\n")
    (work / "in.run1").write_text(head + "read_data bed.data\n" + models
                                  + "thermo 1\nrun 1\n")
    return work


def _time_v(text: str) -> tuple[float, float]:
    """CPU seconds (user + system) and peak RSS (MiB) of /usr/bin/time -v."""
    cpu = sum(float(v) for v in re.findall(
        r"(?:User|System) time \(seconds\): ([0-9.]+)", text))
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
    return cpu, int(rss.group(1)) / 1024


def _liggghts_once(exe: str, case: Path, inp: str) -> tuple[float, float, float, int]:
    proc = subprocess.run(["/usr/bin/time", "-v", exe, "-in", inp, "-log",
                           "log.run", "-echo", "none", "-screen", "screen.run"],
                          cwd=case, stderr=subprocess.PIPE, text=True)
    log = (case / "log.run").read_text(errors="replace")
    m = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps", log)
    if proc.returncode != 0 or not m:
        raise RuntimeError(f"LIGGGHTS failed in {case}:\n{log[-3000:]}")
    cpu, rss = _time_v(proc.stderr)
    return float(m.group(1)), cpu, rss, int(m.group(2))


def liggghts_run(exe: str, case: Path, clock: str = "wall") -> tuple[float, float, int]:
    """Loop time (s), peak RSS (MiB), steps. clock cpu: the CPU time of the
    run less that of a one-step run of the same input (start-up)."""
    loop, cpu, rss, steps = _liggghts_once(exe, case, "in.run")
    if clock == "wall":
        return loop, rss, steps
    _, cpu1, _, steps1 = _liggghts_once(exe, case, "in.run1")
    return cpu - cpu1, rss, steps - steps1


# ------------------------------------------------------------------ fbald
def fbald_case(n: int, xyz: np.ndarray, dest: Path, cartesian: bool,
               flat_history: bool = True) -> Path:
    dt = DT * (FLUID_SUBCYCLES if cartesian else 1)
    params = dict(deltaT=dt, endTime=dt, pairModel="pairHertzMindlinJKR")
    case = bed_case(dest, n, BOX, CELLS, params, gravity=True)
    write_case(case, params, [dict(position=p) for p in xyz], print_every=10**9)
    kc = case / "constant" / "kinematicCloudProperties"
    if cartesian:
        # rayleighFraction so that the Rayleigh bound asks for exactly ten
        # sub-cycles of the fluid step (the Hertz bound is far above at rest)
        frac = 1.0005 * DT / rayleigh_time()
        kc.write_text(re.sub(r"rayleighFraction\s+[^;]+;",
                             f"rayleighFraction {frac!r};", kc.read_text()))
        set_solution(case, "cartesianSubCycles yes;")
    set_collision_model(case, "binnedCollision", skin=SKIN,
                        flatHistory="yes" if flat_history else "no")
    return case


def fbald_run(case: Path, steps: int, dt: float,
              clock: str = "wall") -> tuple[float, float, str]:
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
        raise RuntimeError(f"contactDriver failed in {case}:\n{log[-3000:]}")
    cpu, rss = _time_v((case / "log.time").read_text())
    return (wall if clock == "wall" else cpu), rss, log


def fbald_timed(case: Path, steps: int, cartesian: bool,
                clock: str = "wall") -> tuple[float, float, int]:
    """Loop time (s), peak RSS (MiB), DEM steps of the loop."""
    sub = FLUID_SUBCYCLES if cartesian else 1
    fluid_steps = steps // sub
    full, rss, log = fbald_run(case, fluid_steps, DT * sub, clock)
    startup, _, log1 = fbald_run(case, 1, DT * sub, clock)
    if not cartesian:
        return full - startup, rss, fluid_steps - 1
    # DEM steps as run: ten sub-cycles a step or more where the Hertz bound
    # of a fast parcel asks for more
    pat = r"(\d+) move-collide subCycles \(Cartesian\)"
    counts = [int(v) for v in re.findall(pat, log)]
    if len(counts) != fluid_steps or min(counts) < sub:
        raise RuntimeError(f"expected {fluid_steps} steps of at least {sub}"
                           f" Cartesian sub-cycles in {case}")
    return full - startup, rss, sum(counts) - sum(int(v) for v in re.findall(pat, log1))


# ------------------------------------------------------------------- main
def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[5000, 20000])
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--configs", nargs="+",
                    default=["liggghts_hm", "liggghts_sjkr", "fbald_1", "fbald_cart"],
                    choices=list(CONFIGS))
    ap.add_argument("--name", default="liggghts_bed")
    ap.add_argument("--label", default="",
                    help="a line for the table's caption (the engine version)")
    ap.add_argument("--beds", type=Path, default=None,
                    help="folder of the settled beds (kept, reused)")
    ap.add_argument("--clock", choices=["wall", "cpu"], default="wall",
                    help="loop time as wall time (LIGGGHTS's Loop time) or as"
                         " CPU time less a one-step run's (a machine shared"
                         " with other runs)")
    args = ap.parse_args(argv)
    if args.steps % FLUID_SUBCYCLES:
        ap.error(f"--steps must be a multiple of {FLUID_SUBCYCLES}")
    exe = liggghts_binary()
    t_start = time.perf_counter()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        beds = args.beds or tmp / "beds"
        for n in args.sizes:
            bed_file = beds / f"bed_{n}.txt"
            if bed_file.exists():
                xyz = np.loadtxt(bed_file)
            else:
                xyz = liggghts_settle(exe, n, beds / f"settle_{n}")
                np.savetxt(bed_file, xyz, fmt="%.17g")
            cases = {}
            for c in args.configs:
                if c.startswith("liggghts"):
                    cases[c] = liggghts_case(n, xyz, tmp / f"{c}_{n}",
                                             c == "liggghts_sjkr", args.steps)
                else:
                    cases[c] = fbald_case(n, xyz, tmp / f"{c}_{n}", c != "fbald_1",
                                          c != "fbald_cart_records")
            loops = {c: [] for c in args.configs}
            rss = {c: [] for c in args.configs}
            steps = {}
            for rep in range(args.repeats):
                for c in args.configs:
                    if c.startswith("liggghts"):
                        loop, mem, k = liggghts_run(exe, cases[c], args.clock)
                    else:
                        loop, mem, k = fbald_timed(cases[c], args.steps,
                                                   c != "fbald_1", args.clock)
                    loops[c].append(loop)
                    rss[c].append(mem)
                    steps[c] = k
                    print(f"n={n:6d} {c:14s} repeat {rep + 1}: loop {loop:.2f} s"
                          f" for {k} steps, {n * k / loop:.3g} particle-steps/s,"
                          f" peak {mem:.0f} MiB", flush=True)
            for c in args.configs:
                med = statistics.median(loops[c])
                rows.append(dict(config=c, particles=n, steps=steps[c],
                                 loops=[round(v, 3) for v in loops[c]],
                                 median_s=med, rate=n * steps[c] / med,
                                 peak=max(rss[c])))
    for r in rows:
        ref = next((s for s in rows if s["config"] == "liggghts_hm"
                    and s["particles"] == r["particles"]), None)
        r["ratio"] = r["rate"] / ref["rate"] if ref else float("nan")
    out = HERE / "results"
    out.mkdir(exist_ok=True)
    with open(out / f"{args.name}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["config", "particles", "steps", "repeats_loop_s", "median_loop_s",
                    "particle_steps_per_s", "ratio_to_liggghts_hm", "peak_rss_MiB"])
        for r in rows:
            w.writerow([r["config"], r["particles"], r["steps"],
                        " ".join(map(str, r["loops"])), f"{r['median_s']:.4f}",
                        f"{r['rate']:.4g}", f"{r['ratio']:.3f}", f"{r['peak']:.0f}"])
    sizes = sorted({r["particles"] for r in rows})
    md = ["| code | " + " | ".join(f"{n:,}" for n in sizes) + " |",
          "|---|" + "---|" * len(sizes)]
    for c in args.configs:
        cells = []
        for n in sizes:
            r = next(r for r in rows if r["config"] == c and r["particles"] == n)
            cells.append(f"{r['rate']:.3g}" + ("" if c == "liggghts_hm"
                                               else f" ({r['ratio']:.2f}x)"))
        md.append(f"| {CONFIGS[c]} | " + " | ".join(cells) + " |")
    md.append("")
    clock = ("" if args.clock == "wall" else
             " (loop time: CPU time less that of a one-step run)")
    md.append(f"Particle-steps per second{clock}, median of {args.repeats} interleaved runs of"
              f" {args.steps} DEM steps of {DT:g} s on the bed LIGGGHTS settled"
              f" ({SETTLE_STEPS} steps), ratios against LIGGGHTS Hertz-Mindlin of the"
              f" same run; peak resident memory (MiB): "
              + ", ".join(f"{r['config']} {r['particles']}: {r['peak']:.0f}" for r in rows)
              + ".")
    if args.label:
        md.append("")
        md.append(args.label)
    (out / f"{args.name}.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    print(f"total benchmark time {time.perf_counter() - t_start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
