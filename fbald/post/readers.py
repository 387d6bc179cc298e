# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Reading what a case wrote: lagrangian data, cell fields, monitor files.

Everything here reads files and returns numpy arrays or pandas tables; the
analysis modules never touch a file. Fields and plain lists (lagrangian
scalars and vectors, mesh points, owner, neighbour) are read by foamlib,
the function objects' tables by pandas. Three forms are read by this
module's own parser, on uncompressed ASCII (the template writes
``writeFormat ascii; writeCompression off``): the v1912 ``positions`` lines
``(x y z) celli``, the collision records (a list of label lists) and the
mesh faces; foamlib reads these mixed and nested lists item by item, far
too slowly for a bed of 10^4 particles.

Particle positions: v1912 writes both ``coordinates`` (barycentric, mesh
dependent) and ``positions`` in the pre-v1706 Cartesian form
``(x y z) celli`` while the InfoSwitch ``writeLagrangianPositions`` is 1,
its default in ``$WM_PROJECT_DIR/etc/controlDict``; the reader takes the
Cartesian ``positions`` file.
"""
from __future__ import annotations

import gzip
import io
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from foamlib import FoamFieldFile, FoamFile

from ..foam import processor_folders

CLOUD = "kinematicCloud"
_HEADER_END = re.compile(r"FoamFile\s*\{.*?\}", re.S)
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_UNIFORM_LIST = re.compile(rf"^\s*(\d+)\s*\{{\s*(\(?[^}}]*\)?)\s*\}}", re.S)
_COUNTED_LIST = re.compile(r"^\s*(\d+)\s*\(", re.S)
_INNER = re.compile(r"(\d+)\s*(?:\(([^()]*)\)|\{([^{}]*)\})")


class ReadError(RuntimeError):
    """A file is missing or not in the form this reader knows."""


def _body(path: Path) -> str:
    try:
        text = Path(path).read_text()
    except OSError as err:
        raise ReadError(f"{path}: {err.strerror}") from None
    text = _COMMENT.sub(" ", text)
    m = _HEADER_END.search(text)
    return text[m.end():] if m else text


def _numbers(text: str) -> np.ndarray:
    flat = text.replace("(", " ").replace(")", " ").split()
    return np.array(flat, dtype=float) if flat else np.zeros(0)


def parse_list(text: str, width: int) -> np.ndarray:
    """A counted OpenFOAM list ``N ( ... )`` or ``N{v}`` as an (N, width) array.

    Each item holds ``width`` numbers (1 for a scalar or label, 3 for a
    vector, 4 for a v1912 ``positions`` line ``(x y z) celli``).
    """
    m = _UNIFORM_LIST.match(text)
    if m:
        n = int(m.group(1))
        item = _numbers(m.group(2))
        return np.tile(item.reshape(1, -1), (n, 1)).reshape(n, -1)
    m = _COUNTED_LIST.match(text)
    if not m:
        raise ReadError(f"not a counted list: {text[:40]!r}")
    n = int(m.group(1))
    close = text.rfind(")")
    values = _numbers(text[m.end():close])
    if values.size != n * width:
        raise ReadError(f"list of {n} items of {width} numbers holds {values.size} numbers")
    return values.reshape(n, width)


def read_list(path: Path | str, width: int = 1) -> np.ndarray:
    """A file that is one counted list of numbers: (N,) for width 1, else
    (N, width). Width 4 is a v1912 ``positions`` file (x y z celli), read
    by parse_list; the others by foamlib."""
    path = Path(path)
    if width == 4:
        return parse_list(_body(path), 4)
    if not path.is_file():
        raise ReadError(f"{path}: no such file")
    try:
        data = FoamFile(path)[None]
    except OSError as err:
        raise ReadError(f"{path}: {err.strerror or err}") from None
    except Exception as err:  # foamlib's parse errors
        raise ReadError(f"{path}: {str(err).splitlines()[0]}") from None
    try:
        out = np.asarray(data, dtype=float)
    except (TypeError, ValueError):
        raise ReadError(f"{path}: not a list of numbers") from None
    if out.ndim == 0:
        out = out.reshape(1)
    if out.size == 0:
        return np.zeros(0) if width == 1 else np.zeros((0, width))
    if (width == 1 and out.ndim != 1) or (width > 1 and out.shape[1:] != (width,)):
        raise ReadError(f"{path}: items of shape {out.shape[1:]}, not {width} numbers")
    return out


def read_list_of_lists(path: Path | str) -> list[np.ndarray]:
    """A ``labelFieldField`` (per particle, a list of labels) as integer arrays."""
    body = _body(Path(path)).strip()
    m = _COUNTED_LIST.match(body)
    if not m:
        m = _UNIFORM_LIST.match(body)
        if m:
            item = _INNER.match(m.group(2).strip())
            inner = _inner_values(item) if item else np.zeros(0, dtype=np.int64)
            return [inner] * int(m.group(1))
        raise ReadError(f"{path}: not a list of lists")
    n = int(m.group(1))
    close = body.rfind(")")
    out = [_inner_values(i) for i in _INNER.finditer(body, m.end(), close)]
    if len(out) != n:
        raise ReadError(f"{path}: {n} lists announced, {len(out)} read")
    return out


def _inner_values(m: re.Match) -> np.ndarray:
    k = int(m.group(1))
    if m.group(2) is not None:
        vals = np.array(m.group(2).split(), dtype=np.int64)
    else:
        vals = np.full(k, int(m.group(3)), dtype=np.int64)
    if vals.size != k:
        raise ReadError(f"inner list of {k} holds {vals.size}")
    return vals


# --------------------------------------------------------------- times

def times(case: Path | str) -> list[str]:
    """The case's written time folders (names as written), in order; 0 excluded."""
    out = []
    for p in Path(case).iterdir():
        try:
            t = float(p.name)
        except ValueError:
            continue
        if p.is_dir() and t > 0:
            out.append(p.name)
    return sorted(out, key=float)


def cloud_times(case: Path | str, cloud: str = CLOUD) -> list[str]:
    """Written times that hold the cloud's particle data."""
    return [t for t in times(case) if (Path(case) / t / "lagrangian" / cloud / "positions").is_file()]


# --------------------------------------------------------------- lagrangian

@dataclass
class Cloud:
    """One written time of a cloud: a table of particles and their records.

    ``particles`` columns: x y z (m), d (m), Ux Uy Uz (m/s), origProcId,
    origId. ``records[i]``: (origProcId, origId) of the particles whose pair
    collision record particle i holds, an (k, 2) integer array.
    """
    time: float
    particles: pd.DataFrame
    records: list[np.ndarray] | None


def read_cloud(case: Path | str, time: str, cloud: str = CLOUD) -> Cloud:
    folder = Path(case) / str(time) / "lagrangian" / cloud
    pos = read_list(folder / "positions", 4)
    n = len(pos)
    d = read_list(folder / "d")
    U = read_list(folder / "U", 3)
    origId = read_list(folder / "origId").astype(np.int64)
    origProc = read_list(folder / "origProcId").astype(np.int64)
    for name, arr in (("d", d), ("U", U), ("origId", origId), ("origProcId", origProc)):
        if len(arr) != n:
            raise ReadError(f"{folder}/{name}: {len(arr)} values for {n} particles")
    particles = pd.DataFrame({"x": pos[:, 0], "y": pos[:, 1], "z": pos[:, 2], "d": d,
                              "Ux": U[:, 0], "Uy": U[:, 1], "Uz": U[:, 2],
                              "origProcId": origProc, "origId": origId})
    records = _records(folder, n)
    if records is None:
        # reconstructPar leaves the records out of the case folder; the
        # processor folders of a parallel run keep them
        by_particle = _processor_records(Path(case), str(time), cloud)
        keys = list(zip(origProc.tolist(), origId.tolist()))
        if by_particle is not None and all(k in by_particle for k in keys):
            records = [by_particle[k] for k in keys]
    return Cloud(float(time), particles, records)


_RECORD_IDS = "collisionRecordsPairOrigIdOfOther"
_RECORD_PROCS = "collisionRecordsPairOrigProcOfOther"


def _records(folder: Path, n: int) -> list[np.ndarray] | None:
    """Pair collision records of the n particles of a cloud folder, or None
    where the folder holds none."""
    ids, procs = folder / _RECORD_IDS, folder / _RECORD_PROCS
    if not (ids.is_file() and procs.is_file()):
        return None
    other_id, other_proc = read_list_of_lists(ids), read_list_of_lists(procs)
    if len(other_id) != n or len(other_proc) != n:
        raise ReadError(f"{folder}: collision records for {len(other_id)} of {n} particles")
    return [np.column_stack([p, i]) for p, i in zip(other_proc, other_id)]


def _processor_records(case: Path, time: str, cloud: str) -> dict | None:
    """The pair records of a decomposed run at one time, by (origProcId,
    origId) of the particle holding them, from its processor* folders; None
    when the case has no processor folders or one lacks the time. A rank
    that holds no particle writes no cloud folder."""
    folders = processor_folders(case)
    if not folders:
        return None
    out = {}
    for proc in folders:
        if not (proc / time).is_dir():
            return None
        folder = proc / time / "lagrangian" / cloud
        if not (folder / "origId").is_file():
            continue
        origId = read_list(folder / "origId").astype(np.int64)
        origProc = read_list(folder / "origProcId").astype(np.int64)
        records = _records(folder, len(origId))
        if records is None:
            return None
        out.update(zip(zip(origProc.tolist(), origId.tolist()), records))
    return out


# --------------------------------------------------------------- mesh and cell fields

def _faces(path: Path) -> list[np.ndarray]:
    body = _body(path).strip()
    m = _COUNTED_LIST.match(body)
    if not m:
        raise ReadError(f"{path}: not a face list")
    return [_inner_values(i) for i in _INNER.finditer(body, m.end(), body.rfind(")"))]


def cell_centres(case: Path | str, time: str | None = None) -> np.ndarray:
    """Cell centres (nCells, 3) from polyMesh: the mean of each cell's face centres.

    Exact for the parallelepiped cells of blockMesh or a graded gmsh box; the
    points of a moving mesh are taken from ``<time>/polyMesh`` when written.
    """
    case = Path(case)
    mesh = case / "constant" / "polyMesh"
    points_file = mesh / "points"
    if time is not None and (case / str(time) / "polyMesh" / "points").is_file():
        points_file = case / str(time) / "polyMesh" / "points"
    points = read_list(points_file, 3)
    faces = _faces(mesh / "faces")
    owner = read_list(mesh / "owner").astype(np.int64)
    neighbour = read_list(mesh / "neighbour").astype(np.int64)
    sizes = np.array([len(f) for f in faces])
    flat = np.concatenate(faces)
    face_of = np.repeat(np.arange(len(faces)), sizes)
    fc = np.zeros((len(faces), 3))
    np.add.at(fc, face_of, points[flat])
    fc /= sizes[:, None]
    ncells = int(max(owner.max(), neighbour.max() if len(neighbour) else -1)) + 1
    cells = np.concatenate([owner, neighbour])
    cf = np.concatenate([fc, fc[: len(neighbour)]])
    cc = np.zeros((ncells, 3))
    np.add.at(cc, cells, cf)
    cc /= np.bincount(cells, minlength=ncells)[:, None]
    return cc


def read_cell_field(case: Path | str, time: str, name: str, ncells: int) -> np.ndarray | None:
    """A volume field's internal values (ncells,) or (ncells, 3) (foamlib);
    None if not written."""
    path = Path(case) / str(time) / name
    if not path.is_file():
        return None
    try:
        field = FoamFieldFile(path)
        vector = "Vector" in str(field.class_)
        v = np.asarray(field.internal_field, dtype=float)
    except KeyError:
        raise ReadError(f"{path}: no internalField") from None
    except Exception as err:  # foamlib's parse errors
        raise ReadError(f"{path}: {str(err).splitlines()[0]}") from None
    if v.ndim == (1 if vector else 0):
        # uniform: one value for every cell
        return np.tile(v, (ncells, 1)) if vector else np.full(ncells, float(v))
    if len(v) != ncells:
        raise ReadError(f"{path}: {len(v)} values for {ncells} cells")
    return v


# --------------------------------------------------------------- monitors

def _latest_start(case: Path, name: str, file: str) -> list[Path]:
    """The monitor's file under each of its start times, in time order; a
    saved copy (fbald.results) holds it gzipped as file.gz."""
    folder = Path(case) / "postProcessing" / name
    if not folder.is_dir():
        return []
    found = []
    for p in folder.iterdir():
        for path in (p / file, p / f"{file}.gz"):
            if path.is_file():
                found.append(path)
                break
    return sorted(found, key=lambda p: float(p.parent.name))


def read_text(path: Path) -> str:
    """A text file, gunzipped if its name ends in .gz."""
    path = Path(path)
    if path.suffix == ".gz":
        return gzip.decompress(path.read_bytes()).decode()
    return path.read_text()


def dat_table(text: str) -> np.ndarray:
    """A function object's table from its text (pandas): ``#`` lines are
    comments, vectors ``(a b c)`` become three columns; a last line cut
    short (a run stopped while writing) is left out."""
    flat = text.replace("(", " ").replace(")", " ")
    frame = pd.read_csv(io.StringIO(flat), sep=r"\s+", comment="#", header=None,
                        on_bad_lines="skip", dtype=float)
    return frame.dropna().to_numpy(dtype=float)


def read_dat(case: Path | str, name: str, file: str) -> pd.DataFrame | None:
    """A function object's table over all its start times (restarts joined).

    Rows of a later start replace those of an earlier one from its first
    time on. Columns: time, c1, c2...
    """
    frames = []
    for path in _latest_start(Path(case), name, file):
        try:
            arr = dat_table(read_text(path))
        except pd.errors.EmptyDataError:
            continue
        if len(arr):
            frames.append(arr)
    if not frames:
        return None
    keep = []
    for k, arr in enumerate(frames):
        if k + 1 < len(frames):
            arr = arr[arr[:, 0] < frames[k + 1][0, 0]]
        keep.append(arr)
    width = min(a.shape[1] for a in keep)
    data = np.concatenate([a[:, :width] for a in keep])
    return pd.DataFrame(data, columns=["time"] + [f"c{i}" for i in range(1, width)])


def probe_locations(case: Path | str, name: str, file: str) -> np.ndarray | None:
    """The probe locations from a probes file's header, (nProbes, 3)."""
    paths = _latest_start(Path(case), name, file)
    if not paths:
        return None
    locs = re.findall(rf"^# Probe \d+ \(({_NUMBER}) ({_NUMBER}) ({_NUMBER})\)",
                      read_text(paths[-1]), re.M)
    return np.array(locs, dtype=float).reshape(-1, 3)
