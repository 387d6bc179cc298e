# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Live view of a case's monitors: the latest values its function objects
and its solver log wrote, as a text table refreshed while the case runs,
with since when the pressure drop and the bed height are steady
(fbald.post.stationarity; the mean CN's is the report's, from the written
cloud times).

Sources (each under postProcessing/<name>/<start time>/, the latest start):
pressureDrop (Pa), bedHeight (top of the cells with solid fraction > 0.1),
nearWallProbes (gas velocity and pressure off the vibrating wall),
cloudStatistics (count, mass); from the solver log: the simulated time, the
cloud's kinetic energy and the particles that left through the outlet.
"""
from __future__ import annotations

import re
import sys
import time
from pathlib import Path

from pandas.errors import EmptyDataError

from .parameters import read_parameters
from .post import readers, stationarity
from .post.readers import dat_table
from .run import SOLVER, solver_time

_KE = re.compile(rb"^\s+Linear kinetic energy\s+= (\S+)", re.M)
_ESC = re.compile(rb"^\s+Parcel fate: patch outlet \(number, mass\)\n\s+- escape\s+= (\d+)", re.M)


def latest_file(case: Path, name: str, file: str) -> Path | None:
    folder = case / "postProcessing" / name
    if not folder.is_dir():
        return None
    starts = sorted((p for p in folder.iterdir() if (p / file).is_file()),
                    key=lambda p: float(p.name))
    return starts[-1] / file if starts else None


def last_row(path: Path | None) -> list[float] | None:
    """The numbers of a data file's last whole row (fbald.post.readers.dat_table
    on the file's tail; a row still being written is left out)."""
    if path is None:
        return None
    with open(path, "rb") as f:
        f.seek(0, 2)
        start = max(0, f.tell() - 20_000)
        f.seek(start)
        text = f.read().decode(errors="replace")
    if start > 0:
        text = text.split("\n", 1)[-1]   # the first line may start mid-row
    try:
        rows = dat_table(text)
    except EmptyDataError:
        return None
    return rows[-1].tolist() if len(rows) else None


def log_tail(log: Path, size: int = 400_000) -> bytes:
    if not log.exists():
        return b""
    with open(log, "rb") as f:
        f.seek(0, 2)
        f.seek(max(0, f.tell() - size))
        return f.read()


def snapshot(case: Path) -> dict:
    """The latest monitor values of a case (None where not written yet)."""
    case = Path(case)
    p = read_parameters(case)
    rho = p["pGas"] / (p["RGas"] * p["TGas"])
    out = {"time": solver_time(case / f"log.{SOLVER}"), "endTime": p["endTime"]}
    # the whole pressure-drop history: its last row, and since when it is
    # steady (None: not yet, or too few samples to tell)
    dp = readers.read_dat(case, "pressureDrop", "fieldValueDelta.dat")
    out["dp"] = float(dp["c1"].iloc[-1]) if dp is not None else None
    out["dpSteadySince"] = (stationarity.steady_since(dp["time"].to_numpy(), dp["c1"].to_numpy())
                            if dp is not None else None)
    ext = readers.read_dat(case, "bedHeight", "fieldExtents.dat")
    dz = p["vibratingHeight"] / p["nzVibrating"]
    # time, min (x y z), max (x y z) of the cell centres above the threshold
    if ext is not None and ext.shape[1] >= 7:
        out["bedHeight"] = float(ext["c6"].iloc[-1]) + 0.5 * dz
        out["bedSteadySince"] = stationarity.steady_since(ext["time"].to_numpy(),
                                                          ext["c6"].to_numpy())
    else:
        out["bedHeight"] = out["bedSteadySince"] = None
    row = last_row(latest_file(case, "cloudStatistics", "kinematicCloud.dat"))
    out["parcels"], out["mass"] = (int(row[1]), row[2]) if row else (None, None)
    row = last_row(latest_file(case, "nearWallProbes", "U.gas"))
    out["probeU"] = [tuple(row[1 + 3 * i:4 + 3 * i]) for i in range((len(row) - 1) // 3)] if row else None
    row = last_row(latest_file(case, "nearWallProbes", "p"))
    out["probeP"] = [v * rho for v in row[1:]] if row else None
    tail = log_tail(case / f"log.{SOLVER}")
    ke = _KE.findall(tail)
    out["kinetic"] = float(ke[-1]) if ke else None
    esc = _ESC.findall(tail)
    out["escaped"] = int(esc[-1]) if esc else None
    return out


def fmt(v, spec=".4g"):
    return "-" if v is None else format(v, spec)


def table(case: Path, s: dict) -> str:
    t, t1 = s["time"], s["endTime"]
    frac = 0 if t is None else min(1.0, t / t1)
    lines = [f"{case}  t = {fmt(t)} / {t1:g} s  [{'#' * int(30 * frac):<30}] {100 * frac:5.1f} %",
             f"  pressure drop        {fmt(s['dp'])} Pa   "
             + ("steady since t = " + fmt(s["dpSteadySince"]) + " s"
                if s.get("dpSteadySince") is not None else "not steady yet"),
             f"  bed height           {fmt(None if s['bedHeight'] is None else 1e3 * s['bedHeight'])} mm   "
             + ("steady since t = " + fmt(s["bedSteadySince"]) + " s"
                if s.get("bedSteadySince") is not None else "not steady yet"),
             f"  particles            {fmt(s['parcels'], 'd') if s['parcels'] is not None else '-'}"
             f"   mass {fmt(s['mass'])} kg   kinetic energy {fmt(s['kinetic'])} J",
             f"  left via the outlet  {fmt(s['escaped'], 'd') if s['escaped'] is not None else '-'}"]
    if s["probeU"]:
        names = ["wall z=H/4", "wall z=H/2", "wall z=3H/4", "axis z=H/2"]
        for name, u, pr in zip(names, s["probeU"], s["probeP"] or [None] * 4):
            lines.append(f"  probe {name:<12} U = ({' '.join(fmt(c, '+.3e') for c in u)}) m/s"
                         f"   p = {fmt(pr, '.6g')} Pa")
    return "\n".join(lines)


def watch(case: Path, interval: float = 5.0, once: bool = False) -> int:
    if not (case / "system" / "controlDict").is_file():
        print(f"fbald monitor: {case}: not a case", file=sys.stderr)
        return 2
    try:
        while True:
            s = snapshot(case)
            text = table(case, s)
            if once:
                print(text)
                return 0
            print("\033[2J\033[H" + text, flush=True)
            if s["time"] is not None and s["time"] >= s["endTime"] * (1 - 1e-9):
                return 0
            time.sleep(interval)
    except KeyboardInterrupt:
        return 0
