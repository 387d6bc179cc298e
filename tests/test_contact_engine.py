"""binnedCollision (the project's contact engine) against stock pairCollision.

The reference is OpenFOAM's own pairCollision, independent code: with the
same pair and wall models the two engines must find the same contacts and
give the same trajectories. They differ only in the order in which a
parcel's pair forces are summed, so the trajectories may part by round-off
(a few ulp of a force per sub-step) amplified by the contact dynamics over
the run. Measured: about 1e-14 d in position after 1,000 steps. The
asserted bound, 1e-9 d (4e-14 m), is far below any physical scale (the JKR
separation overlap is 4.45e-8 m, 1e-3 d) yet five orders above what the
round-off gives, so a missed or doubled contact (a force of order 1e-9 N,
moving a parcel by ~1e-9 m in 100 steps) fails it by orders of magnitude.
The contact sets are compared exactly: per parcel, the number of pair and
wall collision records and the sum of the partners' origIds at every
printed step.

A small skin (0.5 um) makes the engine rebuild its lists many times in
the run, so the test covers rebuilds (history kept in the records) as well.
"""
import re

import numpy as np
import pytest

from contact_tools import D, bed_case, parse_rows, set_collision_model, set_end_time
from fbald.foam import FoamError, run_app

BOX = (3e-3, 4e-4, 1e-3)
CELLS = (30, 4, 10)
DT = 1e-7


def compare(rows_a, rows_b):
    assert rows_a.keys() == rows_b.keys()
    dx = max(np.abs(rows_a[k]["x"] - rows_b[k]["x"]).max() for k in rows_a)
    dU = max(np.abs(rows_a[k]["U"] - rows_b[k]["U"]).max() for k in rows_a)
    df = max(np.abs(rows_a[k]["f"] - rows_b[k]["f"]).max() for k in rows_a)
    fmax = max(np.abs(rows_a[k]["f"]).max() for k in rows_a)
    for key in ("nPair", "nWall", "partners"):
        for k in rows_a:
            np.testing.assert_array_equal(rows_a[k][key], rows_b[k][key],
                                          err_msg=f"{key} of parcel {k}")
    pairs = sum(rows_a[k]["nPair"][-1] for k in rows_a) / 2
    walls = sum(rows_a[k]["nWall"][-1] for k in rows_a)
    return dx, dU, df, fmax, pairs, walls


def run_both(tmp_path, n, steps, params, wall, skin=5e-7):
    case = bed_case(tmp_path / "bed", n, BOX, CELLS,
                    dict(deltaT=DT, endTime=steps * DT, **params),
                    wall=wall, print_every=100)
    set_collision_model(case, "pairCollision")
    stock = parse_rows(run_app("contactDriver", case, log="log.stock"))
    set_collision_model(case, "binnedCollision", debug=True, skin=skin)
    log = run_app("contactDriver", case, log="log.binned")
    builds = len(re.findall(r"binnedCollision: list build", log.read_text()))
    return stock, parse_rows(log), builds


def test_jkr_bed_same_as_pair_collision(tmp_path):
    stock, binned, builds = run_both(
        tmp_path, 2000, 1000, dict(pairModel="pairHertzMindlinJKR"),
        "wallHertzMindlin")
    dx, dU, df, fmax, pairs, walls = compare(stock, binned)
    print(f"JKR bed, 2000 parcels, 1000 steps: {builds} list builds,"
          f" {pairs:.0f} pair and {walls:.0f} wall contacts at the end;"
          f" max |dx| = {dx / D:.3e} d, max |dU| = {dU:.3e} m/s,"
          f" max |df| = {df:.3e} N (max |f| {fmax:.3e} N)")
    assert builds >= 5
    assert pairs > 1000 and walls > 50
    assert dx < 1e-9 * D
    assert dU < 1e-9
    assert df < 1e-6 * fmax


def test_stock_models_same_as_pair_collision(tmp_path):
    stock, binned, builds = run_both(
        tmp_path, 1000, 300, dict(pairModel="pairSpringSliderDashpot"),
        "wallSpringSliderDashpot")
    dx, dU, df, fmax, pairs, walls = compare(stock, binned)
    print(f"stock models, 1000 parcels, 300 steps: {builds} list builds,"
          f" {pairs:.0f} pair and {walls:.0f} wall contacts;"
          f" max |dx| = {dx / D:.3e} d, max |df| = {df:.3e} N")
    assert builds >= 2
    assert pairs > 100 and walls > 50
    assert dx < 1e-9 * D
    assert df < 1e-6 * fmax


@pytest.mark.parametrize("entry, value", [("skin", -1e-6), ("binSize", 3e-5)])
def test_bad_input_names_the_entry(tmp_path, entry, value):
    case = bed_case(tmp_path / "bad", 10, BOX, CELLS,
                    dict(deltaT=DT, endTime=DT, pairModel="pairHertzMindlinJKR"))
    set_collision_model(case, "binnedCollision", **{entry: value})
    with pytest.raises(FoamError):
        run_app("contactDriver", case)
    text = (case / "log.contactDriver").read_text()
    assert "FOAM FATAL IO ERROR" in text
    assert f"Entry '{entry}'" in text
    assert "binnedCollisionCoeffs" in text


def test_decomposed_run_stops_clearly(tmp_path):
    """binnedCollision is serial for now: a decomposed run must stop at
    start-up with a FatalError that says so, not run with contacts missing
    across the processor boundary."""
    from fbald.foam import foam_command

    case = bed_case(tmp_path / "par", 10, BOX, CELLS,
                    dict(deltaT=DT, endTime=DT, pairModel="pairHertzMindlinJKR"))
    set_collision_model(case, "binnedCollision")
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object decomposeParDict; }\n"
        "numberOfSubdomains 2;\nmethod simple;\n"
        "coeffs { n (2 1 1); delta 0.001; }\n")
    run_app("decomposePar", case)
    proc = foam_command("mpirun -np 2 contactDriver -parallel > log.par 2>&1",
                        cwd=case, timeout=120)
    log = (case / "log.par").read_text()
    assert proc.returncode != 0
    assert "FOAM FATAL ERROR" in log
    assert "binnedCollision runs serial only" in log
