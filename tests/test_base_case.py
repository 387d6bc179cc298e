# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The base fluidized bed at smoke size: it runs, balances and conserves.

Expected values come from the bed's own parameters, not from earlier runs:
the weight of the particles (minus buoyancy) over the cross-section, the
rate of change of the particles' momentum, and the count injected.
"""
import math

import numpy as np
import pytest

from base_case_tools import G, R_N2, TEMPLATE, pressure_drop, run_case
from fbald.foam import foam_command
from fbald.logs import cloud_history, fatal_errors, last_time
from fbald.parameters import read_parameters, set_parameters
from fbald.post.readers import read_cell_field

pytestmark = pytest.mark.foam


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    """The template at its default (smoke) size, and the same case without particles."""
    import shutil
    root = tmp_path_factory.mktemp("base")
    bed, gas = root / "bed", root / "gasOnly"
    shutil.copytree(TEMPLATE, bed)
    shutil.copytree(TEMPLATE, gas)
    cloud = gas / "constant" / "kinematicCloudProperties"
    cloud.write_text(cloud.read_text().replace("active          true;",
                                               "active          false;", 1))
    run_case(gas)
    log = run_case(bed)
    return bed, gas, log


def test_solver_starts():
    """The solver loads with the project's libraries and knows its options."""
    proc = foam_command("ultrasonicDPMFoam -help")
    assert proc.returncode == 0, proc.stderr
    assert "-cloud" in proc.stdout


def test_smoke_runs_to_end(smoke):
    bed, _, log = smoke
    p = read_parameters(bed)
    assert fatal_errors(log) == []
    assert log.read_text().rstrip().endswith("End")
    assert math.isclose(last_time(log), float(p["endTime"]), rel_tol=1e-9)


def test_pressure_drop_balances_bed_weight(smoke):
    """Bed pressure drop = (weight - buoyancy)/area, and = (W + dP/dt)/A.

    The gas-only run of the same case gives the pressure drop of the gas
    itself (wall friction and hydrostatics); the bed's part is the rest.
    Averaged over the second half of the run, once the bed is suspended.
    """
    bed, gas, log = smoke
    p = read_parameters(bed)
    rho_gas = p["pGas"] / (R_N2 * p["TGas"])
    area = p["Lx"] * p["Ly"]
    mass = p["nParticles"] * p["rhoParticle"] * math.pi / 6 * p["dParticle"] ** 3
    weight = mass * G * (1 - rho_gas / p["rhoParticle"])

    t, dp = pressure_drop(bed)
    _, dp_gas = pressure_drop(gas)
    assert dp_gas[-1] > 0
    t0, t1 = 0.5 * p["endTime"], p["endTime"]
    window = (t > t0) & (t <= t1 + 1e-12)
    dp_bed = dp[window].mean() - dp_gas[-1]

    hist = cloud_history(log)
    assert hist.parcels.iloc[-1] == p["nParticles"]
    i0, i1 = np.searchsorted(hist.time, [t0, t1])
    i1 = min(i1, len(hist) - 1)
    dPdt = (hist.Pz.iloc[i1] - hist.Pz.iloc[i0]) / (hist.time.iloc[i1] - hist.time.iloc[i0])

    print(f"bed dp {dp_bed:.5f} Pa: {dp_bed / (weight / area) - 1:+.2%} from W/A,"
          f" {dp_bed / ((weight + dPdt) / area) - 1:+.2%} from (W + dP/dt)/A")
    assert dp_bed == pytest.approx(weight / area, rel=0.10)
    assert dp_bed == pytest.approx((weight + dPdt) / area, rel=0.05)


@pytest.fixture(scope="module")
def smoothed(tmp_path_factory):
    """The smoke bed with the coupling fields smoothed (diffusion at the
    template's bandwidth)."""
    import shutil
    case = tmp_path_factory.mktemp("smoothed") / "bed"
    shutil.copytree(TEMPLATE, case)
    set_parameters(case, couplingSmoothing="diffusion")
    return case, run_case(case)


def test_smoothed_bed_balances_and_keeps_particle_volume(smoke, smoothed):
    """With smoothing the gas still carries the bed: pressure drop =
    (weight - buoyancy)/area within the unsmoothed bound, and the gas volume
    fraction holds every particle's volume, sum (1 - alpha) V = N pi d^3/6,
    to round-off (the smoothing moves volume, never loses it)."""
    case, log = smoothed
    _, gas, _ = smoke
    p = read_parameters(case)
    assert fatal_errors(log) == []
    assert "Coupling-field smoothing: diffusion" in log.read_text()
    rho_gas = p["pGas"] / (R_N2 * p["TGas"])
    area = p["Lx"] * p["Ly"]
    volume = p["nParticles"] * math.pi / 6 * p["dParticle"] ** 3
    weight = volume * p["rhoParticle"] * G * (1 - rho_gas / p["rhoParticle"])
    t, dp = pressure_drop(case)
    _, dp_gas = pressure_drop(gas)
    window = t > 0.5 * p["endTime"]
    dp_bed = dp[window].mean() - dp_gas[-1]
    print(f"smoothed bed dp {dp_bed:.5f} Pa: {dp_bed / (weight / area) - 1:+.2%} from W/A")
    assert dp_bed == pytest.approx(weight / area, rel=0.10)

    ncells = p["nx"] * p["ny"] * (p["nzVibrating"] + p["nzAbove"])
    cell = p["Lx"] * p["Ly"] * p["Lz"] / ncells
    last = f"{last_time(log):g}"
    alpha = read_cell_field(case, last, "alpha.gas", ncells)
    assert alpha.min() > 0.2, "alphacMin would clip the field"
    assert np.sum(1 - alpha) * cell == pytest.approx(volume, rel=1e-9)


@pytest.fixture(scope="module")
def elutriating(tmp_path_factory):
    """A short column at the paper's other inlet velocity: particles leave."""
    import shutil
    case = tmp_path_factory.mktemp("elutriation") / "bed"
    shutil.copytree(TEMPLATE, case)
    set_parameters(case, Lz=2e-3, vibratingHeight=1e-3, nzVibrating=5, nzAbove=5, Uinlet=0.4, nParticles=300, endTime=0.008,
                   writeInterval=0.004)
    return case, run_case(case)


def test_particles_conserved(elutriating):
    """present + left through the outlet = injected, with some leaving."""
    case, log = elutriating
    p = read_parameters(case)
    hist = cloud_history(log)
    assert fatal_errors(log) == []
    final = hist.iloc[-1]
    assert final.added == p["nParticles"]
    assert final.escaped > 0, "the test needs particles to leave"
    assert final.parcels + final.escaped == final.added
    # and at every step, not only at the end
    assert ((hist.parcels + hist.escaped) == hist.added).all()
