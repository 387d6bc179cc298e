# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Speed against error: the table of a sweep, its errors and Pareto front.

A row is one run: ``knob`` (the sweep), ``label``, ``value``, ``reference``
(1 on the finest point of its knob), the solver's ``wall_s`` and ``cpu_s``
and seven measured numbers:

- ``steady_dp``: the pressure drop over the second half of the fluidization
  span, Pa;
- ``bed_height``: twice the median particle height at the end, m;
- ``mean_cn``, ``p_cn0``: coordination from the collision records;
- ``mean_agglomerate``: particles per agglomerate (number mean).

Errors are relative (|q - q_ref| / |q_ref|) except for P(CN = 0), whose
error is the absolute difference; ``error`` is the largest of the five.
The functions here take and return rows (dicts); ``read_csv`` and
``write_csv`` are the file edges.
"""
from __future__ import annotations

import csv
import math
from pathlib import Path

METRICS = ("steady_dp", "bed_height", "mean_cn", "p_cn0", "mean_agglomerate",
           "dp_amp", "ux_wall_amp")
ABSOLUTE = {"p_cn0"}
#: The knob whose spread (a second packing seed) is the noise floor
NOISE = "noise"
#: What OpenFOAM v1912 does not offer, said next to the table
NOT_AVAILABLE = {
    "coupling interval": "OpenFOAM v1912 reads calcFrequency only for steady-state tracking: a "
                         "transient run evolves the cloud every fluid step, so the coupling "
                         "interval is the fluid step (sweep stepsPerPeriod); coupled on/off "
                         "is run instead",
}
COLUMNS = ["bed", "knob", "label", "value", "reference", "wall_s", "cpu_s", "dem_ratio",
           "subcycles", "particles",
           *METRICS, *(f"err_{m}" for m in METRICS), "error", "note"]
#: The numeric columns (read back as floats)
NUMERIC = COLUMNS[5:-1]


def errors(row: dict, ref: dict) -> dict:
    """The errors of a row against its reference row."""
    out = {}
    for m in METRICS:
        q, r = float(row.get(m, math.nan)), float(ref.get(m, math.nan))
        out[f"err_{m}"] = abs(q - r) if m in ABSOLUTE or r == 0 else abs(q - r) / abs(r)
    finite = [v for v in out.values() if math.isfinite(v)]
    out["error"] = max(finite) if finite else math.nan
    return out


def with_errors(rows: list[dict]) -> list[dict]:
    """Each row with its errors against the reference row of its knob (NaN
    where the knob has no reference)."""
    refs = {r["knob"]: r for r in rows if int(r["reference"])}
    blank = {f"err_{m}": math.nan for m in METRICS} | {"error": math.nan}
    return [{**r, **(errors(r, refs[r["knob"]]) if r["knob"] in refs else blank)} for r in rows]


def pareto_front(rows: list[dict], time_key: str = "cpu_s") -> list[dict]:
    """Rows no other row beats in both time and error (cheapest first)."""
    out, best = [], math.inf
    rows = [r for r in rows if math.isfinite(r["error"]) and math.isfinite(r[time_key])]
    for r in sorted(rows, key=lambda r: (r[time_key], r["error"])):
        if r["error"] < best:
            out.append(r)
            best = r["error"]
    return out


def write_csv(path: Path | str, rows: list[dict]) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            cells = {k: r.get(k, math.nan) for k in COLUMNS}
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in cells.items()})


def read_csv(path: Path | str) -> list[dict]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in NUMERIC:
            r[k] = float(r.get(k) or "nan")
        r["reference"] = int(r["reference"])
    return rows
