# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Saved results (fbald.results) on generated smoke cases given synthetic
monitors (no run): what is saved reads back as the same analysis, the
report of the saved copies says what the report of the cases says, the
saved folder is small, and ``fbald report`` picks a case's own results over
its saved copy and the saved copy where the case has none."""
import gzip
import json
import shutil

import numpy as np
import pytest

from fbald import results
from fbald.casegen import generate
from fbald.cli import main
from fbald.post.case import analyse

HEAD = {"pressureDrop": ("fieldValueDelta.dat", "# Time            \tp\n"),
        "bedHeight": ("fieldExtents.dat", "# Field extents\n# Time  kinematicCloudTheta_internal\n"),
        "cloudStatistics": ("kinematicCloud.dat", "# Time  nParcels  mass\n")}


def write_monitors(case, t, dp, height):
    start = f"{t[0] - (t[1] - t[0]):g}"
    rows = {"pressureDrop": [f"{a:.6g}\t{b:.10e}" for a, b in zip(t, dp)],
            "bedHeight": [f"{a:.6g}  (1e-4 1e-4 1e-4) (2.9e-3 3e-4 {h:.6e})" for a, h in zip(t, height)],
            "cloudStatistics": [f"{a:.6g}\t1000\t9.2e-9" for a in t]}
    for name, (file, head) in HEAD.items():
        folder = case / "postProcessing" / name / start
        folder.mkdir(parents=True)
        (folder / file).write_text(head + "\n".join(rows[name]) + "\n")


@pytest.fixture
def library(tmp_path):
    """base and f20kHz_A20um at smoke fidelity; base with a steady
    pressure drop (mean 1 Pa) and bed, the vibrating case with a 2 Pa sine
    at f on a steady mean."""
    cases = tmp_path / "cases"
    generate("smoke", only=["base", "f20kHz_A20um"], cases_dir=cases)
    rng = np.random.default_rng(3)
    t = np.arange(1, 2001) * 5e-6
    write_monitors(cases / "base", t, 1 + 0.1 * rng.normal(size=len(t)),
                   np.full(len(t), 5e-4))
    tv = 1e-4 + np.arange(1, 2001) * 5e-6
    write_monitors(cases / "f20kHz_A20um", tv,
                   1 + 2 * np.sin(2 * np.pi * 20e3 * (tv - 1e-4)) + 0.1 * rng.normal(size=len(tv)),
                   np.full(len(tv), 5e-4))
    return cases


def test_saved_results_read_back_as_the_analysis(library, tmp_path):
    out = results.save(sorted(library.iterdir()), "smoke", tmp_path / "results",
                       progress=lambda s: None)
    assert out == tmp_path / "results" / "smoke"
    for name in ("base", "f20kHz_A20um"):
        fresh, saved = analyse(library / name), results.load(out / name)
        assert results.is_saved(out / name)
        assert json.dumps(saved.values, sort_keys=True) == \
            json.dumps(json.loads(json.dumps(fresh.values)), sort_keys=True)
        assert saved.window.start == fresh.window.start and saved.window.since == fresh.window.since
        assert np.array_equal(saved.pressure.to_numpy(), fresh.pressure.to_numpy())
        assert np.allclose(saved.spectrum.to_numpy(), fresh.spectrum.to_numpy())
        assert (out / name / "postProcessing" / "pressureDrop").is_dir()
        gz = next((out / name / "postProcessing" / "pressureDrop").glob("*/*.gz"))
        src = next((library / name / "postProcessing" / "pressureDrop").glob("*/*.dat"))
        assert gzip.decompress(gz.read_bytes()) == src.read_bytes()
    # the window (steady from the start) and the 2 Pa amplitude at f
    assert saved.values["dp_amp_f"] == pytest.approx(2.0, rel=0.02)
    for name in ("report.md", "claims.md", "fig4a_pressure_drop.png", "fig9_cn_time.png"):
        assert (out / name).is_file()
    assert "| the paper's claim |" in (out / "claims.md").read_text()
    size = sum(p.stat().st_size for p in (out / "base").rglob("*") if p.is_file())
    assert size < 200_000, size


def test_report_takes_a_case_own_results_else_the_saved_copy(library, tmp_path, capsys):
    root = tmp_path / "results"
    results.save(sorted(library.iterdir()), None, root, progress=lambda s: None)
    # both cases ran: their own folders
    assert results.sources(library, root) == [library / "base", library / "f20kHz_A20um"]
    # a fresh clone: no results in cases/, the saved copies instead
    for case in library.iterdir():
        shutil.rmtree(case / "postProcessing")
    assert results.sources(library, root) == [root / "smoke" / "base", root / "smoke" / "f20kHz_A20um"]
    assert main(["report", "-o", str(tmp_path / "rep"), "--cases-root", str(library),
                 "--results", str(root)]) == 0
    assert "f20kHz_A20um" in (tmp_path / "rep" / "report.md").read_text()
    # nothing to save: one line, non-zero
    assert main(["results", "save", "--cases-root", str(library), "--to", str(root)]) == 2
    assert "no case holds results" in capsys.readouterr().err


def test_saving_refuses_a_fidelity_the_cases_are_not(library, tmp_path, capsys):
    assert main(["results", "save", "--fidelity", "study", "--cases-root", str(library),
                 "--to", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert "--fidelity study: the cases were generated at smoke" in err
    assert not (tmp_path / "r").exists()
