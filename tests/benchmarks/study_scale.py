#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): what the study's scaled-down bed costs in error.

Method
    The study fidelity's base and 20 kHz / 20 um cases (templates/
    library.toml: the paper's gas, particles, cross-section and column;
    the wall from the base's fluidized bed at the fidelity's vibrationStart)
    with other particle counts at the same cross-section, so the bed's
    height scales with the count. Each count runs as the study does (the
    vibrating case from its base's state, fbald run), cases side by side
    on the machine's cores. Every case is judged as the report judges it
    (fbald.post.case.analyse: the statistics window from the stationarity
    check). Compared: the statistics of the paper's figures that do not
    scale with the bed's mass (pressure drop over weight per area, bed
    expansion over the packed height, mean CN, P(CN = 0), mean agglomerate
    size) and the wall's effect on them (20 kHz / 20 um less base), each
    against the study's own count (the committed results/study/, two
    packing seeds: the seed spread is the noise floor).

Usage
    python tests/benchmarks/study_scale.py [--particles 4000 12000]
        [--work /tmp/fbald_study_scale]
Writes tests/benchmarks/results/study_scale.csv and .md. Resumable: the
cases stay in the work folder and fbald run resumes them.
"""
from __future__ import annotations

import argparse
import csv
import math
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))

from fbald import casegen, results  # noqa: E402
from fbald.post import claims  # noqa: E402
from fbald.post.case import analyse  # noqa: E402

RESULTS = HERE / "results"
CASES = ("base", "f20kHz_A20um")
#: (name, what, from a CaseAnalysis: (value, standard error))
def packed_height(p: dict) -> float:
    """The packed bed's height at solid fraction 0.6 (the paper's packing)."""
    volume = float(p["nParticles"]) * math.pi / 6 * float(p["dParticle"]) ** 3
    return volume / 0.6 / (float(p["Lx"]) * float(p["Ly"]))


def expansion(a) -> tuple[float, float]:
    h, se = claims._value(a, "bed_height")
    return h / packed_height(a.params), se / packed_height(a.params)


METRICS = (
    ("dp_over_weight", "Δp / (W/A)", claims._dp_over_weight),
    ("expansion", "H / H packed", expansion),
    ("mean_cn", "mean CN", lambda a: claims._value(a, "mean_cn")),
    ("p_cn0", "P(CN=0)", lambda a: claims._value(a, "p_cn0")),
    ("mean_agglomerate", "agglomerate", lambda a: claims._value(a, "mean_agglomerate")),
)


def library_with(n: int, path: Path) -> None:
    """templates/library.toml with the study fidelity's particle count n."""
    text = (ROOT / "templates" / "library.toml").read_text()
    head, study = text.split("[fidelity.study]\n", 1)
    study, n_sub = re.subn(r"^nParticles = \d+$", f"nParticles = {n}", study, count=1,
                           flags=re.M)
    if n_sub != 1:
        raise SystemExit("study_scale: no nParticles in [fidelity.study] of templates/library.toml")
    # the template from the project's templates/, wherever the copy lies
    head = re.sub(r'^template = "(\w+)"$',
                  lambda m: f'template = "{ROOT / "templates" / m.group(1)}"', head,
                  count=1, flags=re.M)
    path.write_text(head + "[fidelity.study]\n" + study)


def fbald(*args: str) -> list[str]:
    return ["fbald", *args]


def run_one(case: Path) -> int:
    """fbald run the case, its output to its log.study_scale; the exit status."""
    print(f"study_scale: {case.parent.name}/{case.name} started", flush=True)
    with open(case / "log.study_scale", "w") as log:
        return subprocess.run(fbald("run", "--quiet", str(case)), stdout=log,
                              stderr=subprocess.STDOUT).returncode


def run_all(cases: list[Path], lanes: int) -> None:
    """Run the cases, ``lanes`` at a time."""
    with ThreadPoolExecutor(lanes) as pool:
        for case, status in zip(cases, pool.map(run_one, cases)):
            if status != 0:
                raise SystemExit(f"study_scale: {case} failed, see {case}/log.study_scale")
            print(f"study_scale: {case.parent.name}/{case.name} done", flush=True)


def cpu_seconds(case: Path) -> float:
    """The solver's CPU seconds over all its starts: ExecutionTime starts
    again from zero at each resume, so each start's last value counts."""
    log = case / "log.ultrasonicDPMFoam"
    t = [float(v) for v in
         re.findall(r"^ExecutionTime = (\S+) s", log.read_text(errors="replace"), re.M)]
    if not t:
        return math.nan
    return sum(a for a, b in zip(t, t[1:]) if b < a) + t[-1]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--particles", type=int, nargs="+", default=[4000, 12000])
    ap.add_argument("--work", type=Path, default=Path("/tmp/fbald_study_scale"))
    args = ap.parse_args()
    if any(n < 1000 for n in args.particles):
        raise SystemExit("study_scale: --particles must be at least 1000 each")
    args.work.mkdir(parents=True, exist_ok=True)
    folders = {}
    for n in args.particles:
        lib, out = args.work / f"library_{n}.toml", args.work / f"n{n}"
        library_with(n, lib)
        if not (out / "base").is_dir():
            gen = ["casegen", "--fidelity", "study", "--library", str(lib), "--cases", str(out)]
            for c in CASES:
                gen += ["--only", c]
            subprocess.run(fbald(*gen), check=True, stdout=subprocess.DEVNULL)
        folders[n] = out
    lanes = max(1, os.cpu_count() or 1)
    # the bases first (each vibrating case starts from its base's state)
    for c in CASES:
        run_all([folders[n] / c for n in args.particles], lanes)

    study = results.RESULTS / "study"
    if not all(results.is_saved(study / c) for c in CASES):
        raise SystemExit("study_scale: results/study/ lacks base or f20kHz_A20um (run "
                         "./Allrun -fidelity study first); the runs are kept in " + str(args.work))
    ref = {c: [results.load(study / c)] for c in CASES}
    for c in CASES:
        if results.is_saved(study / f"{c}_seed2"):
            ref[c].append(results.load(study / f"{c}_seed2"))
    rows = []
    analysed = {n: {c: analyse(folders[n] / c) for c in CASES} for n in args.particles}
    analysed[8000] = {c: ref[c][0] for c in CASES}
    for n in sorted(analysed):
        for c in CASES:
            a = analysed[n][c]
            row = {"particles": n, "case": c,
                   "cpu_s": cpu_seconds(folders[n] / c) if n in folders else math.nan,
                   "window_start": a.window.start if a.window is not None and a.window.steady else math.nan,
                   "steady": bool(a.window is not None and a.window.steady)}
            for name, _, value in METRICS:
                row[name], row[name + "_se"] = value(a)
            rows.append(row)
    # the noise floor: the study's two seeds
    spread = {}
    for c in CASES:
        if len(ref[c]) == 2:
            for name, _, value in METRICS:
                spread[c, name] = abs(value(ref[c][0])[0] - value(ref[c][1])[0])
    write(rows, spread)
    return 0


def write(rows: list[dict], spread: dict) -> None:
    RESULTS.mkdir(exist_ok=True)
    with open(RESULTS / "study_scale.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    ref = {(r["case"]): r for r in rows if r["particles"] == 8000}
    head = ["particles", "case", "CPU (s)", "steady from (s)"]
    for _, label, _ in METRICS:
        head += [label, f"{label} − 8000"]
    study = casegen.load_library()["fidelity"]["study"]
    t0, t1 = float(study["vibrationStart"]), float(study["endTime"])
    out = ["# The study's bed height against its error (study_scale.py)", "",
           f"Study fidelity (3 x 0.4 x 20 mm, 800 Pa, fluidized {1e3 * t0:g} ms, "
           f"vibrated {1e3 * (t1 - t0):g} ms) with other "
           "particle counts at the same cross-section; 8000 is the study's own count "
           "(results/study/, packing seed 1); each value a window mean ± its standard error. "
           "Noise floor: the study's two packing seeds differ by "
           + "; ".join(f"{c} {label} {spread[c, name]:.3g}" for c in CASES
                       for name, label, _ in METRICS if (c, name) in spread) + ".", "",
           "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    def known(x: float, fmt: str) -> str:
        return "-" if math.isnan(x) else format(x, fmt)

    for r in rows:
        # the committed study keeps no CPU times, and a window the check
        # does not find steady has no start and no standard error
        cells = [str(r["particles"]), r["case"], known(r["cpu_s"], ".0f"),
                 known(r["window_start"], ".4g") if r["steady"] else "not steady"]
        for name, _, _ in METRICS:
            se = r[name + "_se"]
            cells.append(f"{r[name]:.4g}" + ("" if math.isnan(se) else f" ± {se:.2g}"))
            cells.append("-" if r["particles"] == 8000 else f"{r[name] - ref[r['case']][name]:+.3g}")
        out.append("| " + " | ".join(cells) + " |")
    out += ["", "The wall's effect (20 kHz / 20 µm less base):", "",
            "| particles | " + " | ".join(label for _, label, _ in METRICS) + " |",
            "|---|" + "---|" * len(METRICS)]
    by = {(r["particles"], r["case"]): r for r in rows}
    for n in sorted({r["particles"] for r in rows}):
        cells = [f"{by[n, CASES[1]][name] - by[n, CASES[0]][name]:+.3g}" for name, _, _ in METRICS]
        out.append(f"| {n} | " + " | ".join(cells) + " |")
    (RESULTS / "study_scale.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    sys.exit(main())
