#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): where the 2-rank run of ultrasonicDPMFoam loses
time against the serial one, part by part.

Method
    strong_scaling.py's case (the paper's box and 15 x 2 x 100 mesh, a packed
    bed of --particles particles, the fluid step 5e-6 s, JKR, binnedCollision
    with Cartesian sub-cycles) in one configuration (--config: static, still
    or vibrating), with OpenFOAM's profiling switched on in controlDict. The
    solver and the contact engine mark their parts with profiling triggers
    (fbald::moveMesh, fbald::evolveCloud and inside it the sub-cycles' gas
    values, drift and fluid forces, the engine's parcel gathering, its
    agreement on a rebuild, the history's return and take, the pair and
    wall lists (bins, pairs, walls, send lists), the halo exchange, the pair
    and wall contacts, the contact records' expiry and the one track a step;
    fbald::couplingFields, fbald::UcEqn,
    fbald::pressureCorrectors), each rank writing its own
    uniform/profiling. A part's cost per step is its total time in a long
    run less that in a short run, over the steps between (start-up drops
    out). The serial and the 2-rank runs take turns, --repeats rounds,
    medians; each round waits (up to 60 s) for the machine to be quiet,
    since a rank sharing its core stalls every exchange.
    The loss of a part on a rank is its 2-rank time less half its serial
    time: the parts' losses add up to the step's loss, 2-rank wall time less
    half the serial time, so the efficiency is serial / (2 x 2-rank).
    Waiting for the slower rank shows in the parts that synchronize (the
    halo exchange, the linear solvers' reductions, the cloud's transfers in
    the track).

Usage
    python tests/benchmarks/parallel_parts.py [--particles 20000] [--config static]
        [--repeats 3] [--steps 10 60] [--name SUFFIX]
Writes tests/benchmarks/results/parallel_parts<SUFFIX>.csv and .md.
"""
from __future__ import annotations

import argparse
import csv
import re
import statistics
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parents[1]))

import strong_scaling as ss  # noqa: E402
from fbald.foam import foam_env  # noqa: E402
from fbald.post import readers  # noqa: E402

RESULTS = HERE / "results"
PROFILING = """
profiling
{
    active      true;
    cpuInfo     false;
    memInfo     false;
    sysInfo     false;
}
"""
#: The parts reported, in the order of a fluid step; "(rest of ...)" rows
#: are what their parent spends outside the parts listed under it
CLOUD_PARTS = ("cartesianSubCycles::gasAtParcels", "cartesianSubCycles::driftAndFluidForces",
               "binnedCollision::gatherParcels", "binnedCollision::rebuildReduce",
               "binnedCollision::returnHistory", "binnedCollision::lists",
               "binnedCollision::halo", "binnedCollision::takeHistory",
               "binnedCollision::pairs", "binnedCollision::walls", "binnedCollision::records",
               "cartesianSubCycles::track")
#: Inside binnedCollision::lists (shown, not added to the rests)
LIST_PARTS = ("binnedCollision::lists::bins", "binnedCollision::lists::pairs",
              "binnedCollision::lists::walls", "binnedCollision::lists::send")
STEP_PARTS = ("fbald::moveMesh", "fbald::evolveCloud", "fbald::couplingFields",
              "fbald::UcEqn", "fbald::pressureCorrectors")
_TRIGGER = re.compile(r'description\s+"([^"]+)";\s*calls\s+(\d+);\s*totalTime\s+([-+.\deE]+);')


def read_profile(folder: Path) -> dict[str, float]:
    """Total seconds per trigger description in the latest written time's
    uniform/profiling of a case or processor folder."""
    path = folder / readers.times(folder)[-1] / "uniform" / "profiling"
    if not path.is_file():
        raise RuntimeError(f"{path}: no profiling written (profiling active in controlDict?)")
    out: dict[str, float] = {}
    for desc, _calls, total in _TRIGGER.findall(path.read_text()):
        out[desc] = out.get(desc, 0.0) + float(total)
    return out


def parts_of(profile: dict[str, float]) -> dict[str, float]:
    """The reported parts and the cloud's rest (the step's rest needs the
    wall time: with_rest)."""
    out = {k: profile.get(k, 0.0) for k in CLOUD_PARTS + LIST_PARTS + STEP_PARTS}
    out["(rest of the cloud's step)"] = out["fbald::evolveCloud"] - sum(out[k] for k in CLOUD_PARTS)
    return out


ORDER = ("fbald::moveMesh", *CLOUD_PARTS[:6], *LIST_PARTS, *CLOUD_PARTS[6:],
         "(rest of the cloud's step)", "fbald::evolveCloud",
         "fbald::couplingFields", "fbald::UcEqn", "fbald::pressureCorrectors",
         "(rest of the fluid step)", "whole step")


def make(root: Path, config: str, particles: int, nprocs: int, steps: int) -> Path:
    case = ss.make_case(root, config, particles, nprocs, steps)
    control = case / "system" / "controlDict"
    control.write_text(control.read_text() + PROFILING)
    return case


def per_step(root_cases: dict, nprocs: int, short: int, long: int) -> list[dict[str, float]]:
    """Per rank: each part's seconds per fluid step (long less short run)."""
    out = []
    for k in range(nprocs):
        def folder(case):
            return case if nprocs == 1 else case / f"processor{k}"
        a = parts_of(read_profile(folder(root_cases[short])))
        b = parts_of(read_profile(folder(root_cases[long])))
        out.append({p: (b[p] - a[p]) / (long - short) for p in ORDER[:-2]})
    return out


def with_rest(parts: dict[str, float], wall: float) -> dict[str, float]:
    """The step's rest (outside the marked parts: the time loop, the gas's
    transport and turbulence, writing) from the wall time per step (the
    root trigger is still running when the profile is written)."""
    rest = wall - sum(parts[k] for k in STEP_PARTS)
    return {**parts, "(rest of the fluid step)": rest, "whole step": wall}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--particles", type=int, default=20000)
    ap.add_argument("--config", choices=tuple(ss.CONFIGS), default="static")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--steps", type=int, nargs=2, default=[10, 60], metavar=("SHORT", "LONG"))
    ap.add_argument("--name", default="", help="suffix of the result files")
    args = ap.parse_args()
    short, long = args.steps
    if not 1 <= short < long:
        ap.error("--steps SHORT LONG: 1 <= SHORT < LONG")
    if args.particles < 100 or args.repeats < 1:
        ap.error("--particles must be at least 100 and --repeats at least 1")
    env = foam_env()
    rounds: list[dict] = []
    with tempfile.TemporaryDirectory(prefix="parallel_parts_") as tmp:
        root = Path(tmp)
        cases = {(n, k): make(root, args.config, args.particles, n, k)
                 for n in (1, 2) for k in (short, long)}
        for r in range(args.repeats):
            used = ss.wait_quiet(limit=60.0, cores=0.3)
            one = {}
            for n in (1, 2):
                walls = {}
                for k in (short, long):
                    ss.fresh(cases[(n, k)], n)
                    walls[k] = ss.timed_solver(cases[(n, k)], n, env)
                wall = (walls[long][0] - walls[short][0]) / (long - short)
                one[n] = dict(parts=[with_rest(p, wall) for p in
                                     per_step({k: cases[(n, k)] for k in (short, long)},
                                              n, short, long)],
                              wall=wall, others=max(walls[short][2], walls[long][2]))
                print(f"  round {r + 1}, {n} rank(s): {one[n]['wall']:.4f} s wall per step "
                      f"(other work {one[n]['others']:.2f} cores; {used:.2f} before)",
                      file=sys.stderr, flush=True)
            rounds.append(one)
        balance = ss.particle_balance(cases[(2, long)], 2)

    def med(n, rank, part):
        return statistics.median(r[n]["parts"][rank][part] for r in rounds)

    rows = []
    for part in ORDER:
        s = med(1, 0, part)
        r0, r1 = med(2, 0, part), med(2, 1, part)
        rows.append(dict(part=part, serial_s=s, rank0_s=r0, rank1_s=r1,
                         loss0_s=r0 - 0.5 * s, loss1_s=r1 - 0.5 * s))
    wall1 = statistics.median(r[1]["wall"] for r in rounds)
    wall2 = statistics.median(r[2]["wall"] for r in rounds)
    eff = wall1 / (2 * wall2)
    eff_rounds = statistics.median(r[1]["wall"] / (2 * r[2]["wall"]) for r in rounds)
    RESULTS.mkdir(exist_ok=True)
    stem = RESULTS / f"parallel_parts{args.name}"
    with open(stem.with_suffix(".csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    ms = 1e3
    lines = [
        "# Where 2 ranks lose time, part by part (parallel_parts.py)", "",
        f"{args.particles} packed particles in the paper's box and mesh (15 x 2 x 100), "
        f"configuration {args.config}, fluid step 5e-6 s, Cartesian sub-cycles; OpenFOAM's "
        f"profiling, each part's time in a {long}-step run less a {short}-step one per step, "
        f"median of {args.repeats} rounds (serial and 2 ranks in turn), ms per fluid step. "
        "Loss = 2-rank time less half the serial time (the parts add up to the step's); "
        "a rank's wait for the other shows in the parts that synchronize.", "",
        f"Wall time per step: serial {wall1 * ms:.1f} ms, 2 ranks {wall2 * ms:.1f} ms: "
        f"efficiency {eff:.2f} (median of the rounds' own: {eff_rounds:.2f}); "
        f"particle balance (mean over largest rank) {balance:.3f}.", "",
        "| part | serial | rank 0 | rank 1 | loss rank 0 | loss rank 1 |",
        "|---|---|---|---|---|---|",
    ]
    lines += [f"| {r['part']} | {r['serial_s'] * ms:.2f} | {r['rank0_s'] * ms:.2f} | "
              f"{r['rank1_s'] * ms:.2f} | {r['loss0_s'] * ms:+.2f} | {r['loss1_s'] * ms:+.2f} |"
              for r in rows]
    lines += ["", "Rounds (wall s per step, serial / 2 ranks; other work in cores): " + "; ".join(
        f"{r[1]['wall']:.4f} / {r[2]['wall']:.4f} ({r[1]['others']:.2f}, {r[2]['others']:.2f})"
        for r in rounds) + "."]
    stem.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
