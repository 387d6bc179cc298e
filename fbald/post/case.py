# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""One case's analysis: its files read once, turned into tables.

``analyse(case)`` reads the monitors and every written cloud time, judges
where the case is steady (fbald.post.window: the pressure drop, the bed
height and the mean coordination number, from the wall's start for a
vibrating case) and takes its statistics over that window: monitor means
and the pressure spectrum over its samples, the cloud's numbers averaged
over its written times (distributions pooled), each with a batch-means
standard error. A window that is not steady falls back to the fixed rule:
the latest written time (the paper takes its statistics at the end, 0.7 s),
the monitors after the wall's first period. Profiles along x are taken over
the vibrating section's height (z <= vibratingHeight), where the packed bed
sits; the gas's are of the latest written time.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..parameters import read_parameters
from . import readers, stationarity
from .contacts import cn_distribution, separation_overlap_of, size_distribution, snapshot_contacts
from .profiles import bin_edges, binned_mean, field_profile, particle_solid_fraction
from .signals import amplitude_at, amplitude_spectrum, phase_energy
from .window import QUANTITIES, Window, mean_error, span_start, statistics_window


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
    series: pd.DataFrame | None = None          # per written cloud time: time, mean_cn, ...
    snapshots: list = field(default_factory=list)  # (time, cn, sizes, profile) per cloud time
    precursor: pd.DataFrame | None = None       # per step: time, fed, left, taken, held (kg)
    pulses: pd.DataFrame | None = None          # per pulse: fed, taken, utilization...
    coverage: pd.DataFrame | None = None        # per written time: coverage statistics
    window: Window | None = None                # the statistics window (fbald.post.window)
    fluidization: Window | None = None          # a still case's span before t0, judged
    window_times: list = field(default_factory=list)  # cloud times in the window
    values: dict = field(default_factory=dict)  # the report's numbers
    errors: dict = field(default_factory=dict)  # their batch-means standard errors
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


def bed_height_series(case: Path, p: dict) -> pd.DataFrame | None:
    """The bedHeight monitor's bed height (m) over time: the top of the
    highest cell above the threshold; None without the monitor."""
    ext = readers.read_dat(case, "bedHeight", "fieldExtents.dat")
    if ext is None or ext.shape[1] < 7:
        return None
    dz = float(p["vibratingHeight"]) / float(p["nzVibrating"])
    return pd.DataFrame({"time": ext["time"], "height": ext["c6"] + 0.5 * dz})


def monitor_series(case: Path, p: dict, a: CaseAnalysis) -> None:
    """The monitors' time series: pressure drop, bed height, cloud."""
    dp = readers.read_dat(case, "pressureDrop", "fieldValueDelta.dat")
    if dp is not None:
        a.pressure = pd.DataFrame({"time": dp["time"], "dp": dp["c1"]})
    bed = bed_height_series(case, p)
    if bed is not None:
        a.bed = bed
    cl = readers.read_dat(case, "cloudStatistics", "kinematicCloud.dat")
    if cl is not None:
        mass = cl["c2"].to_numpy()
        # particles leave only through the outlet; all are injected at t = 0
        a.cloud = pd.DataFrame({"time": cl["time"], "parcels": cl["c1"], "mass": mass,
                                "elutriated": mass.max() - mass})


def judge_window(p: dict, a: CaseAnalysis) -> None:
    """The statistics window (fbald.post.window) from the monitors and the
    mean CN of the written cloud times; for a still case that the
    vibrating cases start from, also whether its fluidization was steady
    before their start (a note)."""
    series = {}
    if a.pressure is not None:
        series["dp"] = (a.pressure["time"].to_numpy(), a.pressure["dp"].to_numpy())
    if a.bed is not None:
        series["bed"] = (a.bed["time"].to_numpy(), a.bed["height"].to_numpy())
    if a.series is not None:
        series["cn"] = (a.series["time"].to_numpy(), a.series["mean_cn"].to_numpy())
    a.window = statistics_window(series, span_start(p))
    for q, since in a.window.since.items():
        a.values[f"{q}_steady_since"] = since
    a.values["window_start"] = a.window.start
    t0 = float(p.get("vibrationStart", 0))
    if not vibrating(p) and t0 > 0 and series and a.time is not None and a.time > t0:
        before = statistics_window({q: (t[t < t0], y[t < t0]) for q, (t, y) in series.items()},
                                   -math.inf)
        a.fluidization = before
        a.notes.append(f"fluidization before t0 = {t0:g} s (the vibrating cases' start): "
                       + (f"steady from {before.start:.3g} s" if before.steady
                          else before.reason()))


def monitor_values(p: dict, a: CaseAnalysis) -> None:
    """Pressure-drop and bed-height statistics over the window (the fixed
    rule when it is not steady)."""
    w = a.window
    if a.pressure is not None:
        t, dp = a.pressure["time"].to_numpy(), a.pressure["dp"].to_numpy()
        inw = t >= w.start if w.steady else analysis_window(t, p)
        a.spectrum = amplitude_spectrum(t[inw], dp[inw])
        s = inw if w.steady else steady_window(t, p)
        if s.any():
            a.values["steady_dp"] = float(dp[s].mean())
            a.errors["steady_dp"] = mean_error(dp[s]) if s.sum() >= 10 else math.nan
        if vibrating(p):
            f = float(p["frequency"])
            a.values["dp_peak_f"], a.values["dp_amp_f"] = amplitude_at(a.spectrum, f)
            # the amplitude in each of 5 batches of the window
            idx = np.array_split(np.flatnonzero(inw), 5)
            amps = [amplitude_at(amplitude_spectrum(t[k], dp[k]), f)[1] for k in idx if len(k) >= 8]
            a.errors["dp_amp_f"] = mean_error(amps)
    if a.bed is not None:
        t, h = a.bed["time"].to_numpy(), a.bed["height"].to_numpy()
        inw = t >= w.start if w.steady else t >= t[len(t) // 2]
        a.values["bed_height"] = float(h[inw].mean())
        a.errors["bed_height"] = mean_error(h[inw])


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
    w = times >= a.window.start if a.window.steady else analysis_window(times, p)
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


#: The paper's bands of distance from the vibrating wall (section 3.3, Fig.
#: 8b,c): the solid fraction rises within 0.3 mm and falls 0.5-2 mm away
WALL_BANDS = {"solid_wall": (-np.inf, 0.3e-3, 0.3e-3), "solid_dip": (0.5e-3, 2e-3, 1.5e-3),
              "solid_far": (2e-3, np.inf, None)}


def cell_edges_z(p: dict) -> np.ndarray:
    """The mesh's cell faces along z (the vibrating section, then above)."""
    H, Lz = float(p["vibratingHeight"]), float(p["Lz"])
    return np.concatenate([np.linspace(0, H, int(p["nzVibrating"]) + 1),
                           np.linspace(H, Lz, int(p["nzAbove"]) + 1)[1:]])


def snapshot_stats(P: pd.DataFrame, sizes: np.ndarray, p: dict) -> tuple[dict, pd.DataFrame]:
    """One written cloud time's numbers and its profiles along x.

    P: particles with speed and cn; sizes: its agglomerate sizes. Profiles
    are over the vibrating section's height (z <= vibratingHeight), the
    solid fraction is the particles' volume per slab (or per band, or per
    cell of the undeformed mesh averaged over y).
    """
    Lx, Ly, H = float(p["Lx"]), float(p["Ly"]), float(p["vibratingHeight"])
    n = len(P)
    edges = bin_edges(Lx, int(p["nx"]))
    prof = pd.DataFrame({"x": 0.5 * (edges[:-1] + edges[1:])})
    low = P[P["z"] <= H]
    prof["speed"] = binned_mean(low["x"], low["speed"], edges)["mean"].to_numpy()
    prof["cn"] = binned_mean(low["x"], low["cn"], edges)["mean"].to_numpy()
    slab = (edges[1] - edges[0]) * Ly * H
    prof["solid_particles"] = particle_solid_fraction(low["x"], low["d"], edges, slab)["fraction"].to_numpy()
    cn = P["cn"].to_numpy()
    v = dict(mean_cn=float(cn.mean()) if n else np.nan,
             p_cn0=float((cn == 0).mean()) if n else np.nan,
             p_cn_ge4=float((cn >= 4).mean()) if n else np.nan,
             mean_speed=float(P["speed"].mean()) if n else np.nan,
             particles=n, agglomerates=int(len(sizes)),
             largest=int(sizes.max()) if len(sizes) else 0,
             mean_agglomerate=float(n / len(sizes)) if len(sizes) else np.nan,
             max_speed_x=float(np.nanmax(prof["speed"])) if prof["speed"].notna().any() else np.nan)
    vol = np.pi / 6 * low["d"].to_numpy() ** 3
    x = low["x"].to_numpy()
    for key, (lo, hi, width) in WALL_BANDS.items():
        lo_, hi_ = max(lo, 0.0), min(hi, Lx)
        w = width if width is not None else hi_ - lo_
        inside = (x >= lo) & (x < hi)
        v[key] = float(vol[inside].sum() / (w * Ly * H)) if w > 0 and hi_ > lo_ else np.nan
    # the largest solid fraction of a cell (y-averaged), as Fig. 8a shows it
    ze = cell_edges_z(p)
    vol_all = np.pi / 6 * P["d"].to_numpy() ** 3
    grid, _, _ = np.histogram2d(np.clip(P["x"], 0, Lx), np.clip(P["z"], 0, ze[-1]),
                                bins=[edges, ze], weights=vol_all)
    cell = (edges[1] - edges[0]) * Ly * np.diff(ze)[None, :]
    v["max_solid"] = float((grid / cell).max()) if n else np.nan
    return v, prof


def load_particles(case: Path, p: dict, a: CaseAnalysis, history: bool = True) -> None:
    """Every written cloud time's numbers (``a.series``: the mean CN's
    history among them), and the last one's particles."""
    times = readers.cloud_times(case)
    if not times:
        a.notes.append("no written particle data")
        return
    sep = separation_overlap_of(p)
    rows, a.snapshots = [], []
    for t in (times if history else times[-1:]):
        cl, s = cloud_snapshot(case, t, sep)
        P = cl.particles.copy()
        P["speed"] = np.sqrt(P["Ux"] ** 2 + P["Uy"] ** 2 + P["Uz"] ** 2)
        P["cn"], P["agglomerate"] = s["cn"], s["labels"]
        v, prof = snapshot_stats(P, s["sizes"], p)
        rows.append({"time": cl.time, **v})
        a.snapshots.append((cl.time, s["cn"], s["sizes"], prof))
    a.series = pd.DataFrame(rows)
    a.cn_time = a.series[["time", "mean_cn", "particles"]]
    a.time, a.criterion = cl.time, s["criterion"]
    a.particles = P


#: The snapshot numbers the report shows (means over the window)
SNAPSHOT_VALUES = ("mean_cn", "p_cn0", "p_cn_ge4", "mean_speed", "agglomerates", "largest",
                   "mean_agglomerate", "max_speed_x", *WALL_BANDS, "max_solid")


def snapshot_values(p: dict, a: CaseAnalysis) -> None:
    """The cloud's numbers over the window's written times (the last one
    when the window is not steady): means with their batch-means standard
    errors; the CN and agglomerate-size distributions pooled over them; the
    profiles averaged."""
    if a.series is None:
        return
    t = a.series["time"].to_numpy()
    pick = t >= a.window.start - 1e-12 if a.window.steady else t == t[-1]
    a.window_times = t[pick].tolist()
    for key in SNAPSHOT_VALUES:
        col = a.series[key].to_numpy(dtype=float)[pick]
        a.values[key] = float(np.nanmean(col)) if np.isfinite(col).any() else np.nan
        a.errors[key] = mean_error(col)
    for key in ("agglomerates", "largest", "particles"):
        a.values[key] = int(round(float(a.series[key].to_numpy()[pick].mean())))
    chosen = [s for s, keep in zip(a.snapshots, pick) if keep]
    a.cn_dist = cn_distribution(np.concatenate([c for _, c, _, _ in chosen]))
    a.size_dist = size_distribution(np.concatenate([z for _, _, z, _ in chosen]))
    profs = [pr for _, _, _, pr in chosen]
    prof = profs[0].copy()
    for col in ("speed", "cn", "solid_particles"):
        prof[col] = np.nanmean(np.stack([pr[col].to_numpy() for pr in profs]), axis=0) \
            if len(profs) > 1 else profs[0][col]
    a.profiles = prof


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
    """The gas's profiles along x (the last written time) beside the
    particles' (the window's)."""
    Lx, H = float(p["Lx"]), float(p["vibratingHeight"])
    edges = bin_edges(Lx, int(p["nx"]))
    prof = a.profiles if a.profiles is not None else pd.DataFrame({"x": 0.5 * (edges[:-1] + edges[1:])})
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
    monitor_series(case, p, a)
    load_particles(case, p, a, history)
    judge_window(p, a)
    monitor_values(p, a)
    snapshot_values(p, a)
    if not a.window.steady:
        a.notes.append(f"statistics window {a.window.reason()}: the fixed rule (the "
                       "latest written time; monitors after the wall's first period)")
    load_phase_energy(case, p, a)
    load_gas(case, p, a)
    load_profiles(p, a)
    if p.get("coating", "none") != "none":
        from .coating import analyse_case
        if not analyse_case(case, a):
            a.notes.append("coating on, but the solver log holds no chemisorption")
    return a
