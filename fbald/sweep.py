"""Speed against error: sweeps of the knobs that trade run time for accuracy.

A sweep varies one knob of one bed (the library's 20 kHz / 20 um case at a
fidelity, with a packed start and a short window: a fluidization span, then
two vibration periods) and runs each point with the real solver. The knobs:
the DEM sub-step as a fraction of the Rayleigh step (rayleighFraction) and
its other bound, sub-steps per Hertz impact (collisionResolutionSteps);
fluid steps per vibration period (also the coupling interval, below; run
from two packing seeds); the mesh (nx, nz scaled); the particle count (the
bed scaled in depth); the fluidization span; one-way against two-way
coupling; k-epsilon and the pressure-gradient force; the cloud's
cell-to-point weights on the moving mesh (renewed, or those at rest); a
second packing seed
(the sample's own spread, the noise floor of every error). Each run
records the solver's wall and CPU time and five numbers; its error is taken
against the finest point of its own sweep:

- ``steady_dp``: the pressure drop averaged over the second half of the
  fluidization span (fbald.post.case.steady_window), Pa;
- ``bed_height``: twice the median particle height at the end, m (a uniform
  bed from 0 to H has median H/2; unlike the bedHeight monitor it is not
  quantized to the cell height, which the mesh sweep changes);
- ``mean_cn``, ``p_cn0``: coordination from the collision records;
- ``mean_agglomerate``: particles per agglomerate (number mean).

Errors are relative (|q - q_ref| / |q_ref|) except for the probability
P(CN = 0), whose error is the absolute difference; ``error`` is the largest
of the five. ``knob`` names the sweep; the row whose ``reference`` is 1 is
the finest point its errors are taken against.

What OpenFOAM v1912 does not offer is said here, not faked:
- a coupling interval: cloudSolution reads ``calcFrequency`` only for
  steady-state tracking; a transient run evolves the cloud once per fluid
  step, so the coupling interval is the fluid step (the steps-per-period
  sweep). The nearest real knob is the ``coupled`` flag: one-way (the gas
  does not feel the particles) against two-way coupling;
- slip-corrected drag: ErgunWenYuSlipDrag (libfbaldSlipDrag) against the
  template's continuum Ergun-WenYu drag, the slip run the reference.
"""
from __future__ import annotations

import csv
import functools
import json
import math
import re
import resource
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import casegen
from .foam import FoamError, run_app
from .parameters import PARAMETERS, parse, write_parameters
from .post.case import analyse
from .run import RunError, run_case

CASE = "f20kHz_A20um"
METRICS = ("steady_dp", "bed_height", "mean_cn", "p_cn0", "mean_agglomerate")
ABSOLUTE = {"p_cn0"}
NOISE = "noise"
CLOUD = Path("constant") / "kinematicCloudProperties"
CONTROL = Path("system") / "controlDict"
NOT_AVAILABLE = {
    "coupling interval": "OpenFOAM v1912 reads calcFrequency only for steady-state tracking: a "
                         "transient run evolves the cloud every fluid step, so the coupling "
                         "interval is the fluid step (sweep stepsPerPeriod); coupled on/off "
                         "is run instead",
}


@dataclass
class Point:
    """One run of a sweep: parameter overrides and named file edits."""
    knob: str
    label: str
    value: float | str
    params: dict = field(default_factory=dict)
    edits: tuple = ()
    reference: bool = False



#: Each bed: the fidelity it starts from and what the sweep changes in it.
#: The packed start (2 % gaps) gives cohesive contacts to measure; the
#: loose smoke lattice has none (CN = 0 throughout).
BEDS = {
    "smoke": dict(fidelity="smoke", params=dict(packingGap=0.02, vibrationStart=2e-3),
                  periods=2),
    "quick": dict(fidelity="quick", params=dict(), periods=2),
}


def scaled_mesh(base: dict, factor: float) -> dict:
    return {k: int(round(factor * base[k])) for k in ("nx", "nzVibrating", "nzAbove")}


def points(bed: str, reduced: bool = False) -> list[Point]:
    """The sweeps of a bed; ``reduced`` keeps the points that decide the
    fidelity defaults (for the quick bed, whose runs cost minutes)."""
    base = bed_parameters(bed, {})
    out = []
    fractions = (0.05, 0.1, 0.2, 0.4) if reduced else (0.05, 0.1, 0.2, 0.3, 0.4)
    for f in fractions:
        out.append(Point("rayleighFraction", f"DEM sub-step {f:g} t_R", f,
                         {"rayleighFraction": f}, reference=f == min(fractions)))
    # the other bound on the sub-step: a Hertz impact resolved in N sub-steps
    # (collisionResolutionSteps, 12 in the template), which binds above
    # ~0.2 t_R once particles move; at 0.4 t_R it alone sets the sub-step
    resolutions = (24, 12, 6) if reduced else (48, 24, 12, 6)
    for n in resolutions:
        out.append(Point("collisionResolutionSteps", f"{n} sub-steps per impact at 0.4 t_R", n,
                         {"rayleighFraction": 0.4}, edits=(f"resolution:{n}",),
                         reference=n == max(resolutions)))
    steps = (5, 10, 20) if reduced else (5, 10, 20, 40)
    for s in steps:
        out.append(Point("stepsPerPeriod", f"{s} fluid steps per period", s,
                         {"stepsPerPeriod": s}, reference=s == max(steps)))
    if not reduced:
        # the same sweep from another packing: a shift that both seeds show
        # is the step's, not the sample's
        for s in (10, 20, 40):
            out.append(Point("stepsPerPeriod, seed 2", f"{s} fluid steps per period, seed 2", s,
                             {"stepsPerPeriod": s, "packingSeed": 2}, reference=s == 40))
    # the fluidization span before the wall starts (the steady window is its
    # second half): the packed lattice compacts and expands for milliseconds
    spans = sorted({base["vibrationStart"], 1e-3, 2e-3, 4e-3})
    if not reduced:
        for s in spans:
            out.append(Point("fluidization", f"fluidized {s * 1e3:g} ms before the wall starts", s,
                             {"vibrationStart": s}, reference=s == max(spans)))
    factors = (1.0, 1.5) if reduced else (0.6, 0.8, 1.0, 1.2, 1.5)
    for m in factors:
        mesh = scaled_mesh(base, m)
        out.append(Point("mesh", f"mesh x{m:g} ({mesh['nx']} x {mesh['nzVibrating']}"
                         f"+{mesh['nzAbove']} cells)", m, mesh, reference=m == max(factors)))
    if not reduced:
        # the bed scaled in depth (y): same height, mass per area and cells per side
        for k in (0.5, 1, 2):
            n = int(round(k * base["nParticles"]))
            ny = max(1, int(round(k * base["ny"])))
            out.append(Point("particles", f"{n} particles (depth x{k:g})", n,
                             {"nParticles": n, "Ly": k * base["Ly"], "ny": ny},
                             reference=k == 2))
    # slip: the paper's gas has Kn = 0.255, Cc = 1.67 (ErgunWenYuSlipDrag);
    # the fuller model is the reference
    out.append(Point("drag", "Ergun-Wen-Yu over the Cunningham factor", "slip",
                     edits=("slip_drag",), reference=True))
    out.append(Point("drag", "Ergun-Wen-Yu, continuum (default)", "continuum"))
    out.append(Point("coupling", "two-way coupling", "two-way", reference=True))
    out.append(Point("coupling", "one-way (coupled false)", "one-way", edits=("one_way",)))
    out.append(Point("models", "k-epsilon + pressure-gradient force", "RAS+pg",
                     {"simulationType": "RAS"}, reference=True))
    out.append(Point("models", "laminar + pressure-gradient force", "laminar+pg",
                     {"simulationType": "laminar"}))
    out.append(Point("models", "laminar, no pressure-gradient force", "laminar",
                     {"simulationType": "laminar"}, edits=("no_pressure_gradient",)))
    # the cloud's cell-to-point weights on the vibrating mesh: upstream
    # renews them at every motion (the reference), the default keeps those
    # of the mesh at rest
    out.append(Point("cellPointWeights", "cell-to-point weights renewed at every motion",
                     "moving", edits=("weights_moving",), reference=True))
    out.append(Point("cellPointWeights", "cell-to-point weights of the mesh at rest (default)",
                     "rest"))
    # the spread of a different (seeded) start: errors below it are noise
    out.append(Point(NOISE, "packing seed 1 (default)", 1, reference=True))
    out.append(Point(NOISE, "packing seed 2", 2, {"packingSeed": 2}))
    return out


@functools.lru_cache(maxsize=None)
def _library_case(fidelity: str) -> tuple:
    """The library case at a fidelity, checked (read once: others edit the
    package while a sweep runs for minutes)."""
    lib = casegen.load_library()
    p = casegen.case_parameters(lib, casegen.LIBRARY, CASE, fidelity)
    template = casegen.template_dir(lib, casegen.LIBRARY)
    snapshot = Path(tempfile.mkdtemp(prefix="fbald_sweep_template_")) / template.name
    shutil.copytree(template, snapshot)
    return tuple(p.items()), lib["generator"].get("stepsPerPeriod", 10), snapshot


def bed_parameters(bed: str, over: dict) -> dict:
    """The case's full parameter set with the bed's and the point's overrides."""
    spec = BEDS[bed]
    items, default_steps, _ = _library_case(spec["fidelity"])
    p = dict(items)
    p.update(spec["params"])
    p.update({k: v for k, v in over.items() if k != "stepsPerPeriod"})
    steps = over.get("stepsPerPeriod", default_steps)
    f = float(p["frequency"])
    p["deltaT"] = 1.0 / (steps * f)
    p["endTime"] = p["vibrationStart"] + spec["periods"] / f
    p["writeInterval"] = p["endTime"]
    return p


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    if old not in text:
        raise RuntimeError(f"{path}: {old.strip()!r} not found")
    path.write_text(text.replace(old, new, 1))


def make_case(folder: Path, bed: str, point: Point) -> Path:
    """Write the point's case (the library's template, then the overrides).

    The overrides are written unchecked: the sweep goes on purpose beyond
    what the generator allows (5 steps per period, a 0.4 t_R sub-step).
    """
    template = _library_case(BEDS[bed]["fidelity"])[2]
    if folder.exists():
        shutil.rmtree(folder)
    shutil.copytree(template, folder)
    p = bed_parameters(bed, point.params)
    base = parse(folder / PARAMETERS)
    write_parameters(folder / PARAMETERS, {k: v for k, v in p.items() if base.get(k) != v})
    if p["rayleighFraction"] > 0.3:
        # the solver's guard stops above 0.3 t_R by default
        _edit(folder / CONTROL, "adjustTimeStep  no;",
              "adjustTimeStep  no;\nmaxDEMRayleighRatio 0.5;")
    for e in point.edits:
        if e == "one_way":
            _edit(folder / CLOUD, "coupled         true;", "coupled         false;")
        elif e == "no_pressure_gradient":
            text = (folder / CLOUD).read_text()
            new = re.sub(r"\n\s*pressureGradient\s*\{[^}]*\}", "", text, count=1)
            if new == text:
                raise RuntimeError(f"{folder / CLOUD}: no pressureGradient block")
            (folder / CLOUD).write_text(new)
        elif e == "slip_drag":
            text = (folder / CLOUD).read_text()
            new, n = re.subn(r"ErgunWenYuDrag\s*\{\s*alphac\s+alpha\.gas;\s*\}",
                             "ErgunWenYuSlipDrag { alphac alpha.gas; gasConstant 296.8;"
                             " temperature $TGas; }", text)
            if n != 1:
                raise RuntimeError(f"{folder / CLOUD}: {n} ErgunWenYuDrag blocks, not 1")
            (folder / CLOUD).write_text(new)
        elif e == "weights_moving":
            _edit(folder / CONTROL, "cellPointWeights rest;", "cellPointWeights moving;")
        elif e.startswith("resolution:"):
            text = (folder / CLOUD).read_text()
            new, n = re.subn(r"collisionResolutionSteps \d+;",
                             f"collisionResolutionSteps {int(e.split(':')[1])};", text)
            if n != 2:
                raise RuntimeError(f"{folder / CLOUD}: {n} collisionResolutionSteps entries, not 2")
            (folder / CLOUD).write_text(new)
        else:
            raise ValueError(f"unknown edit {e!r}")
    return folder


def run_point(folder: Path) -> dict:
    """Mesh and pack, then run the solver alone under the clocks."""
    run_app("blockMesh", folder)
    run_app("fbald", folder, "packing", ".", log="log.packing")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    run_case(folder, progress=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall_s": wall, "cpu_s": cpu, **sub_steps(folder), **measure(folder)}


def sub_steps(folder: Path) -> dict:
    """The DEM sub-step the solver took: its ratio to the Rayleigh step at the
    start (sub-cycles are whole numbers per fluid step, so the ratio is the
    fluid step over a whole count, at most rayleighFraction) and the mean
    sub-cycles per fluid step (the Hertz impact time adds some in impacts)."""
    text = (folder / "log.ultrasonicDPMFoam").read_text(errors="replace")
    ratio = re.search(r"^DEM step: .* ratio (\S+)", text, re.M)
    cycles = [int(v) for v in re.findall(r"^\s+(\d+) move-collide subCycles", text, re.M)]
    return {"dem_ratio": float(ratio.group(1)) if ratio else math.nan,
            "subcycles": float(np.mean(cycles)) if cycles else math.nan}


def measure(folder: Path) -> dict:
    a = analyse(folder, history=False)
    v = a.values
    z = a.particles["z"].to_numpy() if a.particles is not None else np.zeros(0)
    return {
        "steady_dp": v.get("steady_dp", math.nan),
        "bed_height": 2 * float(np.median(z)) if len(z) else math.nan,
        "mean_cn": v.get("mean_cn", math.nan),
        "p_cn0": v.get("p_cn0", math.nan),
        "mean_agglomerate": (v["particles"] / v["agglomerates"]
                             if v.get("agglomerates") else math.nan),
        "particles": v.get("particles", 0),
    }


def errors(row: dict, ref: dict) -> dict:
    out = {}
    for m in METRICS:
        q, r = float(row[m]), float(ref[m])
        if m in ABSOLUTE or r == 0:
            out[f"err_{m}"] = abs(q - r)
        else:
            out[f"err_{m}"] = abs(q - r) / abs(r)
    out["error"] = max(out.values())
    return out


def with_errors(rows: list[dict]) -> list[dict]:
    """Each row's errors against the reference row of its knob."""
    refs = {r["knob"]: r for r in rows if int(r["reference"])}
    blank = {f"err_{m}": math.nan for m in METRICS} | {"error": math.nan}
    return [{**r, **(errors(r, refs[r["knob"]]) if r["knob"] in refs else blank)} for r in rows]


COLUMNS = ["bed", "knob", "label", "value", "reference", "wall_s", "cpu_s", "dem_ratio",
           "subcycles", "particles",
           *METRICS, *(f"err_{m}" for m in METRICS), "error", "note"]


def write_csv(path: Path, rows: list[dict]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.6g}" if isinstance(r[k], float) else r[k]) for k in COLUMNS})


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in COLUMNS[5:-1]:
            r[k] = float(r[k])
        r["reference"] = int(r["reference"])
    return rows


def pareto_front(rows: list[dict], time_key: str = "cpu_s") -> list[dict]:
    """Rows no other row beats in both time and error (cheapest first)."""
    out, best = [], math.inf
    rows = [r for r in rows if math.isfinite(r["error"]) and math.isfinite(r[time_key])]
    for r in sorted(rows, key=lambda r: (r[time_key], r["error"])):
        if r["error"] < best:
            out.append(r)
            best = r["error"]
    return out


def pareto_plot(rows: list[dict], path: Path, title: str) -> Path:
    """CPU time of the solver against the largest error, one colour a knob."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(10, 5))
    marks = "osD^v<>pPX*h"
    floor = 1e-4
    knobs = list(dict.fromkeys(r["knob"] for r in rows))
    for r in rows:
        if r["knob"] == NOISE and not r["reference"] and math.isfinite(r["error"]):
            ax.axhline(r["error"], color="0.3", ls=":", lw=1,
                       label=f"{r['label']} against seed 1 (sample noise)")
    for k, knob in enumerate(knobs):
        sub = [r for r in rows if r["knob"] == knob and not r["reference"]
               and math.isfinite(r["error"]) and knob != NOISE]
        if not sub:
            continue
        ax.scatter([r["cpu_s"] for r in sub], [max(r["error"], floor) for r in sub],
                   label=knob, s=30, marker=marks[k % len(marks)])
        for r in sub:
            ax.annotate(str(r["value"]), (r["cpu_s"], max(r["error"], floor)), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
    front = pareto_front([r for r in rows if not r["reference"] and r["knob"] != NOISE])
    if front:
        ax.step([r["cpu_s"] for r in front], [max(r["error"], floor) for r in front],
                where="post", color="0.5", lw=0.8, ls="--", label="Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("solver CPU time (s)")
    ax.set_ylabel("largest error against the sweep's finest run")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def run_sweep(bed: str, scratch: Path, selected: list[Point], progress=print,
              keep: bool = False, cache: Path | None = None, build: str = "") -> list[dict]:
    """Run the points one at a time (shared settings run once); rows with errors.

    With ``cache`` (a JSON file) each finished run is stored under its
    settings and the solver ``build``, and a later sweep takes it from there.
    """
    stored = json.loads(cache.read_text()) if cache and cache.is_file() else {}
    done: dict[str, dict] = {}
    rows = []
    for i, pt in enumerate(selected, 1):
        # the same settings reached from two sweeps run once
        key = repr((build, sorted(bed_parameters(bed, pt.params).items()), sorted(pt.edits)))
        if key in stored and key not in done:
            done[key] = stored[key]
            progress(f"[{i}/{len(selected)}] {bed} {pt.knob}: {pt.label} (cached)")
        elif key not in done:
            folder = scratch / f"{bed}_{len(done):02d}"
            make_case(folder, bed, pt)
            progress(f"[{i}/{len(selected)}] {bed} {pt.knob}: {pt.label} ...")
            try:
                done[key] = run_point(folder) | {"note": ""}
            except (RunError, FoamError) as err:
                # a point the solver refuses or that blows up is a result too
                line = next((s for s in str(err).splitlines() if "FOAM FATAL" in s or "Error" in s),
                            str(err).splitlines()[0])
                done[key] = {k: math.nan for k in ("wall_s", "cpu_s", "dem_ratio", "subcycles",
                                                   *METRICS)} | {
                    "particles": 0, "note": f"failed: {line.strip()[:120]} ({folder})"}
            if not keep and not done[key]["note"]:
                shutil.rmtree(folder)
            if cache and not done[key]["note"]:
                stored[key] = done[key]
                cache.write_text(json.dumps(stored))
            r = done[key]
            progress(f"    wall {r['wall_s']:.1f} s, CPU {r['cpu_s']:.1f} s, DEM sub-step "
                     f"{r['dem_ratio']:.3g} t_R, {r['subcycles']:.3g} sub-cycles/step, dp {r['steady_dp']:.4g} Pa,"
                     f" H {r['bed_height']:.4g} m, CN {r['mean_cn']:.4g}, P0 {r['p_cn0']:.4g},"
                     f" agglomerate {r['mean_agglomerate']:.4g}")
        else:
            progress(f"[{i}/{len(selected)}] {bed} {pt.knob}: {pt.label} (same run as before)")
        rows.append({"bed": bed, "knob": pt.knob, "label": pt.label, "value": pt.value,
                     "reference": int(pt.reference), **done[key]})
    return with_errors(rows)
