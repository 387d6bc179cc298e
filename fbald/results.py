# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Compact, committed results: ``results/<fidelity>/``.

``save`` keeps what the report needs of a finished library, no field
dumps: per case its parameters, the monitors' series as the report reads
them (postProcessing/{pressureDrop,bedHeight,cloudStatistics}, gzipped),
and its analysis (fbald.post.case: the numbers of every written cloud time,
the window, the distributions, the profiles, the gas of the lowest part of
the column and the phase-resolved energy; with the coating on, the
precursor's per-step totals, the per-pulse balance and the coverage
statistics per written time, not the coverage fields; as CSV and JSON); then the report
of those copies. ``load`` turns a saved case back into a CaseAnalysis, so
``fbald report`` shows the committed results from a fresh clone, and
``sources`` picks, case by case, a case's own results or the saved copy.
"""
from __future__ import annotations

import gzip
import json
import re
import shutil
from pathlib import Path

import pandas as pd

from . import inputs
from .foam import ROOT
from .parameters import PARAMETERS, read_parameters

RESULTS = ROOT / "results"
#: The monitors kept: (folder under postProcessing, file)
MONITORS = (("pressureDrop", "fieldValueDelta.dat"), ("bedHeight", "fieldExtents.dat"),
            ("cloudStatistics", "kinematicCloud.dat"))
ANALYSIS = "analysis.json"
#: The tables of a CaseAnalysis kept, and their files
TABLES = {"series": "series.csv", "cn_dist": "cn_dist.csv", "size_dist": "size_dist.csv",
          "profiles": "profiles.csv", "phase": "phase.csv", "gas": "gas.csv.gz",
          "coverage": "coverage.csv", "pulses": "pulses.csv", "precursor": "precursor.csv.gz"}
#: From the most faithful down: the saved fidelity a fresh clone's report shows
ORDER = ("paper", "study", "quick", "smoke")
_FIDELITY = re.compile(r"templates/library\.toml: case \S+, fidelity (\w+)\.")


class ResultsError(RuntimeError):
    """Saving refused: one line saying why."""


def is_saved(folder: Path | str) -> bool:
    return (Path(folder) / ANALYSIS).is_file()


def has_results(case: Path | str) -> bool:
    """Whether a case folder holds results of a run (monitors or written times)."""
    case = Path(case)
    return (case / "postProcessing").is_dir() or bool(inputs.written_times(case))


def fidelity_of(case: Path | str) -> str | None:
    """The fidelity fbald casegen wrote the case at (its caseParameters' header)."""
    path = Path(case) / PARAMETERS
    m = _FIDELITY.search(path.read_text()) if path.is_file() else None
    return m.group(1) if m else None


# ----------------------------------------------------------- save

def _window_dict(w) -> dict | None:
    if w is None:
        return None
    return {"span_start": w.span_start, "since": w.since, "start": w.start, "samples": w.samples}


def save_case(a, case: Path, dest: Path) -> Path:
    """Write one analysed case (``a``, of the case folder ``case``) into dest."""
    if dest.exists():
        shutil.rmtree(dest)
    (dest / PARAMETERS).parent.mkdir(parents=True)
    shutil.copy2(case / PARAMETERS, dest / PARAMETERS)
    if (case / "scene.txt").is_file():
        shutil.copy2(case / "scene.txt", dest / "scene.txt")
    for name, file in MONITORS:
        folder = case / "postProcessing" / name
        for start in (sorted(folder.iterdir()) if folder.is_dir() else []):
            src = start / file
            if src.is_file():
                out = dest / "postProcessing" / name / start.name / f"{file}.gz"
                out.parent.mkdir(parents=True, exist_ok=True)
                # mtime 0: the same run saves to the same bytes
                with open(out, "wb") as fh, gzip.GzipFile(fileobj=fh, mode="wb", mtime=0) as gz:
                    gz.write(src.read_bytes())
    gas = a.gas
    if gas is not None:
        # the figures show the lower part of the column only
        gas = gas[gas["z"] <= 2 * float(a.params["vibratingHeight"])]
    tables = {"series": a.series, "cn_dist": a.cn_dist, "size_dist": a.size_dist,
              "profiles": a.profiles, "phase": a.phase, "gas": gas, "coverage": a.coverage,
              "pulses": a.pulses, "precursor": a.precursor}
    for key, frame in tables.items():
        if frame is not None:
            # the precursor's totals are differenced for the breakthrough: all their digits
            frame.to_csv(dest / TABLES[key], index=False,
                         float_format="%.10g" if key == "precursor" else "%.7g",
                         **({"compression": {"method": "gzip", "mtime": 0}}
                            if TABLES[key].endswith(".gz") else {}))
    meta = {"name": a.name, "time": a.time, "criterion": a.criterion, "values": a.values,
            "errors": a.errors, "window": _window_dict(a.window),
            "fluidization": _window_dict(a.fluidization), "window_times": a.window_times,
            "notes": a.notes}
    (dest / ANALYSIS).write_text(json.dumps(meta, indent=1, sort_keys=True, default=float) + "\n")
    return dest


def save(cases: list[Path], fidelity: str | None = None, root: Path | str = RESULTS,
         progress=print) -> Path:
    """Analyse the cases that hold results, save them under root/<fidelity>/
    and write the report of the saved copies there; returns that folder."""
    from .post.case import analyse
    from .report import write_report

    ran = [Path(c) for c in cases if has_results(c)]
    if not ran:
        raise ResultsError("no case holds results (run them first: fbald run all)")
    found = sorted({fidelity_of(c) or "?" for c in ran})
    if len(found) > 1:
        raise ResultsError(f"the cases are of several fidelities ({', '.join(found)}): "
                           "save one library at a time")
    if fidelity is not None and found != [fidelity]:
        raise ResultsError(f"--fidelity {fidelity}: the cases were generated at {found[0]} "
                           "(fbald casegen --fidelity F writes them)")
    fidelity = found[0]
    if fidelity not in ORDER:
        raise ResultsError(f"the cases' fidelity is not known ({fidelity}): generate them "
                           "with fbald casegen")
    out = Path(root) / fidelity
    out.mkdir(parents=True, exist_ok=True)
    saved = []
    for c in ran:
        progress(f"fbald results: saving {c} -> {out / c.name}")
        saved.append(save_case(analyse(c), c, out / c.name))
    keep = {p.name for p in saved}
    for old in out.iterdir():
        if old.is_dir() and is_saved(old) and old.name not in keep:
            shutil.rmtree(old)
    write_report(saved, out, progress)
    return out


# ----------------------------------------------------------- load

def _window(d):
    from .post.window import Window

    if d is None:
        return None
    return Window(span_start=float(d["span_start"]), since=d["since"], start=d["start"],
                  samples=d["samples"])


def load(folder: Path | str):
    """A saved case as a CaseAnalysis (monitors re-read from its copies)."""
    from .post.case import CaseAnalysis, monitor_series, monitor_values

    folder = Path(folder)
    meta = json.loads((folder / ANALYSIS).read_text())
    p = read_parameters(folder)
    a = CaseAnalysis(meta["name"], p, time=meta["time"], criterion=meta["criterion"])
    a.values, a.errors = meta["values"], meta["errors"]
    a.window, a.fluidization = _window(meta["window"]), _window(meta["fluidization"])
    a.window_times, a.notes = meta["window_times"], meta["notes"]
    for key, file in TABLES.items():
        if (folder / file).is_file():
            setattr(a, key, pd.read_csv(folder / file))
    if a.series is not None:
        a.cn_time = a.series[["time", "mean_cn", "particles"]]
    monitor_series(folder, p, a)
    if a.window is not None:
        # the spectrum, from the saved pressure drop; the numbers stay the saved ones
        monitor_values(p, a)
        a.values, a.errors = meta["values"], meta["errors"]
    return a


# ----------------------------------------------------------- which to report

def sources(cases_dir: Path | str, root: Path | str = RESULTS,
            fidelity: str | None = None) -> list[Path]:
    """The folders ``fbald report`` shows by default: each case of cases/
    with its own results, else its saved copy in root/<fidelity>/ (else the
    case itself, if of that fidelity), then the saved cases that cases/
    lacks (more seeds). The fidelity: the one given; else that of the cases
    that ran; else the most faithful saved one."""
    cases = sorted(c.parent.parent for c in Path(cases_dir).glob("*/system/controlDict"))
    ran = [c for c in cases if has_results(c)]
    root = Path(root)
    if fidelity is None:
        if ran:
            fidelity = fidelity_of(ran[0])
        else:
            fidelity = next((f for f in ORDER if (root / f).is_dir()
                             and any(is_saved(p) for p in (root / f).iterdir())), None)
    folder = root / fidelity if fidelity else None
    saved = ({p.name: p for p in sorted(folder.iterdir()) if is_saved(p)}
             if folder is not None and folder.is_dir() else {})
    out = []
    for c in cases:
        if c in ran and fidelity_of(c) == fidelity:
            out.append(c)
            saved.pop(c.name, None)
        elif c.name in saved:
            out.append(saved.pop(c.name))
        elif fidelity_of(c) == fidelity:
            out.append(c)     # not run yet: the report says it has no data
    out += list(saved.values())
    return out or cases

