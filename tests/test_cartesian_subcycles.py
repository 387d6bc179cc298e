# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Cartesian DEM sub-cycles (CartesianCollidingCloud, `cartesianSubCycles
yes`) against upstream's tracked sub-cycles, both on binnedCollision with the
JKR pair model and wallHertzMindlin.

DEM only (contactDriver: no gas, no body force), so the two integrate the
same leapfrog: half kick, drift, contacts, half kick, n times a fluid step.
Upstream moves each parcel through the mesh at every sub-cycle (barycentric
coordinates); the Cartesian cloud adds U dt to a Cartesian position and
tracks once per fluid step. The positions differ by round-off only, which
the contact dynamics amplify over the run; the bound is the engine test's
(tests/test_contact_engine.py): 1e-9 d, five orders above round-off and
far below a missed contact. The contact sets are compared exactly.
"""
import re
import shutil

import numpy as np
import pytest

from contact_runs import compare
from contact_tools import (D, bed_case, parse_rows, set_collision_model, set_control,
                           set_solution, write_case)
from fbald.foam import FoamError, run_app

pytestmark = pytest.mark.foam

BOX = (3e-3, 4e-4, 1e-3)
CELLS = (30, 4, 10)
DT = 1e-6                # fluid step
RAYLEIGH_FRACTION = 0.015  # 0.015 x 5.75e-6 s: 12 DEM sub-cycles a step


def bed(tmp_path, name, n, steps):
    case = bed_case(tmp_path / name, n, BOX, CELLS,
                    dict(deltaT=DT, endTime=steps * DT, pairModel="pairHertzMindlinJKR"),
                    wall="wallHertzMindlin", print_every=10)
    kc = case / "constant" / "kinematicCloudProperties"
    text, k = re.subn(r"rayleighFraction\s+[^;]+;",
                      f"rayleighFraction    {RAYLEIGH_FRACTION};", kc.read_text())
    assert k >= 1
    kc.write_text(text)
    set_collision_model(case, "binnedCollision", debug=True, skin=5e-7)
    return case


def test_cartesian_subcycles_same_as_tracked(tmp_path):
    tracked = bed(tmp_path, "tracked", 2000, 100)
    cartesian = bed(tmp_path, "cartesian", 2000, 100)
    set_solution(cartesian, "cartesianSubCycles yes;")
    log_t = run_app("contactDriver", tracked)
    log_c = run_app("contactDriver", cartesian)
    text_t, text_c = log_t.read_text(), log_c.read_text()
    sub_t = [int(v) for v in re.findall(r"^\s+(\d+) move-collide subCycles$", text_t, re.M)]
    sub_c = [int(v) for v in re.findall(r"^\s+(\d+) move-collide subCycles \(Cartesian\)",
                                        text_c, re.M)]
    assert len(sub_t) == len(sub_c) == 100 and sub_t == sub_c and min(sub_t) >= 10
    builds = len(re.findall(r"binnedCollision: list build", text_c))
    dx, dU, df, fmax, pairs, walls = compare(parse_rows(log_t), parse_rows(log_c))
    print(f"2000 parcels, 100 fluid steps of {sub_t[0]} sub-cycles: {builds} list"
          f" builds, {pairs:.0f} pair and {walls:.0f} wall contacts; max |dx| ="
          f" {dx / D:.3e} d, max |dU| = {dU:.3e} m/s, max |df| = {df:.3e} N"
          f" (max |f| {fmax:.3e} N)")
    assert builds >= 3
    assert pairs > 1000 and walls > 50
    assert dx < 1e-9 * D
    assert dU < 1e-9
    assert df < 1e-6 * fmax


@pytest.mark.parametrize("edit, message", [
    ("cartesianSubCycles maybe;", "is not a switch"),
    ("cartesianSubCycles yes;", "needs collisionModel binnedCollision"),
])
def test_bad_input_names_the_entry(tmp_path, edit, message):
    case = bed(tmp_path, "bad", 10, 1)
    set_solution(case, edit)
    if "yes" in edit:
        set_collision_model(case, "pairCollision")
    with pytest.raises(FoamError):
        run_app("contactDriver", case)
    text = (case / "log.contactDriver").read_text()
    assert "FOAM FATAL IO ERROR" in text
    assert "Entry 'cartesianSubCycles'" in text and message in text


SETTLED_BOX = (1e-3, 4e-4, 1e-3)
SETTLED_CELLS = (10, 4, 10)
SUB_DT = 5e-7            # DEM step
SUB_PER_STEP = 10        # Cartesian sub-cycles a fluid step
RAYLEIGH_TIME = 5.7508e-6  # of the paper's particle (d 40 um, E 100 kPa)


def settled_bed(tmp_path, n, settle_steps):
    """n parcels under gravity, settled for settle_steps fluid steps of at
    least ten DEM sub-cycles (the Rayleigh bound; the Hertz bound of the
    faster parcels asks for more) and written there."""
    dt = SUB_PER_STEP * SUB_DT
    case = bed_case(tmp_path / "settle", n, SETTLED_BOX, SETTLED_CELLS,
                    dict(deltaT=dt, endTime=settle_steps * dt,
                         pairModel="pairHertzMindlinJKR"),
                    wall="wallHertzMindlin", gravity=True)
    kc = case / "constant" / "kinematicCloudProperties"
    # The Rayleigh bound asks for exactly ten sub-cycles of the fluid step
    text, k = re.subn(r"rayleighFraction\s+[^;]+;",
                      f"rayleighFraction    {1.0005 * SUB_DT / RAYLEIGH_TIME!r};",
                      kc.read_text())
    assert k >= 1
    kc.write_text(text)
    set_solution(case, "cartesianSubCycles yes;")
    set_collision_model(case, "binnedCollision", debug=True)
    set_control(case, writeInterval=settle_steps)
    run_app("contactDriver", case)
    assert (case / f"{settle_steps * dt:g}").is_dir()
    return case, settle_steps * dt


def test_flat_history_same_as_records_on_a_settled_bed(tmp_path):
    """The pair history in the engine's arrays through each fluid step's
    sub-cycles (flatHistory yes) against the same history in the collision
    records at every sub-step (flatHistory no): 500 fluid steps of at least
    ten sub-cycles (5,000 DEM steps or more) of a bed
    settled under gravity, restarted from its written records, compared
    every 50 fluid steps. The same law and history (the contact radius
    iterated from a warm start), so the contact sets must be the same and
    the trajectories the same up to round-off: no further apart than
    tracked and Cartesian sub-cycles of the same bed, whose positions differ
    by round-off from the first sub-step on."""
    settle, t0 = settled_bed(tmp_path, 1000, 400)
    dt = SUB_PER_STEP * SUB_DT
    runs = {}
    for flat in ("yes", "no", "tracked"):
        case = tmp_path / f"flat_{flat}"
        shutil.copytree(settle, case)
        set_control(case, startFrom="latestTime", writeInterval=10**8)
        set_collision_model(case, "binnedCollision", debug=True,
                            flatHistory="yes" if flat == "yes" else "no")
        if flat == "tracked":
            # the round-off reference: upstream's tracked sub-cycles
            set_solution(case, "cartesianSubCycles no;")
        # restart: the parcels come from the written time, not from the list
        write_case(case, dict(deltaT=dt, endTime=t0 + 500 * dt,
                              pairModel="pairHertzMindlinJKR"), [],
                   print_every=500 // SUB_PER_STEP)
        runs[flat] = run_app("contactDriver", case)
    text = runs["yes"].read_text()
    pat = r"^\s+(\d+) move-collide subCycles \(Cartesian\)"
    sub = [int(v) for v in re.findall(pat, text, re.M)]
    assert sub == [int(v) for v in re.findall(pat, runs["no"].read_text(), re.M)]
    assert len(sub) == 500 and min(sub) >= SUB_PER_STEP
    builds = len(re.findall(r"binnedCollision: list build", text))
    # the arrays hold the history from each fluid step's start (and build)
    taken = re.findall(r"binnedCollision: pair history of (\d+) contacts in arrays", text)
    assert len(taken) >= 500 and min(map(int, taken)) > 1500
    assert "contacts in arrays" not in runs["no"].read_text()
    rows_f, rows_r = parse_rows(runs["yes"]), parse_rows(runs["no"])
    assert len(next(iter(rows_f.values()))["t"]) == 10
    dx, dU, df, fmax, pairs, walls = compare(rows_f, rows_r)
    dx_ref, dU_ref, df_ref, _, _, _ = compare(rows_r, parse_rows(runs["tracked"]))
    print(f"round-off reference, tracked against Cartesian sub-cycles: max |dx| ="
          f" {dx_ref / D:.3e} d, max |dU| = {dU_ref:.3e} m/s, max |df| = {df_ref:.3e} N")
    print(f"1000 parcels settled for {t0:g} s, {sum(sub)} DEM steps: {builds} list builds,"
          f" {pairs:.0f} pair and {walls:.0f} wall contacts; max |dx| = {dx / D:.3e} d,"
          f" max |dU| = {dU:.3e} m/s, max |df| = {df:.3e} N (max |f| {fmax:.3e} N)")
    # a bed in contact: about four contacts a parcel
    assert pairs > 1500 and walls > 50
    # the contact radius iterated from the last sub-step's: round-off,
    # which the bed's contacts grow; no more than the growth between two
    # legitimate round-offs of the same step (tracked and Cartesian
    # positions), and far below a missed contact
    assert dx <= dx_ref and dx < 1e-5 * D
    assert dU <= dU_ref
    assert df <= df_ref
