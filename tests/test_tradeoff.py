# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""fbald.post.tradeoff on rows whose errors and Pareto front are known."""
import math

import pytest

from fbald.post import tradeoff


def row(knob, value, ref, cpu, dp, cn0=0.1):
    return dict(bed="smoke", knob=knob, label=f"{knob} {value}", value=value, reference=ref,
                wall_s=cpu, cpu_s=cpu, dem_ratio=0.2, subcycles=3.0, particles=10,
                steady_dp=dp, bed_height=1e-3, mean_cn=1.0, p_cn0=cn0,
                mean_agglomerate=2.0, note="")


def test_errors_relative_and_absolute():
    rows = tradeoff.with_errors([row("a", 1, 1, 10.0, 4.0, 0.10),
                                 row("a", 2, 0, 5.0, 3.0, 0.30),
                                 row("b", 1, 0, 1.0, 1.0)])
    assert rows[0]["error"] == 0
    assert rows[1]["err_steady_dp"] == pytest.approx(0.25)      # |3 - 4| / 4
    assert rows[1]["err_p_cn0"] == pytest.approx(0.20)          # absolute
    assert rows[1]["error"] == pytest.approx(0.25)
    assert math.isnan(rows[2]["error"])                         # knob b has no reference


def test_amplitudes_count_where_a_row_has_them():
    """The amplitudes at f enter the largest error where both rows have them;
    a run without vibration (NaN) is judged on the other five."""
    ref = dict(row("a", 1, 1, 10.0, 4.0), dp_amp=8.0, ux_wall_amp=2.0)
    loud = dict(row("a", 2, 0, 5.0, 4.0), dp_amp=24.0, ux_wall_amp=2.2)
    still = dict(row("a", 3, 0, 5.0, 3.0), dp_amp=math.nan, ux_wall_amp=math.nan)
    rows = tradeoff.with_errors([ref, loud, still])
    assert rows[1]["err_dp_amp"] == pytest.approx(2.0)          # |24 - 8| / 8
    assert rows[1]["err_ux_wall_amp"] == pytest.approx(0.1)
    assert rows[1]["error"] == pytest.approx(2.0)
    assert math.isnan(rows[2]["err_dp_amp"]) and rows[2]["error"] == pytest.approx(0.25)


def test_pareto_front_keeps_what_nothing_beats():
    rows = [dict(cpu_s=c, error=e) for c, e in
            [(1, 0.5), (2, 0.6), (3, 0.1), (4, 0.1), (5, 0.01), (0.5, math.nan)]]
    assert [(r["cpu_s"], r["error"]) for r in tradeoff.pareto_front(rows)] == [
        (1, 0.5), (3, 0.1), (5, 0.01)]


def test_csv_round_trip(tmp_path):
    rows = tradeoff.with_errors([row("a", 1, 1, 10.0, 4.0), row("a", 2, 0, 5.0, 3.0)])
    tradeoff.write_csv(tmp_path / "t.csv", rows)
    back = tradeoff.read_csv(tmp_path / "t.csv")
    assert [r["reference"] for r in back] == [1, 0]
    assert back[1]["err_steady_dp"] == pytest.approx(0.25)
    assert back[1]["cpu_s"] == 5.0
