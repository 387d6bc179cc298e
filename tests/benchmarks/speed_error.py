#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): speed against error on the template bed.

Method
    The library's 20 kHz / 20 um case at the smoke or quick fidelity with a
    packed start, a fluidization span (smoke 2 ms, quick the library's
    1 ms) and 2 vibration periods, run once per sweep point, one at a time,
    by sweep_runs.py (sweep_points.py lists the knobs and what v1912 lacks).
    Each run: the solver's wall and CPU time (getrusage of the
    finished child) and its error against the finest point of its sweep in
    the steady pressure drop, bed height, mean CN, P(CN = 0) and mean
    agglomerate size (fbald.post). Points with the same settings in two
    sweeps (the defaults) are run once.

Usage
    python tests/benchmarks/speed_error.py smoke|quick [--reduced] [--knob K ...]
Writes fbald/data/speed_error_<bed>.csv and .txt (the table and the bed's
description, which fbald report shows) and tests/benchmarks/results/
speed_error_<bed>.md and .png (CPU time against the largest error, with the
Pareto front).
"""
from __future__ import annotations

import argparse
import hashlib
import math
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))

sys.path.insert(0, str(HERE))

import sweep_points  # noqa: E402
from fbald import tables  # noqa: E402
from fbald.post import figures, tradeoff  # noqa: E402
from sweep_runs import run_sweep  # noqa: E402

RESULTS = HERE / "results"
SOLVER = ROOT / "platforms" / "linux64GccDPInt32Opt" / "bin" / "ultrasonicDPMFoam"


def solver_id() -> str:
    """Which solver build (the binary and the project's libraries) and template
    ran (others change both while a sweep runs)."""
    template = hashlib.sha256()
    for f in sorted((ROOT / "templates" / "fluidizedBed").rglob("*")):
        if f.is_file():
            template.update(f.relative_to(ROOT).as_posix().encode() + f.read_bytes())
    solver = hashlib.sha256(SOLVER.read_bytes())
    for lib in sorted((SOLVER.parents[1] / "lib").glob("libfbald*.so")):
        solver.update(lib.read_bytes())
    return (f"sha256 {solver.hexdigest()[:12]}; "
            f"template sha256 {template.hexdigest()[:12]}")


def table_md(rows: list[dict]) -> str:
    head = ["knob", "point", "wall (s)", "CPU (s)", "DEM sub-cycles / step", "Δp (Pa)", "H (mm)", "mean CN", "P(CN=0)",
            "agglomerate", "Δp at f (Pa)", "u wall at f (m/s)", "err Δp", "err H", "err CN",
            "err P0", "err agg", "err Δp f", "err u wall", "largest"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        ref = " (reference)" if r["reference"] else ""
        cells = [r["knob"], r["label"] + ref, f"{r['wall_s']:.1f}", f"{r['cpu_s']:.1f}",
                 f"{r['subcycles']:.3g}",
                 f"{r['steady_dp']:.4g}", f"{r['bed_height'] * 1e3:.4g}", f"{r['mean_cn']:.3f}",
                 f"{r['p_cn0']:.3f}", f"{r['mean_agglomerate']:.3f}",
                 f"{r['dp_amp']:.3g}", f"{r['ux_wall_amp']:.3g}"]
        cells += ["-" if r["reference"] or not math.isfinite(r[f"err_{m}"]) else f"{r[f'err_{m}']:.2g}"
                  for m in tradeoff.METRICS]
        cells.append("-" if r["reference"] else f"{r['error']:.2g}")
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("bed", choices=sorted(sweep_points.BEDS))
    ap.add_argument("--reduced", action="store_true",
                    help="the points that decide the defaults (the quick bed's runs cost minutes)")
    ap.add_argument("--knob", action="append", help="run only these sweeps")
    ap.add_argument("--keep", action="store_true", help="keep the run folders")
    args = ap.parse_args()
    pts = sweep_points.points(args.bed, args.reduced)
    if args.knob:
        known = {p.knob for p in pts}
        bad = [k for k in args.knob if k not in known]
        if bad:
            ap.error(f"--knob {bad[0]}: not a sweep of this bed (has: {', '.join(sorted(known))})")
        pts = [p for p in pts if p.knob in args.knob]
    scratch = Path(tempfile.mkdtemp(prefix=f"speed_error_{args.bed}_"))
    before = solver_id()
    cache = Path(tempfile.gettempdir()) / f"speed_error_{args.bed}_cache.json"
    rows = run_sweep(args.bed, scratch, pts, progress=lambda s: print(s, flush=True),
                     keep=args.keep, cache=cache, build=before)
    after = solver_id()
    build = (f"Solver {before}." if before == after else
             f"WARNING: the solver was rebuilt during the sweep ({before}, then {after}).")
    print(build)
    RESULTS.mkdir(exist_ok=True)
    csv_path = tables.speed_error(args.bed)
    tradeoff.write_csv(csv_path, rows)
    png = figures.speed_error(rows, RESULTS / f"speed_error_{args.bed}.png",
                              f"{args.bed} bed: solver CPU time against the largest error")
    p = sweep_points.bed_parameters(args.bed, {})
    md = [f"# Speed against error: {args.bed} bed", "",
          f"Case {sweep_points.CASE} at {sweep_points.BEDS[args.bed]['fidelity']} fidelity, {p['nParticles']} "
          f"particles, packing gap {p['packingGap']:g} d, {p['nx']} x {p['ny']} x "
          f"{p['nzVibrating']}+{p['nzAbove']} cells, fluidization to {p['vibrationStart']:g} s, "
          f"then {sweep_points.BEDS[args.bed]['periods']} periods at {p['frequency'] / 1e3:g} kHz / "
          f"{p['amplitude'] * 1e6:g} µm (end {p['endTime']:g} s). One run per point on this "
          "shared 2-core machine; CPU is the solver's user + system time. Errors against the "
          "finest point of each sweep (reference): relative, except P(CN=0) (absolute); "
          "'largest' is the largest of the seven (the amplitudes at f: over the last period). " + build, "",
          table_md(rows), "", "Not available:", ""]
    md += [f"- {k}: {v}" for k, v in tradeoff.NOT_AVAILABLE.items()]
    md += ["", f"![Pareto plot]({png.name})", ""]
    (RESULTS / f"speed_error_{args.bed}.md").write_text("\n".join(md))
    # the description alone, for fbald report
    csv_path.with_suffix(".txt").write_text(md[2] + "\n")
    print(f"wrote {csv_path} (.txt), {png}, {RESULTS / f'speed_error_{args.bed}.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
