# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Speed against error: running a sweep's points and measuring each run.

Each point's case is meshed, packed and run with the real solver, alone,
under the clocks (the solver's wall and CPU time); then seven numbers are
taken from what it wrote (fbald.post.tradeoff.METRICS):

- ``steady_dp``: the pressure drop averaged over the second half of the
  fluidization span (fbald.post.case.steady_window), Pa;
- ``bed_height``: twice the median particle height at the end, m (a uniform
  bed from 0 to H has median H/2; unlike the bedHeight monitor it is not
  quantized to the cell height, which the mesh sweep changes);
- ``mean_cn``, ``p_cn0``: coordination from the collision records;
- ``mean_agglomerate``: particles per agglomerate (number mean);
- ``dp_amp``, ``ux_wall_amp``: the amplitudes at f of the pressure drop and
  of the wall-normal gas velocity at the near-wall probes, over the last
  vibration period (fbald.post.acoustics).
"""
from __future__ import annotations

import json
import math
import re
import resource
import shutil
import time
from pathlib import Path

import numpy as np

from fbald.foam import FoamError, run_app
from fbald.parameters import read_parameters
from fbald.post import acoustics
from fbald.post.case import analyse
from fbald.post.tradeoff import METRICS, with_errors
from fbald.run import RunError, run_case

from sweep_cases import make_case
from sweep_points import Point, bed_parameters, template


def run_point(folder: Path, measured=None) -> dict:
    """Mesh and pack, then run the solver alone under the clocks; the
    statistics by ``measured`` (default: measure)."""
    run_app("blockMesh", folder)
    run_app("fbald", folder, "packing", ".", log="log.packing")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    run_case(folder, progress=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    log = (folder / "log.ultrasonicDPMFoam").read_text(errors="replace")
    return {"wall_s": wall, "cpu_s": cpu, **sub_steps(log), **(measured or measure)(folder)}


def sub_steps(log: str) -> dict:
    """The DEM sub-step the solver took, from its log's text: its ratio to
    the Rayleigh step at the start (sub-cycles are whole numbers per fluid
    step, so the ratio is the fluid step over a whole count, at most
    rayleighFraction) and the mean sub-cycles per fluid step (the Hertz
    impact time adds some in impacts)."""
    ratio = re.search(r"^DEM step: .* ratio (\S+)", log, re.M)
    cycles = [int(v) for v in re.findall(r"^\s+(\d+) move-collide subCycles", log, re.M)]
    return {"dem_ratio": float(ratio.group(1)) if ratio else math.nan,
            "subcycles": float(np.mean(cycles)) if cycles else math.nan}


def amplitudes_at_f(folder: Path) -> dict:
    """The pressure drop's and the near-wall gas velocity's amplitudes at
    the wall frequency over the last vibration period (NaN without one)."""
    p = read_parameters(folder)
    f = float(p["frequency"])
    start = p["endTime"] - 1.0 / f * (1 - 1e-3)
    if not p["amplitude"] > 0 or start < p["vibrationStart"]:
        return {"dp_amp": math.nan, "ux_wall_amp": math.nan}
    s = acoustics.signals(folder)
    a = acoustics.amplitudes(s, f, start)
    return {"dp_amp": abs(a["dp"]), "ux_wall_amp": float(np.mean(np.abs(a["ux_wall"])))}


def measure(folder: Path) -> dict:
    a = analyse(folder, history=False)
    v = a.values
    z = a.particles["z"].to_numpy() if a.particles is not None else np.zeros(0)
    return {
        **amplitudes_at_f(folder),
        "steady_dp": v.get("steady_dp", math.nan),
        "bed_height": 2 * float(np.median(z)) if len(z) else math.nan,
        "mean_cn": v.get("mean_cn", math.nan),
        "p_cn0": v.get("p_cn0", math.nan),
        "mean_agglomerate": (v["particles"] / v["agglomerates"]
                             if v.get("agglomerates") else math.nan),
        "particles": v.get("particles", 0),
    }


def failed(err: Exception, folder: Path) -> dict:
    """The row of a point the solver refuses or that blows up: a result too."""
    lines = str(err).splitlines() or [type(err).__name__]
    line = next((s for s in lines if "FOAM FATAL" in s or "Error" in s), lines[0])
    return {k: math.nan for k in ("wall_s", "cpu_s", "dem_ratio", "subcycles", *METRICS)} | {
        "particles": 0, "note": f"failed: {line.strip()[:120]} ({folder})"}


def run_sweep(bed: str, scratch: Path, selected: list[Point], progress=print,
              keep: bool = False, cache: Path | None = None, build: str = "",
              measured=None) -> list[dict]:
    """Run the points one at a time (shared settings run once); rows with errors.

    The template is copied once into ``scratch`` (others may edit it while
    the sweep runs) and removed at the end unless ``keep``. With ``cache``
    (a JSON file) each finished run is stored under its settings and the
    solver ``build``, and a later sweep takes it from there.
    """
    stored = json.loads(cache.read_text()) if cache and cache.is_file() else {}
    snapshot = scratch / "template"
    if snapshot.exists():
        shutil.rmtree(snapshot)
    shutil.copytree(template(), snapshot)
    done: dict[str, dict] = {}
    rows = []
    try:
        for i, pt in enumerate(selected, 1):
            # the same settings reached from two sweeps run once
            key = repr((build, sorted(bed_parameters(bed, pt.params).items()), sorted(pt.edits)))
            head = f"[{i}/{len(selected)}] {bed} {pt.knob}: {pt.label}"
            if key in stored and key not in done:
                done[key] = stored[key]
                progress(f"{head} (cached)")
            elif key not in done:
                folder = scratch / f"{bed}_{len(done):02d}"
                make_case(folder, bed, pt, snapshot)
                progress(f"{head} ...")
                try:
                    done[key] = run_point(folder, measured) | {"note": ""}
                except (RunError, FoamError) as err:
                    done[key] = failed(err, folder)
                if not keep and not done[key]["note"]:
                    shutil.rmtree(folder)
                if cache and not done[key]["note"]:
                    stored[key] = done[key]
                    cache.write_text(json.dumps(stored))
                r = done[key]
                progress(f"    wall {r['wall_s']:.1f} s, CPU {r['cpu_s']:.1f} s, DEM sub-step "
                         f"{r['dem_ratio']:.3g} t_R, {r['subcycles']:.3g} sub-cycles/step, "
                         f"dp {r['steady_dp']:.4g} Pa, H {r['bed_height']:.4g} m, "
                         f"CN {r['mean_cn']:.4g}, P0 {r['p_cn0']:.4g}, "
                         f"agglomerate {r['mean_agglomerate']:.4g}")
            else:
                progress(f"{head} (same run as before)")
            rows.append({"bed": bed, "knob": pt.knob, "label": pt.label, "value": pt.value,
                         "reference": int(pt.reference), **done[key]})
    finally:
        if not keep:
            shutil.rmtree(snapshot, ignore_errors=True)
    return with_errors(rows)
