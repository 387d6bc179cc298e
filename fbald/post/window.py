# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The statistics window of a case: where its state is steady.

The check (fbald.post.stationarity) runs on each monitored quantity over
the case's span (a vibrating case: from the wall's start t0; a still one:
the whole run): the pressure drop, the bed height and the mean coordination
number of the written cloud times. The window starts at the latest of the
times from which each is steady; it is steady only if every quantity that
has a series is. When one is not (or too short to judge), the window falls
back to the fixed rule (``Window.steady`` False): the case's statistics are
then those of the fixed rule and the report says "not steady".

Uncertainties are batch-means standard errors of the window's samples
(``mean_error``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import stationarity

#: The quantities the window is judged on, and how the report names them
QUANTITIES = {"dp": "Δp", "bed": "bed height", "cn": "mean CN"}


@dataclass
class Window:
    span_start: float               # where the check's span starts (s)
    since: dict = field(default_factory=dict)  # quantity -> steady from (s), None: not steady
    start: float | None = None      # the window's first time; None: the fixed rule
    samples: dict = field(default_factory=dict)  # quantity -> samples in the span

    @property
    def steady(self) -> bool:
        return self.start is not None

    def reason(self) -> str:
        """Why the window is not steady ('' when it is)."""
        if self.steady:
            return ""
        if not self.since:
            return "no monitored series"
        bad = [f"{QUANTITIES[q]} ({'too few samples: ' + str(self.samples[q]) if self.samples[q] < 2 * stationarity.BATCHES else 'not steady'})"
               for q, s in self.since.items() if s is None]
        return "not steady: " + ", ".join(bad)


def span_start(p: dict) -> float:
    """Where a case's check starts: the wall's start for a vibrating case."""
    return float(p.get("vibrationStart", 0.0)) if float(p.get("amplitude", 0)) > 0 else -math.inf


def statistics_window(series: dict, start: float) -> Window:
    """The window from ``series`` {quantity: (t, y)} judged over t >= start."""
    w = Window(span_start=start)
    for q, (t, y) in series.items():
        t, y = np.asarray(t, float), np.asarray(y, float)
        keep = (t >= start) & np.isfinite(y)
        w.samples[q] = int(keep.sum())
        w.since[q] = stationarity.steady_since(t[keep], y[keep])
    if w.since and all(s is not None for s in w.since.values()):
        w.start = max(w.since.values())
    return w


def mean_error(values) -> float:
    """Standard error of the mean of a window's samples: batch means (5
    batches) from 10 samples on, the plain error of the mean of 2-9
    samples (taken as independent: snapshots written far apart), NaN for
    fewer."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if len(v) >= 10:
        return stationarity.mean_error(v)
    if len(v) >= 2:
        return float(v.std(ddof=1) / math.sqrt(len(v)))
    return math.nan
