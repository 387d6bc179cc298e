# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Speed against error: the sweeps of the knobs that trade run time for accuracy.

A sweep varies one knob of one bed (the library's 20 kHz / 20 um case at a
fidelity, with a packed start and a short window: a fluidization span, then
two vibration periods). The knobs: the DEM sub-step as a fraction of the
Rayleigh step (rayleighFraction) and its other bound, sub-steps per Hertz
impact (collisionResolutionSteps); fluid steps per vibration period (also
the coupling interval, below; run from two packing seeds); the mesh (nx, nz
scaled); the particle count (the bed scaled in depth); the fluidization
span; one-way against two-way coupling; the gas model; k-epsilon and the pressure-gradient
force; the cloud's cell-to-point weights on the moving mesh (renewed, or
those at rest); the model forms against the paper's choices (the JKR
convention, the distributor, the bed's absolute pressure); a second packing
seed (the sample's own spread, the noise
floor of every error). ``reference`` marks the finest point of a knob, the
one its errors are taken against (fbald.post.tradeoff).

What OpenFOAM v1912 does not offer is said, not faked
(fbald.post.tradeoff.NOT_AVAILABLE):
- a coupling interval: a transient run evolves the cloud once per fluid
  step, so the coupling interval is the fluid step (the steps-per-period
  sweep); the nearest real knob is the ``coupled`` flag, one-way (the gas
  does not feel the particles) against two-way coupling;
- slip-corrected drag: ErgunWenYuSlipDrag (libfbaldSlipDrag) against the
  template's continuum Ergun-WenYu drag, the slip run the reference.

This module only defines points and their parameters; sweep_cases.py writes
a point's case and sweep_runs.py runs it.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, field

from fbald import casegen
from fbald.post.tradeoff import NOISE

CASE = "f20kHz_A20um"


@dataclass
class Point:
    """One run of a sweep: parameter overrides and named file edits
    (sweep_cases.EDITS)."""
    knob: str
    label: str
    value: float | str
    params: dict = field(default_factory=dict)
    edits: tuple = ()
    reference: bool = False


#: Each bed: the fidelity it starts from and what the sweep changes in it.
#: The packed start (2 % gaps) gives cohesive contacts to measure; the
#: loose smoke lattice has none (CN = 0 throughout).
BEDS = {
    "smoke": dict(fidelity="smoke", params=dict(packingGap=0.02, vibrationStart=2e-3),
                  periods=2),
    "quick": dict(fidelity="quick", params=dict(), periods=2),
}


@functools.lru_cache(maxsize=None)
def library_case(fidelity: str) -> tuple:
    """(parameter items, the library's steps per period) of the sweep's case
    at a fidelity, checked; read once, as others edit the library while a
    sweep runs for minutes."""
    lib = casegen.load_library()
    p = casegen.case_parameters(lib, casegen.LIBRARY, CASE, fidelity)
    return tuple(p.items()), lib["generator"].get("stepsPerPeriod", 10)


def template():
    """The template folder the library's cases are made from."""
    return casegen.template_dir(casegen.load_library(), casegen.LIBRARY)


def bed_parameters(bed: str, over: dict) -> dict:
    """The case's full parameter set with the bed's and the point's overrides."""
    spec = BEDS[bed]
    items, default_steps = library_case(spec["fidelity"])
    p = dict(items)
    p.update(spec["params"])
    p.update({k: v for k, v in over.items() if k != "stepsPerPeriod"})
    steps = over.get("stepsPerPeriod", default_steps)
    f = float(p["frequency"])
    p["deltaT"] = 1.0 / (steps * f)
    p["endTime"] = p["vibrationStart"] + spec["periods"] / f
    p["writeInterval"] = over.get("writeInterval", p["endTime"])
    return p


def scaled_mesh(base: dict, factor: float) -> dict:
    return {k: int(round(factor * base[k])) for k in ("nx", "nzVibrating", "nzAbove")}


def points(bed: str, reduced: bool = False) -> list[Point]:
    """The sweeps of a bed; ``reduced`` keeps the points that decide the
    fidelity defaults (for the quick bed, whose runs cost minutes)."""
    base = bed_parameters(bed, {})
    out = []
    fractions = (0.05, 0.1, 0.2, 0.4) if reduced else (0.05, 0.1, 0.2, 0.3, 0.4)
    for f in fractions:
        out.append(Point("rayleighFraction", f"DEM sub-step {f:g} t_R", f,
                         {"rayleighFraction": f}, reference=f == min(fractions)))
    # the other bound on the sub-step: a Hertz impact resolved in N sub-steps,
    # which binds above ~0.2 t_R once particles move; at 0.4 t_R it alone
    # sets the sub-step
    resolutions = (24, 12, 6) if reduced else (48, 24, 12, 6)
    for n in resolutions:
        out.append(Point("collisionResolutionSteps", f"{n} sub-steps per impact at 0.4 t_R", n,
                         {"rayleighFraction": 0.4, "collisionResolutionSteps": n},
                         reference=n == max(resolutions)))
    steps = (5, 10, 20) if reduced else (5, 10, 20, 40)
    for s in steps:
        out.append(Point("stepsPerPeriod", f"{s} fluid steps per period", s,
                         {"stepsPerPeriod": s}, reference=s == max(steps)))
    if not reduced:
        # the same sweep from another packing: a shift that both seeds show
        # is the step's, not the sample's
        for s in (10, 20, 40):
            out.append(Point("stepsPerPeriod, seed 2", f"{s} fluid steps per period, seed 2", s,
                             {"stepsPerPeriod": s, "packingSeed": 2}, reference=s == 40))
    # the fluidization span before the wall starts (the steady window is its
    # second half): the packed lattice compacts and expands for milliseconds
    spans = sorted({base["vibrationStart"], 1e-3, 2e-3, 4e-3})
    if not reduced:
        for s in spans:
            out.append(Point("fluidization", f"fluidized {s * 1e3:g} ms before the wall starts", s,
                             {"vibrationStart": s}, reference=s == max(spans)))
    factors = (1.0, 1.5) if reduced else (0.6, 0.8, 1.0, 1.2, 1.5)
    for m in factors:
        mesh = scaled_mesh(base, m)
        out.append(Point("mesh", f"mesh x{m:g} ({mesh['nx']} x {mesh['nzVibrating']}"
                         f"+{mesh['nzAbove']} cells)", m, mesh, reference=m == max(factors)))
    if not reduced:
        # the bed scaled in depth (y): same height, mass per area and cells per side
        for k in (0.5, 1, 2):
            n = int(round(k * base["nParticles"]))
            ny = max(1, int(round(k * base["ny"])))
            out.append(Point("particles", f"{n} particles (depth x{k:g})", n,
                             {"nParticles": n, "Ly": k * base["Ly"], "ny": ny},
                             reference=k == 2))
    # slip: the paper's gas has Kn = 0.255, Cc = 1.67 (ErgunWenYuSlipDrag);
    # the fuller model is the reference
    out.append(Point("drag", "Ergun-Wen-Yu over the Cunningham factor", "slip",
                     edits=("slip_drag",), reference=True))
    out.append(Point("drag", "Ergun-Wen-Yu, continuum (default)", "continuum"))
    out.append(Point("coupling", "two-way coupling", "two-way", reference=True))
    out.append(Point("coupling", "one-way (coupled false)", "one-way", edits=("one_way",)))
    out.append(Point("models", "k-epsilon + pressure-gradient force", "RAS+pg",
                     {"simulationType": "RAS"}, reference=True))
    out.append(Point("models", "laminar + pressure-gradient force", "laminar+pg",
                     {"simulationType": "laminar"}))
    out.append(Point("models", "laminar, no pressure-gradient force", "laminar",
                     {"simulationType": "laminar"}, edits=("no_pressure_gradient",)))
    # the cloud's cell-to-point weights on the vibrating mesh: upstream
    # renews them at every motion (the reference), the default keeps those
    # of the mesh at rest
    out.append(Point("cellPointWeights", "cell-to-point weights renewed at every motion",
                     "moving", edits=("weights_moving",), reference=True))
    out.append(Point("cellPointWeights", "cell-to-point weights of the mesh at rest (default)",
                     "rest"))
    # model forms, each against the paper's choice: the JKR convention
    # (EDEM's one curve, the library's), the distributor (a wall for the
    # particles, the library's) and the bed's absolute pressure (800 Pa, the
    # paper fidelity's; smoke and quick keep the stated 1000 Pa)
    out.append(Point("JKR convention", "edem, EDEM's one-curve JKR (default)", "edem",
                     reference=True))
    out.append(Point("JKR convention", "hysteretic, the classical JKR loop", "hysteretic",
                     edits=("jkr_hysteretic",)))
    out.append(Point("distributor", "inlet a wall for the particles (default)", "solid",
                     reference=True))
    out.append(Point("distributor", "inlet open to the particles", "open",
                     edits=("open_distributor",)))
    out.append(Point("pressure", "gas at 800 Pa (the paper fidelity's)", 800.0,
                     {"pGas": 800.0}, reference=True))
    out.append(Point("pressure", f"gas at {base['pGas']:g} Pa (default)", float(base["pGas"])))
    # the gas: the study's ideal gas (the barotropic gas, adiabatic, the
    # library's for this case) against the isothermal index and the
    # incompressible gas
    out.append(Point("gas model", "barotropic, adiabatic n = gamma (default)", "barotropic",
                     {"gasModel": "barotropic", "polytropicIndex": float(base["gammaGas"])},
                     reference=True))
    out.append(Point("gas model", "barotropic, isothermal n = 1", "isothermal",
                     {"gasModel": "barotropic", "polytropicIndex": 1.0}))
    out.append(Point("gas model", "incompressible", "incompressible",
                     {"gasModel": "incompressible"}))
    # the spread of a different (seeded) start: errors below it are noise
    out.append(Point(NOISE, "packing seed 1 (default)", 1, reference=True))
    out.append(Point(NOISE, "packing seed 2", 2, {"packingSeed": 2}))
    return out
