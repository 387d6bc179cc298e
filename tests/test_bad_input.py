# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Bad-input corpus: the generator and the C++ models refuse each bad input
with a message that names the entry, and nothing is written or lost.

Generator: a library (templates/library.toml) with one bad entry; fbald
casegen exits 2 with one line naming the parameter, its value and the
allowed range, and the cases folder (holding a case already) is unchanged.
C++: a generated case with one bad entry in a model's dictionary; the
solver stops with a FatalIOError naming the entry and writes no time.
"""
import re
import shutil

import pytest

from fbald import checks
from fbald.casegen import generate
from fbald.cli import main
from fbald.foam import ROOT, foam_command, run_app
from fbald.parameters import set_parameters

LIBRARY = (ROOT / "templates" / "library.toml").read_text()


def set_key(text, table, key, value):
    """The library text with key = value in [table] (replaced or added)."""
    head = f"[{table}]\n"
    start = text.index(head) + len(head)
    nxt = text.find("\n[", start)
    end = len(text) if nxt < 0 else nxt + 1
    body = text[start:end]
    line = re.compile(rf"^{re.escape(key)} = .*$", re.M)
    body = line.sub(f"{key} = {value}", body) if line.search(body) else f"{key} = {value}\n" + body
    return text[:start] + body + text[end:]


# (what, edit of the library text, extra CLI arguments, words the message must hold)
A = "cases.f20kHz_A20um"
Q = "fidelity.quick"
GENERATOR = [
    ("negative amplitude", (A, "amplitude", "-1e-6"), [], ["amplitude", "-1e-06", "[0, inf) m"]),
    ("amplitude over the wall cell", (A, "amplitude", "2e-4"), [],
     ["amplitude", "0.0002", "maxCellFraction 0.5", "wall cell 0.0001875"]),
    ("zero frequency", (A, "frequency", "0.0"), [], ["frequency", "0.0", "(0, inf) Hz"]),
    ("frequency as text", (A, "frequency", '"20kHz"'), [], ["frequency", "'20kHz'", "a number"]),
    ("fractional particle count", (Q, "nParticles", "1000.5"), [],
     ["nParticles", "1000.5", "an integer in [1, inf)"]),
    ("particles overflow the box", (Q, "nParticles", "10000000"), [],
     ["nParticles", "10000000", "fits the box"]),
    ("Poisson ratio 0.5", (A, "poissonsRatio", "0.5"), [], ["poissonsRatio", "0.5", "(-1, 0.5)"]),
    ("Poisson ratio -1", (A, "poissonsRatio", "-1.0"), [], ["poissonsRatio", "-1.0", "(-1, 0.5)"]),
    ("zero restitution", (A, "restitution", "0.0"), [], ["restitution", "0.0", "(0, 1]"]),
    ("restitution above 1", (A, "restitution", "1.5"), [], ["restitution", "1.5", "(0, 1]"]),
    ("zero Young's modulus", (A, "youngsModulus", "0.0"), [], ["youngsModulus", "0.0", "(0, inf) Pa"]),
    ("negative friction", (A, "friction", "-0.1"), [], ["friction", "-0.1", "[0, inf)"]),
    ("negative surface energy", (A, "surfaceEnergy", "-1e-5"), [],
     ["surfaceEnergy", "-1e-05", "[0, inf) J/m2"]),
    ("zero diameter", (A, "dParticle", "0.0"), [], ["dParticle", "0.0", "(0, inf) m"]),
    ("particle wider than the box", (A, "dParticle", "5e-3"), [], ["dParticle", "0.005", "below"]),
    ("negative temperature", (A, "TGas", "-5.0"), [], ["TGas", "-5.0", "(0, inf) K"]),
    ("zero pressure", (A, "pGas", "0.0"), [], ["pGas", "0.0", "(0, inf) Pa"]),
    ("zero gas constant", (A, "RGas", "0.0"), [], ["RGas", "0.0", "(0, inf) J/kg/K"]),
    ("ratio of specific heats 1", (A, "gammaGas", "1.0"), [], ["gammaGas", "1.0", "(1, inf)"]),
    ("vibrating section above the top", (A, "vibratingHeight", "0.05"), [],
     ["vibratingHeight", "0.05", "below Lz"]),
    ("no cells", (Q, "nx", "0"), [], ["nx", "0", "an integer in [1, inf)"]),
    ("fractional cells", (Q, "nx", "2.5"), [], ["nx", "2.5", "an integer"]),
    ("packing gap 1", (A, "packingGap", "1.0"), [], ["packingGap", "1.0", "(0, 1)"]),
    ("DEM step too long", (A, "rayleighFraction", "0.9"), [],
     ["rayleighFraction", "0.9", "0.3 Rayleigh steps"]),
    ("no sub-steps per impact", (A, "collisionResolutionSteps", "0"), [],
     ["collisionResolutionSteps", "0", "(0, inf)"]),
    ("too few steps per period", ("generator", "stepsPerPeriod", "5"), [],
     ["stepsPerPeriod", "5", ">= 10"]),
    ("unknown turbulence choice", ("generator", "simulationType", '"kOmega"'), [],
     ["simulationType", "kOmega", "auto, laminar, RAS"]),
    ("LES in a case", (A, "simulationType", '"LES"'), [], ["simulationType", "LES", "laminar, RAS"]),
    ("misspelt parameter", (A, "amplitud", "1e-6"), [], ["amplitud", "not a parameter"]),
    ("time step in the library", (A, "deltaT", "1e-6"), [], ["deltaT", "set by the generator"]),
    ("mesh motion in the library", (A, "meshMotion", '"staticFvMesh"'), [],
     ["meshMotion", "set by the generator"]),
    ("negative vibration periods", (Q, "vibrationPeriods", "-1"), [],
     ["vibrationPeriods", "-1", "> 0"]),
    ("write interval past the end", (Q, "writeInterval", "0.3"), [],
     ["writeInterval", "0.3", "at most endTime"]),
    ("write interval off the step", (Q, "writeInterval", "2.51e-4"), [],
     ["writeInterval", "0.000251", "whole number of deltaT"]),
    ("negative inlet velocity", (A, "Uinlet", "-0.04"), [], ["Uinlet", "-0.04", "[0, inf) m/s"]),
    ("viscosity as text", (A, "muGas", '"abc"'), [], ["muGas", "'abc'", "a number"]),
    ("zero maxCellFraction", (A, "maxCellFraction", "0.0"), [], ["maxCellFraction", "0.0", "(0, 1]"]),
    ("vibration after the end", (A, "vibrationStart", "0.8"), ["--fidelity", "paper"],
     ["vibrationStart", "0.8", "before endTime = 0.7"]),
    ("unknown case", None, ["--only", "f15kHz"], ["--only", "f15kHz", "not a case"]),
    ("bad case name", "[cases.bad-name]\namplitude = 1e-5\n", [], ["bad-name", "case name"]),
    ("unknown section", "[extra]\nx = 1\n", [], ["extra", "unknown"]),
    ("TOML syntax error", "[cases.f20kHz_A20um\n", [], ["library", "line"]),
    ("zero box width", (A, "Lx", "0.0"), [], ["Lx", "0.0", "(0, inf) m"]),
    ("negative box depth", (A, "Ly", "-4e-4"), [], ["Ly", "-0.0004", "(0, inf) m"]),
    ("zero box height", (A, "Lz", "0.0"), [], ["Lz", "0.0", "(0, inf) m"]),
    ("no cells across the depth", (A, "ny", "0"), [], ["ny", "0", "an integer in [1, inf)"]),
    ("no cells in the vibrating section", (A, "nzVibrating", "0"), [],
     ["nzVibrating", "0", "an integer in [1, inf)"]),
    ("fractional cells above", (A, "nzAbove", "40.5"), [], ["nzAbove", "40.5", "an integer"]),
    ("negative ramp", (A, "rampCycles", "-1.0"), [], ["rampCycles", "-1.0", "[0, inf)"]),
    ("outlet pressure as text", (A, "pOutlet", '"low"'), [], ["pOutlet", "'low'", "a number"]),
    ("zero particle density", (A, "rhoParticle", "0.0"), [],
     ["rhoParticle", "0.0", "(0, inf) kg/m3"]),
    ("negative rolling friction", (A, "rollingFriction", "-0.01"), [],
     ["rollingFriction", "-0.01", "[0, inf)"]),
    ("negative wall surface energy", (A, "wallSurfaceEnergy", "-1e-5"), [],
     ["wallSurfaceEnergy", "-1e-05", "[0, inf) J/m2"]),
    ("negative packing seed", (A, "packingSeed", "-1"), [],
     ["packingSeed", "-1", "an integer in [0, inf)"]),
    ("half the lattice vacant", (A, "packingVacancies", "0.5"), [],
     ["packingVacancies", "0.5", "[0, 0.5)"]),
    ("unknown smoothing", (A, "couplingSmoothing", '"gaussian"'), [],
     ["couplingSmoothing", "gaussian", "none, diffusion"]),
    ("zero smoothing bandwidth", (A, "smoothingBandwidth", "0.0"), [],
     ["smoothingBandwidth", "0.0", "(0, 20] particle diameters"]),
    ("unknown gas model", (A, "gasModel", '"idealGas"'), [],
     ["gasModel", "idealGas", "incompressible, barotropic"]),
    ("polytropic index above 5/3", (A, "polytropicIndex", "1.8"), [],
     ["polytropicIndex", "1.8", "[1, 1.66667]"]),
    ("outlet far field of zero", (A, "outletFarField", "0.0"), [],
     ["outletFarField", "0.0", "(0, inf) m"]),
    ("unknown coating", (A, "coating", '"ald"'), [], ["coating", "ald", "none, chemisorption"]),
    ("negative precursor pressure", (A, "precursorPressure", "-1.0"), [],
     ["precursorPressure", "-1.0", "[0, inf) Pa"]),
    ("negative pulse start", (A, "pulseStart", "-0.1"), [], ["pulseStart", "-0.1", "[0, inf) s"]),
    ("zero pulse duration", (A, "pulseDuration", "0.0"), [],
     ["pulseDuration", "0.0", "(0, inf) s"]),
    ("negative purge", (A, "purgeDuration", "-1.0"), [], ["purgeDuration", "-1.0", "[0, inf) s"]),
    ("no pulse", (A, "pulses", "0"), [], ["pulses", "0", "an integer in [1, inf)"]),
    ("sticking probability above 1", (A, "stickingProbability", "1.5"), [],
     ["stickingProbability", "1.5", "(0, 1]"]),
    ("zero site density", (A, "siteDensity", "0.0"), [],
     ["siteDensity", "0.0", "(0, 1e+20] 1/m2"]),
    ("site density scale above 1", (A, "siteDensityScale", "2.0"), [],
     ["siteDensityScale", "2.0", "(0, 1]"]),
    ("precursor at the bed's pressure", (A, "precursorPressure", "1000.0"), [],
     ["precursorPressure", "1000.0", "below pGas = 1000 Pa"]),
    ("negative end time", ("fidelity.paper", "endTime", "-0.7"), ["--fidelity", "paper"],
     ["endTime", "-0.7", "(0, inf) s"]),
]


@pytest.fixture(scope="module")
def workspace(tmp_path_factory):
    root = tmp_path_factory.mktemp("badgen")
    shutil.copytree(ROOT / "templates" / "fluidizedBed", root / "templates" / "fluidizedBed")
    generate("smoke", only=["base"], library=ROOT / "templates" / "library.toml",
             cases_dir=root / "cases")
    (root / "cases" / "base" / "log.ultrasonicDPMFoam").write_text("results to keep\n")
    return root


def snapshot(folder):
    return {p.relative_to(folder).as_posix(): p.read_bytes()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def test_corpus_covers_every_parameter():
    """Each parameter fbald.checks knows has a bad value in the corpus."""
    bad = {edit[1] for _, edit, _, _ in GENERATOR if isinstance(edit, tuple)}
    assert sorted(set(checks.SPECS) - bad) == []


@pytest.mark.parametrize("what,edit,args,words", GENERATOR, ids=[g[0] for g in GENERATOR])
def test_generator_refuses(workspace, capsys, what, edit, args, words):
    text = LIBRARY
    if isinstance(edit, tuple):
        text = set_key(text, *edit)
    elif isinstance(edit, str):
        text = edit + text if edit.startswith("[extra]") else text + edit
    lib = workspace / "templates" / "library.toml"
    lib.write_text(text)
    cases = workspace / "cases"
    before = snapshot(cases)
    rc = main(["casegen", "--library", str(lib), "--cases", str(cases), "--force", *args])
    err = capsys.readouterr().err.strip()
    assert rc == 2
    assert "\n" not in err, err                  # one line
    for word in words:
        assert word in err, err
    assert snapshot(cases) == before             # nothing written, nothing lost
    assert sorted(p.name for p in cases.iterdir()) == ["base"]


# ---- the C++ models -----------------------------------------------------

BC = "0/pointDisplacement"
CLOUD = "constant/kinematicCloudProperties"
PAIR = "pairHertzMindlinJKRCoeffs"
WALL = "wallHertzMindlinCoeffs"
CONTROL = "system/controlDict"
GAS = "constant/gasProperties"
COATING = "constant/coatingProperties"
# (what, parameter to set | (file, block, entry, value or None to remove), words)
MODELS = [
    ("BC negative amplitude", {"amplitude": -1e-6}, ["amplitude", "-1e-06", "negative"]),
    ("BC zero frequency", {"frequency": 0.0}, ["frequency", "must be > 0"]),
    ("BC negative frequency", {"frequency": -5.0}, ["frequency", "-5", "must be > 0"]),
    ("BC negative rampCycles", {"rampCycles": -1.0}, ["rampCycles", "-1", ">= 0"]),
    ("BC zero maxCellFraction", {"maxCellFraction": 0.0}, ["maxCellFraction", "must be > 0"]),
    ("BC amplitude over the wall cell", {"amplitude": 1.5e-4},
     ["amplitude", "0.00015", "maxCellFraction"]),
    ("BC zero direction", (BC, "vibratingWall", "direction", "(0 0 0)"),
     ["direction", "zero vector"]),
    ("BC missing amplitude", (BC, "vibratingWall", "amplitude", None), ["amplitude", "not found"]),
    ("pair zero Young's modulus", (CLOUD, PAIR, "youngsModulus", "0"), ["youngsModulus", "(0,"]),
    ("pair Poisson ratio 0.5", (CLOUD, PAIR, "poissonsRatio", "0.5"), ["poissonsRatio", "(-1, 0.5)"]),
    ("pair Poisson ratio -1", (CLOUD, PAIR, "poissonsRatio", "-1"), ["poissonsRatio", "(-1, 0.5)"]),
    ("pair zero restitution", (CLOUD, PAIR, "restitution", "0"), ["restitution", "(0, 1]"]),
    ("pair restitution 1.2", (CLOUD, PAIR, "restitution", "1.2"), ["restitution", "1.2", "(0, 1]"]),
    ("pair negative friction", (CLOUD, PAIR, "frictionCoefficient", "-0.1"),
     ["frictionCoefficient", "-0.1", "[0,"]),
    ("pair negative surface energy", (CLOUD, PAIR, "surfaceEnergy", "-1e-5"),
     ["surfaceEnergy", "-1e-05", "[0,"]),
    ("pair missing surface energy", (CLOUD, PAIR, "surfaceEnergy", None),
     ["surfaceEnergy", "not found"]),
    ("pair missing friction", (CLOUD, PAIR, "frictionCoefficient", None),
     ["frictionCoefficient", "not found"]),
    ("wall negative Young's modulus", (CLOUD, WALL, "youngsModulus", "-1"), ["youngsModulus", "-1"]),
    ("wall Poisson ratio 0.7", (CLOUD, WALL, "poissonsRatio", "0.7"), ["poissonsRatio", "0.7"]),
    ("wall zero restitution", (CLOUD, WALL, "restitution", "0"), ["restitution", "(0, 1]"]),
    ("wall negative friction", (CLOUD, WALL, "frictionCoefficient", "-1"),
     ["frictionCoefficient", "-1"]),
    ("wall negative surface energy", (CLOUD, WALL, "surfaceEnergy", "-1"), ["surfaceEnergy", "-1"]),
    ("wall missing restitution", (CLOUD, WALL, "restitution", None), ["restitution", "not found"]),
    ("unknown particleTracking", (CONTROL, None, "particleTracking", "tetMesh"),
     ["particleTracking", "tetMesh", "frozenMesh", "movingMesh"]),
    ("unknown cellPointWeights", (CONTROL, None, "cellPointWeights", "fresh"),
     ["cellPointWeights", "fresh", "rest", "moving"]),
    ("unknown gas", (GAS, None, "gas", "idealGas"),
     ["Unknown gas idealGas", "barotropic", "incompressible"]),
    ("gas polytropic index 2", (GAS, "barotropicCoeffs", "polytropicIndex", "2"),
     ["polytropicIndex", "[1, 1.66", "range allowed"]),
    ("gas zero temperature", (GAS, "barotropicCoeffs", "T", "0"), ["'T'", "(0,"]),
    ("gas missing pReference", (GAS, "barotropicCoeffs", "pReference", None),
     ["pReference", "not found"]),
    ("coating model unknown", (COATING, None, "coating", "ald"),
     ["Unknown coating ald", "chemisorption", "none"]),
    ("coating sticking probability 2", {"coating": "chemisorption", "stickingProbability": 2.0},
     ["'stickingProbability' = 2", "(0, 1]", "range allowed"]),
    ("coating no pulse", {"coating": "chemisorption", "pulses": 0}, ["'pulses' = 0", "at least 1"]),
]


@pytest.fixture(scope="module")
def meshed(tmp_path_factory):
    """A smoke vibrating case, meshed and packed once (small, so each start is quick)."""
    root = tmp_path_factory.mktemp("badmodels")
    generate("smoke", only=["f20kHz_A20um"], cases_dir=root)
    case = root / "f20kHz_A20um"
    set_parameters(case, nParticles=100, Lz=4e-3, nzAbove=0 + 10, vibratingHeight=2e-3,
                   nzVibrating=10)
    run_app("blockMesh", case)
    run_app("fbald", case, "packing", ".", log="log.packing")
    return case


def edit_block(text, block, entry, value):
    """Set (value) or remove (None) entry inside the named sub-dictionary
    (block None: a top-level entry that the file holds)."""
    if block is None:
        line = re.compile(rf"^{re.escape(entry)}\s+[^;]*;\n", re.M)
        assert line.search(text), entry
        return line.sub("" if value is None else f"{entry} {value};\n", text, count=1)
    start = text.index(block)
    open_ = text.index("{", start)
    depth, i = 0, open_
    while True:
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        if depth == 0:
            break
        i += 1
    body = text[open_:i]
    line = re.compile(rf"^(\s*){re.escape(entry)}\s+[^;]*;\n", re.M)
    if value is None:
        assert line.search(body), entry
        body = line.sub("", body, count=1)
    elif line.search(body):
        body = line.sub(lambda m: f"{m.group(1)}{entry} {value};\n", body, count=1)
    else:
        body = body.replace("{\n", f"{{\n        {entry} {value};\n", 1)
    return text[:open_] + body + text[i:]


@pytest.mark.foam
@pytest.mark.parametrize("what,edit,words", MODELS, ids=[m[0] for m in MODELS])
def test_model_refuses(meshed, tmp_path, what, edit, words):
    case = tmp_path / "case"
    shutil.copytree(meshed, case, symlinks=True)
    if isinstance(edit, dict):
        set_parameters(case, **edit)
    else:
        path, block, entry, value = edit
        f = case / path
        f.write_text(edit_block(f.read_text(), block, entry, value))
    before = snapshot(case)
    proc = foam_command("ultrasonicDPMFoam > log.bad 2>&1", cwd=case, timeout=120)
    log = (case / "log.bad").read_text()
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in log, log[-2000:]
    fatal = log[log.index("FOAM FATAL IO ERROR"):]
    for word in words:
        assert word in fatal, fatal[:1500]
    after = snapshot(case)
    after.pop("log.bad")
    assert after == before                      # no time written, nothing changed
    assert sorted(p.name for p in case.iterdir() if p.name[0].isdigit()) == ["0"]
