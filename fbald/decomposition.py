# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""How a case is split over MPI ranks: system/decomposeParDict.

The particles lie in a bed at the bottom of a tall column, and they cost far
more than the gas. A split along z leaves the whole bed on the lowest ranks,
so the ranks are laid out across x and y first and along z only when x and y
have too few cells; among those layouts the one with the fewest processor
faces (the halo the ranks exchange every step) is taken.

Where the case has its particles already (the packing, or the state it
starts from), the ranks' slabs are cut between whole cell layers so that
each holds the same work, a particle counting 1 and a cell GAS_CELL_WEIGHT
(OpenFOAM's manual method, constant/cellDecomposition); the simple method's
equal cell counts leave the bed's particles unbalanced and cut a cell layer
in two across the bed. Without particles: the simple method.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from .parameters import edit_text, read_parameters

DICT = Path("system") / "decomposeParDict"
CELL_DECOMPOSITION = Path("constant") / "cellDecomposition"
_N = re.compile(r"^(\s*n\s+)\([^)]*\);", re.M)
_COEFFS = re.compile(r"^coeffs\s*\{[^}]*\}", re.M)
#: The work of a gas cell in particles: the paper mesh's static fluid step
#: with 20,000 packed particles spends about 19 ms on its 3000 cells' gas and
#: 30 ms on the cloud (tests/benchmarks/results/parallel_parts.md)
GAS_CELL_WEIGHT = 4.0


class DecompositionError(ValueError):
    """No layout of the ranks fits the mesh; the message says why."""


def cells(p: dict) -> tuple[int, int, int]:
    """The case's blockMesh cell counts (nx, ny, nz)."""
    missing = [k for k in ("nx", "ny", "nzVibrating", "nzAbove") if k not in p]
    if missing:
        raise DecompositionError(f"system/caseParameters has no {', '.join(missing)}: "
                                 f"the ranks are laid out from the cell counts of the template's "
                                 f"parameters")
    return int(p["nx"]), int(p["ny"]), int(p["nzVibrating"]) + int(p["nzAbove"])


def layout(nprocs: int, nx: int, ny: int, nz: int) -> tuple[int, int, int]:
    """Ranks along (x, y, z) for OpenFOAM's simple method: z splits last,
    then fewest processor faces; every rank keeps at least one cell per axis."""
    if nprocs < 1:
        raise DecompositionError(f"-np {nprocs}: the number of ranks must be at least 1")
    best = None
    for a in range(1, min(nprocs, nx) + 1):
        if nprocs % a:
            continue
        for b in range(1, min(nprocs // a, ny) + 1):
            if (nprocs // a) % b:
                continue
            c = nprocs // (a * b)
            if c > nz:
                continue
            faces = (a - 1) * ny * nz + (b - 1) * nx * nz + (c - 1) * nx * ny
            key = (c, faces)
            if best is None or key < best[0]:
                best = (key, (a, b, c))
    if best is None:
        raise DecompositionError(f"-np {nprocs}: the mesh has {nx} x {ny} x {nz} cells; "
                                 f"allowed: a rank count that splits into at most "
                                 f"{nx} x {ny} x {nz} ({nx * ny * nz} ranks)")
    return best[1]


def balanced_cuts(weights: np.ndarray, parts: int) -> list[int]:
    """Where to cut a row of layers with these weights into ``parts`` slabs
    of about equal weight: the first layer of each slab after the first,
    every slab at least one layer; each cut the layer boundary nearest its
    share of the total."""
    w = np.asarray(weights, dtype=float)
    if parts < 1 or parts > len(w):
        raise DecompositionError(f"{parts} slabs of {len(w)} cell layers: allowed 1 to {len(w)}")
    cum = np.concatenate([[0.0], np.cumsum(w)])
    cuts = []
    for q in range(1, parts):
        lo = (cuts[-1] if cuts else 0) + 1          # after the previous cut
        hi = len(w) - (parts - q)                   # room for the slabs left
        target = cum[-1] * q / parts
        best = min(range(lo, hi + 1), key=lambda c: (abs(cum[c] - target), c))
        cuts.append(best)
    return cuts


def particle_positions(case: Path) -> np.ndarray | None:
    """The particles the run starts from: the latest written cloud, else the
    packing (constant/kinematicCloudPositions); None if neither."""
    from .post import readers
    times = readers.cloud_times(case)
    if times:
        path = case / times[-1] / "lagrangian" / readers.CLOUD / "positions"
        return readers.read_list(path, 4)[:, :3]
    packing = case / "constant" / "kinematicCloudPositions"
    if packing.is_file():
        return readers.read_list(packing, 3)
    return None


def work_balanced(case: Path, n: tuple[int, int, int]) -> np.ndarray | None:
    """Each cell's rank: slabs along x, y and z (n of them) cut between whole
    cell layers to balance the particles plus the cells' gas weight; None
    without particles or on a mesh whose cells are not in layers."""
    from .post import readers
    xyz = particle_positions(case)
    if xyz is None or len(xyz) == 0:
        return None
    cc = readers.cell_centres(case)
    part = np.zeros((len(cc), 3), dtype=int)
    for d in range(3):
        if n[d] == 1:
            continue
        layers = np.unique(np.round(cc[:, d], 12))
        if len(layers) < n[d]:
            return None
        edges = 0.5 * (layers[1:] + layers[:-1])
        cell_layer = np.searchsorted(edges, cc[:, d])
        weights = (np.bincount(np.searchsorted(edges, xyz[:, d]), minlength=len(layers))
                   + GAS_CELL_WEIGHT * np.bincount(cell_layer, minlength=len(layers)))
        part[:, d] = np.searchsorted(np.array(balanced_cuts(weights, n[d])), cell_layer,
                                     side="right")
    return part[:, 0] + n[0] * (part[:, 1] + n[1] * part[:, 2])


def write_decomposition(case: Path | str, nprocs: int) -> tuple[int, int, int]:
    """Write the case's decomposition for nprocs ranks (system/decomposeParDict,
    and constant/cellDecomposition when the slabs are balanced on the
    particles); return the layout n."""
    case = Path(case)
    n = layout(nprocs, *cells(read_parameters(case)))
    path = case / DICT
    text = path.read_text()
    if len(_N.findall(text)) != 1:
        raise DecompositionError(f"{path}: expected one 'n (..);' entry for the simple method")
    text = _N.sub(lambda m: f"{m.group(1)}({n[0]} {n[1]} {n[2]});", text)
    ranks = work_balanced(case, n) if nprocs > 1 else None
    (case / CELL_DECOMPOSITION).unlink(missing_ok=True)
    if ranks is None:
        text = edit_text(text, {"numberOfSubdomains": nprocs, "method": "simple"},
                         "decomposeParDict")
    else:
        text = edit_text(text, {"numberOfSubdomains": nprocs, "method": "manual"},
                         "decomposeParDict")
        if "dataFile" not in text:
            text = _COEFFS.sub(lambda m: m.group(0)[:-1] + '    dataFile    "cellDecomposition";\n}',
                               text, count=1)
        (case / CELL_DECOMPOSITION).write_text(
            "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
            "    class       labelList;\n    object      cellDecomposition;\n}\n\n"
            f"// the rank of each cell: fbald.decomposition.work_balanced\n{len(ranks)}\n(\n"
            + "\n".join(map(str, ranks)) + "\n)\n")
    path.write_text(text)
    return n
