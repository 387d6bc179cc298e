# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The packed start (fbald.packing.lattice_bed), against its geometry.

- no two spheres overlap and every sphere is inside the box, with and
  without vacancies;
- the jitter keeps every centre within 0.4 of the gap of its lattice site;
- with a fraction v of vacancies, two seeds fill different sites: for two
  random n-subsets of N = n / (1 - v) sites the expected count of sites
  held in one and not the other is n (1 - n / N) = n v;
- out-of-range vacancies are refused naming the entry.
"""
import numpy as np
import pytest
from scipy.spatial import cKDTree

from fbald.packing import lattice_bed

D = 40e-6
BOX = (1.5e-3, 0.4e-3, 10e-3)
GAP = 0.02


def sites(xyz, gap=GAP):
    """The lattice indices of the centres (the nearest site)."""
    pitch = D * (1 + gap)
    jitter = 0.4 * (pitch - D)
    margin = 0.5 * D + jitter + 0.5 * gap * D
    return np.rint((xyz - margin) / pitch).astype(int)


@pytest.mark.parametrize("vacancies", [0.0, 0.1])
def test_no_overlap_and_inside(vacancies):
    xyz = lattice_bed(4000, D, BOX, GAP, seed=3, vacancies=vacancies)
    assert xyz.shape == (4000, 3)
    dist, _ = cKDTree(xyz).query(xyz, k=2)
    assert dist[:, 1].min() > D
    assert (xyz - D / 2 > 0).all() and (xyz + D / 2 < np.array(BOX)).all()


def test_jitter_stays_within_the_gap():
    xyz = lattice_bed(4000, D, BOX, GAP, seed=3)
    pitch = D * (1 + GAP)
    margin = 0.5 * D + 0.4 * (pitch - D) + 0.5 * GAP * D
    off = xyz - (margin + sites(xyz) * pitch)
    assert np.abs(off).max() <= 0.4 * (pitch - D) * (1 + 1e-9)


def test_vacancies_give_seeds_different_structures():
    n, v = 4000, 0.1
    a = {tuple(s) for s in sites(lattice_bed(n, D, BOX, GAP, seed=1, vacancies=v))}
    b = {tuple(s) for s in sites(lattice_bed(n, D, BOX, GAP, seed=2, vacancies=v))}
    assert len(a) == len(b) == n
    expected = n * v
    assert abs(len(a - b) - expected) < 0.2 * expected
    # without vacancies the seeds fill the same sites
    a0 = {tuple(s) for s in sites(lattice_bed(n, D, BOX, GAP, seed=1))}
    b0 = {tuple(s) for s in sites(lattice_bed(n, D, BOX, GAP, seed=2))}
    assert a0 == b0


@pytest.mark.parametrize("vacancies", [-0.1, 0.5])
def test_bad_vacancies_are_refused(vacancies):
    with pytest.raises(ValueError, match="packingVacancies"):
        lattice_bed(100, D, BOX, GAP, vacancies=vacancies)
