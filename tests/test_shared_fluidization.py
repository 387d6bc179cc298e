# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""One shared fluidization (fbald.shared): every vibrating case starts from
the base case's written state at the wall's start t0, bit for bit, and says
so; the generator refuses a library whose cases cannot share it."""
import shutil

import pytest

from fbald import shared
from fbald.casegen import LIBRARY, CaseGenError, generate
from fbald.foam import ROOT
from fbald.logs import cloud_history
from fbald.parameters import read_parameters
from fbald.run import run_case


def files(folder):
    return {p.relative_to(folder).as_posix(): p.read_bytes()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    root = tmp_path_factory.mktemp("shared")
    generate("smoke", only=["base", "f20kHz_A20um", "f40kHz_A20um"], cases_dir=root)
    return root


def test_only_vibrating_cases_take_the_state(library):
    assert shared.source(library / "base") is None
    for name in ("f20kHz_A20um", "f40kHz_A20um"):
        base, t0 = shared.source(library / name)
        assert base == library / "base"
        assert t0 == pytest.approx(read_parameters(library / name)["vibrationStart"])


@pytest.mark.foam
def test_vibrating_cases_start_from_the_base_state(library):
    """Running a vibrating case first runs the base (it has no results yet),
    then copies its written t0 into the case: every file of it (gas fields,
    particles, contact records, the injector's state) byte for byte, plus
    the wall's pointDisplacement. The case steps on from t0 with the base's
    particles (no packing, no injection), and a second vibrating case starts
    from the very same state without running the base again."""
    base, f20, f40 = library / "base", library / "f20kHz_A20um", library / "f40kHz_A20um"
    run_case(f20, progress=False)
    t0 = read_parameters(f20)["vibrationStart"]
    state = shared.time_folder(base, t0)
    assert state is not None
    copied = files(f20 / state.name)
    assert copied.pop("pointDisplacement")
    assert copied == files(state)
    assert "collisionRecordsPairOrigIdOfOther" in " ".join(copied)
    note = (f20 / shared.START).read_text()
    assert f"started from base at t = {state.name} s" in note
    assert shared.digest(state)[:16] in note
    assert not (f20 / "log.packing").exists()
    log = (f20 / "log.ultrasonicDPMFoam").read_text()
    first = float(log.split("\nTime = ", 1)[1].split("\n", 1)[0])
    assert first == pytest.approx(t0 + read_parameters(f20)["deltaT"], rel=1e-9)
    n = read_parameters(f20)["nParticles"]
    hist = cloud_history(f20 / "log.ultrasonicDPMFoam")
    assert (hist.parcels + hist.escaped == n).all() and hist.added.max() <= n
    base_log = (base / "log.ultrasonicDPMFoam").read_bytes()
    run_case(f40, progress=False)
    assert (base / "log.ultrasonicDPMFoam").read_bytes() == base_log
    other = files(f40 / state.name)
    other.pop("pointDisplacement")
    assert other == files(state)


def test_generator_refuses_cases_that_cannot_share(tmp_path):
    """A vibrating case with another particle count, a base that does not
    write at t0, a base that is not in the library: one line each, nothing
    written."""
    text = LIBRARY.read_text()
    (tmp_path / "templates").mkdir()
    shutil.copytree(ROOT / "templates/fluidizedBed", tmp_path / "templates/fluidizedBed")
    lib = tmp_path / "templates/library.toml"
    out = tmp_path / "cases"
    cases = [("[cases.f20kHz_A20um]\n", "[cases.f20kHz_A20um]\nnParticles = 900\n",
              "case f20kHz_A20um: cannot start from base's state: they differ in nParticles"),
             ('sharedFluidization = "base"', 'sharedFluidization = "bed"',
              "generator.sharedFluidization = 'bed': not a case of the library")]
    for old, new, message in cases:
        assert old in text
        lib.write_text(text.replace(old, new, 1))
        with pytest.raises(CaseGenError, match=message):
            generate("smoke", library=lib, cases_dir=out)
        assert not out.exists()
    lib.write_text(text.replace("[cases.base]\n", "[cases.base]\nwriteInterval = 4e-5\n", 1))
    with pytest.raises(CaseGenError, match="base does not write at t0 = 0.0001 s"):
        generate("smoke", library=lib, cases_dir=out)


def test_slurm_job_of_a_shared_case(library, tmp_path):
    """fbald run --slurm of a vibrating case: refused in one line while the
    base has not written t0 (nothing written); once it has, the state is
    copied in when the job is written, so the job resumes from t0."""
    from fbald.cli import main
    gen = tmp_path / "lib"
    generate("smoke", only=["base", "f20kHz_A20um"], cases_dir=gen)
    case = gen / "f20kHz_A20um"
    before = files(case)
    assert main(["run", "--slurm", str(case)]) == 2
    assert files(case) == before
    t0 = read_parameters(case)["vibrationStart"]
    state = shared.time_folder(library / "base", t0)
    if state is None:
        pytest.skip("needs the base state of test_vibrating_cases_start_from_the_base_state")
    shutil.copytree(state, gen / "base" / state.name)
    shutil.copy2(library / "base/constant/kinematicCloudPositions", gen / "base/constant")
    assert main(["run", "--slurm", str(case)]) == 0
    assert (case / "job.slurm").is_file() and (case / shared.START).is_file()
    assert files(case / state.name).keys() - {"pointDisplacement"} == files(state).keys()
