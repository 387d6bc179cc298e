# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""One shared fluidization: vibrating cases start from the base case's state.

In the study every vibrating case starts from the same fluidized bed at the
wall's start t0. ``fbald casegen`` writes system/fluidizedState into each
vibrating case (the case whose state it takes, and t0) when the library's
``generator.sharedFluidization`` names the base case and the two differ only
in what the wall and the time step change. ``fbald run`` then starts such a
case by copying the base's written time t0 into it (the gas fields, the
particles with their contact records, the cloud's injection state), running
the base first if it has not reached t0, and records where the start came
from in the case's .fbald-start.
"""
from __future__ import annotations

import hashlib
import math
import shutil
from pathlib import Path

from .inputs import time_folders
from .parameters import parse, read_parameters

STATE = Path("system") / "fluidizedState"
START = ".fbald-start"
#: What a vibrating case may change from the case whose state it takes
MAY_DIFFER = {"frequency", "amplitude", "rampCycles", "meshMotion", "deltaT", "endTime",
              "gasModel", "polytropicIndex", "outletFarField", "writeInterval",
              # the precursor is a trace: it leaves the gas and the particles as they are
              "coating", "precursorPressure", "pulseStart", "pulseDuration", "purgeDuration",
              "pulses", "stickingProbability", "siteDensity", "siteDensityScale"}
RECORDS = "collisionRecordsPairOrigIdOfOther"

STATE_TEXT = """/*--------------------------------*- C++ -*----------------------------------*\\
  fbald: ultrasonic-vibration-assisted fluidized bed (OpenFOAM v1912)
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      fluidizedState;
}}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
// Written by fbald casegen: this case starts from the fluidized bed of the
// case below at its written time t0 (the wall's start), not from a packing;
// fbald run copies that state in (and runs that case first if needed)
case            {case};
time            {time};
"""


class SharedStateError(RuntimeError):
    """A shared start that cannot be made: one line saying why."""


def mismatch(base: dict, case: dict) -> list[str]:
    """The parameters in which ``case`` may not differ from ``base`` but does."""
    return [k for k in sorted(base.keys() | case.keys())
            if k not in MAY_DIFFER and base.get(k) != case.get(k)]


def whole_multiple(span: float, step: float) -> bool:
    n = span / step
    return abs(n - round(n)) <= 1e-6 * max(1.0, n)


def check_pair(base_name: str, base: dict, name: str, case: dict) -> None:
    """SharedStateError unless ``case`` can start from ``base`` at its t0."""
    diff = mismatch(base, case)
    if diff:
        raise SharedStateError(
            f"case {name}: cannot start from {base_name}'s state: they differ in "
            f"{', '.join(diff[:4])} (allowed to differ: {', '.join(sorted(MAY_DIFFER))})")
    t0 = float(case["vibrationStart"])
    if not t0 > 0:
        raise SharedStateError(f"case {name}: vibrationStart = {t0:g}: a shared start needs t0 > 0")
    if float(base["endTime"]) < t0 * (1 - 1e-9):
        raise SharedStateError(f"case {name}: {base_name} ends at {base['endTime']:g} s, "
                               f"before t0 = {t0:g} s")
    if not whole_multiple(t0, float(base["writeInterval"])):
        raise SharedStateError(f"case {name}: {base_name} does not write at t0 = {t0:g} s "
                               f"(writeInterval {base['writeInterval']:g} s)")
    if not whole_multiple(t0, float(case["deltaT"])):
        raise SharedStateError(f"case {name}: t0 = {t0:g} s is not a whole number of its "
                               f"deltaT = {case['deltaT']:g} s")


def write_state(case: Path, base_name: str, t0: float) -> None:
    (case / STATE).write_text(STATE_TEXT.format(case=base_name, time=repr(float(t0))))


def source(case: Path | str) -> tuple[Path, float] | None:
    """(the case whose state this one takes, t0), or None for a case of its own."""
    path = Path(case) / STATE
    if not path.is_file():
        return None
    d = parse(path)
    return Path(case).parent / str(d["case"]), float(d["time"])


def time_folder(case: Path, t: float) -> Path | None:
    """The case's written time folder at t (s), or None."""
    return next((p for p in time_folders(case)
                 if math.isclose(float(p.name), t, rel_tol=1e-9, abs_tol=1e-15)), None)


def digest(folder: Path) -> str:
    h = hashlib.sha256()
    for p in sorted(folder.rglob("*")):
        if p.is_file():
            h.update(p.relative_to(folder).as_posix().encode() + p.read_bytes())
    return h.hexdigest()


def start_from_state(case: Path | str, run_base) -> str:
    """Copy the base's state at t0 into ``case`` (run_base(base) runs the base
    if it has not written t0); returns the line recorded in .fbald-start."""
    case = Path(case)
    base, t0 = source(case)
    if not (base / "system" / "controlDict").is_file():
        raise SharedStateError(f"{case}: starts from {base}'s state at t = {t0:g} s, "
                               f"but {base} is not a case (generate it with fbald casegen)")
    check_pair(base.name, read_parameters(base), case.name, read_parameters(case))
    state = time_folder(base, t0)
    if state is None:
        run_base(base)
        state = time_folder(base, t0)
    if state is None:
        raise SharedStateError(f"{base} has no written time {t0:g} s to start {case} from")
    cloud = state / "lagrangian" / "kinematicCloud"
    if cloud.is_dir() and not (cloud / RECORDS).is_file():
        raise SharedStateError(f"{state}: no contact records (a run on several ranks, "
                               f"reconstructed); run {base} serially for a shared start")
    shutil.copytree(state, case / state.name)
    positions = Path("constant") / "kinematicCloudPositions"
    if not (case / positions).exists():
        shutil.copy2(base / positions, case / positions)
    # the wall's mesh-motion field, which a still base does not write
    motion = case / "0" / "pointDisplacement"
    if motion.is_file() and not (case / state.name / "pointDisplacement").exists():
        shutil.copy2(motion, case / state.name / "pointDisplacement")
    line = (f"started from {base.name} at t = {state.name} s "
            f"(sha256 of that state {digest(state)[:16]})")
    (case / START).write_text(line + "\n")
    return line
