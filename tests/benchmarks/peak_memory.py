#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): peak resident memory of the coupled solver with
each contact engine, against the figures of contact_engine.csv.

Method
    contact_engine.py's coupled runs (ultrasonicDPMFoam on the paper's box
    and mesh, 5,000 and 20,000 particles at rest on a lattice, static gas
    in a closed box with a top outlet, fluid step 5e-6 s) with stock
    pairCollision, binnedCollision with tracked sub-cycles and with
    Cartesian sub-cycles, each for --steps fluid steps; the largest
    resident set of the run from /usr/bin/time -v. Memory does not depend
    on the machine's load, so this may run beside other work. The
    reference is the peak_rss_MiB column of the committed
    contact_engine.csv (the engine before its flat arrays, state-only
    halo and single-segment track); the goal is at most 1.2 times it.

Usage
    python tests/benchmarks/peak_memory.py [--steps N]
Writes tests/benchmarks/results/peak_memory.{csv,md}.
"""
from __future__ import annotations

import argparse
import csv
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from contact_engine import (coupled_case, coupled_run, set_collision_model,  # noqa: E402
                            set_solution)

RESULTS = HERE / "results"
ENGINES = [("pairCollision", False), ("binnedCollision", False), ("binnedCollision", True)]


def reference() -> dict:
    """(engine, label, particles) -> peak MiB of the committed contact_engine.csv."""
    out = {}
    with open(RESULTS / "contact_engine.csv", newline="") as f:
        for r in csv.DictReader(f):
            if r["run"].startswith("coupled"):
                out[(r["engine"], r["run"], int(r["particles"]))] = float(r["peak_rss_MiB"])
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=10, help="fluid steps a run (default 10)")
    args = ap.parse_args()
    if args.steps < 1:
        print(f"peak_memory: --steps {args.steps}: must be at least 1", file=sys.stderr)
        return 2
    ref = reference()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in (5000, 20000):
            for engine, cartesian in ENGINES:
                case = coupled_case(Path(tmp) / f"c_{n}_{engine}_{int(cartesian)}", n)
                if cartesian:
                    set_solution(case, "cartesianSubCycles yes;")
                set_collision_model(case, engine)
                label = "coupled, Cartesian" if cartesian else "coupled"
                _, mib, _ = coupled_run(case, args.steps)
                before = ref.get((engine, label, n), float("nan"))
                rows.append(dict(engine=engine, run=label, particles=n, steps=args.steps,
                                 peak_rss_MiB=round(mib, 1), reference_MiB=before,
                                 ratio=round(mib / before, 3)))
                print(f"{engine:15s} {label:20s} n={n:6d}: peak {mib:.0f} MiB "
                      f"(reference {before:.0f})", file=sys.stderr, flush=True)
    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / "peak_memory.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = ["# Peak memory of the coupled solver (peak_memory.py)", "",
             f"ultrasonicDPMFoam, contact_engine.py's coupled case (the paper's box and mesh, "
             f"static gas), {args.steps} fluid steps of 5e-6 s; largest resident set "
             "(/usr/bin/time -v) against the committed contact_engine.csv.", "",
             "| engine | run | particles | peak RSS (MiB) | contact_engine.csv (MiB) | ratio |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['engine']} | {r['run']} | {r['particles']} | {r['peak_rss_MiB']:.0f} "
                     f"| {r['reference_MiB']:.0f} | {r['ratio']:.2f} |")
    (RESULTS / "peak_memory.md").write_text("\n".join(lines) + "\n")
    print((RESULTS / "peak_memory.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
