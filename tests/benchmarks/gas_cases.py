# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Gas-only cases on the bed's vibrating mesh: incompressible and compressible.

The bed's solver treats the gas as incompressible: the volume the wall
sweeps leaves the outlet in the same step. At 10-40 kHz the acoustic
wavelength c/f (c = sqrt(gamma R T) ~ 419 m/s) is 42-10 mm, against the 20 mm
column. This module builds two gas-only cases from templates/fluidizedBed on
the same mesh and the same ultrasonicWallDisplacement wall
(dynamicMotionSolverFvMesh), and runs them:

- ``incompressible``: the template itself with an empty cloud (no parcel
  injected), run by ultrasonicDPMFoam (the project's gas);
- ``barotropic``: the template with an empty cloud and its barotropic gas
  (the ideal gas linearized about pGas, n = gammaGas), run by
  ultrasonicDPMFoam: the project's compressible gas;
- ``compressible``: the template's mesh and wall motion with
  templates/compressibleGas on top (rhoPimpleFoam, nitrogen as a perfect
  gas at the bed's T, p and mu, the project's postProcessing/ monitors),
  the outlet either at fixed pressure or waveTransmissive
  (system/gasParameters).

Both take the same time step, set by the acoustic Courant number c dt/dx,
so the difference between them is the gas model alone (``steps_per_period``
runs one at a given step instead, e.g. the library's 10 per period). The
signal analysis is fbald.post.acoustics; ``window`` gives it the analysed
periods of a ``Setup``.
"""
from __future__ import annotations

import math
import resource
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fbald.foam import ROOT, run_app
from fbald.parameters import read_parameters, set_parameters, write_parameters
from fbald.post.acoustics import compressible, sound_speed

BED = ROOT / "templates" / "fluidizedBed"
GAS = ROOT / "templates" / "compressibleGas"

MODELS = ("incompressible", "compressible", "barotropic")
OUTLETS = ("fixedValue", "waveTransmissive")

#: Files the compressible case takes from the bed template: the mesh, the
#: wall motion and the parameters they read
SHARED = ("system/blockMeshDict", "system/caseParameters", "system/derivedParameters",
          "system/decomposeParDict", "constant/dynamicMeshDict", "0/pointDisplacement")


def smallest_cell(p: dict) -> float:
    """The template's smallest cell edge in x and z (ny=1 makes y the depth)."""
    return min(p["Lx"] / p["nx"], p["vibratingHeight"] / p["nzVibrating"],
               (p["Lz"] - p["vibratingHeight"]) / p["nzAbove"])


def acoustic_steps(p: dict, frequency: float, cfl: float) -> int:
    """Steps per period so that the acoustic Courant number c dt/dx <= cfl."""
    c = sound_speed(p["TGas"], p["RGas"], p["gammaGas"])
    return math.ceil(c / (frequency * cfl * smallest_cell(p)))


@dataclass
class Setup:
    """One comparison run: the wall motion, the time step and the outlet."""
    frequency: float
    amplitude: float = 20e-6
    periods: int = 8          # run length; the last ``analysed`` are analysed
    analysed: int = 4
    ramp: int = 2             # sin^2 ramp of the wall over the first periods
    cfl: float = 0.5          # acoustic Courant number c dt/dx
    outlet: str = "fixedValue"
    steps_per_period: int | None = None   # instead of the acoustic step (the library's: 10)
    time_scheme: str = "backward"         # of the barotropic gas (rhoPimpleFoam's: backward)
    wall_heat: str = "isothermal"         # rhoPimpleFoam's walls: isothermal or adiabatic

    def check(self) -> None:
        if not self.frequency > 0:
            raise ValueError(f"frequency {self.frequency}: must be > 0 Hz")
        if not self.amplitude > 0:
            raise ValueError(f"amplitude {self.amplitude}: must be > 0 m")
        if not 0 < self.analysed <= self.periods - self.ramp:
            raise ValueError(f"analysed {self.analysed}: must be 1 to periods - ramp "
                             f"({self.periods - self.ramp})")
        if not 0 < self.cfl <= 2:
            raise ValueError(f"cfl {self.cfl}: the acoustic Courant number must be in (0, 2]")
        if self.steps_per_period is not None and self.steps_per_period < 5:
            raise ValueError(f"steps_per_period {self.steps_per_period}: must be at least 5")
        if self.wall_heat not in ("isothermal", "adiabatic"):
            raise ValueError(f"wall_heat {self.wall_heat!r}: must be isothermal or adiabatic")
        if self.outlet not in OUTLETS:
            raise ValueError(f"outlet {self.outlet!r}: must be one of {', '.join(OUTLETS)}")

    @property
    def start(self) -> float:
        """Where the analysed periods start: the last ``analysed`` whole
        periods (less a thousandth of a period, so the first sample is out)."""
        return (self.periods - self.analysed + 1e-3) / self.frequency


def window(t, setup: Setup):
    """The samples of the analysed periods."""
    return t > setup.start


def bed_parameters(setup: Setup) -> dict:
    """The caseParameters both models share for ``setup``."""
    p = read_parameters(BED)
    n = setup.steps_per_period or acoustic_steps(dict(p, ny=1), setup.frequency, setup.cfl)
    dt = 1.0 / (setup.frequency * n)
    end = setup.periods / setup.frequency
    return dict(ny=1, amplitude=setup.amplitude, frequency=setup.frequency,
                vibrationStart=0.0, rampCycles=setup.ramp,
                meshMotion="dynamicMotionSolverFvMesh", deltaT=dt, endTime=end,
                writeInterval=end)


EMPTY_POSITIONS = """FoamFile
{
    version     2.0;
    format      ascii;
    class       vectorField;
    location    "constant";
    object      kinematicCloudPositions;
}

// no parcels: the gas alone
0
(
)
"""


def build(dest: Path | str, model: str, setup: Setup) -> Path:
    """Write a gas-only case of ``model`` for ``setup`` at dest (meshed)."""
    setup.check()
    if model not in MODELS:
        raise ValueError(f"model {model!r}: must be one of {', '.join(MODELS)}")
    dest = Path(dest)
    if dest.exists():
        raise FileExistsError(f"{dest} exists")
    params = bed_parameters(setup)
    if model in ("incompressible", "barotropic"):
        shutil.copytree(BED, dest, ignore=shutil.ignore_patterns("Allrun", "Allclean"))
        # the cloud stays active, as the solver always runs it, but holds no
        # parcel: its injector starts from no positions
        (dest / "constant" / "kinematicCloudPositions").write_text(EMPTY_POSITIONS)
        if model == "barotropic":
            base = read_parameters(BED)
            params.update(gasModel="barotropic", polytropicIndex=base["gammaGas"])
            add_monitor(dest, "axisProbes")
            set_time_scheme(dest, setup.time_scheme)
            if setup.outlet == "fixedValue":
                # the template's barotropic outlet is waveTransmissive
                pfile = dest / "0" / "p"
                pfile.write_text(pfile.read_text().replace("#ifeq $gasModel barotropic",
                                                           "#ifeq $gasModel none", 1))
    else:
        shutil.copytree(GAS, dest)
        for rel in SHARED:
            shutil.copy2(BED / rel, dest / rel)
        write_parameters(dest / "system" / "gasParameters", {"outletCondition": setup.outlet})
        if setup.wall_heat == "adiabatic":
            # no heat through the walls: the barotropic gas's physics (its
            # sound loses energy to the walls' viscous layers only)
            tfile = dest / "0" / "T"
            text = tfile.read_text()
            walls = '"(walls|vibratingWall)"\n    {\n        type            fixedValue;'
            if walls not in text:
                raise RuntimeError(f"{tfile}: no fixed-temperature walls to make adiabatic")
            tfile.write_text(text.replace(walls, '"(walls|vibratingWall)"\n    {\n'
                                                 '        type            zeroGradient;'))
    set_parameters(dest, **params)
    run_app("blockMesh", dest)
    return dest


def add_function(case: Path, name: str, include: str) -> None:
    """Add a function object, the dictionary file ``include``, to the
    case's functions."""
    control = case / "system" / "controlDict"
    entry = f'    {name} {{ #include "{include}" }}'
    control.write_text(control.read_text().replace("functions\n{", "functions\n{\n" + entry, 1))


def add_monitor(case: Path, name: str) -> None:
    """Add the project's postProcessing/<name> to the case's functions."""
    add_function(case, name, f"$FBALD_ROOT/postProcessing/{name}")


FLUX_MONITOR = """type            surfaceFieldValue;
libs            ("libfieldFunctionObjects.so");
regionType      patch;
name            {patch};
operation       sum;
fields          (phi.gas);
writeFields     false;
writeControl    timeStep;
writeInterval   1;
log             false;
"""


def add_flux_monitors(case: Path) -> None:
    """inletFlux and outletFlux: the gas's volume flux through each (m3/s)."""
    for patch in ("inlet", "outlet"):
        (case / "system" / f"{patch}Flux").write_text(FLUX_MONITOR.format(patch=patch))
        add_function(case, f"{patch}Flux", f"{patch}Flux")


def set_time_scheme(case: Path, scheme: str) -> None:
    if scheme not in ("Euler", "backward"):
        raise ValueError(f"time scheme {scheme!r}: must be Euler or backward")
    schemes = case / "system" / "fvSchemes"
    schemes.write_text(schemes.read_text().replace("default         Euler;",
                                                   f"default         {scheme};", 1))


def solver_of(case: Path | str) -> str:
    return "rhoPimpleFoam" if compressible(case) else "ultrasonicDPMFoam"


def run(case: Path | str) -> dict:
    """Run the case's solver; its wall and CPU time (s)."""
    case = Path(case)
    app = solver_of(case)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    run_app(app, case)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"solver": app, "wall_s": wall, "cpu_s": cpu}


# Closed column: the gas-only template case with every boundary a wall at
# rest, for the sound speed and the mass of a compressible gas

CLOSED_P = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      p;
}}
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform {p0};
boundaryField
{{
    ".*"
    {{
        type            fixedFluxPressure;
        value           uniform {p0};
    }}
}}
"""

CLOSED_U = """FoamFile
{
    version     2.0;
    format      ascii;
    class       volVectorField;
    object      U.gas;
}
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    // slip: the sound speed alone, without the walls' viscous layers
    // (which slow a 1 mm pulse in the 3 mm column by about 1 %)
    ".*"
    {
        type            slip;
    }
}
"""

PROBES = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      pulseProbes;
}}
type            probes;
libs            ("libsampling.so");
writeControl    timeStep;
writeInterval   1;
fields          (p);
probeLocations
(
{points}
);
"""


@dataclass
class Pulse:
    """A Gaussian pressure pulse in the closed column, the gas at rest."""
    polytropic_index: float = 1.4
    amplitude: float = 1.0        # Pa
    centre: float = 5e-3          # m above the bottom
    width: float = 1.5e-3         # standard deviation, m
    probes: tuple = (9e-3, 16e-3)  # probe heights on the axis, m
    end: float = 3.6e-5           # s
    cfl: float = 0.25             # acoustic Courant number c dt/dz


def closed_column(dest: Path | str, pulse: Pulse, time_scheme: str = "backward") -> Path:
    """The template's column (ny = 1), closed and still, with a pressure
    pulse: ultrasonicDPMFoam with the barotropic gas and an empty cloud."""
    dest = Path(dest)
    if dest.exists():
        raise FileExistsError(f"{dest} exists")
    shutil.copytree(BED, dest, ignore=shutil.ignore_patterns("Allrun", "Allclean"))
    (dest / "constant" / "kinematicCloudPositions").write_text(EMPTY_POSITIONS)
    p = read_parameters(dest)
    c = math.sqrt(pulse.polytropic_index * p["RGas"] * p["TGas"])
    dz = (p["Lz"] - p["vibratingHeight"]) / p["nzAbove"]
    dt = pulse.cfl * dz / c
    steps = math.ceil(pulse.end / dt)
    set_parameters(dest, ny=1, gasModel="barotropic", polytropicIndex=pulse.polytropic_index,
                   deltaT=pulse.end / steps, endTime=pulse.end, writeInterval=pulse.end)
    p = read_parameters(dest)
    rho = p["pGas"] / (p["RGas"] * p["TGas"])
    p0 = p["pOutlet"] / rho
    (dest / "0" / "U.gas").write_text(CLOSED_U)
    (dest / "0" / "p").write_text(CLOSED_P.format(p0=p0))
    x = p["Lx"] / 2
    points = "\n".join(f"    ({x} {p['Ly'] / 2} {z})" for z in pulse.probes)
    (dest / "system" / "pulseProbes").write_text(PROBES.format(points=points))
    add_function(dest, "pulseProbes", "pulseProbes")
    set_time_scheme(dest, time_scheme)
    run_app("blockMesh", dest)
    run_app("postProcess", dest, "-func", "writeCellCentres", "-time", "0")
    from foamlib import FoamFieldFile
    z = np.asarray(FoamFieldFile(dest / "0" / "Cz").internal_field)
    field = FoamFieldFile(dest / "0" / "p")
    field.internal_field = p0 + pulse.amplitude / rho * np.exp(
        -0.5 * ((z - pulse.centre) / pulse.width) ** 2)
    for name in ("C", "Cx", "Cy", "Cz", "V"):
        (dest / "0" / name).unlink(missing_ok=True)
    return dest
