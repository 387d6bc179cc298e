# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Checks of a case's parameters before anything is written.

Every parameter of system/caseParameters has a type, a unit and a range
here; then the checks that involve several of them (amplitude against the
wall cell, time step against the period, the particles against the box).
A failed check is one line: the parameter, its value and what is allowed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from . import scene
from .packing import lattice_bed

INF = math.inf


@dataclass(frozen=True)
class Spec:
    kind: type            # float, int or str
    unit: str
    lo: float = -INF
    hi: float = INF
    lo_open: bool = False
    hi_open: bool = False
    allowed: tuple = ()   # for str parameters

    def describe(self) -> str:
        if self.kind is str:
            return "one of " + ", ".join(self.allowed)
        left = "(" if self.lo_open or self.lo == -INF else "["
        right = ")" if self.hi_open or self.hi == INF else "]"
        lo = "-inf" if self.lo == -INF else f"{self.lo:g}"
        hi = "inf" if self.hi == INF else f"{self.hi:g}"
        kind = "an integer" if self.kind is int else "a number"
        unit = f" {self.unit}" if self.unit else ""
        return f"{kind} in {left}{lo}, {hi}{right}{unit}"


def pos(unit):
    return Spec(float, unit, 0, INF, lo_open=True)


SPECS: dict[str, Spec] = {
    "Lx": pos("m"), "Ly": pos("m"), "Lz": pos("m"),
    "nx": Spec(int, "", 1), "ny": Spec(int, "", 1),
    "nzVibrating": Spec(int, "", 1), "nzAbove": Spec(int, "", 1),
    "vibratingHeight": pos("m"),
    "amplitude": Spec(float, "m", 0),
    "frequency": pos("Hz"),
    "vibrationStart": Spec(float, "s", 0),
    "rampCycles": Spec(float, "", 0),
    "maxCellFraction": Spec(float, "", 0, 1, lo_open=True),
    "meshMotion": Spec(str, "", allowed=("staticFvMesh", "dynamicMotionSolverFvMesh")),
    "simulationType": Spec(str, "", allowed=("laminar", "RAS")),
    "pGas": pos("Pa"), "TGas": pos("K"), "muGas": pos("Pa s"),
    "RGas": pos("J/kg/K"), "gammaGas": Spec(float, "", 1, lo_open=True),
    "gasModel": Spec(str, "", allowed=("incompressible", "barotropic")),
    "polytropicIndex": Spec(float, "", 1, 5 / 3),
    "outletFarField": pos("m"),
    "Uinlet": Spec(float, "m/s", 0),
    "pOutlet": Spec(float, "Pa"),
    "dParticle": pos("m"), "rhoParticle": pos("kg/m3"),
    "youngsModulus": pos("Pa"),
    "poissonsRatio": Spec(float, "", -1, 0.5, lo_open=True, hi_open=True),
    "restitution": Spec(float, "", 0, 1, lo_open=True),
    "friction": Spec(float, "", 0),
    "rollingFriction": Spec(float, "", 0),
    "surfaceEnergy": Spec(float, "J/m2", 0),
    "wallSurfaceEnergy": Spec(float, "J/m2", 0),
    "rayleighFraction": Spec(float, "", 0, 1, lo_open=True),
    "collisionResolutionSteps": pos(""),
    "nParticles": Spec(int, "", 1),
    "packingGap": Spec(float, "", 0, 1, lo_open=True, hi_open=True),
    "packingSeed": Spec(int, "", 0),
    "packingVacancies": Spec(float, "", 0, 0.5, hi_open=True),
    "couplingSmoothing": Spec(str, "", allowed=("none", "diffusion")),
    "smoothingBandwidth": Spec(float, "particle diameters", 0, 20, lo_open=True),
    "coating": Spec(str, "", allowed=("none", "chemisorption")),
    "precursorPressure": Spec(float, "Pa", 0),
    "pulseStart": Spec(float, "s", 0),
    "pulseDuration": pos("s"),
    "purgeDuration": Spec(float, "s", 0),
    "pulses": Spec(int, "", 1),
    "stickingProbability": Spec(float, "", 0, 1, lo_open=True),
    "siteDensity": Spec(float, "1/m2", 0, 1e20, lo_open=True),
    "siteDensityScale": Spec(float, "", 0, 1, lo_open=True),
    "deltaT": pos("s"), "endTime": pos("s"), "writeInterval": pos("s"),
}


class ParameterError(ValueError):
    """One bad parameter: the message is the one line to print."""


def fail(name, value, allowed):
    raise ParameterError(f"{name} = {value!r}: must be {allowed}")


def check_value(name: str, value, spec: Spec):
    if spec.kind is str:
        if not isinstance(value, str) or value not in spec.allowed:
            fail(name, value, spec.describe())
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        fail(name, value, spec.describe())
    if spec.kind is int and not isinstance(value, int):
        fail(name, value, spec.describe())
    if not math.isfinite(value):
        fail(name, value, spec.describe())
    below = value <= spec.lo if spec.lo_open else value < spec.lo
    above = value >= spec.hi if spec.hi_open else value > spec.hi
    if below or above:
        fail(name, value, spec.describe())


def check(p: dict) -> None:
    """Raise ParameterError on the first bad parameter of a full parameter set."""
    for name in p:
        if name not in SPECS:
            raise ParameterError(f"{name} = {p[name]!r}: not a parameter "
                                 f"(known: {', '.join(sorted(SPECS))})")
    for name, spec in SPECS.items():
        if name not in p:
            raise ParameterError(f"{name}: missing (must be {spec.describe()})")
        check_value(name, p[name], spec)

    # Consistency
    if p["vibratingHeight"] >= p["Lz"]:
        fail("vibratingHeight", p["vibratingHeight"], f"below Lz = {p['Lz']:g} m")
    if p["dParticle"] >= min(p["Lx"], p["Ly"]):
        fail("dParticle", p["dParticle"], f"below the box's smallest side {min(p['Lx'], p['Ly']):g} m")
    if p["precursorPressure"] >= p["pGas"]:
        fail("precursorPressure", p["precursorPressure"],
             f"below pGas = {p['pGas']:g} Pa (a trace in the carrier)")
    vib = p["amplitude"] > 0
    motion = "dynamicMotionSolverFvMesh" if vib else "staticFvMesh"
    if p["meshMotion"] != motion:
        fail("meshMotion", p["meshMotion"],
             f"{motion} for amplitude = {p['amplitude']:g} m")
    wall_cell = p["Lx"] / p["nx"]
    limit = p["maxCellFraction"] * wall_cell
    if p["amplitude"] > limit:
        fail("amplitude", p["amplitude"],
             f"in [0, {limit:g}] m: maxCellFraction {p['maxCellFraction']:g} of the "
             f"wall cell {wall_cell:g} m (Lx/nx)")
    if vib:
        steps = 1 / (p["frequency"] * p["deltaT"])
        if steps < scene.MIN_STEPS_PER_PERIOD * (1 - 1e-9):
            fail("deltaT", p["deltaT"],
                 f"at most {1 / (scene.MIN_STEPS_PER_PERIOD * p['frequency']):g} s: "
                 f"{scene.MIN_STEPS_PER_PERIOD} steps per period at {p['frequency']:g} Hz "
                 f"(now {steps:.3g})")
        if p["vibrationStart"] >= p["endTime"]:
            fail("vibrationStart", p["vibrationStart"], f"before endTime = {p['endTime']:g} s")
    if p["writeInterval"] > p["endTime"]:
        fail("writeInterval", p["writeInterval"], f"at most endTime = {p['endTime']:g} s")
    if p["deltaT"] > p["writeInterval"]:
        fail("deltaT", p["deltaT"], f"at most writeInterval = {p['writeInterval']:g} s")
    for name, span, unit in (("writeInterval", p["writeInterval"], "deltaT"),
                             ("endTime", p["endTime"], "writeInterval")):
        ratio = span / p[unit]
        if abs(ratio - round(ratio)) > 1e-6 * ratio:
            fail(name, p[name], f"a whole number of {unit} = {p[unit]:g} s (now {ratio:.6g})")
    n, _ = scene.numbers(p)
    if n["dtDEM/t_R"].value > scene.MAX_DEM_RAYLEIGH:
        fail("rayleighFraction", p["rayleighFraction"],
             f"such that the DEM sub-step is at most {scene.MAX_DEM_RAYLEIGH} Rayleigh steps")
    try:
        lattice_bed(p["nParticles"], p["dParticle"], (p["Lx"], p["Ly"], p["Lz"]),
                    p["packingGap"], p["packingSeed"], p.get("packingVacancies", 0.0))
    except ValueError as err:
        fail("nParticles", p["nParticles"], f"a count whose lattice fits the box ({err})")
