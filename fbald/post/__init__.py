# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Post-processing of fbald cases: readers at the edges, analysis on arrays.

- ``readers``: what the solver and its function objects wrote (lagrangian
  data of a written time, cell fields and centres, the monitors' .dat files);
- ``contacts``: contact pairs (the collision records, or the JKR separation
  distance), coordination numbers, agglomerates;
- ``signals``: spectra and the phase-resolved energy of a fluctuation;
- ``profiles``: binned profiles along an axis;
- ``stationarity``, ``window``: whether a series is steady, and the
  statistics window of a case;
- ``case``: one case's analysis over its window;
- ``claims``: the paper's claims (fbald/data/paper.toml) judged;
- ``figures``: matplotlib figures from the tables.
"""
