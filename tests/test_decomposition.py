# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""fbald.decomposition: the rank layout fbald run and the Slurm job use,
against layouts worked out by hand for the paper's 15 x 2 x 100 mesh."""
import pytest

from fbald.decomposition import DecompositionError, layout

MESH = (15, 2, 100)


@pytest.mark.parametrize("ranks, expected", [
    (1, (1, 1, 1)),
    (2, (2, 1, 1)),      # across x: 200 processor faces; across y 1500, along z 30 but z
    (4, (4, 1, 1)),      # 600 faces against 1700 for (2 2 1)
    (16, (8, 2, 1)),     # x holds at most 15: 8 x 2, no z split
    (30, (15, 2, 1)),    # one cell column per rank
    (64, (8, 2, 4)),     # 64 = 2^6 and x*y <= 30 leaves at least 4 along z
    (31, (1, 1, 31)),    # a prime above 15 only fits along z
])
def test_layout(ranks, expected):
    assert layout(ranks, *MESH) == expected


@pytest.mark.parametrize("ranks", [0, -2, 3001, 37 * 2 * 101])
def test_layout_refused(ranks):
    with pytest.raises(DecompositionError, match=f"-np {ranks}: "):
        layout(ranks, *MESH)


# ------------------------------------------------ slabs balanced on the work
import itertools  # noqa: E402

import numpy as np  # noqa: E402

from fbald.decomposition import balanced_cuts  # noqa: E402


def brute_force_cuts(weights, parts):
    """The cuts (as balanced_cuts returns them) of the least heaviest slab,
    by trying every placement."""
    best = None
    for cuts in itertools.combinations(range(1, len(weights)), parts - 1):
        bounds = [0, *cuts, len(weights)]
        heaviest = max(sum(weights[a:b]) for a, b in zip(bounds[:-1], bounds[1:]))
        if best is None or heaviest < best[0] - 1e-12:
            best = (heaviest, list(cuts))
    return best


@pytest.mark.parametrize("seed, layers, parts", [(1, 15, 2), (2, 15, 3), (3, 8, 4), (4, 12, 2)])
def test_balanced_cuts_near_the_best_split(seed, layers, parts):
    """The cuts at each slab's share of the total: the heaviest slab is within
    one layer's weight of the best placement found by trying them all, and
    every slab keeps at least one layer."""
    rng = np.random.default_rng(seed)
    w = rng.uniform(0.5, 3.0, layers)
    cuts = balanced_cuts(w, parts)
    bounds = [0, *cuts, layers]
    slabs = [w[a:b].sum() for a, b in zip(bounds[:-1], bounds[1:])]
    assert all(b > a for a, b in zip(bounds[:-1], bounds[1:]))
    best, _ = brute_force_cuts(list(w), parts)
    assert max(slabs) <= best + w.max()


def test_balanced_cuts_on_a_bed_against_the_wall():
    """15 equal cell layers (200 cells, weight 4 each), the particles
    crowded toward x = 0: 2 slabs cut where the halves of the total work
    meet, not at the middle layer as equal cell counts would."""
    particles = np.array([3000, 2600, 2000, 1600, 1400, 1200, 1100, 1000,
                          1000, 1000, 1000, 1000, 1000, 1000, 1100])
    w = particles + 4.0 * 200
    cuts = balanced_cuts(w, 2)
    # by hand: the first six layers carry 3,800 + 3,400 + 2,800 + 2,400
    # + 2,200 + 2,000 = 16,600 of 33,000 (five: 14,600)
    assert cuts == [6]


@pytest.mark.parametrize("parts, layers", [(0, 5), (6, 5)])
def test_balanced_cuts_refused(parts, layers):
    with pytest.raises(DecompositionError, match=f"{parts} slabs of {layers} cell layers"):
        balanced_cuts(np.ones(layers), parts)
