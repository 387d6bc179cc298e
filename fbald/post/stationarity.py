# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Is a monitored signal steady, and since when?

A window of a signal (pressure drop, bed height, mean coordination number)
is split into consecutive batches, each longer than the signal's
fluctuations, so that the batch means are nearly independent. Three tests,
each at 5/3 % so that a steady signal fails any of them at most 5 % of the
time:

- drift: a straight line fitted to the batch means; its change over the
  window must be inside ``T_CRIT`` of its own standard error (two-sided
  Student's t, batches - 2 degrees of freedom);
- start-up (Geweke's comparison): the mean of the first tenth against the
  mean of the last half, within ``T_CRIT`` of their difference's standard
  error; both means' errors come from the last half's batch means (10
  batches, scaled to each part's length), the noise of the steady process
  the null hypothesis has, so that a transient inside the first tenth
  does not hide itself by inflating its own error. A transient that has
  died within the first batches bends the line without tilting it, and
  this sees it;
- independence (von Neumann's ratio of the batch means): the mean square
  of successive differences against twice their variance, C = 1 - that
  ratio, is near 0 for independent means and near 1 for means that move
  smoothly. A bed that rises and falls again inside the window neither
  tilts the line (it bends it) nor survives the start-up test's error,
  which its own swing inflates; this sees it, and it sees a signal whose
  correlation time is longer than a batch, whose batch-means errors would
  be too small.

``steady_since`` moves the window's start forward until the rest of the
signal passes all three.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

BATCHES = 10
#: Each test's level: the three together at most 5 %
LEVEL = 0.05 / 3
#: Two-sided 5/3 % point of Student's t with 8 degrees of freedom: the
#: drift test's BATCHES - 2 (the start-up test's 9, from 10 batch means,
#: is a little under it: 2.93)
T_CRIT = 3.016


@dataclass
class Verdict:
    steady: bool
    trend: float      # change of the fitted line over the window (signal units)
    error: float      # standard error of that change
    start_shift: float  # first tenth's mean less the last half's
    start_z: float    # that shift over its standard error
    mean: float       # the window's mean
    mean_error: float  # batch-means standard error of the mean
    independence: float  # von Neumann's C of the batch means
    independence_crit: float  # its upper LEVEL point


@functools.lru_cache(maxsize=None)
def independence_crit(batches: int) -> float:
    """The upper LEVEL point of von Neumann's C for ``batches`` independent
    normal means, from 400,000 draws of them (seeded: the same number every
    run; its sampling error about 0.002; for 10 means 0.583, where the
    normal approximation, sd sqrt((k - 2) / (k^2 - 1)), gives 0.605)."""
    m = np.random.default_rng(1941).normal(size=(400_000, batches))
    return float(np.quantile(von_neumann(m), 1.0 - LEVEL))


def von_neumann(means: np.ndarray) -> np.ndarray:
    """C = 1 - sum of squared successive differences / (2 sum of squared
    deviations), along the last axis."""
    d = (np.diff(means, axis=-1) ** 2).sum(axis=-1)
    v = ((means - means.mean(axis=-1, keepdims=True)) ** 2).sum(axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(v > 0, 1.0 - d / (2.0 * v), 0.0)


def batch_means(t: np.ndarray, y: np.ndarray, batches: int = BATCHES):
    """(centre time, mean) of each of ``batches`` consecutive equal batches."""
    tb = np.array([b.mean() for b in np.array_split(t, batches)])
    yb = np.array([b.mean() for b in np.array_split(y, batches)])
    return tb, yb


def check(t, y, batches: int = BATCHES) -> Verdict:
    """The trend test on the whole of (t, y)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if batches < 3 or len(t) < 2 * batches:
        raise ValueError(f"{len(t)} samples: the test needs at least {2 * batches} "
                         f"({batches} batches of 2)")
    tb, yb = batch_means(t, y, batches)
    x = tb - tb.mean()
    slope = float((x * (yb - yb.mean())).sum() / (x * x).sum())
    resid = yb - yb.mean() - slope * x
    s2 = float((resid ** 2).sum() / (batches - 2))
    span = float(t[-1] - t[0])
    trend = slope * span
    error = math.sqrt(s2 / (x * x).sum()) * span
    n = len(y)
    head, tail = y[: max(n // 10, 5)], y[n // 2:]
    shift = float(head.mean() - tail.mean())
    # the noise of a mean from the tail's batch means alone: under the null
    # (one steady process) it is the head's too, and a transient inside the
    # head does not inflate it
    means = np.array([b.mean() for b in np.array_split(tail, batches)])
    se = math.sqrt(means.var(ddof=1) * (len(tail) / batches / len(head) + 1 / batches))
    z = shift / se if se > 0 else (0.0 if shift == 0 else math.inf)
    c, c_crit = float(von_neumann(yb)), independence_crit(batches)
    steady = abs(trend) <= T_CRIT * error and abs(z) <= T_CRIT and c <= c_crit
    return Verdict(steady, trend, error, shift, z, float(y.mean()), standard_error(yb),
                   c, c_crit)


def standard_error(means: np.ndarray) -> float:
    """Standard error of the mean of a signal from its batch means."""
    return float(means.std(ddof=1) / math.sqrt(len(means)))


def mean_error(y: np.ndarray, batches: int = 5) -> float:
    """Batch-means standard error of the mean of y."""
    return standard_error(np.array([b.mean() for b in np.array_split(y, batches)]))


def steady_since(t, y, min_fraction: float = 0.25, starts: int = 20,
                 batches: int = BATCHES) -> float | None:
    """The earliest of ``starts`` evenly spaced window starts from which the
    rest of the signal is steady; None if none passes with at least
    ``min_fraction`` of the signal left."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if len(t) < 2 * batches:
        return None
    last = t[0] + (1 - min_fraction) * (t[-1] - t[0])
    for s in np.linspace(t[0], last, starts):
        keep = t >= s
        if keep.sum() >= 2 * batches and check(t[keep], y[keep], batches).steady:
            return float(s)
    return None
