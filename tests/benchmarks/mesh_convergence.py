#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): does the smoke bed converge with the mesh?

Method
    The speed-against-error sweep's smoke bed (sweep_points.BEDS, the
    library's 20 kHz / 20 um case, 1000 particles) on isotropic meshes with
    cells of 5, 4, 3, 2 and 1.5 particle diameters (every direction refined
    together), each from two packing seeds, with the coupling fields left in
    the parcels' cells (smoothing none) and smoothed (diffusion, bandwidth
    --bandwidth particle diameters). One run at a time (sweep_runs).
    For each setting and seed: the five statistics of the speed-against-
    error table, their successive differences from one mesh to the next
    finer (relative; P(CN=0) absolute) and the seed spread (the two seeds'
    difference at the same mesh), and the CPU time.

Usage
    python tests/benchmarks/mesh_convergence.py [--bandwidth 3] [--cells 5 4 3 2 1.5]
                                                [--none-down-to 2]
Writes tests/benchmarks/results/mesh_convergence_smoke.csv and .md.
Resumable: finished runs are cached in the temporary folder.
"""
from __future__ import annotations

import argparse
import csv
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))
sys.path.insert(0, str(HERE))

from sweep_points import Point, bed_parameters  # noqa: E402
from speed_error import solver_id  # noqa: E402
from sweep_runs import run_sweep  # noqa: E402

from fbald.post import tradeoff  # noqa: E402

RESULTS = HERE / "results"
SEEDS = (1, 2)


def mesh_for(cells_per_d: float, base: dict) -> dict:
    """Cell counts for cells of about cells_per_d particle diameters."""
    d = base["dParticle"]
    h = cells_per_d * d
    nz = max(1, round(base["Lz"] / h))
    nzv = max(1, round(nz * base["vibratingHeight"] / base["Lz"]))
    return {"nx": max(1, round(base["Lx"] / h)), "ny": max(1, round(base["Ly"] / h)),
            "nzVibrating": nzv, "nzAbove": nz - nzv}


def points(bed: str, cells: list[float], bandwidth: float, settings: tuple,
           none_down_to: float = 0) -> list[Point]:
    base = bed_parameters(bed, {})
    out = []
    for smoothing in settings:
        finest = min(c for c in cells if smoothing != "none" or c >= none_down_to)
        extra = {"couplingSmoothing": smoothing}
        if smoothing == "diffusion":
            extra["smoothingBandwidth"] = bandwidth
        for seed in SEEDS:
            knob = f"{smoothing}, seed {seed}"
            for c in cells:
                if c < finest:
                    continue
                mesh = mesh_for(c, base)
                out.append(Point(knob, f"cells {c:g} d ({mesh['nx']} x {mesh['ny']} x "
                                 f"{mesh['nzVibrating']}+{mesh['nzAbove']})", c,
                                 {**mesh, **extra, "packingSeed": seed},
                                 reference=c == finest))
    return out


def summary(rows: list[dict], cells: list[float], settings: tuple) -> list[str]:
    """Per setting: successive differences and seed spread, mesh by mesh."""
    key = {"dp": "steady_dp", "H": "bed_height", "CN": "mean_cn", "P0": "p_cn0",
           "agg": "mean_agglomerate"}
    names = list(key)
    by = {(r["knob"], float(r["value"])): r for r in rows}

    def diff(a, b, m):
        if m == "P0":
            return abs(a[key[m]] - b[key[m]])
        return abs(a[key[m]] - b[key[m]]) / max(abs(b[key[m]]), 1e-300)

    out = []
    for smoothing in settings:
        out += [f"### smoothing {smoothing}", "",
                "| cells (d) | " + " | ".join(f"Δ{n} seed 1" for n in names) + " | "
                + " | ".join(f"Δ{n} seed 2" for n in names) + " | "
                + " | ".join(f"seed spread {n}" for n in names) + " |",
                "|" + "---|" * (1 + 3 * len(names))]
        for coarse, fine in zip(cells, cells[1:]):
            cells_row = [f"{coarse:g} → {fine:g}"]
            for seed in SEEDS:
                a = by.get((f"{smoothing}, seed {seed}", coarse))
                b = by.get((f"{smoothing}, seed {seed}", fine))
                cells_row += [f"{diff(a, b, m):.2g}" if a and b else "-" for m in names]
            a = by.get((f"{smoothing}, seed 1", fine))
            b = by.get((f"{smoothing}, seed 2", fine))
            cells_row += [f"{diff(a, b, m):.2g}" if a and b else "-" for m in names]
            out.append("| " + " | ".join(cells_row) + " |")
        out.append("")
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bandwidth", type=float, default=3.0,
                    help="smoothing bandwidth in particle diameters (default 3)")
    ap.add_argument("--cells", type=float, nargs="+", default=[5, 4, 3, 2, 1.5],
                    help="cell sizes in particle diameters, coarse to fine")
    ap.add_argument("--none-down-to", type=float, default=0,
                    help="run the unsmoothed setting only on cells of at least this many d")
    ap.add_argument("--bed", choices=("smoke", "quick"), default="smoke")
    ap.add_argument("--settings", nargs="+", choices=("none", "diffusion"),
                    default=["none", "diffusion"], help="coupling smoothing settings to run")
    args = ap.parse_args()
    cells = sorted(args.cells, reverse=True)
    settings = tuple(args.settings)
    BED = args.bed
    pts = points(BED, cells, args.bandwidth, settings, args.none_down_to)
    scratch = Path(tempfile.mkdtemp(prefix="mesh_convergence_"))
    cache = Path(tempfile.gettempdir()) / f"mesh_convergence_{BED}_cache.json"
    # coarse meshes of every setting first, so a cut-short run still compares
    pts.sort(key=lambda p: -float(p.value))
    rows = run_sweep(BED, scratch, pts, progress=lambda s: print(s, flush=True),
                     cache=cache, build=solver_id())
    RESULTS.mkdir(exist_ok=True)
    cols = ["knob", "label", "value", "cpu_s", "wall_s", "steady_dp", "bed_height", "mean_cn",
            "p_cn0", "mean_agglomerate", "note"]
    rows.sort(key=lambda r: (r["knob"], -float(r["value"])))
    with open(RESULTS / f"mesh_convergence_{BED}.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    p = bed_parameters(BED, {})
    md = ["# Mesh convergence of the smoke bed, with and without smoothed coupling", "",
          f"The speed-against-error smoke bed ({p['nParticles']} particles of "
          f"{p['dParticle'] * 1e6:g} µm, {p['Lx'] * 1e3:g} x {p['Ly'] * 1e3:g} x "
          f"{p['Lz'] * 1e3:g} mm, fluidized to {p['vibrationStart']:g} s, then 2 periods at "
          f"{p['frequency'] / 1e3:g} kHz / {p['amplitude'] * 1e6:g} µm) on isotropic meshes, "
          f"two packing seeds; smoothing diffusion at {args.bandwidth:g} d. Successive "
          "differences are relative (P(CN=0) absolute) from one mesh to the next finer; "
          "the seed spread is the two seeds' difference on the finer mesh. "
          "One run at a time on the shared 2-core machine.", "",
          "| setting | mesh | CPU (s) | Δp (Pa) | H (mm) | mean CN | P(CN=0) | agglomerate |",
          "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['knob']} | {r['label']} | {r['cpu_s']:.1f} | {r['steady_dp']:.4g} | "
                  f"{r['bed_height'] * 1e3:.4g} | {r['mean_cn']:.3f} | {r['p_cn0']:.3f} | "
                  f"{r['mean_agglomerate']:.3f} |")
    md += ["", "## Successive differences and seed spread", ""] + summary(rows, cells, settings)
    (RESULTS / f"mesh_convergence_{BED}.md").write_text("\n".join(md) + "\n")
    print(f"wrote {RESULTS / f'mesh_convergence_{BED}.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
