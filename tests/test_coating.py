# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The precursor and the particles' coverage of ultrasonicDPMFoam
(libfbaldCoating, coating chemisorption), on small template cases.

Expected values are computed here from the inputs, not taken from a run:
- an empty column with a precursor step at its inlet: the front travels and
  spreads as the 1-D advection-diffusion solution with a fixed inlet value
  (Ogata and Banks), the diffusivity written here from kinetic theory;
- one particle held in a uniform precursor: its coverage is 1 - exp(-t/tau),
  tau = N_s c sqrt(2 pi m k T)/(s0 p_i) from the inputs;
- the precursor's balance: fed = left + taken up + held in the gas, every
  step, serial and on two ranks;
- a restart carries every particle's coverage (and a restart from zeroed
  coverages does not reproduce the run, so the test can fail);
- a particle whose contacts hide its whole surface takes up nothing, one
  with one hemisphere hidden half the free rate, an isolated one the free
  rate.
"""
from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from scipy.special import erfc, erfcx

from fbald.foam import ROOT, run_app
from fbald.parameters import read_parameters, set_parameters

pytestmark = pytest.mark.foam

BED = ROOT / "templates" / "fluidizedBed"
KB = 1.380649e-23
NA = 6.02214076e23
# TMA monomer and N2, the model's defaults
M_TMA, D_TMA = 0.07209, 5.4e-10
M_N2, D_N2 = 0.0280134, 3.798e-10

HEADER = "FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}\n"


def diffusivity(p, T, M1=M_TMA, d1=D_TMA, M2=M_N2, d2=D_N2):
    """Chapman-Enskog binary diffusion coefficient of rigid spheres [m2/s]."""
    m1, m2 = M1 / NA, M2 / NA
    mu = m1 * m2 / (m1 + m2)
    sigma = 0.5 * (d1 + d2)
    n = p / (KB * T)
    return 3.0 / (8.0 * n * sigma**2) * math.sqrt(KB * T / (2 * math.pi * mu))


def tau(p_i, T, s0, site_density, scale=1.0, M=M_TMA, exposed=1.0):
    """Time constant of the coverage of a particle in a precursor at p_i."""
    flux = p_i / math.sqrt(2 * math.pi * (M / NA) * KB * T)
    return site_density * scale / (s0 * flux * exposed)


def write_positions(case: Path, points) -> None:
    rows = "\n".join(f"({x!r} {y!r} {z!r})" for x, y, z in points)
    (case / "constant" / "kinematicCloudPositions").write_text(
        HEADER.format(cls="vectorField", obj="kinematicCloudPositions")
        + f"{len(points)}\n(\n{rows}\n)\n")


def write_coating(case: Path, **coeffs) -> None:
    body = " ".join(f"{k} {v};" for k, v in coeffs.items())
    (case / "constant" / "coatingProperties").write_text(
        HEADER.format(cls="dictionary", obj="coatingProperties")
        + f"coating chemisorption;\nchemisorptionCoeffs {{ {body} }}\n")


def column(dest: Path, points=(), gravity=True, coating=None, **params) -> Path:
    """The bed template at dest with the given parcels (none: the gas
    alone), caseParameters and coating coefficients (None: no
    coatingProperties), meshed."""
    shutil.copytree(BED, dest, ignore=shutil.ignore_patterns("Allrun", "Allclean"))
    write_positions(dest, list(points))
    if not gravity:
        g = dest / "constant" / "g"
        g.write_text(g.read_text().replace("(0 0 -9.81)", "(0 0 0)"))
        # nothing drives the parcels: the health guard's reference speed is 0
        cd = dest / "system" / "controlDict"
        cd.write_text(cd.read_text().replace("adjustTimeStep", "maxParticleSpeed 1;\nadjustTimeStep", 1))
    set_parameters(dest, **params)
    # 17 digits: a restart reads back the very doubles written
    cd = dest / "system" / "controlDict"
    cd.write_text(cd.read_text().replace("writePrecision  10;", "writePrecision  17;"))
    if coating is not None:
        write_coating(dest, **coating)
    run_app("blockMesh", dest)
    return dest


FLOAT = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def balance_rows(log: Path) -> np.ndarray:
    """(time, fed, left, taken, held, at start, balance error, step
    imbalance) of every step of a solver log."""
    rows, t = [], None
    pat = re.compile(
        rf"Precursor fed = ({FLOAT}) kg, left = ({FLOAT}) kg, taken up = ({FLOAT}) kg,"
        rf" in gas = ({FLOAT}) kg, at start = ({FLOAT}) kg, balance error = ({FLOAT}),"
        rf" step imbalance = ({FLOAT})")
    for line in log.read_text().splitlines():
        if line.startswith("Time = "):
            t = float(line.split("=")[1])
        m = pat.match(line)
        if m:
            rows.append((t, *map(float, m.groups())))
    return np.array(rows)


def coverage_rows(log: Path) -> np.ndarray:
    """(time, mean, min, max) of the coverage at every step."""
    rows, t = [], None
    pat = re.compile(rf"Coverage mean = ({FLOAT}), min = ({FLOAT}), max = ({FLOAT})")
    for line in log.read_text().splitlines():
        if line.startswith("Time = "):
            t = float(line.split("=")[1])
        m = pat.match(line)
        if m:
            rows.append((t, *map(float, m.groups())))
    return np.array(rows)


def read_list(path: Path) -> np.ndarray:
    """An ascii OpenFOAM scalar or label list file as an array."""
    text = path.read_text()
    body = text[text.index("}") + 1:]
    m = re.search(r"(\d+)\s*\(([^)]*)\)", body, re.S)
    if m is None:
        m = re.search(r"(\d+)\s*\{\s*(" + FLOAT + r")\s*\}", body)
        return np.full(int(m.group(1)), float(m.group(2)))
    return np.array(m.group(2).split(), dtype=float)


def cloud_field(case: Path, time: str, name: str) -> np.ndarray:
    return read_list(case / time / "lagrangian" / "kinematicCloud" / name)


# ------------------------------------------------------------ empty column

# An atmospheric column: D = 1.7e-5 m2/s, so that advection and diffusion
# both shape the front (Peclet 24 at the probed front); 0.2 mm cells
STEP = dict(p_i=10.0, U=0.04, t=0.25, pressure=1e5, T=423.0, dt=2e-4)


@pytest.fixture(scope="module")
def front(tmp_path_factory):
    s = STEP
    case = column(tmp_path_factory.mktemp("front") / "case", nx=1, ny=1,
                  Uinlet=s["U"], deltaT=s["dt"], endTime=s["t"], writeInterval=s["t"],
                  coating=dict(pressure=s["pressure"], temperature=s["T"],
                               partialPressure=s["p_i"], pulseDuration=1))
    run_app("ultrasonicDPMFoam", case)
    return case


def ogata_banks(z, t, U, D):
    """c/c0 of a fixed inlet value c0 from t = 0 into a semi-infinite
    column at speed U with diffusivity D."""
    a = (z - U * t) / (2 * np.sqrt(D * t))
    b = (z + U * t) / (2 * np.sqrt(D * t))
    # exp(Uz/D) erfc(b) = erfcx(b) exp(Uz/D - b^2), without overflow
    return 0.5 * (erfc(a) + erfcx(b) * np.exp(U * z / D - b**2))


def level_crossing(z, c, level):
    """Where a decreasing profile c(z) crosses level (linear interpolation)."""
    i = int(np.argmax(c < level))
    return z[i - 1] + (c[i - 1] - level) * (z[i] - z[i - 1]) / (c[i - 1] - c[i])


def test_precursor_front_is_the_advection_diffusion_solution(front):
    """Front position (the half level) and width (between the 0.84 and 0.16
    levels, 2 sqrt(2 D t) for a pure erfc) of the profile along the empty
    column against Ogata-Banks with the kinetic-theory D, each within 2 %."""
    s = STEP
    p = read_parameters(front)
    D = diffusivity(s["pressure"], s["T"])
    log = (front / "log.ultrasonicDPMFoam").read_text()
    logged = float(re.search(r"binary diffusion coefficient .*: (\S+) m2/s", log).group(1))
    # OpenFOAM v1912 keeps CODATA 2006 constants: k and N_A to 2e-6
    assert logged == pytest.approx(D, rel=1e-5)
    field = read_list(front / f"{s['t']:g}" / "pPrecursor") / s["p_i"]
    nz = p["nzVibrating"] + p["nzAbove"]
    dz = p["Lz"] / nz
    z = (np.arange(nz) + 0.5) * dz
    ref = ogata_banks(z, s["t"], s["U"], D)
    pos, pos_ref = (level_crossing(z, c, 0.5) for c in (field, ref))
    width = level_crossing(z, field, 0.16) - level_crossing(z, field, 0.84)
    width_ref = level_crossing(z, ref, 0.16) - level_crossing(z, ref, 0.84)
    print(f"front {pos * 1e3:.4f} mm (reference {pos_ref * 1e3:.4f}), width "
          f"{width * 1e3:.4f} mm (reference {width_ref * 1e3:.4f}), D {D:.4g} m2/s")
    assert pos == pytest.approx(pos_ref, rel=0.02)
    assert width == pytest.approx(width_ref, rel=0.02)
    # the front is inside the column, well away from the outlet
    assert field[-1] < 1e-3 and field[0] > 0.99


# ------------------------------------------------------------ held particles

# Gas at rest at p_i everywhere, no gravity, two cells (4 and 16 mm tall):
# the particles stay where they are placed. The sticking probability is
# small so that a particle takes up 1e-7 of its cell's precursor: the gas
# stays uniform, and tau is the free particle's
HELD = dict(p_i=10.0, T=423.0, s0=1e-6, Ns=5.7e18, scale=2.65e-5)
HELD_CELLS = dict(nx=1, ny=1, nzVibrating=1, nzAbove=1, Uinlet=0.0,
                  deltaT=1e-5, endTime=3e-3, writeInterval=3e-3)


def held_coating(**extra):
    h = HELD
    return dict(temperature=h["T"], partialPressure=h["p_i"],
                initialPartialPressure=h["p_i"], stickingProbability=h["s0"],
                siteDensity=h["Ns"], siteDensityScale=h["scale"], pulseDuration=1,
                **extra)


@pytest.fixture(scope="module")
def single(tmp_path_factory):
    case = column(tmp_path_factory.mktemp("single") / "case", [(1.5e-3, 2e-4, 2e-3)],
                  gravity=False, coating=held_coating(), **HELD_CELLS)
    run_app("ultrasonicDPMFoam", case)
    return case


def test_held_particle_coverage_is_first_order(single):
    """A particle alone in a uniform precursor: theta(t) = 1 - exp(-t/tau)
    at every step to 1e-6, tau = N_s c sqrt(2 pi m k T)/(s0 p_i) (about
    1 ms here), over three tau."""
    h = HELD
    t0 = tau(h["p_i"], h["T"], h["s0"], h["Ns"], h["scale"])
    rows = coverage_rows(single / "log.ultrasonicDPMFoam")
    assert len(rows) == round(HELD_CELLS["endTime"] / HELD_CELLS["deltaT"])
    expected = 1 - np.exp(-rows[:, 0] / t0)
    err = np.max(np.abs(rows[:, 1] - expected))
    print(f"tau {t0 * 1e3:.4f} ms, final coverage {rows[-1, 1]:.6f}, largest error {err:.2e}")
    assert err < 1e-6
    assert rows[-1, 1] > 0.9
    # the dimer's molar mass would give tau sqrt(2) longer
    assert np.max(np.abs(rows[:, 1] - (1 - np.exp(-rows[:, 0] / (math.sqrt(2) * t0))))) > 1e-2


R_P = 20e-6   # the template's particle radius


@pytest.fixture(scope="module")
def shadowed(tmp_path_factory):
    """A chain of three touching particles along x and one alone; each
    contact hides a hemisphere (capRadius = R): the chain's middle particle
    is hidden whole, its ends half."""
    gap = 2 * R_P - 5e-8        # 50 nm overlap
    chain = [(0.8e-3 + k * gap, 2e-4, 2e-3) for k in range(3)]
    alone = (2.2e-3, 2e-4, 2e-3)
    case = column(tmp_path_factory.mktemp("shadow") / "case", chain + [alone],
                  gravity=False, coating=held_coating(capRadius=R_P),
                  **{**HELD_CELLS, "writeInterval": HELD_CELLS["endTime"] / 2})
    run_app("ultrasonicDPMFoam", case)
    return case


def test_shadowed_particle_takes_up_nothing(shadowed):
    """Coverage at the end: the middle of the chain 0 (its two contacts hide
    its whole surface), the ends 1 - exp(-t/(2 tau)), the particle alone
    1 - exp(-t/tau), each to 1e-6."""
    h = HELD
    t_end = f"{HELD_CELLS['endTime']:g}"
    theta = cloud_field(shadowed, t_end, "coverage")
    ids = cloud_field(shadowed, t_end, "origId").astype(int)
    by_id = dict(zip(ids, theta))
    assert sorted(by_id) == [0, 1, 2, 3]
    t0 = tau(h["p_i"], h["T"], h["s0"], h["Ns"], h["scale"])
    t = HELD_CELLS["endTime"]
    print({k: round(v, 7) for k, v in by_id.items()}, f"free {1 - math.exp(-t / t0):.7f}")
    assert by_id[1] == 0.0
    assert by_id[0] == pytest.approx(1 - math.exp(-t / (2 * t0)), abs=1e-6)
    assert by_id[2] == pytest.approx(1 - math.exp(-t / (2 * t0)), abs=1e-6)
    assert by_id[3] == pytest.approx(1 - math.exp(-t / t0), abs=1e-6)
    # the copy beside the cloud's fields is the parcel's slot
    assert np.array_equal(theta, cloud_field(shadowed, t_end, "tTurb"))


# ------------------------------------------------------------ a small bed

# The base bed cut down: a 2 mm column of 0.2 mm cells, 120 particles, the
# left wall vibrating (the mesh moves); two 0.5 ms pulses with purges. The
# physical sites: the bed takes up a good part of what is fed
BED_PARAMS = dict(Lz=2e-3, vibratingHeight=1e-3, nzVibrating=5, nzAbove=5, nParticles=120,
                  amplitude=2e-6, frequency=20e3, meshMotion="dynamicMotionSolverFvMesh",
                  deltaT=1e-5, endTime=1.6e-3, writeInterval=8e-4)
BED_COATING = dict(partialPressure=10, pulseStart=1e-4, pulseDuration=5e-4, purgeDuration=5e-4,
                   pulses=2, stickingProbability=0.01, siteDensityScale=1, capRadius=1.27e-6)


def bed(dest: Path, **coating) -> Path:
    """The small bed at dest with its coating, written at 17 digits (a
    restart reads back the very doubles written)."""
    shutil.copytree(BED, dest, ignore=shutil.ignore_patterns("Allrun", "Allclean"))
    set_parameters(dest, **BED_PARAMS)
    cd = dest / "system" / "controlDict"
    cd.write_text(cd.read_text().replace("writePrecision  10;", "writePrecision  17;"))
    write_coating(dest, **{**BED_COATING, **coating})
    return dest


@pytest.fixture(scope="module")
def beds(tmp_path_factory):
    """The small bed run serially, on 2 ranks, serially with the coupling
    fields smoothed and serially in the barotropic gas (fbald run)."""
    from fbald import run as fbald_run
    root = tmp_path_factory.mktemp("bed")
    names = ("serial", "parallel", "smoothed", "barotropic")
    serial, parallel, smoothed, barotropic = (bed(root / name) for name in names)
    set_parameters(smoothed, couplingSmoothing="diffusion")
    set_parameters(barotropic, gasModel="barotropic")
    fbald_run.run_case(serial, progress=False)
    fbald_run.run_case(parallel, nprocs=2, progress=False)
    fbald_run.run_case(smoothed, progress=False)
    fbald_run.run_case(barotropic, progress=False)
    return {"serial": serial, "2 ranks": parallel, "smoothed": smoothed,
            "barotropic": barotropic}


@pytest.mark.parametrize("which", ["serial", "2 ranks", "smoothed", "barotropic"])
def test_precursor_balance_closes_every_step(beds, which):
    """fed = left + taken up + held in the gas at every step to 1e-8 of
    what was fed, while the wall vibrates, the pulse starts and stops and
    the bed takes up a tenth or more of it; with the coupling smoothing the
    sink is spread over its kernel and still balances; in the barotropic
    gas the volume flux carries the partial pressure as well."""
    case = beds[which]
    rows = balance_rows(case / "log.ultrasonicDPMFoam")
    assert len(rows) == round(BED_PARAMS["endTime"] / BED_PARAMS["deltaT"])
    fed, left, taken, held, start = rows[-1, 1:6]
    worst = np.max(np.abs(rows[:, 6]))
    print(f"{which}: fed {fed:.4e} kg, left {left:.4e}, taken {taken:.4e}, held {held:.4e}; "
          f"largest balance error {worst:.2e} of fed")
    assert start == 0.0
    # recomputed here from the logged totals
    closure = np.abs(rows[:, 1] - rows[:, 2] - rows[:, 3] - rows[:, 4]) / np.maximum(rows[:, 1], 1e-300)
    assert np.max(closure[rows[:, 1] > 0]) < 1e-8
    assert worst < 1e-8
    assert taken > 0.1 * fed and left > 0


def zero_coverage(case: Path, time: str) -> None:
    """Set every parcel's coverage slot (and its copy) at one written time to 0."""
    folder = case / time / "lagrangian" / "kinematicCloud"
    for name in ("tTurb", "coverage"):
        path = folder / name
        text = path.read_text()
        head, body = text[:text.index("}") + 1], text[text.index("}") + 1:]
        n = len(read_list(path))
        path.write_text(head + f"\n{n}\n(\n" + "\n".join(["0"] * n) + "\n)\n")


def test_restart_keeps_every_coverage(beds, tmp_path):
    """The serial bed restarted from its middle time ends with every
    particle's coverage (by origId) within 1e-6 of the uninterrupted run's
    (the restart rebuilds the DEM's neighbour lists, which sums the contact
    forces in another order: the trajectories part at round-off and the
    coverages by 1e-8 in 80 steps); the same restart with the coverages
    zeroed at the middle ends 1e-3 or more below it, so the coverage comes
    from the restart files."""
    from fbald import run as fbald_run
    serial = beds["serial"]
    mid, end = (f"{t:g}" for t in (BED_PARAMS["writeInterval"], BED_PARAMS["endTime"]))
    runs = {}
    for label in ("restart", "zeroed"):
        case = tmp_path / label
        shutil.copytree(serial, case, ignore=shutil.ignore_patterns(end, "log.*", "postProcessing"))
        if label == "zeroed":
            zero_coverage(case, mid)
        fbald_run.run_case(case, progress=False)
        assert f"Time = {mid}\n" not in (case / "log.ultrasonicDPMFoam").read_text()
        runs[label] = case

    def by_id(case):
        ids = cloud_field(case, end, "origId").astype(int)
        return dict(zip(ids, cloud_field(case, end, "coverage")))

    ref, restart, zeroed = by_id(serial), by_id(runs["restart"]), by_id(runs["zeroed"])
    assert sorted(ref) == sorted(restart) and len(ref) == BED_PARAMS["nParticles"]
    diff = max(abs(restart[k] - ref[k]) for k in ref)
    lost = min(ref[k] - zeroed[k] for k in ref)
    print(f"restart: largest coverage difference {diff:.3g}; zeroed restart: "
          f"smallest shortfall {lost:.3g}; mean coverage {np.mean(list(ref.values())):.4f}")
    assert diff < 1e-6
    assert lost > 1e-3


def test_restart_of_held_particles_is_exact(shadowed, tmp_path):
    """The shadowed particles restarted from the middle time (contacts from
    the restart's collision records, coverage from its files) end with
    coverages equal, bit for bit, to the uninterrupted run's."""
    mid, end = (f"{t:g}" for t in (HELD_CELLS["endTime"] / 2, HELD_CELLS["endTime"]))
    case = tmp_path / "restart"
    shutil.copytree(shadowed, case, ignore=shutil.ignore_patterns(end, "log.*", "postProcessing"))
    run_app("ultrasonicDPMFoam", case)
    assert f"Time = {mid}\n" not in (case / "log.ultrasonicDPMFoam").read_text()
    a, b = (cloud_field(c, end, "coverage") for c in (shadowed, case))
    ids = [cloud_field(c, end, "origId") for c in (shadowed, case)]
    assert np.array_equal(ids[0], ids[1])
    print("coverages", a, "restarted", b)
    assert np.array_equal(a, b) and a.max() > 0.5


def test_coverage_crosses_a_processor_boundary(tmp_path):
    """One particle shot across the boundary between two ranks through a
    uniform precursor: it ends on the other rank with the coverage of the
    free particle, 1 - exp(-t/tau), to 1e-6 (a coverage lost on the way
    would restart from 0 there)."""
    from fbald import run as fbald_run
    case = column(tmp_path / "case", [(0.4e-3, 2e-4, 2e-3)], gravity=False,
                  coating=held_coating(), **{**HELD_CELLS, "nx": 2})
    kc = case / "constant" / "kinematicCloudProperties"
    kc.write_text(kc.read_text().replace("U0              (0 0 0);", "U0              (3 0 0);"))
    cd = case / "system" / "controlDict"
    cd.write_text(cd.read_text().replace("maxParticleSpeed 1;", "maxParticleSpeed 10;"))
    fbald_run.run_case(case, nprocs=2, progress=False)
    end = f"{HELD_CELLS['endTime']:g}"
    on_rank = [len(read_list(case / f"processor{k}" / end / "lagrangian" / "kinematicCloud" / "origId"))
               if (case / f"processor{k}" / end / "lagrangian" / "kinematicCloud" / "origId").exists()
               else 0 for k in range(2)]
    h = HELD
    t0 = tau(h["p_i"], h["T"], h["s0"], h["Ns"], h["scale"])
    theta = cloud_field(case, end, "coverage")
    origin = cloud_field(case, end, "origProcId")
    print(f"parcels per rank at the end {on_rank}, injected on rank {origin}, coverage {theta}, "
          f"free {1 - math.exp(-HELD_CELLS['endTime'] / t0):.7f}")
    assert on_rank == [0, 1] and origin[0] == 0
    assert theta[0] == pytest.approx(1 - math.exp(-HELD_CELLS["endTime"] / t0), abs=1e-6)


@pytest.mark.parametrize("entry, value, words", [
    ("stickingProbability", 2, ["'stickingProbability' = 2", "(0, 1]"]),
    ("partialPressure", 2000, ["'partialPressure' = 2000", "[0, 1000)"]),
    ("siteDensityScale", 0, ["'siteDensityScale' = 0", "(0, 1]"]),
    ("pulses", 0, ["'pulses' = 0", "at least 1"]),
    ("inletPatches", "(nowhere)", ["'inletPatches'", "names no patch"]),
])
def test_bad_entry_is_refused_by_name(tmp_path, entry, value, words):
    """An entry out of its range stops the solver before the first step
    with a FatalIOError naming it and the range allowed; nothing is written."""
    from fbald.foam import FoamError
    case = column(tmp_path / "case", coating={entry: value}, nx=1, ny=1, endTime=1e-4)
    with pytest.raises(FoamError) as err:
        run_app("ultrasonicDPMFoam", case)
    text = str(err.value)
    assert "FOAM FATAL IO ERROR" in text and all(w in text for w in words), text
    assert "Time = " not in (case / "log.ultrasonicDPMFoam").read_text()
    assert sorted(p.name for p in case.iterdir() if p.name[0].isdigit()) == ["0"]


def test_unknown_coating_is_refused(tmp_path):
    from fbald.foam import FoamError
    case = column(tmp_path / "case", nx=1, ny=1, endTime=1e-4)
    (case / "constant" / "coatingProperties").write_text(
        HEADER.format(cls="dictionary", obj="coatingProperties") + "coating ald;\n")
    with pytest.raises(FoamError, match=r"Unknown coating ald; allowed: 2\s*\(\s*chemisorption\s+none\s*\)"):
        run_app("ultrasonicDPMFoam", case)


def test_inlet_follows_the_pulse_schedule(tmp_path):
    """Two 50 ms pulses from 50 ms with 50 ms purges: the inlet value
    written at each time is the schedule's (10 Pa inside a pulse, 0
    before, between and after)."""
    case = column(tmp_path / "case", nx=1, ny=1, deltaT=1e-3, endTime=0.25, writeInterval=0.01,
                  coating=dict(partialPressure=10, pulseStart=0.05, pulseDuration=0.05,
                               purgeDuration=0.05, pulses=2))
    run_app("ultrasonicDPMFoam", case)

    def schedule(t):
        s = t - 0.05
        k = math.floor(s / 0.1) if s >= 0 else -1
        return 10.0 if 0 <= k < 2 and s - 0.1 * k < 0.05 else 0.0

    for t in (0.04, 0.06, 0.09, 0.12, 0.16, 0.19, 0.22):
        text = (case / f"{t:g}" / "pPrecursor").read_text()
        m = re.search(r"inlet\s*\{[^}]*value\s+uniform\s+(" + FLOAT + r")", text)
        assert m, text[-800:]
        assert float(m.group(1)) == schedule(t), t
