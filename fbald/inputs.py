# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""A case's inputs, recorded when its run starts, so that a later ``fbald
run`` can tell whether the results in the case are those of its inputs.

The record (``.fbald-inputs`` in the case) holds the parameters of
``system/caseParameters`` and the sha256 of every other input: the files
under ``system/``, ``constant/`` and ``0/`` and the project's monitors
(``$FBALD_ROOT/postProcessing/``), less what running writes there (the
mesh, the particle positions, the decomposition). Results written with
other inputs are stale; the one change that leaves them valid is a later
``endTime`` (the run resumes to it): every other change affects the
results already written, or (a monitor) the series that would continue
them.
"""
from __future__ import annotations

import hashlib
import json
import shutil
from dataclasses import dataclass, field
from pathlib import Path

from .foam import ROOT, processor_folders
from .parameters import PARAMETERS, read_parameters

RECORD = ".fbald-inputs"
FOLDERS = ("system", "constant", "0")
#: what running writes among the inputs (fbald run, blockMesh, fbald packing)
WRITTEN = ("constant/polyMesh/", "constant/kinematicCloudPositions", "system/decomposeParDict",
           "constant/cellDecomposition")
MONITORS = ROOT / "postProcessing"
#: endTime may change (later than the results): the run resumes to it
RESUMABLE = ("endTime",)


@dataclass
class Inputs:
    """What a case's results depend on: parameter values and file hashes."""
    parameters: dict = field(default_factory=dict)
    files: dict = field(default_factory=dict)

    def to_json(self) -> str:
        return json.dumps({"parameters": self.parameters, "files": self.files},
                          indent=1, sort_keys=True) + "\n"

    @classmethod
    def from_json(cls, text: str) -> "Inputs":
        data = json.loads(text)
        return cls(dict(data["parameters"]), dict(data["files"]))


def _plain(value):
    return value if isinstance(value, (bool, int, float, str)) else str(value)


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _skipped(rel: str) -> bool:
    name = rel.rsplit("/", 1)[-1]
    return (rel == PARAMETERS.as_posix() or name.startswith(".") or name.endswith("~")
            or any(rel == w or (w.endswith("/") and rel.startswith(w)) for w in WRITTEN))


def current(case: Path | str, monitors: Path | str | None = None) -> Inputs:
    """The inputs the case has now (monitors: the folder of the monitor files)."""
    case = Path(case)
    monitors = MONITORS if monitors is None else monitors
    files = {}
    for folder in FOLDERS:
        for path in sorted((case / folder).rglob("*")):
            rel = path.relative_to(case).as_posix()
            if path.is_file() and not _skipped(rel):
                files[rel] = _digest(path)
    for path in sorted(Path(monitors).glob("*")):
        if path.is_file() and path.suffix != ".md":
            files[f"$FBALD_ROOT/postProcessing/{path.name}"] = _digest(path)
    params = {k: _plain(v) for k, v in read_parameters(case).items()}
    return Inputs(params, files)


def changes(old: Inputs, new: Inputs) -> list[str]:
    """What differs from old to new, one short phrase each ([] if the same)."""
    out = []
    for key in sorted(old.parameters.keys() | new.parameters.keys()):
        a, b = old.parameters.get(key), new.parameters.get(key)
        if a != b:
            out.append(f"{key} {a} -> {b}" if a is not None and b is not None
                       else f"{key} {'added' if a is None else 'removed'}")
    out += [f"edited {rel}" for rel in old.files if rel in new.files
            and old.files[rel] != new.files[rel]]
    out += [f"removed {rel}" for rel in old.files if rel not in new.files]
    out += [f"new {rel}" for rel in new.files if rel not in old.files]
    return out


def stale(old: Inputs, new: Inputs, latest: float) -> list[str]:
    """The changes that make results written up to ``latest`` (s) stale.

    A later endTime is not one (the run resumes to it); an endTime before
    the latest written time is (results past the end)."""
    out = []
    for change in changes(old, new):
        key = change.split(" ", 1)[0]
        if key in RESUMABLE and key in old.parameters and key in new.parameters:
            end = new.parameters[key]
            if isinstance(end, (int, float)) and end >= latest * (1 - 1e-9):
                continue
            change += f" (before the latest written time {latest:g} s)"
        out.append(change)
    return out


def written_times(case: Path | str) -> list[float]:
    """The times the case wrote after its first (serial or decomposed)."""
    case = Path(case)
    out = set()
    for folder in [case, *processor_folders(case)]:
        out.update(float(t.name) for t in time_folders(folder)[1:])
    return sorted(out)


def time_folders(folder: Path) -> list[Path]:
    """The time folders of a case or processor folder, earliest first."""
    out = []
    for p in folder.iterdir():
        try:
            float(p.name)
        except ValueError:
            continue
        if p.is_dir():
            out.append(p)
    return sorted(out, key=lambda p: float(p.name))


def recorded(case: Path | str) -> Inputs | None:
    path = Path(case) / RECORD
    if not path.is_file():
        return None
    try:
        return Inputs.from_json(path.read_text())
    except (ValueError, KeyError, TypeError):
        return None


def record(case: Path | str, inputs: Inputs) -> None:
    path = Path(case) / RECORD
    tmp = path.with_name(RECORD + ".tmp")
    tmp.write_text(inputs.to_json())
    tmp.replace(path)


def clean_results(case: Path | str) -> list[Path]:
    """Remove what running the case wrote; return what was removed.

    The written times after the first, the processor folders, the monitors'
    output and the logs go; so do the mesh and the particle positions where
    the case's own steps made them (log.blockMesh, log.packing): a mesh or a
    packing made another way (fbald mesh, a user's file) stays.
    """
    case = Path(case)
    gone = time_folders(case)[1:] + processor_folders(case)
    gone += [case / "postProcessing", case / RECORD]
    made = {"log.blockMesh": case / "constant" / "polyMesh",
            "log.packing": case / "constant" / "kinematicCloudPositions"}
    gone += [path for log, path in made.items() if (case / log).is_file()]
    gone += sorted(case.glob("log.*"))
    removed = []
    for path in gone:
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        elif path.exists() or path.is_symlink():
            path.unlink()
        else:
            continue
        removed.append(path)
    return removed
