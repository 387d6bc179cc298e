#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): do the smoke and quick beds converge with the mesh?

Method
    A speed-against-error bed (sweep_points.BEDS, the library's 20 kHz /
    20 um case) on isotropic meshes with cells of 5, 4, 3, 2 and 1.5
    particle diameters (every direction refined together), each from two
    packing seeds, with the coupling fields left in the parcels' cells
    (smoothing none) and smoothed (diffusion, bandwidth --bandwidth particle
    diameters). One run at a time (sweep_runs). The statistics are window
    means over the second half of the fluidization and the two vibration
    periods (PROTOCOL), each with its standard error. For each setting and
    seed: their successive differences from one mesh to the next finer
    against the noise floor, each mesh's error against the finest, and the
    CPU time.

Usage
    python tests/benchmarks/mesh_convergence.py [--bed smoke|quick] [--bandwidth 3]
        [--cells 5 4 3 2 1.5] [--settings none diffusion] [--none-down-to 2]
Writes tests/benchmarks/results/mesh_convergence_<bed>.csv and .md.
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

import math  # noqa: E402

import numpy as np  # noqa: E402

from fbald.parameters import read_parameters  # noqa: E402
from fbald.post import readers, stationarity  # noqa: E402
from fbald.post.case import cloud_snapshot  # noqa: E402
from fbald.post.contacts import separation_overlap_of  # noqa: E402

RESULTS = HERE / "results"
SEEDS = (1, 2)
#: Per bed: the fluidization span, the write interval and the start of the
#: statistics window, which ends where the wall starts: the fluidized bed's
#: second half (the packed lattice compacts first; the two vibration periods
#: after it carry the acoustics, not the bed's statistics)
#: The packed lattice has 5 % of its sites left empty at random, so that
#: the two seeds are two structures of the same mean packing, not one
#: structure jittered twice (whose spread stays near zero for milliseconds)
PROTOCOL = {
    "smoke": dict(vibrationStart=2e-3, writeInterval=1e-4, packingVacancies=0.05, window=1e-3),
    "quick": dict(vibrationStart=4e-3, writeInterval=1e-4, packingVacancies=0.05, window=2e-3),
}
STATS = ("steady_dp", "bed_height", "mean_cn", "p_cn0", "mean_agglomerate")


def window_statistics(folder: Path, start: float) -> dict:
    """The five statistics averaged over the window (start to the wall's
    start): the pressure drop over its monitor rows, the particle statistics
    over the written snapshots; each with its standard error (batch means
    of the pressure drop; the snapshots' spread over the square root of
    their number) and the stationarity verdicts of the pressure drop and
    the mean CN over the window (fbald.post.stationarity)."""
    p = read_parameters(folder)
    end = float(p["vibrationStart"]) + 1e-12
    out = {}
    dp = readers.read_dat(folder, "pressureDrop", "fieldValueDelta.dat")
    t = dp["time"].to_numpy()
    y = dp.iloc[:, 1].to_numpy()
    w = (t >= start - 1e-12) & (t <= end)
    out["steady_dp"], out["se_steady_dp"] = float(y[w].mean()), stationarity.mean_error(y[w])
    try:
        out["dp_window_steady"] = int(stationarity.check(t[w], y[w]).steady)
    except ValueError:
        out["dp_window_steady"] = -1
    sep = separation_overlap_of(p)
    snaps = {k: [] for k in STATS[1:]}
    times = [t for t in readers.cloud_times(folder) if start - 1e-12 <= float(t) <= end]
    for time in times:
        for k, v in snapshot_statistics(folder, time, sep).items():
            snaps[k].append(v)
    for k, v in snaps.items():
        v = np.asarray(v)
        out[k] = float(v.mean()) if len(v) else math.nan
        out[f"se_{k}"] = float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else math.nan
    out["snapshots"] = len(snaps["mean_cn"])
    try:
        out["cn_window_steady"] = int(stationarity.check([float(t) for t in times],
                                                         snaps["mean_cn"], 5).steady)
    except ValueError:
        out["cn_window_steady"] = -1
    return out


def snapshot_statistics(folder: Path, time: str, sep: float) -> dict:
    """The particle statistics of one written cloud time: the bed height
    (twice the median particle height, m), mean CN, P(CN=0) and the mean
    agglomerate size (particles over agglomerates)."""
    cl, snap = cloud_snapshot(folder, time, sep)
    cn, sizes = snap["cn"], snap["sizes"]
    return {"bed_height": 2 * float(np.median(cl.particles["z"])),
            "mean_cn": float(cn.mean()), "p_cn0": float((cn == 0).mean()),
            "mean_agglomerate": len(cn) / max(len(sizes), 1)}


def mesh_for(cells_per_d: float, base: dict) -> dict:
    """Cell counts for cells of about cells_per_d particle diameters."""
    d = base["dParticle"]
    h = cells_per_d * d
    nz = max(1, round(base["Lz"] / h))
    nzv = max(1, round(nz * base["vibratingHeight"] / base["Lz"]))
    return {"nx": max(1, round(base["Lx"] / h)), "ny": max(1, round(base["Ly"] / h)),
            "nzVibrating": nzv, "nzAbove": nz - nzv}


def points(bed: str, cells: list[float], bandwidth: float, settings: tuple,
           none_down_to: float = 0, protocol: dict | None = None) -> list[Point]:
    """The sweep's points; ``protocol`` (default PROTOCOL[bed]) sets the
    fluidization span, the write interval and the vacancies."""
    base = bed_parameters(bed, {})
    out = []
    for smoothing in settings:
        finest = min(c for c in cells if smoothing != "none" or c >= none_down_to)
        proto = {k: v for k, v in (protocol or PROTOCOL[bed]).items() if k != "window"}
        extra = {"couplingSmoothing": smoothing, **proto}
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


NAMES = {"steady_dp": "Δp", "bed_height": "H", "mean_cn": "CN", "p_cn0": "P0",
         "mean_agglomerate": "agg"}


def _diff(a: dict, b: dict, m: str) -> float:
    """a against b: relative, P(CN=0) absolute."""
    d = abs(a[m] - b[m])
    return d if m == "p_cn0" else d / max(abs(b[m]), 1e-300)


def _noise(a: dict, b: dict, m: str) -> float:
    """The noise floor of a difference at one mesh, on the scale of _diff:
    the larger of the two seeds' spread and twice the standard error of a
    difference of two window means."""
    spread = abs(a[m] - b[m])
    se = 2 * math.hypot(a.get(f"se_{m}", 0.0), b.get(f"se_{m}", 0.0))
    floor = max(spread, se if math.isfinite(se) else 0.0)
    return floor if m == "p_cn0" else floor / max(abs(0.5 * (a[m] + b[m])), 1e-300)


def summary(rows: list[dict], cells: list[float], settings: tuple) -> list[str]:
    """Per setting: successive differences of each seed against the noise
    floor at the finer mesh; then each mesh's error against the finest
    (seed means) with the finest mesh's noise floor."""
    by = {(r["knob"], float(r["value"])): r for r in rows}
    out = []
    for smoothing in settings:
        out += [f"### smoothing {smoothing}: successive differences", "",
                "| cells (d) | " + " | ".join(
                    f"Δ{NAMES[m]} (seeds 1, 2; noise)" for m in STATS) + " |",
                "|" + "---|" * (1 + len(STATS))]
        for coarse, fine in zip(cells, cells[1:]):
            row = [f"{coarse:g} → {fine:g}"]
            for m in STATS:
                pair = [(by.get((f"{smoothing}, seed {k}", coarse)),
                         by.get((f"{smoothing}, seed {k}", fine))) for k in SEEDS]
                if not all(a and b and math.isfinite(a[m]) and math.isfinite(b[m])
                           for a, b in pair):
                    row.append("-")
                    continue
                d = [_diff(a, b, m) for a, b in pair]
                noise = _noise(pair[0][1], pair[1][1], m)
                mark = " ✓" if max(d) <= noise else ""
                row.append(f"{d[0]:.2g}, {d[1]:.2g}; {noise:.2g}{mark}")
            out.append("| " + " | ".join(row) + " |")
        finest = cells[-1]
        ref = [by.get((f"{smoothing}, seed {k}", finest)) for k in SEEDS]
        if all(ref) and all(math.isfinite(r["mean_cn"]) for r in ref):
            mean_ref = {m: 0.5 * (ref[0][m] + ref[1][m]) for m in STATS}
            out += ["", f"### smoothing {smoothing}: error against cells of {finest:g} d "
                        "(seed means; the last row is the finest mesh's noise floor)", "",
                    "| cells (d) | " + " | ".join(f"err {NAMES[m]}" for m in STATS) + " |",
                    "|" + "---|" * (1 + len(STATS))]
            for c in cells[:-1]:
                rs = [by.get((f"{smoothing}, seed {k}", c)) for k in SEEDS]
                if not all(rs):
                    continue
                mean = {m: 0.5 * (rs[0][m] + rs[1][m]) for m in STATS}
                out.append(f"| {c:g} | " + " | ".join(
                    f"{_diff(mean, mean_ref, m):.2g}" for m in STATS) + " |")
            out.append(f"| noise at {finest:g} | " + " | ".join(
                f"{_noise(ref[0], ref[1], m):.2g}" for m in STATS) + " |")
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
    ap.add_argument("--bed", choices=tuple(PROTOCOL), default="smoke")
    ap.add_argument("--settings", nargs="+", choices=("none", "diffusion"),
                    default=["none", "diffusion"], help="coupling smoothing settings to run")
    ap.add_argument("--name", default="",
                    help="suffix of the result files (another bandwidth's sweep)")
    args = ap.parse_args()
    cells = sorted(args.cells, reverse=True)
    settings = tuple(args.settings)
    bed = args.bed
    window = PROTOCOL[bed]["window"]
    pts = points(bed, cells, args.bandwidth, settings, args.none_down_to)
    scratch = Path(tempfile.mkdtemp(prefix="mesh_convergence_"))
    cache = Path(tempfile.gettempdir()) / f"mesh_convergence_{bed}_cache.json"
    # coarse meshes of every setting first, so a cut-short run still compares
    pts.sort(key=lambda p: -float(p.value))
    rows = run_sweep(bed, scratch, pts, progress=lambda s: print(s, flush=True),
                     cache=cache, build=solver_id() + f"; window {window:g} s",
                     measured=lambda folder: window_statistics(folder, window))
    RESULTS.mkdir(exist_ok=True)
    cols = ["knob", "label", "value", "cpu_s", "wall_s", *STATS, *(f"se_{m}" for m in STATS),
            "snapshots", "dp_window_steady", "cn_window_steady", "note"]
    rows.sort(key=lambda r: (r["knob"], -float(r["value"])))
    with open(RESULTS / f"mesh_convergence_{bed}{args.name}.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    p = bed_parameters(bed, {k: v for k, v in PROTOCOL[bed].items() if k != "window"})
    md = [f"# Mesh convergence of the {bed} bed, with and without smoothed coupling", "",
          f"Solver build: {solver_id()}.", "",
          f"The speed-against-error {bed} bed ({p['nParticles']} particles of "
          f"{p['dParticle'] * 1e6:g} µm, {p['Lx'] * 1e3:g} x {p['Ly'] * 1e3:g} x "
          f"{p['Lz'] * 1e3:g} mm, {p['gasModel']} gas, fluidized from a packed lattice with "
          f"{p['packingVacancies']:.0%} of its sites empty at random to "
          f"{p['vibrationStart'] * 1e3:g} ms, then 2 periods at "
          f"{p['frequency'] / 1e3:g} kHz / {p['amplitude'] * 1e6:g} µm) on isotropic meshes, "
          f"two packing seeds; smoothing diffusion at {args.bandwidth:g} d (kernel standard "
          "deviation), the parcels seeing the gas velocity through it. Statistics are "
          f"window means from {window * 1e3:g} ms to the wall's start: the pressure drop over its "
          f"monitor rows, the particle statistics over the snapshots written every "
          f"{p['writeInterval'] * 1e3:g} ms (± standard errors). Successive differences are "
          "relative (P(CN=0) absolute) from one mesh to the next finer, for each seed; the "
          "noise floor at a mesh is the larger of the two seeds' spread and twice the "
          "standard error of a difference of two window means (✓: both seeds' differences "
          "within it). One run at a time; CPU seconds of the solver.", "",
          "| setting | mesh | CPU (s) | Δp (Pa) | H (mm) | mean CN | P(CN=0) | agglomerate |"
          " steady (Δp, CN) |",
          "|---|---|---|---|---|---|---|---|---|"]
    steady = {1: "yes", 0: "no", -1: "too short"}
    for r in rows:
        if r.get("note"):
            md.append(f"| {r['knob']} | {r['label']} | - | {r['note']} | | | | | |")
            continue
        md.append(
            f"| {r['knob']} | {r['label']} | {r['cpu_s']:.1f} | "
            f"{r['steady_dp']:.4g} ± {r['se_steady_dp']:.2g} | "
            f"{r['bed_height'] * 1e3:.4g} ± {r['se_bed_height'] * 1e3:.2g} | "
            f"{r['mean_cn']:.3f} ± {r['se_mean_cn']:.2g} | "
            f"{r['p_cn0']:.3f} ± {r['se_p_cn0']:.2g} | "
            f"{r['mean_agglomerate']:.3f} ± {r['se_mean_agglomerate']:.2g} | "
            f"{steady.get(int(r['dp_window_steady']), '-')}, "
            f"{steady.get(int(r['cn_window_steady']), '-')} |")
    md += ["", "## Successive differences, errors and noise", ""] + summary(rows, cells, settings)
    (RESULTS / f"mesh_convergence_{bed}{args.name}.md").write_text("\n".join(md) + "\n")
    print(f"wrote {RESULTS / f'mesh_convergence_{bed}{args.name}.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
