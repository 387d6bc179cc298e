# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Initial particle positions: a loose lattice bed resting on the bottom.

The lattice spacing is a diameter plus a gap, so no two particles overlap at
the start; a small deterministic jitter (seeded) breaks the lattice's
symmetry without closing the gap. With vacancies, that fraction of the
lattice's sites is left empty at random (seeded): two seeds then start from
different structures of the same mean packing, so that their spread is the
spread of independent beds, not only of the jitter.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  fbald: initial particle positions (written by fbald.packing)
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       vectorField;
    location    "constant";
    object      kinematicCloudPositions;
}
"""


def lattice_bed(n: int, d: float, box: tuple[float, float, float],
                gap: float = 0.05, seed: int = 1, vacancies: float = 0.0) -> np.ndarray:
    """Return an (n, 3) array of centres of n spheres of diameter d.

    Layers of a square lattice of pitch d*(1+gap) fill the box's x-y section
    from the bottom up, a gap away from every wall; with ``vacancies`` > 0
    the lattice has n / (1 - vacancies) sites and n of them, drawn at
    random, hold a particle.
    """
    if n <= 0:
        raise ValueError(f"nParticles must be positive, got {n}")
    if not 0 < gap < 1:
        raise ValueError(f"packingGap must be in (0, 1), got {gap}")
    if not 0 <= vacancies < 0.5:
        raise ValueError(f"packingVacancies must be in [0, 0.5), got {vacancies}")
    sites = int(np.ceil(n / (1 - vacancies))) if vacancies > 0 else n
    lx, ly, lz = box
    pitch = d * (1 + gap)
    jitter = 0.4 * (pitch - d)
    margin = 0.5 * d + jitter + 0.5 * gap * d
    nx = int((lx - 2 * margin) // pitch) + 1
    ny = int((ly - 2 * margin) // pitch) + 1
    if nx < 1 or ny < 1:
        raise ValueError(f"a {d} m particle does not fit in the {lx} x {ly} m section")
    layers = -(-sites // (nx * ny))
    top = margin + (layers - 1) * pitch
    if top > lz - margin:
        raise ValueError(f"{n} particles need a {top:.3g} m tall lattice; the box is {lz} m")
    k, j, i = np.unravel_index(np.arange(sites), (layers, ny, nx))
    xyz = np.column_stack([margin + i * pitch, margin + j * pitch, margin + k * pitch])
    rng = np.random.default_rng(seed)
    if sites > n:
        # a separate stream, so that the jitter of the kept sites is the
        # same draw whatever the vacancies
        keep = np.sort(np.random.default_rng([seed, 1]).choice(sites, n, replace=False))
        xyz = xyz[keep]
    xyz += rng.uniform(-jitter, jitter, size=xyz.shape)
    return xyz


def write_positions(path: Path | str, xyz: np.ndarray) -> None:
    """Write centres as an OpenFOAM vectorField (manualInjection's positionsFile)."""
    lines = [HEADER, f"{len(xyz)}\n(\n"]
    lines += [f"({x:.9e} {y:.9e} {z:.9e})\n" for x, y, z in xyz]
    lines.append(")\n")
    Path(path).write_text("".join(lines))
