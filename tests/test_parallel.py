# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The smoke bed on 2 MPI ranks (fbald run -np 2: decomposePar, mpirun,
reconstructPar) against the same bed run serially, with each gas model;
and the barotropic gas's bed against the incompressible one (the wall is at
rest, so the two gases must give the same bed).

A parallel run is not bit-identical to a serial one (the linear solvers sum
in another order, and the bed amplifies the difference), so the two are
compared as two realizations of the same bed: time averages over the second
half of the run, where the bed is suspended, must differ by less than K
standard errors of their difference. The standard errors come from each
run's own fluctuations (see the tests), not from a tolerance fitted to what
the runs gave. Particle conservation is exact: every injected particle is
on exactly one rank at every written time.
"""
import math
import shutil

import numpy as np
import pytest

from fbald import run as fbald_run
from fbald.logs import cloud_history, fatal_errors, last_time
from fbald.parameters import read_parameters, set_parameters
from fbald.post import readers
from fbald.post.contacts import coordination_numbers, contacts_from_records
from base_case_tools import G, R_N2, TEMPLATE, pressure_drop, run_case

pytestmark = pytest.mark.foam

RANKS = 2
# Two-sided bounds in standard errors of the difference of two independent
# runs. Pressure drop: the standard errors come from 10 batch means (9
# degrees of freedom), P(|t_9| > 4) = 3e-3. Coordination number: Poisson
# counting errors of ~100 contacts, close to normal, P(|z| > 3) = 2.7e-3.
K_DP = 4.0
K_CN = 3.0
BATCHES = 10


GASES = ("incompressible", "barotropic")


@pytest.fixture(scope="module")
def bed_runs(tmp_path_factory):
    """The template's smoke bed with a gas model, written every 0.5 ms,
    serial and on 2 ranks (run on first use)."""
    done = {}

    def runs_of(gas):
        if gas not in done:
            root = tmp_path_factory.mktemp(f"parallel_{gas}")
            serial, parallel = root / "serial", root / "parallel"
            shutil.copytree(TEMPLATE, serial)
            set_parameters(serial, writeInterval=5e-4, gasModel=gas)
            shutil.copytree(serial, parallel)
            run_case(serial)
            fbald_run.run_case(parallel, nprocs=RANKS, progress=False)
            done[gas] = (serial, parallel)
        return done[gas]
    return runs_of


@pytest.fixture(scope="module", params=GASES)
def runs(request, bed_runs):
    return bed_runs(request.param)


def rank_clouds(case, t):
    """The cloud of each processor folder at time t (the collision records
    are there: reconstructPar does not carry them to the case folder)."""
    return [readers.read_cloud(case / f"processor{k}", t) for k in range(RANKS)]


def joined(clouds):
    """(origProcId, origId, pair records) of the particles of several clouds."""
    proc = np.concatenate([c.particles.origProcId.to_numpy() for c in clouds])
    ids = np.concatenate([c.particles.origId.to_numpy() for c in clouds])
    return proc, ids, [r for c in clouds for r in c.records]


def whole_cloud(case, t, parallel):
    """(origProcId, origId) of every particle and its mean coordination number."""
    clouds = rank_clouds(case, t) if parallel else [readers.read_cloud(case, t)]
    proc, ids, records = joined(clouds)
    cn = coordination_numbers(contacts_from_records(proc, ids, records), len(ids))
    return proc, ids, cn.mean()


def second_half(case, folder=None):
    """The written times after half of the run (of ``folder``, default the case)."""
    end = read_parameters(case)["endTime"]
    return [t for t in readers.cloud_times(folder or case) if float(t) > 0.5 * end + 1e-12]


def test_parallel_run_reaches_the_end(runs):
    serial, parallel = runs
    log = parallel / "log.ultrasonicDPMFoam"
    assert fatal_errors(log) == []
    assert "nProcs : 2" in log.read_text()
    assert math.isclose(last_time(log), read_parameters(parallel)["endTime"], rel_tol=1e-9)
    # the bed is split across x (each rank holds part of it), not along z
    assert "(2 1 1)" in (parallel / "system" / "decomposeParDict").read_text()


def test_ranks_hold_whole_layers_and_equal_work(runs):
    """fbald run decomposes on the work (fbald.decomposition): each x layer
    of cells wholly on one rank, and the ranks' work at the start (the
    packing's particles plus GAS_CELL_WEIGHT a cell) equal to within the
    heaviest layer's."""
    from fbald.decomposition import GAS_CELL_WEIGHT
    _, parallel = runs
    assert "manual" in (parallel / "system" / "decomposeParDict").read_text()
    ranks = readers.read_list(parallel / "constant" / "cellDecomposition").astype(int)
    cc = readers.cell_centres(parallel)
    layer = np.unique(np.round(cc[:, 0], 12), return_inverse=True)[1]
    for k in np.unique(layer):
        assert len(np.unique(ranks[layer == k])) == 1, f"x layer {k} split"
    xyz = readers.read_list(parallel / "constant" / "kinematicCloudPositions", 3)
    edges = np.unique(np.round(cc[:, 0], 12))
    p_layer = np.searchsorted(0.5 * (edges[1:] + edges[:-1]), xyz[:, 0])
    w_layer = (np.bincount(p_layer, minlength=len(edges))
               + GAS_CELL_WEIGHT * np.bincount(layer, minlength=len(edges)))
    rank_of_layer = np.array([ranks[layer == k][0] for k in range(len(edges))])
    work = np.bincount(rank_of_layer, weights=w_layer, minlength=2)
    assert abs(work[0] - work[1]) <= w_layer.max(), work


def test_particles_conserved_across_ranks(runs):
    """At every written time each injected particle is on exactly one rank,
    both ranks hold particles, and the log's counts balance at every step."""
    _, parallel = runs
    n = int(read_parameters(parallel)["nParticles"])
    times = readers.cloud_times(parallel / "processor0")
    assert len(times) == 20
    for t in times:
        per_rank = [len(c.particles) for c in rank_clouds(parallel, t)]
        assert min(per_rank) > 0.25 * n, per_rank
        proc, ids, _ = whole_cloud(parallel, t, parallel=True)
        tags = set(zip(proc.tolist(), ids.tolist()))
        assert len(proc) == n and len(tags) == n, f"t = {t}: {len(proc)} particles, {len(tags)} distinct"
    hist = cloud_history(parallel / "log.ultrasonicDPMFoam")
    assert len(hist) == 1000 and hist.added.iloc[-1] == n
    assert ((hist.parcels + hist.escaped) == hist.added).all()


def batch_standard_error(y, batches=BATCHES):
    """Standard error of the mean of a correlated signal: the spread of the
    means of consecutive batches (each longer than the fluctuations)."""
    means = np.array([b.mean() for b in np.array_split(y, batches)])
    return means.std(ddof=1) / math.sqrt(batches)


def test_pressure_drop_agrees(runs):
    """Mean inlet-outlet pressure drop over the second half: serial and
    parallel differ by less than K_DP standard errors (batch means) of the
    difference of two independent runs. Batches of 50 steps (0.5 ms): the
    signal's autocorrelation is below 0.15 beyond a few steps."""
    means, errors = [], []
    for case in runs:
        t, dp = pressure_drop(case)
        end = read_parameters(case)["endTime"]
        y = dp[t > 0.5 * end]
        assert len(y) == 500
        means.append(y.mean())
        errors.append(batch_standard_error(y))
    bound = K_DP * math.hypot(*errors)
    # The check must resolve the bed: the bound is under a quarter of the
    # bed's (weight - buoyancy)/area, so a parallel run that lost one rank's
    # share of the bed (about half its weight) fails it.
    p = read_parameters(runs[0])
    rho_gas = p["pGas"] / (R_N2 * p["TGas"])
    mass = p["nParticles"] * p["rhoParticle"] * math.pi / 6 * p["dParticle"] ** 3
    bed = mass * G * (1 - rho_gas / p["rhoParticle"]) / (p["Lx"] * p["Ly"])
    assert bound < 0.25 * bed, (bound, bed)
    assert abs(means[1] - means[0]) < bound, (means, errors)


def test_coordination_number_agrees(runs):
    """Mean coordination number averaged over the written times of the
    second half. With M contacts among N particles, mean CN = 2M/N; two
    independent runs draw M as independent counts, so each time average
    carries the counting error sqrt(var M) = sqrt(M) (Poisson), giving
    SE = 2 sqrt(M)/N = sqrt(2 CN/N). It is not divided by the number of
    times: the bed's contacts persist across the 0.5 ms between writes."""
    serial, parallel = runs
    n = int(read_parameters(serial)["nParticles"])
    times = second_half(serial)
    assert len(times) == 10 and times == second_half(parallel, parallel / "processor0")
    cn_s = np.mean([whole_cloud(serial, t, parallel=False)[2] for t in times])
    cn_p = np.mean([whole_cloud(parallel, t, parallel=True)[2] for t in times])
    assert cn_s > 0.05, "the test needs contacts"
    bound = K_CN * math.hypot(math.sqrt(2 * cn_s / n), math.sqrt(2 * cn_p / n))
    assert abs(cn_p - cn_s) < bound, (cn_s, cn_p, bound)


def test_barotropic_gas_mass_balance_every_step(bed_runs):
    """The barotropic gas's mass (alphac rho over the cells) changes by what
    the inlet and outlet pass, at every step of the bed's run, serial and on
    2 ranks, to the solver's tolerance: the log's step imbalance, a fraction
    of the gas mass, under 1e-8."""
    for case in bed_runs("barotropic"):
        text = (case / "log.ultrasonicDPMFoam").read_text()
        imbalance = np.array([float(line.rsplit("=", 1)[1]) for line in text.splitlines()
                              if line.startswith("Gas mass = ")])
        assert len(imbalance) == 1000
        assert np.max(np.abs(imbalance)) < 1e-8, np.max(np.abs(imbalance))


def test_barotropic_bed_at_rest_is_the_incompressible_bed(bed_runs):
    """With the wall at rest (the limit of no vibration) the barotropic and
    the incompressible gas give the same bed: serial runs of each, compared
    as two realizations with the same bounds as serial against parallel
    (pressure drop within K_DP standard errors, mean coordination number
    within K_CN counting errors)."""
    inc, baro = bed_runs("incompressible")[0], bed_runs("barotropic")[0]
    means, errors = [], []
    for case in (inc, baro):
        t, dp = pressure_drop(case)
        y = dp[t > 0.5 * read_parameters(case)["endTime"]]
        means.append(y.mean())
        errors.append(batch_standard_error(y))
    assert abs(means[1] - means[0]) < K_DP * math.hypot(*errors), (means, errors)
    n = int(read_parameters(inc)["nParticles"])
    times = second_half(inc)
    cn = [np.mean([whole_cloud(case, t, parallel=False)[2] for t in times]) for case in (inc, baro)]
    bound = K_CN * math.hypot(*(math.sqrt(2 * c / n) for c in cn))
    assert cn[0] > 0.05, "the test needs contacts"
    assert abs(cn[1] - cn[0]) < bound, (cn, bound)


def contact_set(proc, ids, records):
    """The contact pairs as a set of ((origProcId, origId), (origProcId, origId))."""
    pairs = contacts_from_records(proc, ids, records)
    key = list(zip(proc.tolist(), ids.tolist()))
    return {tuple(sorted((key[i], key[j]))) for i, j in pairs}


def test_reconstructed_case_reads_the_ranks_records(runs):
    """reconstructPar leaves the collision records out of the case folder;
    read_cloud of the case takes them from the processor folders, so the
    reconstructed snapshot has exactly the contacts of the two ranks."""
    _, parallel = runs
    times = second_half(parallel, parallel / "processor0")
    for t in times:
        folder = parallel / t / "lagrangian" / readers.CLOUD
        assert not (folder / "collisionRecordsPairOrigIdOfOther").exists()
        whole = readers.read_cloud(parallel, t)
        assert whole.records is not None, t
        expect = contact_set(*joined(rank_clouds(parallel, t)))
        assert contact_set(*joined([whole])) == expect, t
    assert len(expect) > 0, "the test needs contacts"


@pytest.fixture(scope="module")
def elutriating_parallel(tmp_path_factory):
    """test_base_case's short column at 0.4 m/s, on 2 ranks: particles cross
    between the ranks and leave through the outlet."""
    case = tmp_path_factory.mktemp("elutriation_parallel") / "bed"
    shutil.copytree(TEMPLATE, case)
    set_parameters(case, Lz=2e-3, vibratingHeight=1e-3, nzVibrating=5, nzAbove=5, Uinlet=0.4,
                   nParticles=300, endTime=0.008, writeInterval=0.001)
    fbald_run.run_case(case, nprocs=RANKS, progress=False)
    return case


def test_particles_conserved_with_transfers_and_escapes(elutriating_parallel):
    case = elutriating_parallel
    n = int(read_parameters(case)["nParticles"])
    hist = cloud_history(case / "log.ultrasonicDPMFoam")
    assert fatal_errors(case / "log.ultrasonicDPMFoam") == []
    assert hist.added.iloc[-1] == n
    assert hist.escaped.iloc[-1] > 0, "the test needs particles to leave"
    assert ((hist.parcels + hist.escaped) == hist.added).all()
    moved = 0
    for t in readers.cloud_times(case / "processor0"):
        clouds = rank_clouds(case, t)
        moved += sum(int((c.particles.origProcId != k).sum()) for k, c in enumerate(clouds))
        tags = [(int(p), int(i)) for c in clouds
                for p, i in zip(c.particles.origProcId, c.particles.origId)]
        step = hist.iloc[np.argmin(abs(hist.time - float(t)))]
        assert len(tags) == len(set(tags)) == step.parcels
    assert moved > 0, "the test needs particles to cross between the ranks"
