# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""fbald run: progress, one log per application, SIGINT -> the case writes its
current time and exits cleanly, and the resumed run reproduces an
uninterrupted one (particles and contact records)."""
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from fbald.casegen import generate
from fbald.foam import ROOT
from fbald.logs import fatal_errors
from fbald.parameters import set_parameters
from fbald.run import latest_time, time_dirs

pytestmark = pytest.mark.foam

END = 3e-3
CUT = 2.3e-3   # after the bottom layer has landed: contacts in progress


def fbald(*args):
    return [sys.executable, "-m", "fbald.cli", *args]


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    root = tmp_path_factory.mktemp("run")
    generate("smoke", only=["base"], cases_dir=root)
    # a small cohesive bed that the gas presses onto the bottom (a downward
    # inlet velocity, set past the generator's checks): contacts form
    set_parameters(root / "base", Lx=1e-3, nx=5, Ly=2e-4, ny=1, nParticles=300, packingGap=0.05,
                   Uinlet=-0.05, endTime=END,
                   writeInterval=1.5e-3)
    shutil.copytree(root / "base", root / "whole", symlinks=True)
    shutil.move(root / "base", root / "cut")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    done = subprocess.run(fbald("run", str(root / "whole")), env=env, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return root, env, done


def test_logs_and_progress(pair):
    root, _, done = pair
    for app in ("blockMesh", "packing", "ultrasonicDPMFoam"):
        assert (root / "whole" / f"log.{app}").is_file()
    assert "100.0 %" in done.stderr and "t = 0.003 / 0.003 s" in done.stderr
    assert latest_time(root / "whole") == pytest.approx(END)


def read_cloud(case, t):
    """Per-particle U, angular momentum, ids, and the contact records (PyFoam)."""
    folder = case / f"{t:g}" / "lagrangian" / "kinematicCloud"

    def field(name):
        return ParsedParameterFile(str(folder / name), listDictWithHeader=True).content

    def vectors(items):
        return np.array([[float(v) for v in str(item).strip("()").split()] for item in items])

    out = {"U": vectors(field("U")), "omega": vectors(field("angularMomentum")),
           "origId": np.array(field("origId"))}
    # contact state: per particle, the partners' ids and the records' data
    out["partners"] = [list(r) for r in field("collisionRecordsPairOrigIdOfOther")]
    out["pairData"] = [vectors(r) if len(r) else np.zeros((0, 3))
                       for r in field("collisionRecordsPairData")]
    out["wallData"] = [vectors(r) if len(r) else np.zeros((0, 3))
                       for r in field("collisionRecordsWallData")]
    return out


def test_interrupt_and_resume(pair):
    root, env, _ = pair
    cut = root / "cut"
    proc = subprocess.Popen(fbald("run", "--quiet", str(cut)), env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log = cut / "log.ultrasonicDPMFoam"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        text = log.read_text() if log.exists() else ""
        times = re.findall(r"^Time = (\S+)$", text, re.M)
        if times and float(times[-1]) >= CUT:
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "resume" in err
    t_cut = latest_time(cut)
    assert CUT <= t_cut < END             # it wrote the time it had reached
    assert any(read_cloud(cut, t_cut)["partners"]), "the test needs contacts at the cut"
    text = log.read_text()
    assert fatal_errors(log) == []
    assert text.rstrip().endswith("End")  # a clean exit, not a kill
    assert f"Time = {t_cut:g}" in text

    again = subprocess.run(fbald("run", "--quiet", str(cut)), env=env, capture_output=True,
                           text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    assert latest_time(cut) == pytest.approx(END)
    assert f"start from {t_cut:g} s" in log.read_text()

    a, b = read_cloud(root / "whole", END), read_cloud(cut, END)
    assert len(a["origId"]) == 300 and np.array_equal(a["origId"], b["origId"])
    assert a["partners"] == b["partners"] and any(a["partners"])
    # The case writes 10 significant digits in ASCII, so the resumed run
    # starts from a state rounded at ~1e-10, which the contacts can amplify
    # (chaotically, in a few particles). Same particles, same contacts; the
    # velocities agree to 1e-4 of the largest for most particles and on average.
    scale = np.abs(a["U"]).max()
    per = np.abs(a["U"] - b["U"]).max(axis=1) / scale
    assert np.median(per) < 1e-5
    assert (per < 1e-4).mean() > 0.75
    assert np.abs(a["U"].mean(axis=0) - b["U"].mean(axis=0)).max() < 1e-3 * scale
    shuffled = np.roll(a["U"], 1, axis=0)                  # the checks can fail
    assert (np.abs(a["U"] - shuffled).max(axis=1) / scale < 1e-4).mean() < 0.75
    for key in ("pairData", "wallData"):
        assert [x.shape for x in a[key]] == [y.shape for y in b[key]]


def test_monitor_shows_the_latest_values(pair, capsys):
    from fbald.cli import main
    root, _, _ = pair
    case = root / "whole"
    assert main(["monitor", "--once", str(case)]) == 0
    out = capsys.readouterr().out
    dp = np.loadtxt(case / "postProcessing/pressureDrop/0/fieldValueDelta.dat")[-1, 1]
    info = np.loadtxt(case / "postProcessing/cloudStatistics/0/kinematicCloud.dat")[-1]
    assert f"pressure drop        {dp:.4g} Pa" in out
    assert f"particles            {int(info[1])}   mass {info[2]:.4g} kg" in out
    assert int(info[1]) == 300
    assert "left via the outlet  0" in out
    assert "t = 0.003 / 0.003 s" in out and "100.0 %" in out
    assert out.count("probe ") == 4


def test_edited_case_is_refused_then_rerun(pair, tmp_path):
    """A run case whose caseParameters change: fbald run refuses in one line
    and writes nothing; --rerun removes the results and runs the new inputs
    (an endTime before the written times: results past the end otherwise)."""
    root, env, _ = pair
    case = tmp_path / "edited"
    shutil.copytree(root / "whole", case, symlinks=True)
    end = END / 3
    set_parameters(case, endTime=end, writeInterval=end)
    before = {p: p.read_bytes() for p in sorted(case.rglob("*")) if p.is_file()}
    done = subprocess.run(fbald("run", "--quiet", str(case)), env=env, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 1
    assert len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert "its inputs changed" in done.stderr and "endTime 0.003 -> 0.001" in done.stderr
    assert {p: p.read_bytes() for p in sorted(case.rglob("*")) if p.is_file()} == before

    again = subprocess.run(fbald("run", "--quiet", "--rerun", str(case)), env=env,
                           capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    assert time_dirs(case) == [0.0, pytest.approx(end)]
    log = (case / "log.ultrasonicDPMFoam").read_text()
    assert log.count("// fbald run: start from") == 1 and fatal_errors(case / "log.ultrasonicDPMFoam") == []
    assert subprocess.run(fbald("run", "--quiet", str(case)), env=env, capture_output=True,
                          text=True, timeout=120).returncode == 0     # now current: done


def test_allrun_writes_the_logs_fbald_run_writes(pair, tmp_path):
    """The case's own Allrun names each step's log as fbald run does."""
    root, env, _ = pair
    generate("smoke", only=["base"], cases_dir=tmp_path)
    case = tmp_path / "base"
    set_parameters(case, Lx=1e-3, nx=5, Ly=2e-4, ny=1, nParticles=50, endTime=1e-5,
                   writeInterval=1e-5)
    done = subprocess.run(["bash", str(case / "Allrun")], env=dict(env, FBALD_ROOT=str(ROOT)),
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    logs = sorted(p.name for p in case.glob("log.*"))
    assert logs == sorted(p.name for p in (root / "whole").glob("log.*"))
    assert logs == ["log.blockMesh", "log.packing", "log.ultrasonicDPMFoam"]
    assert "fbald packing: 50 particles" in (case / "log.packing").read_text()
