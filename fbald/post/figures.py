# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The report's figures: matplotlib, all cases on one figure, SI units.

Each function takes the cases' analyses (``CaseAnalysis``) and returns a
Figure; numbering follows the paper (Figs 4a to 11).
"""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402


def _label(a) -> str:
    p = a.params
    if float(p.get("amplitude", 0)) > 0:
        return f"{a.name} ({float(p['frequency'])/1e3:g} kHz, {float(p['amplitude'])*1e6:g} µm)"
    return f"{a.name} (no vibration)"


def _empty(ax, what: str):
    ax.text(0.5, 0.5, f"no data: {what}", ha="center", va="center", transform=ax.transAxes,
            color="0.4")


def _mm(ax, x=True):
    (ax.set_xlabel if x else ax.set_ylabel)("x (m)" if x else "z (m)")


def pressure_drop(cases):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.2))
    any_ = False
    for a in cases:
        if a.pressure is None:
            continue
        any_ = True
        a1.plot(a.pressure["time"], a.pressure["dp"], lw=0.8, label=_label(a))
        if a.spectrum is not None and len(a.spectrum) > 1:
            a2.semilogy(a.spectrum["frequency"][1:], a.spectrum["amplitude"][1:] + 1e-12,
                        lw=0.8, label=a.name)
        if float(a.params.get("amplitude", 0)) > 0:
            a2.axvline(float(a.params["frequency"]), color="0.7", ls=":", lw=0.8)
    if not any_:
        _empty(a1, "pressureDrop monitor")
    a1.set_xlabel("time t (s)")
    a1.set_ylabel("pressure drop Δp (Pa)")
    a1.set_title("(a) pressure drop, inlet − outlet")
    a1.legend(fontsize=7)
    a2.set_xlabel("frequency (Hz)")
    a2.set_ylabel("amplitude of Δp (Pa)")
    a2.set_title("spectrum of Δp in the vibration window (dotted: f)")
    a2.legend(fontsize=7)
    fig.tight_layout()
    return fig


def gas_energy(cases):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.2))
    has_k = False
    for a in cases:
        if a.profiles is not None and "k" in a.profiles:
            has_k = True
            a1.plot(a.profiles["x"], a.profiles["k"], "o-", ms=3, label=_label(a))
        if a.phase is not None:
            a2.semilogy(a.phase["x"], a.phase["E_phase"] + 1e-16, "o-", ms=4, label=_label(a))
    if not has_k:
        _empty(a1, "k-ε off (laminar) in every case")
    a1.set_xlabel("x, distance from the vibrating wall (m)")
    a1.set_ylabel("gas turbulent kinetic energy k (m²/s²)")
    a1.set_title("turbulent kinetic energy, mean over z ≤ vibrating height")
    a2.set_xlabel("x, distance from the vibrating wall (m)")
    a2.set_ylabel("phase-resolved energy ½⟨|ũ′|²⟩ (m²/s²)")
    a2.set_title("gas-velocity fluctuation energy at the probes (mid vibrating height)")
    for ax in (a1, a2):
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def _row(cases, width=3.6, height=5.0):
    n = max(len(cases), 1)
    fig, axes = plt.subplots(1, n, figsize=(max(width * n, 7), height), squeeze=False)
    return fig, axes[0]


def _xz(gas, column, p):
    """A cell field averaged over y on the (x, z) grid of the undeformed mesh.

    Columns are the nx slabs of width Lx/nx (cells next to a moving wall
    keep their column); rows are the distinct cell heights (to 1 um).
    """
    dx = float(p["Lx"]) / int(p["nx"])
    ix = np.clip(np.floor(gas["x"].to_numpy() / dx), 0, int(p["nx"]) - 1)
    g = gas.assign(xr=(ix + 0.5) * dx, zr=gas["z"].round(6))
    tab = g.groupby(["zr", "xr"])[column].mean().unstack()
    return tab.columns.to_numpy(), tab.index.to_numpy(), tab.to_numpy()


def gas_velocity(cases):
    fig, axes = _row(cases)
    for ax, a in zip(axes, cases):
        if a.gas is None or "Ux" not in a.gas:
            _empty(ax, "U.gas")
            continue
        H = 2 * float(a.params["vibratingHeight"])
        x, z, ux = _xz(a.gas, "Ux", a.params)
        _, _, uz = _xz(a.gas, "Uz", a.params)
        keep = z <= H
        mag = np.hypot(ux, uz)[keep]
        # arrows show the direction, the colour the speed (it spans decades
        # between the wall's neighbourhood and the rest)
        unit = np.where(mag > 0, 1 / np.where(mag > 0, mag, 1), 0)
        pos = mag[mag > 0]
        norm = LogNorm(pos.min(), max(pos.max(), 1.0001 * pos.min())) if pos.size else None
        q = ax.quiver(*np.meshgrid(x, z[keep]), ux[keep] * unit, uz[keep] * unit, mag,
                      cmap="viridis", norm=norm, pivot="mid", angles="xy", scale_units="xy",
                      scale=1 / (0.8 * (x[1] - x[0] if len(x) > 1 else 1)), width=0.006)
        fig.colorbar(q, ax=ax, label="|U_gas| in x-z (m/s)")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_title(f"{a.name}, t = {a.time if a.time is not None else float('nan'):.3g} s", fontsize=9)
    fig.suptitle("gas velocity: direction (arrows) and speed (colour), lower part of the column")
    fig.tight_layout()
    return fig


def particle_velocity(cases):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.2), gridspec_kw={"width_ratios": [1, 2]})
    names, means = [], []
    for a in cases:
        if "mean_speed" in a.values:
            names.append(a.name)
            means.append(a.values["mean_speed"])
        if a.profiles is not None and "speed" in a.profiles:
            a2.plot(a.profiles["x"], a.profiles["speed"], "o-", ms=3, label=_label(a))
    if names:
        a1.bar(range(len(names)), means)
        a1.set_xticks(range(len(names)), names, rotation=30, ha="right", fontsize=8)
    else:
        _empty(a1, "particles")
    a1.set_ylabel("mean particle speed |U_p| (m/s)")
    a1.set_title("mean over all particles")
    a2.set_xlabel("x, distance from the vibrating wall (m)")
    a2.set_ylabel("mean particle speed |U_p| (m/s)")
    a2.set_title("along x (particles with z ≤ vibrating height)")
    if a2.get_legend_handles_labels()[0]:
        a2.legend(fontsize=7)
    fig.tight_layout()
    return fig


def solid_fraction_contours(cases):
    fig, axes = _row(cases)
    for ax, a in zip(axes, cases):
        if a.gas is None or "solid" not in a.gas:
            _empty(ax, "alpha.gas")
            continue
        H = 2 * float(a.params["vibratingHeight"])
        x, z, s = _xz(a.gas, "solid", a.params)
        keep = z <= H
        m = ax.pcolormesh(x, z[keep], s[keep], shading="nearest", cmap="magma_r", vmin=0)
        fig.colorbar(m, ax=ax, label="solid volume fraction (-)")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_title(a.name, fontsize=9)
    fig.suptitle("solid volume fraction, 1 − alpha.gas (lower part of the column)")
    fig.tight_layout()
    return fig


def _profile(cases, column, ylabel, title):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for a in cases:
        if a.profiles is not None and column in a.profiles:
            ax.plot(a.profiles["x"], a.profiles[column], "o-", ms=3, label=_label(a))
    if not ax.get_legend_handles_labels()[0]:
        _empty(ax, column)
    else:
        ax.legend(fontsize=7)
    ax.set_xlabel("x, distance from the vibrating wall (m)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    fig.tight_layout()
    return fig


def solid_fraction_profile(cases):
    """The particles' volume per slab over the window (the gas's 1 - alpha
    at the latest time where a case has no particle profile)."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for a in cases:
        if a.profiles is None:
            continue
        col = next((c for c in ("solid_particles", "solid_gas") if c in a.profiles), None)
        if col is not None:
            ax.plot(a.profiles["x"], a.profiles[col], "o-", ms=3, label=_label(a))
    if not ax.get_legend_handles_labels()[0]:
        _empty(ax, "solid fraction")
    else:
        ax.legend(fontsize=7)
    ax.set_xlabel("x, distance from the vibrating wall (m)")
    ax.set_ylabel("solid volume fraction (-)")
    ax.set_title("solid fraction along x, mean over z ≤ vibrating height")
    fig.tight_layout()
    return fig


def cn_along_x(cases):
    return _profile(cases, "cn", "mean coordination number (-)",
                    "coordination number along x (z ≤ vibrating height)")


def cn_time(cases):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for a in cases:
        if a.cn_time is not None:
            line, = ax.plot(a.cn_time["time"], a.cn_time["mean_cn"], "o-", ms=3, label=_label(a))
            if a.window is not None and a.window.steady:
                ax.axvline(a.window.start, color=line.get_color(), ls="--", lw=0.7)
            if float(a.params.get("amplitude", 0)) > 0:
                ax.axvline(float(a.params["vibrationStart"]), color="0.8", ls=":")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    else:
        _empty(ax, "particles")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("mean coordination number (-)")
    ax.set_title("mean coordination number (dotted: vibration start; dashed: window start)")
    fig.tight_layout()
    return fig


def distributions(cases):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.2))
    n = max(len(cases), 1)
    w = 0.8 / n
    for k, a in enumerate(cases):
        if a.cn_dist is not None:
            a1.bar(a.cn_dist["cn"] + (k - (n - 1) / 2) * w, a.cn_dist["probability"], w,
                   label=a.name)
        if a.size_dist is not None:
            a2.loglog(a.size_dist["size"], a.size_dist["probability"], "o-", ms=3, label=a.name)
    a1.set_xlabel("coordination number (-)")
    a1.set_ylabel("probability (of a particle)")
    a1.set_title("coordination number (pooled over the window)")
    a2.set_xlabel("agglomerate size (primary particles)")
    a2.set_ylabel("probability (of an agglomerate)")
    a2.set_title("agglomerate size (connected components of the contact graph)")
    for ax in (a1, a2):
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def bed_and_elutriation(cases):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.2))
    for a in cases:
        if a.bed is not None:
            a1.plot(a.bed["time"], a.bed["height"], lw=0.9, label=_label(a))
        if a.cloud is not None:
            a2.plot(a.cloud["time"], a.cloud["elutriated"], lw=0.9, label=_label(a))
    a1.set_xlabel("time t (s)")
    a1.set_ylabel("bed height (m)")
    a1.set_title("top of the cells with solid fraction > 0.1")
    a2.set_xlabel("time t (s)")
    a2.set_ylabel("elutriated mass (kg)")
    a2.set_title("mass that left through the outlet")
    for ax, what in ((a1, "bedHeight monitor"), (a2, "cloudStatistics monitor")):
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
        else:
            _empty(ax, what)
    fig.tight_layout()
    return fig


#: file name, caption, function, the paper's figure (its marks: fbald/data/paper.toml)
FIGURES = [
    ("fig4a_pressure_drop.png", "Fig. 4a: pressure drop against time and its spectrum",
     pressure_drop, "4a"),
    ("fig5_gas_energy.png", "Fig. 5: gas turbulent kinetic energy along x (k-ε cases) and the "
     "phase-resolved energy of the gas velocity fluctuation along x (every case)", gas_energy, "5"),
    ("fig6_gas_velocity.png", "Fig. 6: gas velocity vectors", gas_velocity, "6"),
    ("fig7_particle_velocity.png", "Fig. 7: particle velocity, mean and along x (window means)",
     particle_velocity, "7"),
    ("fig8a_solid_fraction.png", "Fig. 8a: solid volume fraction", solid_fraction_contours, "8a"),
    ("fig8b_solid_fraction_x.png", "Fig. 8b,c: solid volume fraction along x (window mean)",
     solid_fraction_profile, "8b"),
    ("fig9_cn_time.png", "Fig. 9: mean coordination number against time", cn_time, "9"),
    ("fig10_distributions.png", "Fig. 10: distributions of coordination number and agglomerate "
     "size (pooled over the window)", distributions, "10"),
    ("fig11_cn_x.png", "Fig. 11: mean coordination number along x (window mean)", cn_along_x, "11"),
    ("bed_elutriation.png", "Bed height and elutriated mass against time", bed_and_elutriation,
     None),
]


def paper_marks(fig, figure: str | None, cases, marks: list[dict]) -> None:
    """Draw the paper's values of one figure (black, dashed or starred)."""
    names = {a.name for a in cases}
    for m in marks:
        if m["figure"] != figure or m["panel"] >= len(fig.axes):
            continue
        if "case" in m and m["case"] not in names:
            continue
        ax = fig.axes[m["panel"]]
        y = m["y"]
        if isinstance(y, list):
            ax.axhspan(y[0], y[1], color="k", alpha=0.08, label=m["label"])
        elif "case" not in m:
            ax.axhline(y, color="k", ls="--", lw=0.9, label=m["label"])
        else:
            x = m.get("x")
            if x is None:
                # a bar of that case (its tick label)
                ticks = [t.get_text() for t in ax.get_xticklabels()]
                if m["case"] not in ticks:
                    continue
                x = ticks.index(m["case"])
            ax.plot([x], [y], "k*", ms=10, label=m["label"])
        ax.legend(fontsize=7)


def _sci(fig):
    """Scientific tick labels (an offset ×10^n) where values are small or large."""
    for ax in fig.axes:
        for axis in ("x", "y"):
            try:
                ax.ticklabel_format(axis=axis, style="sci", scilimits=(-2, 3), useMathText=True)
            except AttributeError:  # log or categorical axis
                pass


def write_all(cases, folder) -> list[tuple[str, str]]:
    """Write every figure into ``folder``; returns [(file name, caption)]."""
    from pathlib import Path
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    from .claims import load

    marks = load().get("mark", [])
    out = []
    for name, caption, make, figure in FIGURES:
        fig = make(cases)
        paper_marks(fig, figure, cases, marks)
        _sci(fig)
        fig.savefig(folder / name, dpi=110)
        plt.close(fig)
        out.append((name, caption))
    return out


def speed_error(rows: list[dict], path, title: str):
    """A sweep's solver CPU time against its largest error, one colour a knob
    (fbald.post.tradeoff rows), with the Pareto front; saved to path."""
    from .tradeoff import NOISE, pareto_front

    fig, ax = plt.subplots(figsize=(10, 5))
    marks = "osD^v<>pPX*h"
    floor = 1e-4
    knobs = list(dict.fromkeys(r["knob"] for r in rows))
    for r in rows:
        if r["knob"] == NOISE and not r["reference"] and np.isfinite(r["error"]):
            ax.axhline(r["error"], color="0.3", ls=":", lw=1,
                       label=f"{r['label']} against seed 1 (sample noise)")
    for k, knob in enumerate(knobs):
        sub = [r for r in rows if r["knob"] == knob and not r["reference"]
               and np.isfinite(r["error"]) and knob != NOISE]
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


def ald_breakthrough(cases):
    """The outlet's precursor partial pressure over the inlet's against
    time (fbald.post.coating.breakthrough), the pulses shaded."""
    from .coating import Schedule, case_breakthrough

    fig, ax = plt.subplots(figsize=(8, 4.2))
    shaded = False
    for a in cases:
        sched = Schedule.from_values(a.values)
        if a.precursor is None or sched is None:
            continue
        b = case_breakthrough(a)
        ax.plot(b["time"], b["breakthrough"], lw=0.9, label=_label(a))
        if not shaded:
            for s, e in sched.windows(float(a.precursor["time"].iloc[-1])):
                ax.axvspan(s, min(e, s + sched.duration), color="0.9", zorder=0)
            shaded = True
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("p_out / p_in")
    ax.set_title("breakthrough at the outlet, a vibrating case's over each period "
                 "(shaded: pulses)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def ald_coverage(cases):
    """The coverage over the particles against time: mean (solid), 5th
    percentile (dashed), 95th (dotted), the pulses shaded."""
    from .coating import Schedule

    fig, ax = plt.subplots(figsize=(8, 4.2))
    shaded = False
    for a in cases:
        c = a.coverage
        if c is None or c.empty:
            continue
        line, = ax.plot(c["time"], c["mean"], lw=1.0, marker=".", label=f"{_label(a)}: mean")
        ax.plot(c["time"], c["p5"], ls="--", lw=1.0, color=line.get_color(),
                label=f"{a.name}: 5th percentile")
        ax.plot(c["time"], c["p95"], ls=":", lw=1.0, color=line.get_color())
        sched = Schedule.from_values(a.values)
        if sched is not None and not shaded:
            for s, e in sched.windows(float(c["time"].iloc[-1])):
                ax.axvspan(s, min(e, s + sched.duration), color="0.9", zorder=0)
            shaded = True
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("coverage θ")
    ax.set_title("coverage over the particles at the written times (dotted: 95th "
                 "percentile; shaded: pulses)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig
