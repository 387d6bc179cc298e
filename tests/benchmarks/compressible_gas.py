#!/usr/bin/env python
# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Benchmark (not a test): the error of the incompressible-gas assumption
(incompressible against compressible gas).

Method
    Gas only, on the base template's mesh (3 x 20 mm, 15 x 1 x 100 cells of
    0.2 mm, ny = 1) with its vibrating wall (the lower 4 mm of x = 0,
    ultrasonicWallDisplacement, dynamicMotionSolverFvMesh), A = 20 um at 10,
    20 and 40 kHz, a sin^2 ramp over the first 2 periods, 8 periods in all;
    the last 4 are analysed. gas_cases.py builds four runs per
    frequency, all with the same time step, set by the acoustic Courant
    number c dt/dx = 0.5 (c = sqrt(gamma R T) = 419 m/s):
      incompressible  ultrasonicDPMFoam, an empty cloud (the project's gas);
      fixedValue      rhoPimpleFoam, outlet at fixed pressure (as the
                      incompressible model's outlet; a pressure-release end
                      that reflects sound back into the column);
      waveTransmissive rhoPimpleFoam, outlet letting plane waves out (the
                      real reactor's column continues into the freeboard and
                      the exhaust line, which return little of the sound);
      incompressible10 the incompressible gas at the library's step, 10 steps
                      per period;
      barotropic      ultrasonicDPMFoam with the project's barotropic gas
                      (n = gamma, the waveTransmissive outlet, backward in
                      time as rhoPimpleFoam), at the acoustic step: its
                      error against rhoPimpleFoam is the linearization's and
                      the energy equation's (the isothermal walls' heat
                      loss), at the same discretization.
    Then the barotropic gas at 10, 20 and 40 steps per period, Euler (the
    library's scheme) and backward, against itself at the acoustic step:
    the steps per period its pressure signal needs.
    At f the complex amplitude (least squares, with mean and trend) of:
    the inlet-outlet pressure difference (pressureDrop), the pressure at the
    mid near-wall probe, and the wall-normal velocity at the near-wall probes
    (nearWallProbes) and along gasLineX. The incompressible run's error is
    the complex relative difference |a_inc - a_comp| / |a_comp| (amplitude and
    phase), taken against each compressible run. The compressible runs' axis
    probes are fitted by two damped plane waves (speed, damping, reflection
    at the outlet).

Usage
    python tests/benchmarks/compressible_gas.py [--frequencies 10e3 20e3 40e3]
        [--periods 8] [--keep DIR [--reuse]]
Writes fbald/data/compressible_gas.csv (the table fbald scene reads) and
tests/benchmarks/results/compressible_gas.md and .png (about 10 min).
"""
from __future__ import annotations

import argparse
import csv
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))

sys.path.insert(0, str(HERE))

import gas_cases as cg  # noqa: E402
from fbald import tables  # noqa: E402
from fbald.post import acoustics  # noqa: E402
from fbald.parameters import read_parameters  # noqa: E402

RESULTS = HERE / "results"
# name, model, outlet, steps per period (None: the acoustic step)
RUNS = (("incompressible", "incompressible", "fixedValue", None),
        ("fixedValue", "compressible", "fixedValue", None),
        ("waveTransmissive", "compressible", "waveTransmissive", None),
        ("incompressible10", "incompressible", "fixedValue", 10),
        ("barotropic", "barotropic", "waveTransmissive", None))
#: The barotropic gas's step study: steps per period and time schemes
STEP_STUDY = ((10, 20, 40), ("Euler", "backward"))


def run_frequency(root: Path, f: float, periods: int, analysed: int,
                  reuse: bool = False) -> tuple[list[dict], dict]:
    out, sig = [], {}
    cost = {}
    runs = list(RUNS) + [(f"barotropic{n}{scheme}", "barotropic", "waveTransmissive", n, scheme)
                         for n in STEP_STUDY[0] for scheme in STEP_STUDY[1]]
    for name, model, outlet, n, *scheme in runs:
        setup = cg.Setup(f, periods=periods, analysed=analysed, outlet=outlet,
                         steps_per_period=n, time_scheme=(scheme or ["backward"])[0])
        case = root / f"{name}_{f/1e3:g}kHz"
        done = case / "cost.json"
        if reuse and done.is_file():
            cost[name] = json.loads(done.read_text())
            print(f"  {f/1e3:g} kHz {name}: reused {case}", flush=True)
        else:
            cg.build(case, model, setup)
            p = read_parameters(case)
            steps = round(p["endTime"] / p["deltaT"])
            print(f"  {f/1e3:g} kHz {name}: {steps} steps of {p['deltaT']:.3g} s ...",
                  flush=True)
            cost[name] = dict(cg.run(case), steps=steps)
            done.write_text(json.dumps(cost[name]))
        print(f"    {cost[name]['cpu_s']:.1f} s CPU, {cost[name]['wall_s']:.1f} s wall", flush=True)
        sig[name] = acoustics.signals(case)
    p = read_parameters(root / f"incompressible_{f/1e3:g}kHz")
    wavelength, he = acoustics.helmholtz(p)
    setup = cg.Setup(f, periods=periods, analysed=analysed)
    for name in ("fixedValue", "waveTransmissive"):
        e = acoustics.compare(sig["incompressible"], sig[name], f, setup.start)
        # the incompressible gas as the library runs it, 10 steps per period
        lib = acoustics.compare(sig["incompressible10"], sig[name], f, setup.start)
        e.update(dp_amp_inc10_Pa=lib["dp_amp_inc_Pa"], dp_ratio_inc10=lib["dp_ratio"],
                 ux_wall_error_inc10=lib["ux_wall_error"],
                 ux_wall_amp_inc10=lib["ux_wall_amp_inc"])
        waves = acoustics.axis_waves(root / f"{name}_{f/1e3:g}kHz", f, setup.start)
        e.update(wave_speed=waves.speed, wave_damping=waves.attenuation,
                 reflection=waves.reflection)
        # the project's barotropic gas against the same reference
        b = acoustics.compare(sig["barotropic"], sig[name], f, setup.start)
        ab = acoustics.amplitudes(sig["barotropic"], f, setup.start)
        ac = acoustics.amplitudes(sig[name], f, setup.start)
        e.update(dp_amp_baro_Pa=b["dp_amp_inc_Pa"],
                 dp_error_baro=acoustics.relative_error(ab["dp"], ac["dp"]),
                 p_wall_error_baro=acoustics.relative_error(ab["p_wall"], ac["p_wall"]),
                 ux_wall_error_baro=b["ux_wall_error"])
        # the barotropic gas's own step study, against it at the acoustic step
        for n in STEP_STUDY[0]:
            for scheme in STEP_STUDY[1]:
                an = acoustics.amplitudes(sig[f"barotropic{n}{scheme}"], f, setup.start)
                e[f"dp_error_baro{n}{scheme}"] = acoustics.relative_error(an["dp"], ab["dp"])
                e[f"dp_ratio_baro{n}{scheme}"] = abs(an["dp"]) / abs(ab["dp"])
        row = dict(frequency_Hz=f, amplitude_m=setup.amplitude, outlet=name,
                   Lz_m=p["Lz"], wavelength_mm=wavelength * 1e3, helmholtz_kLz=he,
                   deltaT_s=p["deltaT"], steps=cost[name]["steps"], **e,
                   cpu_inc_s=cost["incompressible"]["cpu_s"],
                   wall_inc_s=cost["incompressible"]["wall_s"],
                   cpu_comp_s=cost[name]["cpu_s"], wall_comp_s=cost[name]["wall_s"],
                   cpu_baro_s=cost["barotropic"]["cpu_s"],
                   cpu_baro10_s=cost["barotropic10Euler"]["cpu_s"])
        out.append(row)
    return out, sig


def write_csv(rows: list[dict], path: Path) -> None:
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def write_md(rows: list[dict], path: Path, periods: int, analysed: int) -> None:
    lines = [
        "# Incompressible against compressible gas (compressible_gas.py)",
        "",
        "Gas only on the base template's vibrating mesh (3 x 20 mm, 15 x 1 x 100 cells, "
        f"vibrating 4 mm at x = 0), A = 20 um, {periods} periods (sin^2 ramp over 2), the last "
        f"{analysed} analysed. The incompressible run (ultrasonicDPMFoam, empty cloud) and "
        "rhoPimpleFoam with the named outlet take the same step (acoustic Courant number 0.5); "
        "'inc10' is the incompressible gas at the library's 10 steps per period. Amplitudes at "
        "f; errors are complex relative differences (amplitude and phase) against the "
        "compressible run. The wall velocity the gas sees is the step's mean, "
        "(s(t) - s(t - dt))/dt, half a step behind: at 10 steps per period 18 degrees, "
        "2 sin(9 deg) = 31 % in complex terms (inc10 lags the compressible gas by 16-19 "
        "degrees, its amplitude within 7 %).",
        "",
        "| f (kHz) | outlet | lambda (mm) | k Lz | dp inc (Pa) | dp inc10 (Pa) | dp comp (Pa) "
        "| dp inc/comp | p wall inc (Pa) | p wall comp (Pa) | p wall inc/comp "
        "| ux wall inc (m/s) | ux wall inc10 (m/s) | ux wall comp (m/s) | ux wall error "
        "| ux wall error inc10 | ux line error |",
        "|" + "---|" * 17,
    ]
    for r in rows:
        lines.append(
            f"| {r['frequency_Hz']/1e3:g} | {r['outlet']} | {r['wavelength_mm']:.3g} "
            f"| {r['helmholtz_kLz']:.3g} | {r['dp_amp_inc_Pa']:.3g} | {r['dp_amp_inc10_Pa']:.3g} "
            f"| {r['dp_amp_comp_Pa']:.3g} | {r['dp_ratio']:.3g} | {r['p_wall_amp_inc_Pa']:.3g} "
            f"| {r['p_wall_amp_comp_Pa']:.3g} | {r['p_wall_ratio']:.3g} "
            f"| {r['ux_wall_amp_inc']:.3g} | {r['ux_wall_amp_inc10']:.3g} "
            f"| {r['ux_wall_amp_comp']:.3g} "
            f"| {r['ux_wall_error']:.1%} | {r['ux_wall_error_inc10']:.1%} "
            f"| {r['ux_line_error']:.1%} |")
    lines += [
        "",
        "The compressible runs' axis pressure (z = 6-18 mm) fitted by an upgoing and a "
        "reflected damped plane wave: phase speed (sqrt(gamma R T) = 419 m/s), damping and "
        "the reflection at the outlet. Cost: the solver's CPU seconds (wall seconds) on the "
        "shared 2-core machine.",
        "",
        "| f (kHz) | outlet | c fit (m/s) | damping (1/m) | reflection | steps "
        "| CPU inc (s) | CPU comp (s) |",
        "|" + "---|" * 8,
    ]
    for r in rows:
        lines.append(
            f"| {r['frequency_Hz']/1e3:g} | {r['outlet']} | {r['wave_speed']:.0f} "
            f"| {r['wave_damping']:.3g} | {r['reflection']:.2f} | {r['steps']} "
            f"| {r['cpu_inc_s']:.0f} ({r['wall_inc_s']:.0f}) "
            f"| {r['cpu_comp_s']:.0f} ({r['wall_comp_s']:.0f}) |")
    lines += [
        "",
        "The project's barotropic gas (ultrasonicDPMFoam, gasModel barotropic, n = gamma, "
        "backward, the acoustic step) against each rhoPimpleFoam run: complex relative "
        "differences at f. Against the waveTransmissive run (the same outlet) the difference is "
        "the linearization's and the energy equation's: rhoPimpleFoam's isothermal walls also "
        "take heat from the sound (Kirchhoff's thermal term, a third of the walls' damping), "
        "which a barotropic gas has not.",
        "",
        "| f (kHz) | outlet | dp baro (Pa) | dp comp (Pa) | dp error | p wall error "
        "| ux wall error | CPU baro (s) |",
        "|" + "---|" * 8,
    ]
    for r in rows:
        lines.append(
            f"| {r['frequency_Hz']/1e3:g} | {r['outlet']} | {r['dp_amp_baro_Pa']:.3g} "
            f"| {r['dp_amp_comp_Pa']:.3g} | {r['dp_error_baro']:.1%} "
            f"| {r['p_wall_error_baro']:.1%} | {r['ux_wall_error_baro']:.1%} "
            f"| {r['cpu_baro_s']:.0f} |")
    steps, schemes = STEP_STUDY
    lines += [
        "",
        "Steps per period the barotropic gas needs: the inlet-outlet pressure difference at f "
        "at 10-40 steps per period against the barotropic gas at the acoustic step (complex "
        "relative difference; in brackets the amplitude ratio). The library's scheme is Euler.",
        "",
        "| f (kHz) | acoustic steps / period | "
        + " | ".join(f"{n} {sch}" for n in steps for sch in schemes) + " |",
        "|" + "---|" * (2 + len(steps) * len(schemes)),
    ]
    for r in rows:
        if r["outlet"] != "waveTransmissive":
            continue
        per = round(1 / (r["frequency_Hz"] * r["deltaT_s"]))
        lines.append(
            f"| {r['frequency_Hz']/1e3:g} | {per} | "
            + " | ".join(f"{r[f'dp_error_baro{n}{sch}']:.1%} ({r[f'dp_ratio_baro{n}{sch}']:.2f})"
                         for n in steps for sch in schemes) + " |")
    path.write_text("\n".join(lines) + "\n")


def figure(signals: dict, path: Path, periods: int, analysed: int) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    freqs = sorted(signals)
    fig, axes = plt.subplots(3, len(freqs), figsize=(4.2 * len(freqs), 9.6), squeeze=False)
    style = {"incompressible": "k-", "incompressible10": "C7:", "fixedValue": "C0-",
             "waveTransmissive": "C3--", "barotropic": "C2-."}
    names = {"incompressible": "incompressible", "incompressible10":
             "incompressible, 10 steps/period", "barotropic": "barotropic (ultrasonicDPMFoam)"}
    for j, f in enumerate(freqs):
        for name, s in signals[f].items():
            if name not in style:
                continue
            phase = s.time * f
            mid = int(np.argmin(np.abs(s.z_wall - np.median(s.z_wall))))
            label = names.get(name, f"compressible, {name}")
            axes[0, j].plot(phase, s.dp - s.dp[phase > periods - 4].mean(), style[name],
                            lw=1, label=label)
            axes[1, j].plot(phase, s.ux_wall[:, mid], style[name], lw=1, label=label)
            start = cg.Setup(f, periods=periods, analysed=analysed).start
            amp = acoustics.amplitudes(s, f, start)["ux_line"]
            axes[2, j].plot(s.x_line * 1e3, np.abs(amp), style[name] + "o", lw=1, ms=3,
                            label=label)
        axes[0, j].set_title(f"{f/1e3:g} kHz, A = 20 um")
        axes[0, j].set_ylabel("inlet - outlet p, minus mean (Pa)")
        axes[1, j].set_ylabel("u_x at the mid near-wall probe (m/s)")
        axes[1, j].set_xlabel("t f (periods)")
        axes[2, j].set_ylabel("amplitude of u_x at f along gasLineX (m/s)")
        axes[2, j].set_xlabel("x (mm), mid height of the vibrating section")
        axes[2, j].set_ylim(bottom=0)
        for ax in axes[:, j]:
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frequencies", type=float, nargs="+", default=[10e3, 20e3, 40e3])
    ap.add_argument("--periods", type=int, default=8)
    ap.add_argument("--analysed", type=int, default=4)
    ap.add_argument("--keep", type=Path, help="write the cases here and keep them")
    ap.add_argument("--reuse", action="store_true",
                    help="with --keep: analyse the runs already there again (their cost.json)")
    args = ap.parse_args(argv)
    RESULTS.mkdir(exist_ok=True)
    rows, signals = [], {}
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        root = args.keep or Path(tmp)
        root.mkdir(parents=True, exist_ok=True)
        for f in args.frequencies:
            r, s = run_frequency(root, f, args.periods, args.analysed, args.reuse)
            rows += r
            signals[f] = s
    write_csv(rows, tables.COMPRESSIBLE_GAS)
    write_md(rows, RESULTS / "compressible_gas.md", args.periods, args.analysed)
    figure(signals, RESULTS / "compressible_gas.png", args.periods, args.analysed)
    print((RESULTS / "compressible_gas.md").read_text())
    print(f"total {time.perf_counter() - start:.0f} s wall")
    return 0


if __name__ == "__main__":
    sys.exit(main())
