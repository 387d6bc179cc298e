# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""A hard case of the gas: the barotropic gas on cells of 1.5 particle diameters.

At the study's 800 Pa the gas's kinematic viscosity is about 2e-3 m^2/s,
so on 60 um cells and the 5 us step of 20 kHz the viscous diffusion number
nu dt/h^2 is about 3 and the acoustic Courant number about 100. There the
PISO correctors converge slowly, and two of them leave an error that grows
from step to step (pressureCorrectors.H). The bed: 400 particles packed at
rest in a 0.9 x 0.4 x 2 mm column, smoothed coupling, 50 steps.

References, independent of the solver:
- a bed at rest with the template's inlet cannot drive the gas faster than
  the inlet's interstitial speed times a small factor: the Courant number
  stays below 5 U_in dt / (0.3 h) (a solid fraction of 0.7 at most);
- the gas mass balance of every step closes to round-off (1e-9 relative);
- with the correctors cut to PISO's two (maxPCorrectors 2) the same case
  breaks the bound or is stopped by the cloud health guard: the test can
  tell a stable run from an unstable one.
"""
from __future__ import annotations

import re

import numpy as np
import pytest

from fbald.foam import foam_command
from wall_cases import bed_case

pytestmark = pytest.mark.foam

D = 40e-6
H = 1.5 * D
DT = 5e-6
BED = dict(Lx=0.9e-3, Ly=0.4e-3, Lz=2e-3, vibratingHeight=1e-3, nx=15, ny=7,
           nzVibrating=17, nzAbove=16, nParticles=400, packingGap=0.02,
           gasModel="barotropic", pGas=800, couplingSmoothing="diffusion",
           amplitude=0.0, deltaT=DT, endTime=50 * DT, writeInterval=50 * DT)
U_INLET = 0.04   # the template's Uinlet
COURANT_BOUND = 5 * U_INLET * DT / (0.3 * H)


def run(dest, max_correctors=None):
    bed_case(dest, **BED)
    if max_correctors is not None:
        f = dest / "system" / "fvSolution"
        text = f.read_text()
        assert "nCorrectors     2;" in text
        f.write_text(text.replace("nCorrectors     2;",
                                  f"nCorrectors     2;\n    maxPCorrectors {max_correctors};"))
    proc = foam_command("ultrasonicDPMFoam > log.ultrasonicDPMFoam 2>&1", cwd=dest)
    return proc.returncode, (dest / "log.ultrasonicDPMFoam").read_text()


def courant_max(log: str) -> np.ndarray:
    return np.array([float(v) for v in re.findall(r"^Courant Number mean: \S+ max: (\S+)",
                                                  log, re.M)])


@pytest.fixture(scope="module")
def adaptive(tmp_path_factory):
    return run(tmp_path_factory.mktemp("fine") / "case")


def test_fine_cells_stay_at_the_inlets_speed(adaptive, record_property):
    rc, log = adaptive
    assert rc == 0, log[-2000:]
    co = courant_max(log)
    correctors = [int(v) for v in re.findall(r"^Pressure correctors: (\d+)", log, re.M)]
    record_property("outcome", f"fine cells: Courant max {co.max():.3g} "
                               f"(bound {COURANT_BOUND:.3g}), correctors {min(correctors)}"
                               f"-{max(correctors)} a step")
    assert len(co) == 50
    assert co.max() < COURANT_BOUND
    assert max(correctors) > 2   # the case needs more than PISO's two


def test_fine_cells_balance_the_gas_mass(adaptive):
    _, log = adaptive
    imbalance = np.array([float(v) for v in
                          re.findall(r"step imbalance = (\S+)$", log, re.M)])
    assert len(imbalance) == 50
    assert np.abs(imbalance).max() < 1e-9


def test_two_correctors_are_unstable_on_fine_cells(tmp_path):
    rc, log = run(tmp_path / "case", max_correctors=2)
    co = courant_max(log)
    stopped = rc != 0 and "maxParticleSpeed" in log
    assert stopped or co.max() > COURANT_BOUND
