# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The case library: templates/library.toml + the template -> cases/<name>/.

Generation is deterministic (same library, same bytes) and safe:
- every parameter is checked (fbald.checks) before anything is written;
- each case is written to a temporary folder beside its target and renamed
  into place, so a failure leaves the old folder as it was;
- a case folder that holds results or edits (anything that differs from
  the manifest the generator wrote into it) is only replaced with force.
"""
from __future__ import annotations

import hashlib
import os
import re
import shutil
import tempfile
import tomllib
from pathlib import Path

from . import checks, scene, shared
from .foam import ROOT
from .parameters import PARAMETERS, edit_text, parse

LIBRARY = ROOT / "templates" / "library.toml"
CASES = ROOT / "cases"
MANIFEST = ".fbald-casegen"
SCENE = "scene.txt"
FIDELITIES = ("smoke", "quick", "study", "paper")
NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
GENERATOR_KEYS = {"template": str, "default_fidelity": str, "stepsPerPeriod": int,
                  "simulationType": str, "gasModel": str, "sharedFluidization": str}


class CaseGenError(RuntimeError):
    """Generation refused: one line saying why."""


def load_library(path: Path | str = LIBRARY) -> dict:
    path = Path(path)
    try:
        lib = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as err:
        raise CaseGenError(f"library {path}: {err}") from None
    for key in lib:
        if key not in ("generator", "fidelity", "cases"):
            raise CaseGenError(f"library section {key!r}: unknown (allowed: generator, fidelity, cases)")
    gen = lib.get("generator", {})
    for key, value in gen.items():
        kind = GENERATOR_KEYS.get(key)
        if kind is None:
            raise CaseGenError(f"generator.{key} = {value!r}: unknown "
                               f"(allowed: {', '.join(GENERATOR_KEYS)})")
        if not isinstance(value, kind) or isinstance(value, bool):
            raise CaseGenError(f"generator.{key} = {value!r}: must be {kind.__name__}")
    steps = gen.get("stepsPerPeriod", 10)
    if steps < scene.MIN_STEPS_PER_PERIOD:
        raise CaseGenError(f"generator.stepsPerPeriod = {steps}: must be an integer >= "
                           f"{scene.MIN_STEPS_PER_PERIOD}")
    if gen.get("simulationType", "auto") not in ("auto", "laminar", "RAS"):
        raise CaseGenError(f"generator.simulationType = {gen['simulationType']!r}: "
                           "must be one of auto, laminar, RAS")
    if gen.get("gasModel", "auto") not in ("auto", "incompressible", "barotropic"):
        raise CaseGenError(f"generator.gasModel = {gen['gasModel']!r}: "
                           "must be one of auto, incompressible, barotropic")
    if gen.get("default_fidelity", "quick") not in FIDELITIES:
        raise CaseGenError(f"generator.default_fidelity = {gen['default_fidelity']!r}: "
                           f"must be one of {', '.join(FIDELITIES)}")
    cases = lib.get("cases", {})
    if not cases:
        raise CaseGenError(f"library {path}: no cases")
    for name, over in cases.items():
        check_case_entry(f"cases.{name}", name, over)
    for name, fid in lib.get("fidelity", {}).items():
        if name not in FIDELITIES:
            raise CaseGenError(f"fidelity {name!r}: unknown (allowed: {', '.join(FIDELITIES)})")
        extra = fid.get("cases", {})
        if not isinstance(extra, dict):
            raise CaseGenError(f"fidelity.{name}.cases = {extra!r}: must be a table of cases")
        for case, over in extra.items():
            where = f"fidelity.{name}.cases.{case}"
            check_case_entry(where, case, over)
            if case in cases:
                raise CaseGenError(f"{where}: a case of the library already has that name")
            like = over.get("like")
            if like not in cases:
                raise CaseGenError(f"{where}.like = {like!r}: must name a case of the library "
                                   f"(has: {', '.join(cases)})")
    return lib


def check_case_entry(where: str, name: str, over) -> None:
    if not NAME.match(name):
        raise CaseGenError(f"case name {name!r}: must be a letter then letters, digits, _")
    if not isinstance(over, dict):
        raise CaseGenError(f"{where} = {over!r}: must be a table of parameters")


def library_cases(lib: dict, fidelity: str) -> dict[str, dict]:
    """{name: its parameter overrides} of the library at one fidelity: the
    library's cases, then those the fidelity adds (fidelity.F.cases.NAME, a
    copy of the case it names with ``like`` and its own parameters on top:
    another packing seed, for one)."""
    out = dict(lib["cases"])
    for name, over in lib.get("fidelity", {}).get(fidelity, {}).get("cases", {}).items():
        own = {k: v for k, v in over.items() if k != "like"}
        out[name] = {**lib["cases"][over["like"]], **own}
    return out


def template_dir(lib: dict, library_path: Path) -> Path:
    name = lib.get("generator", {}).get("template", "fluidizedBed")
    folder = Path(library_path).parent / name
    if not (folder / PARAMETERS).is_file():
        raise CaseGenError(f"generator.template = {name!r}: no {PARAMETERS} in {folder}")
    return folder


def case_parameters(lib: dict, library_path: Path, name: str, fidelity: str) -> dict:
    """The full, checked parameter set of one case at one fidelity."""
    gen = lib.get("generator", {})
    base = parse(template_dir(lib, library_path) / PARAMETERS)
    fid = lib.get("fidelity", {}).get(fidelity)
    if fid is None:
        raise CaseGenError(f"--fidelity {fidelity!r}: not in the library "
                           f"(has: {', '.join(lib.get('fidelity', {}))})")
    p = dict(base)
    fid = {k: v for k, v in fid.items() if k != "cases"}
    own = library_cases(lib, fidelity)[name]
    periods = fid.pop("vibrationPeriods", None)
    if periods is not None and "endTime" in fid:
        raise CaseGenError(f"fidelity.{fidelity}: give endTime or vibrationPeriods, not both")
    for source, over in ((f"fidelity.{fidelity}", fid), (f"cases.{name}", own)):
        for key, value in over.items():
            if key not in checks.SPECS:
                raise CaseGenError(f"{source}.{key} = {value!r}: not a parameter "
                                   f"of {PARAMETERS}")
            if key in ("deltaT", "meshMotion"):
                raise CaseGenError(f"{source}.{key} = {value!r}: set by the generator "
                                   "(from frequency and amplitude), not by the library")
            p[key] = value
    # Values the generator derives (after a type check of what they use)
    for key in ("frequency", "amplitude"):
        checks.check_value(key, p[key], checks.SPECS[key])
    p["deltaT"] = 1.0 / (gen.get("stepsPerPeriod", 10) * p["frequency"])
    if periods is not None:
        if isinstance(periods, bool) or not isinstance(periods, (int, float)) or not periods > 0:
            raise CaseGenError(f"fidelity.{fidelity}.vibrationPeriods = {periods!r}: "
                               "must be a number > 0")
        checks.check_value("vibrationStart", p["vibrationStart"], checks.SPECS["vibrationStart"])
        p["endTime"] = p["vibrationStart"] + periods / p["frequency"]
    p["meshMotion"] = "dynamicMotionSolverFvMesh" if p["amplitude"] > 0 else "staticFvMesh"
    # the choices the generator makes unless the library sets them, from
    # the scene of a checked parameter set
    picks = [key for key in ("simulationType", "gasModel")
             if key not in own and key not in fid]
    if picks:
        if "simulationType" in picks:
            p["simulationType"] = "laminar"   # for scene to evaluate the rest
        checks.check(p)
        rules = {"simulationType": scene.simulation_type, "gasModel": scene.gas_model}
        for key in picks:
            choice = gen.get(key, "auto")
            p[key] = rules[key](p) if choice == "auto" else choice
    checks.check(p)
    return p


def render(template: Path, p: dict, name: str, fidelity: str, dest: Path,
           start: str | None = None) -> None:
    """Write the case into the empty folder dest (``start``: the case whose
    fluidized state it starts from, fbald.shared)."""
    shutil.copytree(template, dest, dirs_exist_ok=True)
    par = dest / PARAMETERS
    base = parse(par)
    changed = {k: v for k, v in p.items() if base.get(k) != v or type(base.get(k)) is not type(v)}
    text = edit_text(par.read_text(), changed)
    text = re.sub(r"^// SI units throughout\..*$",
                  f"// SI units throughout. Generated by fbald casegen from\n"
                  f"// templates/library.toml: case {name}, fidelity {fidelity}.",
                  text, count=1, flags=re.M)
    par.write_text(text)
    back = parse(par)
    for key, value in p.items():
        if back.get(key) != value and not (isinstance(value, float)
                                           and abs(back.get(key) - value) <= 1e-9 * abs(value)):
            raise CaseGenError(f"{name}: {key} reads back as {back.get(key)!r}, not {value!r}")
    (dest / SCENE).write_text(scene.report(p, f"{name} ({fidelity})") + "\n")
    if start:
        shared.write_state(dest, start, float(p["vibrationStart"]))
    write_manifest(dest)


def file_hashes(folder: Path) -> dict[str, str]:
    out = {}
    for path in sorted(folder.rglob("*")):
        if path.is_file() and path.name != MANIFEST:
            out[path.relative_to(folder).as_posix()] = hashlib.sha256(path.read_bytes()).hexdigest()
    return out


def write_manifest(folder: Path) -> None:
    lines = [f"{h}  {rel}" for rel, h in file_hashes(folder).items()]
    (folder / MANIFEST).write_text(
        "# fbald casegen: the files it wrote (sha256); a case that differs\n"
        "# holds results or edits and is replaced only with --force\n" + "\n".join(lines) + "\n")


def changes(folder: Path) -> list[str]:
    """What in folder differs from its manifest (results, edits); [] if pristine."""
    manifest = folder / MANIFEST
    if not manifest.is_file():
        return ["no manifest (not written by fbald casegen)"]
    recorded = {}
    for line in manifest.read_text().splitlines():
        if line and not line.startswith("#"):
            digest, rel = line.split("  ", 1)
            recorded[rel] = digest
    now = file_hashes(folder)
    out = [f"edited {rel}" for rel in recorded if rel in now and now[rel] != recorded[rel]]
    out += [f"removed {rel}" for rel in recorded if rel not in now]
    out += [f"new {rel}" for rel in now if rel not in recorded]
    return out


def shared_starts(lib: dict, library: Path, fidelity: str, plans: list) -> dict[str, str]:
    """{vibrating case: the case whose state it starts from} when the library
    shares one fluidization (generator.sharedFluidization); checked here.
    A vibrating case that differs from that case in more than the wall (its
    packing seed, say) takes the still case of the library it matches."""
    base_name = lib.get("generator", {}).get("sharedFluidization")
    if not base_name:
        return {}
    if base_name not in lib["cases"]:
        raise CaseGenError(f"generator.sharedFluidization = {base_name!r}: not a case of the "
                           f"library (has: {', '.join(lib['cases'])})")
    base = case_parameters(lib, library, base_name, fidelity)
    if float(base["amplitude"]) > 0:
        raise CaseGenError(f"generator.sharedFluidization = {base_name!r}: its wall vibrates "
                           "(the shared state is a bed at rest)")
    still = {base_name: base}
    for name in library_cases(lib, fidelity):
        if name != base_name:
            q = case_parameters(lib, library, name, fidelity)
            if float(q["amplitude"]) == 0:
                still[name] = q
    out = {}
    for name, p, _ in plans:
        if name not in still and float(p["amplitude"]) > 0:
            match = next((s for s, q in still.items() if not shared.mismatch(q, p)), base_name)
            try:
                shared.check_pair(match, still[match], name, p)
            except shared.SharedStateError as err:
                raise CaseGenError(str(err)) from None
            out[name] = match
    return out


def generate(fidelity: str | None = None, only: list[str] | None = None, force: bool = False,
             library: Path | str = LIBRARY, cases_dir: Path | str = CASES) -> list[Path]:
    """Write the library's cases; return their folders. All checks come first."""
    library = Path(library)
    lib = load_library(library)
    fidelity = fidelity or lib.get("generator", {}).get("default_fidelity", "quick")
    if fidelity not in lib.get("fidelity", {}):
        raise CaseGenError(f"--fidelity {fidelity!r}: not in the library "
                           f"(has: {', '.join(lib.get('fidelity', {}))})")
    names = list(library_cases(lib, fidelity))
    for n in only or []:
        if n not in names:
            raise CaseGenError(f"--only {n!r}: not a case of the library (has: {', '.join(names)})")
    names = [n for n in names if not only or n in only]
    template = template_dir(lib, library)
    cases_dir = Path(cases_dir)
    plans = []
    for name in names:
        try:
            p = case_parameters(lib, library, name, fidelity)
        except checks.ParameterError as err:
            raise CaseGenError(f"case {name}: {err}") from None
        target = cases_dir / name
        if target.exists() and not force:
            diff = changes(target)
            if diff:
                more = f" (and {len(diff) - 3} more)" if len(diff) > 3 else ""
                raise CaseGenError(f"case {name}: {target} holds results or edits "
                                   f"({'; '.join(diff[:3])}{more}); use --force to replace it")
        plans.append((name, p, target))
    starts = shared_starts(lib, library, fidelity, plans)
    cases_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for name, p, target in plans:
        tmp = Path(tempfile.mkdtemp(prefix=f".{name}.new-", dir=cases_dir))
        try:
            render(template, p, name, fidelity, tmp, starts.get(name))
            os.chmod(tmp, 0o755)
            if target.exists():
                old = Path(tempfile.mkdtemp(prefix=f".{name}.old-", dir=cases_dir))
                os.rmdir(old)
                target.rename(old)
                tmp.rename(target)
                shutil.rmtree(old)
            else:
                tmp.rename(target)
        finally:
            if tmp.exists():
                shutil.rmtree(tmp)
        written.append(target)
    return written
