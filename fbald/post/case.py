# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""One case's analysis: its files read once, turned into tables.

``analyse(case)`` reads the monitors, every written cloud time (mean
coordination number against time) and the analysis time (the latest written
time: the paper takes its statistics at the end, 0.7 s), and returns a
``CaseAnalysis`` of pandas tables. Profiles along x are taken over the
vibrating section's height (z <= vibratingHeight), where the packed bed
sits.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..parameters import read_parameters
from . import readers, stationarity
from .contacts import cn_distribution, separation_overlap_of, size_distribution, snapshot_contacts
from .profiles import bin_edges, binned_mean, field_profile, particle_solid_fraction
from .signals import amplitude_at, amplitude_spectrum, phase_energy


@dataclass
class CaseAnalysis:
    name: str
    params: dict
    time: float | None = None                   # analysis time (s)
    criterion: str | None = None                # 'records' or 'geometric'
    pressure: pd.DataFrame | None = None        # time, dp (Pa)
    spectrum: pd.DataFrame | None = None        # frequency (Hz), amplitude (Pa)
    bed: pd.DataFrame | None = None             # time, height (m)
    cloud: pd.DataFrame | None = None           # time, parcels, mass, elutriated (kg)
    cn_time: pd.DataFrame | None = None         # time, mean_cn, particles
    particles: pd.DataFrame | None = None       # analysis time: x y z d U.. speed cn agglomerate
    cn_dist: pd.DataFrame | None = None
    size_dist: pd.DataFrame | None = None
    profiles: pd.DataFrame | None = None        # x, speed, cn, solid_particles, solid_gas, k
    gas: pd.DataFrame | None = None             # cell centres x y z, Ux Uy Uz, solid, k
    phase: pd.DataFrame | None = None           # x, z, E_phase, E_total, E_random (probes)
    values: dict = field(default_factory=dict)  # the report's numbers
    notes: list = field(default_factory=list)


def vibrating(p: dict) -> bool:
    return float(p.get("amplitude", 0)) > 0


def analysis_window(t: np.ndarray, p: dict) -> np.ndarray:
    """Samples of the vibration window (after the first period past t0);
    for a still wall, the same span at the end of the run."""
    t0 = float(p.get("vibrationStart", 0)) + 1 / float(p["frequency"])
    keep = t >= t0
    if keep.sum() < 8:
        keep = t >= t[len(t) // 2] if len(t) else keep
    return keep


def steady_window(t: np.ndarray, p: dict) -> np.ndarray:
    """The second half of the fluidization before the wall starts (all of
    the run's second half for a still wall)."""
    if vibrating(p):
        t0 = float(p["vibrationStart"])
        keep = (t >= 0.5 * t0) & (t < t0)
    else:
        keep = t >= 0.5 * t[-1] if len(t) else np.zeros(0, bool)
    return keep


def steady_before_wall(t: np.ndarray, y: np.ndarray, p: dict) -> float | None:
    """When the signal became steady (fbald.post.stationarity) over the span
    before the wall starts (the whole run for a still wall); None if not."""
    keep = t < float(p["vibrationStart"]) if vibrating(p) else np.ones(len(t), bool)
    return stationarity.steady_since(t[keep], y[keep])


def load_monitors(case: Path, p: dict, a: CaseAnalysis) -> None:
    dp = readers.read_dat(case, "pressureDrop", "fieldValueDelta.dat")
    if dp is not None:
        a.pressure = pd.DataFrame({"time": dp["time"], "dp": dp["c1"]})
        t = a.pressure["time"].to_numpy()
        w = analysis_window(t, p)
        a.spectrum = amplitude_spectrum(t[w], a.pressure["dp"].to_numpy()[w])
        s = steady_window(t, p)
        if s.any():
            a.values["steady_dp"] = float(a.pressure["dp"][s].mean())
        a.values["dp_steady_since"] = steady_before_wall(t, a.pressure["dp"].to_numpy(), p)
        if vibrating(p):
            f = float(p["frequency"])
            a.values["dp_peak_f"], a.values["dp_amp_f"] = amplitude_at(a.spectrum, f)
    ext = readers.read_dat(case, "bedHeight", "fieldExtents.dat")
    if ext is not None and ext.shape[1] >= 7:
        # the top of the highest cell above the threshold
        dz = float(p["vibratingHeight"]) / float(p["nzVibrating"])
        a.bed = pd.DataFrame({"time": ext["time"], "height": ext["c6"] + 0.5 * dz})
        a.values["bed_steady_since"] = steady_before_wall(
            a.bed["time"].to_numpy(), a.bed["height"].to_numpy(), p)
    cl = readers.read_dat(case, "cloudStatistics", "kinematicCloud.dat")
    if cl is not None:
        mass = cl["c2"].to_numpy()
        # particles leave only through the outlet; all are injected at t = 0
        a.cloud = pd.DataFrame({"time": cl["time"], "parcels": cl["c1"], "mass": mass,
                                "elutriated": mass.max() - mass})


def load_phase_energy(case: Path, p: dict, a: CaseAnalysis) -> None:
    """Phase-resolved gas-velocity fluctuation energy at the probes that lie
    at mid-height of the vibrating section, ordered along x."""
    stations, series, times = [], [], None
    folder = case / "postProcessing"
    names = sorted(q.name for q in folder.iterdir() if q.is_dir()) if folder.is_dir() else []
    for name in names:
        loc = readers.probe_locations(case, name, "U.gas")
        if loc is None or len(loc) == 0:
            continue
        tab = readers.read_dat(case, name, "U.gas")
        if tab is None or tab.shape[1] != 1 + 3 * len(loc):
            continue
        if times is not None and len(tab) != len(times):
            continue
        times = tab["time"].to_numpy()
        u = tab.iloc[:, 1:].to_numpy().reshape(len(tab), len(loc), 3)
        for k, xyz in enumerate(loc):
            stations.append(xyz)
            series.append(u[:, k])
    if not stations:
        return
    stations = np.array(stations)
    zmid = 0.5 * float(p["vibratingHeight"])
    zsel = stations[np.argmin(np.abs(stations[:, 2] - zmid)), 2]
    pick = np.flatnonzero(np.isclose(stations[:, 2], zsel))
    pick = pick[np.argsort(stations[pick, 0])]
    _, first = np.unique(stations[pick, 0], return_index=True)
    pick = pick[first]
    w = analysis_window(times, p)
    u = np.stack([series[k] for k in pick], axis=1)[w]
    e = phase_energy(times[w], u, float(p["frequency"]), float(p.get("vibrationStart", 0)))
    e.insert(0, "x", stations[pick, 0])
    e.insert(1, "z", stations[pick, 2])
    a.phase = e
    a.values["max_phase_energy"] = float(e["E_phase"].max())


def cloud_snapshot(case: Path, time: str, separation: float):
    cl = readers.read_cloud(case, time)
    P = cl.particles
    s = snapshot_contacts(P[["x", "y", "z"]].to_numpy(), P["d"].to_numpy(), cl.records,
                          P["origProcId"].to_numpy(), P["origId"].to_numpy(), separation)
    return cl, s


def load_particles(case: Path, p: dict, a: CaseAnalysis, history: bool = True) -> None:
    times = readers.cloud_times(case)
    if not times:
        a.notes.append("no written particle data")
        return
    sep = separation_overlap_of(p)
    rows = []
    for t in (times if history else []):
        if t == times[-1]:
            continue
        _, s = cloud_snapshot(case, t, sep)
        rows.append((float(t), s["cn"].mean() if len(s["cn"]) else np.nan, len(s["cn"])))
    cl, s = cloud_snapshot(case, times[-1], sep)
    rows.append((cl.time, s["cn"].mean() if len(s["cn"]) else np.nan, len(s["cn"])))
    a.cn_time = pd.DataFrame(rows, columns=["time", "mean_cn", "particles"])
    a.time, a.criterion = cl.time, s["criterion"]
    P = cl.particles.copy()
    P["speed"] = np.sqrt(P["Ux"] ** 2 + P["Uy"] ** 2 + P["Uz"] ** 2)
    P["cn"], P["agglomerate"] = s["cn"], s["labels"]
    a.particles = P
    a.cn_dist = cn_distribution(s["cn"])
    a.size_dist = size_distribution(s["sizes"])
    a.values.update(mean_cn=float(P["cn"].mean()), p_cn0=float((P["cn"] == 0).mean()),
                    mean_speed=float(P["speed"].mean()), particles=len(P),
                    agglomerates=int(len(s["sizes"])), largest=int(s["sizes"].max()))


def load_gas(case: Path, p: dict, a: CaseAnalysis) -> None:
    if a.time is None:
        times = readers.times(case)
        if not times:
            return
        time = times[-1]
    else:
        time = next(t for t in readers.times(case) if np.isclose(float(t), a.time))
    cc = readers.cell_centres(case, time)
    n = len(cc)
    alpha = readers.read_cell_field(case, time, "alpha.gas", n)
    U = readers.read_cell_field(case, time, "U.gas", n)
    k = readers.read_cell_field(case, time, "k.gas", n)
    gas = pd.DataFrame({"x": cc[:, 0], "y": cc[:, 1], "z": cc[:, 2]})
    if U is not None:
        gas["Ux"], gas["Uy"], gas["Uz"] = U[:, 0], U[:, 1], U[:, 2]
    if alpha is not None:
        gas["solid"] = 1 - alpha
    if k is not None and p.get("simulationType") == "RAS":
        gas["k"] = k
    a.gas = gas


def load_profiles(p: dict, a: CaseAnalysis) -> None:
    Lx, Ly = float(p["Lx"]), float(p["Ly"])
    H = float(p["vibratingHeight"])
    edges = bin_edges(Lx, int(p["nx"]))
    prof = pd.DataFrame({"x": 0.5 * (edges[:-1] + edges[1:])})
    if a.particles is not None:
        P = a.particles[a.particles["z"] <= H]
        prof["speed"] = binned_mean(P["x"], P["speed"], edges)["mean"].to_numpy()
        prof["cn"] = binned_mean(P["x"], P["cn"], edges)["mean"].to_numpy()
        slab = (edges[1] - edges[0]) * Ly * H
        prof["solid_particles"] = particle_solid_fraction(P["x"], P["d"], edges, slab)["fraction"].to_numpy()
        a.values["max_speed_x"] = float(np.nanmax(prof["speed"])) if prof["speed"].notna().any() else np.nan
    if a.gas is not None:
        c = a.gas[["x", "y", "z"]].to_numpy()
        if "solid" in a.gas:
            prof["solid_gas"] = field_profile(c, a.gas["solid"], edges, H)["mean"].to_numpy()
        if "k" in a.gas:
            prof["k"] = field_profile(c, a.gas["k"], edges, H)["mean"].to_numpy()
            a.values["max_k_x"] = float(np.nanmax(prof["k"]))
    a.profiles = prof


def analyse(case: Path | str, history: bool = True) -> CaseAnalysis:
    case = Path(case)
    p = read_parameters(case)
    a = CaseAnalysis(case.name, p)
    start = case / ".fbald-start"
    if start.is_file():
        # a shared fluidization: the state this case resumed from (fbald.shared)
        a.notes.append(start.read_text().strip())
    load_monitors(case, p, a)
    load_phase_energy(case, p, a)
    load_particles(case, p, a, history)
    load_gas(case, p, a)
    load_profiles(p, a)
    return a
