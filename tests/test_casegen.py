# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""fbald casegen: the committed cases/ is what the library generates, byte
for byte; values follow the library's rules; no clobbering; atomic writes."""
import re
import shutil
import subprocess

import pytest

from fbald import casegen, shared
from fbald.casegen import CaseGenError, generate, load_library
from fbald.foam import ROOT
from fbald.parameters import read_parameters

NAMES = ["base", "f10kHz_A20um", "f20kHz_A20um", "f40kHz_A20um", "f20kHz_A10um", "f20kHz_A30um"]


def committed_files(name):
    out = subprocess.run(["git", "ls-files", f"cases/{name}"], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.split()
    return sorted(out)


def test_committed_cases_are_regenerated_byte_for_byte(tmp_path):
    generate(cases_dir=tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(NAMES)
    for name in NAMES:
        files = committed_files(name)
        assert files, f"cases/{name} is not committed"
        fresh = sorted(f"cases/{name}/{p.relative_to(tmp_path / name).as_posix()}"
                       for p in (tmp_path / name).rglob("*") if p.is_file())
        assert fresh == files
        for rel in files:
            got = (tmp_path / rel.split("/", 1)[1]).read_bytes()
            assert got == (ROOT / rel).read_bytes(), rel
        # the scripts stay executable
        assert (tmp_path / name / "Allrun").stat().st_mode & 0o111


@pytest.mark.parametrize("fidelity", ["smoke", "quick", "study", "paper"])
def test_rules(tmp_path, fidelity):
    generate(fidelity, cases_dir=tmp_path)
    lib = casegen.load_library()
    start = {"smoke": 1e-4, "quick": 1e-3, "study": 0.12, "paper": 0.5}[fidelity]
    for name in NAMES:
        p = read_parameters(tmp_path / name)
        f = {"base": 20e3}.get(name) or float(name[1:3]) * 1e3
        a = 0 if name == "base" else float(name.split("_A")[1][:2]) * 1e-6
        assert p["frequency"] == pytest.approx(f)
        assert p["amplitude"] == pytest.approx(a)
        assert p["deltaT"] == pytest.approx(1 / (10 * f), rel=1e-9)      # 10 steps per period
        assert p["meshMotion"] == ("staticFvMesh" if a == 0 else "dynamicMotionSolverFvMesh")
        assert p["simulationType"] == "laminar"
        # every vibrating library column is acoustically long (k Lz >= 0.3)
        assert p["gasModel"] == ("incompressible" if a == 0 else "barotropic")
        assert p["vibrationStart"] == pytest.approx(start)
        periods = lib["fidelity"][fidelity].get("vibrationPeriods")
        end = {"study": 0.17}.get(fidelity, 0.7) if periods is None else start + periods / f
        assert p["endTime"] == pytest.approx(end, rel=1e-9)
    if fidelity == "paper":
        p = read_parameters(tmp_path / "f20kHz_A20um")
        assert (p["nParticles"], p["deltaT"]) == (43000, pytest.approx(5e-6))
    extra = {"study": ["base_seed2", "f20kHz_A20um_seed2"]}.get(fidelity, [])
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(NAMES + extra)


def test_study_seeds_share_their_own_fluidization(tmp_path):
    """The study's seed-2 cases are base and f20kHz_A20um with packing seed
    2 and nothing else changed; the seed-2 vibrating case starts from
    base_seed2's state, the seed-1 cases from base's; the study keeps the
    paper's gas pressure, cross-section, mesh and vibrating section."""
    generate("study", cases_dir=tmp_path)
    for name in ("base", "f20kHz_A20um"):
        one, two = read_parameters(tmp_path / name), read_parameters(tmp_path / f"{name}_seed2")
        assert (one["packingSeed"], two["packingSeed"]) == (1, 2)
        assert {k for k in one if one[k] != two[k]} == {"packingSeed"}
    assert shared.source(tmp_path / "f20kHz_A20um_seed2") == (tmp_path / "base_seed2",
                                                             pytest.approx(0.12))
    assert shared.source(tmp_path / "f20kHz_A20um")[0] == tmp_path / "base"
    assert shared.source(tmp_path / "base_seed2") is None
    p = read_parameters(tmp_path / "f20kHz_A20um")
    paper = casegen.load_library()["fidelity"]["paper"]
    for key in ("pGas", "Lx", "Ly", "Lz", "nx", "ny", "vibratingHeight", "nzVibrating", "nzAbove"):
        assert p[key] == pytest.approx(paper[key]), key
    # the mean CN check needs 20 written times in each span
    assert (p["endTime"] - p["vibrationStart"]) / p["writeInterval"] >= 40


def test_fidelity_cases_must_copy_a_library_case(tmp_path):
    text = casegen.LIBRARY.read_text().replace('like = "base"', 'like = "nosuch"')
    (tmp_path / "templates").mkdir()
    shutil.copytree(ROOT / "templates/fluidizedBed", tmp_path / "templates/fluidizedBed")
    (tmp_path / "templates/library.toml").write_text(text)
    with pytest.raises(CaseGenError, match=r"fidelity.study.cases.base_seed2.like = 'nosuch': "
                                           "must name a case of the library"):
        generate("study", library=tmp_path / "templates/library.toml", cases_dir=tmp_path / "c")
    assert not (tmp_path / "c").exists()


def test_comments_kept(tmp_path):
    """Only value lines change; the template's comments survive intact."""
    generate(only=["f40kHz_A20um"], cases_dir=tmp_path)
    new = (tmp_path / "f40kHz_A20um/system/caseParameters").read_text().splitlines()
    old = (ROOT / "templates/fluidizedBed/system/caseParameters").read_text().splitlines()
    comments = [l for l in old if l.startswith("//") and "SI units" not in l]
    assert comments and all(c in new for c in comments)
    assert len(new) == len(old) + 1


@pytest.mark.foam
def test_k_epsilon_selectable(tmp_path):
    lib = (ROOT / "templates/library.toml").read_text().replace(
        'simulationType = "auto"', 'simulationType = "RAS"')
    (tmp_path / "templates").mkdir()
    shutil.copytree(ROOT / "templates/fluidizedBed", tmp_path / "templates/fluidizedBed")
    (tmp_path / "templates/library.toml").write_text(lib)
    generate("smoke", only=["base"], library=tmp_path / "templates/library.toml",
             cases_dir=tmp_path / "cases")
    case = tmp_path / "cases/base"
    assert read_parameters(case)["simulationType"] == "RAS"
    # and it runs: two steps of k-epsilon on a small bed
    from fbald.parameters import set_parameters
    from fbald.run import run_case
    set_parameters(case, nParticles=100, endTime=2e-5, writeInterval=1e-5)
    log = run_case(case, progress=False).read_text()
    assert "Selecting RAS turbulence model kEpsilon" in log
    assert "Solving for epsilon.gas" in log and log.rstrip().endswith("End")


def test_incompressible_gas_selectable(tmp_path):
    """generator.gasModel overrides the scene's pick; an unknown one is refused."""
    text = (ROOT / "templates/library.toml").read_text()
    (tmp_path / "templates").mkdir()
    shutil.copytree(ROOT / "templates/fluidizedBed", tmp_path / "templates/fluidizedBed")
    lib = tmp_path / "templates/library.toml"
    lib.write_text(text.replace('gasModel = "auto"', 'gasModel = "incompressible"'))
    generate("smoke", only=["f20kHz_A20um"], library=lib, cases_dir=tmp_path / "cases")
    assert read_parameters(tmp_path / "cases/f20kHz_A20um")["gasModel"] == "incompressible"
    lib.write_text(text.replace('gasModel = "auto"', 'gasModel = "ideal"'))
    with pytest.raises(CaseGenError, match="generator.gasModel = 'ideal': must be one of auto, "
                                           "incompressible, barotropic"):
        load_library(lib)


def snapshot(folder):
    return {p.relative_to(folder).as_posix(): p.read_bytes()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def test_no_clobbering_without_force(tmp_path):
    generate("smoke", only=["base"], cases_dir=tmp_path)
    case = tmp_path / "base"
    generate("smoke", only=["base"], cases_dir=tmp_path)       # pristine: regenerated
    (case / "log.ultrasonicDPMFoam").write_text("results\n")
    before = snapshot(case)
    with pytest.raises(CaseGenError, match="holds results or edits.*new log.ultrasonicDPMFoam"):
        generate("quick", only=["base"], cases_dir=tmp_path)
    assert snapshot(case) == before
    (case / "log.ultrasonicDPMFoam").unlink()
    par = case / "system/caseParameters"
    par.write_text(par.read_text().replace("packingSeed     1;", "packingSeed     2;"))
    with pytest.raises(CaseGenError, match="edited system/caseParameters"):
        generate("quick", only=["base"], cases_dir=tmp_path)
    assert read_parameters(case)["packingSeed"] == 2
    generate("quick", only=["base"], force=True, cases_dir=tmp_path)
    assert read_parameters(case)["packingSeed"] == 1
    quick = casegen.load_library()["fidelity"]["quick"]
    assert read_parameters(case)["nParticles"] == quick["nParticles"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["base"]   # no temporary folders


def test_atomic_write(tmp_path, monkeypatch):
    """A failure while writing leaves the old folder as it was, and no debris."""
    generate("smoke", only=["base"], cases_dir=tmp_path)
    before = snapshot(tmp_path / "base")
    real = casegen.render

    def broken(template, p, name, fidelity, dest, start=None):
        real(template, p, name, fidelity, dest, start)
        (dest / "system/controlDict").write_text("half written")
        raise OSError("disk full")

    monkeypatch.setattr(casegen, "render", broken)
    with pytest.raises(OSError, match="disk full"):
        generate("quick", only=["base"], force=True, cases_dir=tmp_path)
    assert snapshot(tmp_path / "base") == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["base"]


@pytest.mark.foam
@pytest.mark.parametrize("deltaT", [2.5e-6, 6.25e-7])
def test_template_writes_every_write_interval_at_a_small_step(tmp_path, deltaT):
    """The template counts its write interval in steps with #eval. v1912
    prints a plain $deltaT there with six decimals (2.5e-6 as 3e-06, 6.25e-7
    as 1e-06), so the 40 kHz case wrote every 83 steps instead of 100 and
    missed its end; the template's $[deltaT] keeps the value. Expected: the
    written times are the multiples of writeInterval = 8 steps up to the end,
    16 steps (the step count is the input, not the code's output)."""
    from fbald.parameters import set_parameters
    from fbald.run import run_case
    from fbald.post.readers import times
    generate("smoke", only=["base"], cases_dir=tmp_path)
    case = tmp_path / "base"
    set_parameters(case, nParticles=10, deltaT=deltaT, endTime=16 * deltaT,
                   writeInterval=8 * deltaT)
    run_case(case, progress=False)
    written = [float(t) for t in times(case) if float(t) > 0]
    assert written == pytest.approx([8 * deltaT, 16 * deltaT], rel=1e-9)


def test_cases_include_the_project_monitors():
    """The template's monitors are the files of postProcessing/, each
    included by name (wallMotion and axisProbes are there to add by hand:
    the vibrating wall's motion, and the sound along a gas-only column), and each generated case includes the same."""
    pattern = re.compile(r'#include "\$FBALD_ROOT/postProcessing/(\w+)"')
    sources = ("system/controlDict", "constant/kinematicCloudProperties")
    used = set(pattern.findall("".join((ROOT / "templates" / "fluidizedBed" / rel).read_text()
                                       for rel in sources)))
    files = {p.name for p in (ROOT / "postProcessing").iterdir()
             if p.is_file() and "." not in p.name}
    assert used <= files
    assert files - used == {"wallMotion", "axisProbes"}
    for name in NAMES:
        case = ROOT / "cases" / name
        assert set(pattern.findall("".join((case / rel).read_text() for rel in sources))) == used
        assert not (case / "system" / "monitors").exists()
