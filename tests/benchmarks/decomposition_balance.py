#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): 2 ranks decomposed on the work against OpenFOAM's
simple method.

Method
    strong_scaling.py's case (the paper's box and mesh, --particles packed
    particles, a configuration of CONFIGS) on 2 ranks decomposed two ways:
    fbald's (fbald.decomposition: x slabs cut between whole cell layers on
    the particles' work plus the cells', OpenFOAM's manual method) and
    OpenFOAM's simple method with the same layout (equal cell counts, which
    on the 15 x 2 x 100 mesh cut a cell layer across the bed). The serial
    run and the two decompositions take turns, --repeats rounds; wall time
    per fluid step from the difference of a long and a short run, medians,
    efficiency against the serial run of the same rounds.

Usage
    python tests/benchmarks/decomposition_balance.py [--config vibrating]
        [--particles 20000] [--repeats 3]
Writes tests/benchmarks/results/decomposition_balance_<config>.md.
"""
from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import strong_scaling as ss  # noqa: E402
from fbald.decomposition import cells, layout  # noqa: E402
from fbald.foam import foam_env, run_app  # noqa: E402
from fbald.parameters import read_parameters  # noqa: E402

RESULTS = HERE / "results"


def simple(case: Path) -> None:
    """Redecompose with OpenFOAM's simple method in fbald's layout."""
    n = layout(2, *cells(read_parameters(case)))
    (case / "constant" / "cellDecomposition").unlink(missing_ok=True)
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        f"numberOfSubdomains 2;\nmethod simple;\ncoeffs {{ n ({n[0]} {n[1]} {n[2]}); }}\n")
    run_app("decomposePar", case, "-force")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="vibrating", choices=list(ss.CONFIGS))
    ap.add_argument("--particles", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    env = foam_env()
    short, long = ss.CONFIGS[args.config][1]
    variants = ("serial", "fbald", "simple")
    with tempfile.TemporaryDirectory(prefix="fbald_decomp_") as tmp:
        root = Path(tmp)
        cases = {}
        for steps in (short, long):
            cases[("serial", steps)] = ss.make_case(root / "serial", args.config,
                                                    args.particles, 1, steps)
            cases[("fbald", steps)] = ss.make_case(root / "fbald", args.config,
                                                   args.particles, 2, steps)
            cases[("simple", steps)] = ss.make_case(root / "simple", args.config,
                                                    args.particles, 2, steps)
            simple(cases[("simple", steps)])
        method = (cases[("fbald", long)] / "system" / "decomposeParDict").read_text()
        if "manual" not in method:
            print("decomposition_balance: fbald's decomposition fell back to simple "
                  "(no particles?)", file=sys.stderr)
            return 1
        wall = {v: [] for v in variants}
        others = {v: [] for v in variants}
        balance = {}
        for r in range(args.repeats):
            for v in variants:
                n = 1 if v == "serial" else 2
                got = {}
                for steps in (short, long):
                    ss.fresh(cases[(v, steps)], n)
                    got[steps] = ss.timed_solver(cases[(v, steps)], n, env)
                wall[v].append((got[long][0] - got[short][0]) / (long - short))
                others[v].append(max(got[short][2], got[long][2]))
                balance[v] = ss.particle_balance(cases[(v, long)], n)
                print(f"  {args.config} round {r + 1} {v}: {wall[v][-1] * 1e3:.1f} ms per step "
                      f"(other work {others[v][-1]:.2f} cores)", file=sys.stderr, flush=True)
    med = {v: statistics.median(wall[v]) for v in variants}
    lines = [
        f"# 2 ranks decomposed on the work against the simple method "
        f"(decomposition_balance.py, {args.config})",
        "",
        f"strong_scaling.py's {args.config} case, {args.particles} packed particles on the "
        f"paper's 15 x 2 x 100 mesh; serial and both decompositions in turn, {args.repeats} "
        "rounds, wall ms per fluid step (a long less a short run), medians; efficiency = serial "
        "/ (2 x 2-rank). fbald: x slabs cut between whole cell layers on the particles plus "
        "the cells' gas weight (manual method); simple: OpenFOAM's equal cell counts in the "
        "same layout.",
        "",
        "| decomposition | ms per step | efficiency | particle balance (mean / largest rank) "
        "| rounds (ms) | other work (cores) |",
        "|---|---|---|---|---|---|",
    ]
    for v in variants:
        eff = "-" if v == "serial" else f"{med['serial'] / (2 * med[v]):.2f}"
        lines.append(f"| {v} | {med[v] * 1e3:.1f} | {eff} | {balance[v]:.3f} | "
                     + " ".join(f"{w * 1e3:.1f}" for w in wall[v]) + " | "
                     + " ".join(f"{o:.2f}" for o in others[v]) + " |")
    RESULTS.mkdir(exist_ok=True)
    out = RESULTS / f"decomposition_balance_{args.config}.md"
    out.write_text("\n".join(lines) + "\n")
    print(f"decomposition_balance: wrote {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
