# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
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

from contact_runs import compare
from contact_tools import (set_control, D, bed_case, parse_rows, set_collision_model,
                           set_end_time, write_case)
from fbald.foam import FoamError, run_app

pytestmark = pytest.mark.foam

BOX = (3e-3, 4e-4, 1e-3)
CELLS = (30, 4, 10)
DT = 1e-7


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


def test_search_radius_beyond_the_contacts_changes_nothing(tmp_path):
    """The template's search radius, 1.1 d, against 1.5 d: a JKR pair's
    force ends at d plus the separation gap (1e-3 d), so the wider radius
    lists more pairs and finds no further contact. The same contacts at
    every printed step and trajectories within the engine test's bound (the
    two radii bin and order the pairs differently: round-off)."""
    case = bed_case(tmp_path / "bed", 2000, BOX, CELLS,
                    dict(deltaT=DT, endTime=1000 * DT, pairModel="pairHertzMindlinJKR"),
                    wall="wallHertzMindlin", print_every=100)
    rows, listed = {}, {}
    for radius in (1.5, 1.1):
        set_collision_model(case, "binnedCollision", debug=True, skin=5e-7,
                            maxInteractionDistance=radius * D)
        log = run_app("contactDriver", case, log=f"log.radius{radius}")
        rows[radius] = parse_rows(log)
        listed[radius] = int(re.search(r"list build 1 .*?: \d+ parcels, (\d+) listed pairs",
                                       log.read_text()).group(1))
    dx, dU, df, fmax, pairs, walls = compare(rows[1.5], rows[1.1])
    print(f"listed pairs at the first build: {listed[1.5]} (1.5 d), {listed[1.1]} (1.1 d);"
          f" {pairs:.0f} pair contacts; max |dx| = {dx / D:.3e} d")
    assert pairs > 1000
    assert listed[1.1] < 0.6 * listed[1.5]
    assert dx < 1e-9 * D
    assert df < 1e-6 * fmax


@pytest.mark.parametrize("entry, value", [
    ("skin", -1e-6),                    # negative skin
    ("binSize", 3e-5),                  # below the particle diameter 4e-5
    ("maxInteractionDistance", 3.9e-5),  # below the particle diameter
])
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



# ------------------------------------------------------------ decomposed run
def field_rows(tdir, name):
    """Rows of an ascii lagrangian field of the cloud, as strings."""
    text = (tdir / "lagrangian" / "kinematicCloud" / name).read_text()
    body = text.split("FoamFile", 1)[1].split("}", 1)[1]
    m = re.search(r"\n(\d+)\s*\n\(\n(.*?)\n\)\s*\n", body, flags=re.S)
    if m is None:
        return []
    lines = m.group(2).splitlines()
    assert len(lines) == int(m.group(1))
    return lines


def cloud_state(tdirs):
    """{origId: (position, f, sorted partner origIds)} over the time
    folders of all processors."""
    out = {}
    for tdir in tdirs:
        ids = [int(v) for v in field_rows(tdir, "origId")]
        pos = [np.array(l.strip("(").split(")")[0].split(), dtype=float)
               for l in field_rows(tdir, "positions")]
        f = [np.array(l.strip("()").split(), dtype=float)
             for l in field_rows(tdir, "f")]
        other = field_rows(tdir, "collisionRecordsPairOrigIdOfOther")
        for k, i in enumerate(ids):
            partners = re.sub(r"^\d+", "", other[k]).strip("()").split()
            out[i] = (pos[k], f[k], sorted(int(v) for v in partners))
    return out


@pytest.mark.parametrize("pair, wall", [
    ("pairHertzMindlinJKR", "wallHertzMindlin"),
    ("pairSpringSliderDashpot", "wallSpringSliderDashpot"),
])
def test_decomposed_run_keeps_every_contact(tmp_path, pair, wall):
    """The bed split in two at x = 1.5 mm (simple decomposition, 2 ranks;
    the boundary cuts a column of the lattice, about 17 contacts across it)
    against the serial run from the same written state, 200 steps on. Same
    contacts (the partners of every parcel, from the written collision
    records), same forces and total force, positions within round-off (the
    same 1e-9 d bound as above; measured 2e-14 d)."""
    from fbald.foam import foam_command

    steps0, steps = 20, 200
    case = bed_case(tmp_path / "bed", 2000, BOX, CELLS,
                    dict(deltaT=DT, endTime=steps0 * DT, pairModel=pair),
                    wall=wall, u_sd=0.03)
    set_collision_model(case, "binnedCollision", debug=True, skin=5e-7)
    set_control(case, writeInterval=steps0)
    run_app("contactDriver", case)
    t0 = f"{steps0 * DT:g}"
    assert (case / t0 / "lagrangian").is_dir()

    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object decomposeParDict; }\n"
        "numberOfSubdomains 2;\nmethod simple;\n"
        "coeffs { n (2 1 1); delta 0.001; }\n")
    set_control(case, startFrom="latestTime", writeInterval=steps0 + steps)
    write_case(case, dict(deltaT=DT, endTime=(steps0 + steps) * DT,
                          pairModel=pair), [],
               print_every=10**9)
    run_app("decomposePar", case, "-latestTime")
    proc = foam_command("mpirun -np 2 contactDriver -parallel > log.par 2>&1",
                        cwd=case, timeout=300)
    log = (case / "log.par").read_text()
    assert proc.returncode == 0 and "FOAM FATAL" not in log, log[-3000:]
    halo = [int(m) for m in re.findall(r"(\d+) halo copies", log)]
    run_app("contactDriver", case, log="log.serial")

    t1 = f"{(steps0 + steps) * DT:g}"
    serial = cloud_state([case / t1])
    par = cloud_state([case / f"processor{r}" / t1 for r in (0, 1)])
    assert serial.keys() == par.keys() and len(serial) == 2000
    across = 0
    owner = {}
    for r in (0, 1):
        for i in field_rows(case / f"processor{r}" / t1, "origId"):
            owner[int(i)] = r
    for i, (x, f, partners) in serial.items():
        assert par[i][2] == partners, f"partners of parcel {i}"
        across += sum(owner[j] != owner[i] for j in partners)
    n_contacts = sum(len(v[2]) for v in serial.values()) // 2
    dx = max(np.abs(serial[i][0] - par[i][0]).max() for i in serial)
    f_ser = np.sum([v[1] for v in serial.values()], axis=0)
    f_par = np.sum([v[1] for v in par.values()], axis=0)
    fmax = max(np.abs(v[1]).max() for v in serial.values())
    df = max(np.abs(serial[i][1] - par[i][1]).max() for i in serial)
    print(f"decomposed, {pair}: {n_contacts} contacts, {across // 2} across the"
          f" processor boundary, halo copies per rank {halo[:2]};"
          f" max |dx| = {dx / D:.2e} d, max |df| = {df:.2e} N (max |f| {fmax:.2e}),"
          f" total force serial {f_ser} parallel {f_par}")
    assert across // 2 >= 10
    assert dx < 1e-9 * D
    assert df < 1e-6 * fmax
    np.testing.assert_allclose(f_par, f_ser, rtol=0, atol=1e-9 * fmax)


# ------------------------------------------------------- vibrating wall
def test_vibrating_wall_at_sub_step_time(tmp_path):
    """The vibrating-wall rebound of test_wall_particles (moving mesh,
    ultrasonicDPMFoam): with analyticWallMotion (the default) binnedCollision
    puts the wall where ultrasonicWallDisplacement has it at each collision
    sub-step, at that instant's velocity, and the rebound speed follows the
    ODE of a particle struck by the analytic wall (contact_references.
    contact_ode, independent of the C++) within 1e-3, closer than
    pairCollision, whose wall sits at the fluid step's mesh position and
    moves at the step's mean velocity. With analyticWallMotion no it is
    pairCollision's result exactly."""
    from contact_references import contact_ode
    from wall_cases import parameters, prepare, read_points, written_times

    out = {}
    for tag, engine, extra in [("stock", "pairCollision", {}),
                               ("analytic", "binnedCollision", {}),
                               ("mesh", "binnedCollision",
                                {"analyticWallMotion": "no"})]:
        case = prepare(tmp_path / tag / "case", name="wallParticleRebound")
        if engine == "binnedCollision":
            set_collision_model(case, engine, **extra)
        run_app("ultrasonicDPMFoam", case)
        end = written_times(case)[-1]
        out[tag] = read_points(case / end / "lagrangian" / "kinematicCloud" / "U")
        par = parameters(case)
    u_ref = contact_ode(par, moving=True)
    err = {k: v[0, 0] / u_ref - 1 for k, v in out.items()}
    print(f"rebound speed vs the analytic-wall ODE {u_ref:.6f} m/s:"
          f" pairCollision {err['stock']:+.2e}, binnedCollision analytic"
          f" {err['analytic']:+.2e}, at the mesh position {err['mesh']:+.2e}")
    np.testing.assert_array_equal(out["mesh"], out["stock"])
    assert abs(err["analytic"]) < 1e-3
    assert abs(err["analytic"]) < abs(err["stock"])
