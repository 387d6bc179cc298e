# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The scene of a case: its dimensionless numbers and the modelling choices
they imply, computed from the case's parameters (system/caseParameters).

Conventions (doc/physics.md, "The scene's rules"):
- the gas is an ideal gas of the case's RGas and gammaGas (nitrogen);
- the mean free path is the hard-sphere (Chapman-Enskog) one,
  lambda = mu/p sqrt(pi R T / 2); Kn = lambda/d;
- the slip (Cunningham) factor is Cc = 1 + Kn (2.514 + 0.8 exp(-0.55/Kn))
  (Davies' coefficients written with Kn = lambda/d);
- cohesion is the largest tension of eq 11 as printed, 3 pi gamma R*,
  R* = R/2 for equal spheres (pairHertzMindlinJKR uses the same);
- the Rayleigh step is pi R sqrt(rho/G)/(0.1631 nu + 0.8766), and the DEM
  sub-step is what ultrasonicDPMFoam takes: the fluid step split into
  ceil(dt/(rayleighFraction t_R)) sub-cycles.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

G = 9.81

#: Thresholds behind the choices
RE_LAMINAR = 2000.0      # bed (channel) Reynolds number below which the flow is laminar
MACH_INCOMPRESSIBLE = 0.3
SLIP_MATTERS = 0.05      # Cc - 1 above which continuum drag is off by more than 5 %
MIN_STEPS_PER_PERIOD = 10
SIGNAL_STEPS_PER_PERIOD = 40  # barotropic pressure at f within 5 % (backward, measured)
MAX_DEM_RAYLEIGH = 0.3   # the solver's maxDEMRayleighRatio default
HELMHOLTZ_COMPACT = 0.3  # k Lz below which the column's gas moves as one (incompressible)
ACOUSTIC_ERROR = 0.10    # measured incompressible error (at f) that is still adequate
PRANDTL = 0.72           # nitrogen's Prandtl number, for its thermal diffusivity


@dataclass
class Number:
    symbol: str
    value: float
    meaning: str


def numbers(p: dict) -> dict[str, Number]:
    """The case's dimensionless numbers (and the few dimensional ones they need)."""
    d, rho_p = p["dParticle"], p["rhoParticle"]
    mu, T, pg = p["muGas"], p["TGas"], p["pGas"]
    U, Lx, nx = p["Uinlet"], p["Lx"], p["nx"]
    f, A, dt = p["frequency"], p["amplitude"], p["deltaT"]
    E, nu = p["youngsModulus"], p["poissonsRatio"]
    R = d / 2

    R_gas, gamma = p["RGas"], p["gammaGas"]
    rho_g = pg / (R_gas * T)
    nu_g = mu / rho_g
    m = rho_p * math.pi * d**3 / 6
    tau_p = rho_p * d**2 / (18 * mu)
    lam = mu / pg * math.sqrt(math.pi * R_gas * T / 2)
    kn = lam / d
    cc = 1 + kn * (2.514 + 0.8 * math.exp(-0.55 / kn))
    c = math.sqrt(gamma * R_gas * T)
    omega = 2 * math.pi * f
    u_wall = omega * A
    delta = math.sqrt(2 * nu_g / omega)
    dx = Lx / nx
    cohesion = 3 * math.pi * p["surfaceEnergy"] * (R / 2)
    weight = m * G
    Gmod = E / (2 * (1 + nu))
    t_r = math.pi * R * math.sqrt(rho_p / Gmod) / (0.1631 * nu + 0.8766)
    n_sub = max(1, math.ceil(dt / (p["rayleighFraction"] * t_r)))
    v_t = tau_p * G * (1 - rho_g / rho_p)

    out = [
        Number("Re_p", U * d / nu_g, "particle Reynolds number, U d / nu (Stokes regime below 1)"),
        Number("Re_bed", U * Lx / nu_g, "bed Reynolds number, U Lx / nu"),
        Number("St", tau_p * U / d, "Stokes number, tau_p U / d with tau_p = rho_p d^2 / (18 mu)"),
        Number("St_vib", tau_p * omega, "vibration Stokes number, tau_p omega"),
        Number("Kn", kn, "Knudsen number, lambda / d, lambda = mu/p sqrt(pi R T / 2)"),
        Number("Cc", cc, "slip (Cunningham) factor: continuum drag / slip drag"),
        Number("Bo_c", cohesion / weight, "cohesion / weight, 3 pi gamma R* / (m g)"),
        Number("Ma_wall", u_wall / c, "wall Mach number, 2 pi f A / c"),
        Number("He", omega * p["Lz"] / c, "Helmholtz number k Lz = 2 pi f Lz / c = 2 pi Lz / "
               f"wavelength (the column is acoustically compact below ~{HELMHOLTZ_COMPACT:g})"),
        Number("delta/dx", delta / dx, "Stokes layer sqrt(2 nu / omega) / first cell width"),
        Number("N_period", 1 / (f * dt), "fluid steps per vibration period, 1 / (f deltaT)"),
        Number("dtDEM/t_R", dt / n_sub / t_r, "DEM sub-step / Rayleigh step"),
        Number("dx/d", dx / d, "cell width / particle diameter"),
        Number("A/dx", A / dx, "amplitude / wall cell width (the BC refuses > maxCellFraction)"),
    ]
    table = {n.symbol: n for n in out}
    # dimensional companions, for the reasons
    extra = dict(rho_g=rho_g, nu_g=nu_g, lam=lam, tau_p=tau_p, c=c, u_wall=u_wall,
                 delta=delta, dx=dx, t_r=t_r, n_sub=n_sub, dt_dem=dt / n_sub,
                 v_t=v_t, v_t_slip=v_t * cc, cohesion=cohesion, weight=weight,
                 wavelength=c / f)
    return table, extra


@dataclass
class Choice:
    topic: str
    choice: str
    reason: str


def choices(p: dict) -> list[Choice]:
    """Modelling choices the numbers imply, each with its reason."""
    n, x = numbers(p)
    vib = p["amplitude"] > 0
    out = []
    re_bed, re_p = n["Re_bed"].value, n["Re_p"].value
    if re_bed < RE_LAMINAR:
        out.append(Choice("turbulence", "laminar",
                          f"Re_bed = {re_bed:.3g} and Re_p = {re_p:.2g}, far below ~{RE_LAMINAR:g}: "
                          "no turbulence to model; k-epsilon (simulationType RAS, the paper's "
                          "choice) stays selectable"))
    else:
        out.append(Choice("turbulence", "RAS", f"Re_bed = {re_bed:.3g} above ~{RE_LAMINAR:g}: "
                          "standard k-epsilon"))
    ma = n["Ma_wall"].value
    out.append(Choice("compressibility", "incompressible" if ma < MACH_INCOMPRESSIBLE else "compressible",
                      f"wall Mach number {ma:.2g} (density changes ~Ma^2 = {ma**2:.1g}); the acoustic "
                      f"wavelength c/f = {x['wavelength']*1e3:.3g} mm" if vib else
                      "no wall motion; gas speeds ~ Uinlet, Mach ~ "
                      f"{p['Uinlet']/x['c']:.1g}"))
    if vib:
        out.append(acoustics(p, n["He"].value, x["wavelength"]))
    out.append(gas(p, n["He"].value if vib else 0.0))
    if vib:
        out.append(polytropic(p))
    cc = n["Cc"].value
    out.append(Choice("drag", "slip correction matters" if cc - 1 > SLIP_MATTERS else "continuum drag",
                      f"Kn = {n['Kn'].value:.2g}, Cc = {cc:.3g}: continuum drag overestimates the "
                      f"gas force {cc:.2f} times; terminal velocity {x['v_t']*100:.2g} cm/s "
                      f"(Stokes), {x['v_t_slip']*100:.2g} cm/s with slip, against "
                      f"Uinlet {p['Uinlet']*100:.3g} cm/s. The template's continuum "
                      "Ergun-WenYu drag (as the paper's) has no slip correction; "
                      "ErgunWenYuSlipDrag in particleForces divides it by Cc"))
    if vib:
        r = n["delta/dx"].value
        out.append(Choice("near-wall mesh", "resolved" if r >= 2 else "under-resolved",
                          f"Stokes layer {x['delta']*1e3:.3g} mm = {r:.2g} first cells: "
                          + ("resolved" if r >= 2 else
                             "the oscillating gas layer needs cells graded toward the wall "
                             "(the gmsh path)")))
        k = n["N_period"].value
        signal = ("" if p.get("gasModel") != "barotropic" else
                  f"; the barotropic gas's pressure signal at f needs about "
                  f"{SIGNAL_STEPS_PER_PERIOD} steps per period with the backward scheme to be "
                  "within 5 % (14-38 % off at 10 Euler steps; "
                  "tests/benchmarks/results/compressible_gas.md), the particle statistics do not")
        out.append(Choice("fluid step", "ok" if k >= MIN_STEPS_PER_PERIOD else "too coarse",
                          f"{k:.3g} steps per period (at least {MIN_STEPS_PER_PERIOD})" + signal))
    q = n["dtDEM/t_R"].value
    out.append(Choice("DEM step", "ok" if q <= MAX_DEM_RAYLEIGH else "too coarse",
                      f"sub-step {x['dt_dem']:.3g} s = {q:.2g} Rayleigh steps ({x['t_r']:.3g} s), "
                      f"{x['n_sub']} sub-cycles per fluid step; limit {MAX_DEM_RAYLEIGH}"))
    dxd = n["dx/d"].value
    out.append(Choice("CFD-DEM averaging", "ok" if dxd >= 3 else "cells too small",
                      f"cells {dxd:.3g} particle diameters wide (unresolved CFD-DEM needs >~ 3)"))
    bo = n["Bo_c"].value
    out.append(Choice("cohesion", "cohesive (Geldart C-like)" if bo > 1 else "free-flowing",
                      f"largest JKR tension 3 pi gamma R* = {x['cohesion']:.3g} N = {bo:.3g} weights "
                      f"(the paper's 1.5 pi gamma R* convention gives {bo/2:.3g})"))
    return out


def acoustics(p: dict, he: float, wavelength: float, table=None) -> Choice:
    """Is the incompressible gas adequate for the case's wall frequency?

    From the Helmholtz number alone when the column is compact; otherwise
    from the measured table (fbald.tables.compressible_gas: the row nearest
    in frequency, against the waveTransmissive outlet, the reactor's), when
    it exists."""
    from . import tables

    head = (f"wavelength c/f = {wavelength*1e3:.3g} mm against the column's Lz = "
            f"{p['Lz']*1e3:.3g} mm, k Lz = {he:.2g}")
    if he < HELMHOLTZ_COMPACT:
        return Choice("acoustics", "incompressible adequate",
                      f"{head}: the column is compact, its gas moves as one")
    rows = tables.compressible_gas() if table is None else table
    row = tables.nearest(rows, float(p["frequency"]), "waveTransmissive")
    if row is None:
        return Choice("acoustics", "suspect (unmeasured)",
                      f"{head} (>= {HELMHOLTZ_COMPACT:g}): sound takes {he / (2 * math.pi):.2g} "
                      "of a period to cross the column, which the incompressible gas makes "
                      "instantaneous; tests/benchmarks/compressible_gas.py measures the error")
    fixed = tables.nearest(rows, float(p["frequency"]), "fixedValue")
    u_err, dp = row["ux_wall_error"], row["dp_ratio"]
    u_ok = u_err <= ACOUSTIC_ERROR
    p_ok = abs(dp - 1) <= ACOUSTIC_ERROR
    choice = ("incompressible adequate" if u_ok and p_ok else
              "incompressible: velocity" if u_ok else
              "compressible needed")
    where = (f"measured at {row['frequency_Hz']/1e3:g} kHz, {row['amplitude_m']*1e6:g} um on the "
             f"{row['Lz_m']*1e3:.3g} mm template column (k Lz {row['helmholtz_kLz']:.2g}; "
             "fbald/data/compressible_gas.csv)")
    verdict = (f"the incompressible gas is {'adequate' if u_ok else 'not adequate'} for the "
               f"near-wall gas velocity (off by {u_err:.0%} in the first cells, amplitude and "
               f"phase; {row['ux_line_error']:.0%} along x at mid height, gasLineX"
               + (f"; {row['ux_wall_error_inc10']:.0%} at the library's 10 steps per period, "
                  "mostly the half-step lag of the wall velocity"
                  if "ux_wall_error_inc10" in row else "")
               + ") and "
               f"{'adequate' if p_ok else 'not adequate'} for the pressure signal (inlet-outlet "
               f"dp amplitude {dp:.3g} x the compressible gas's"
               + (f", {fixed['dp_ratio']:.3g} x with a fixed-pressure outlet" if fixed else "")
               + f"); limit {ACOUSTIC_ERROR:.0%}")
    return Choice("acoustics", choice, f"{head}; {where}: {verdict}")


def gas(p: dict, he: float) -> Choice:
    """The gas model: barotropic where the column is not acoustically compact
    (the pressure signal, Fig. 4a, needs the sound's travel), else
    incompressible."""
    if p["amplitude"] > 0 and he >= HELMHOLTZ_COMPACT:
        return Choice("gas model", "barotropic",
                      f"k Lz = {he:.2g} >= {HELMHOLTZ_COMPACT:g}: the wall's sound takes "
                      f"{he / (2 * math.pi):.2g} of a period to cross the column and rings in it; "
                      "an incompressible gas makes the column move as one and overstates the "
                      "pressure swing (tests/benchmarks/results/compressible_gas.md); "
                      "gasModel incompressible stays selectable")
    why = ("no wall motion: the gas speeds are ~Uinlet and the pressure follows the bed's "
           "weight" if p["amplitude"] <= 0 else
           f"k Lz = {he:.2g} < {HELMHOLTZ_COMPACT:g}: the column is compact, its gas moves as one")
    return Choice("gas model", "incompressible", why)


def thermal_depth(p: dict) -> float:
    """Thermal penetration depth sqrt(2 alpha / omega) of the gas at the wall
    frequency; the thermal diffusivity k / (rho cp) is nu / Pr."""
    rho = p["pGas"] / (p["RGas"] * p["TGas"])
    alpha = p["muGas"] / (PRANDTL * rho)
    return math.sqrt(2 * alpha / (2 * math.pi * p["frequency"]))


def polytropic(p: dict) -> Choice:
    """The barotropic gas's polytropic index: adiabatic (gamma) where the sound
    lives in free gas wider than the thermal penetration depth; the bed's gas
    (pores of ~d) would be isothermal, but it holds little of the column."""
    delta = thermal_depth(p)
    return Choice("polytropic index", f"gamma = {p['gammaGas']:g} (adiabatic)",
                  f"thermal penetration depth {delta*1e3:.2g} mm at {p['frequency']/1e3:g} kHz "
                  f"against the column's {p['Lx']*1e3:.3g} mm width: the free gas above the bed, "
                  "where the sound travels, cannot exchange heat within a period; in the bed the "
                  f"pores (~{p['dParticle']*1e6:.3g} um) are much narrower, isothermal there "
                  "(polytropicIndex 1)")


def gas_model(p: dict) -> str:
    """The gas model the numbers pick: 'incompressible' or 'barotropic'."""
    n, _ = numbers(p)
    return gas(p, n["He"].value).choice


def simulation_type(p: dict) -> str:
    """The gas model the numbers pick: 'laminar' or 'RAS'."""
    return next(c.choice for c in choices(p) if c.topic == "turbulence")


def report(p: dict, name: str = "") -> str:
    """The scene as text: the numbers, then the choices."""
    n, _ = numbers(p)
    lines = [f"Scene of {name}" if name else "Scene", ""]
    lines.append(f"{'number':<11} {'value':>10}  meaning")
    for num in n.values():
        lines.append(f"{num.symbol:<11} {num.value:>10.3g}  {num.meaning}")
    lines += ["", f"{'topic':<18} {'choice':<26} reason"]
    for c in choices(p):
        lines.append(f"{c.topic:<18} {c.choice:<26} {c.reason}")
    return "\n".join(lines)
