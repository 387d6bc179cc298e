# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The post-processing on a real tiny run of the template.

300 particles in a 0.4 x 0.2 mm column settle for 4 ms with no gas inflow,
so that cohesive contacts form; the case is made with fbald's own tools
(template copy, set_parameters, blockMesh, fbald packing, the solver).
"""
import shutil

import numpy as np
import pytest

from fbald.foam import ROOT, run_app
from fbald.parameters import read_parameters, set_parameters
from fbald.post import readers
from fbald.post.case import analyse
from fbald.post.contacts import (contacts_from_records, contacts_geometric, coordination_numbers,
                                 separation_overlap_of)

pytestmark = pytest.mark.foam

TEMPLATE = ROOT / "templates" / "fluidizedBed"
N = 300


@pytest.fixture(scope="module")
def settled(tmp_path_factory):
    case = tmp_path_factory.mktemp("post") / "settle"
    shutil.copytree(TEMPLATE, case)
    set_parameters(case, nParticles=N, packingGap=0.05, Lx=4e-4, Ly=2e-4, nx=2, ny=1,
                   Lz=4e-3, vibratingHeight=2e-3, nzVibrating=10, nzAbove=10, Uinlet=0.0,
                   endTime=4e-3, writeInterval=2e-3)
    for app, args in (("blockMesh", ()), ("fbald", ("packing", ".")), ("ultrasonicDPMFoam", ())):
        run_app(app, case, *args, timeout=600)
    return case


def test_reader_gets_every_particle_in_its_cell(settled):
    """The particle count injected, and each Cartesian position inside the
    cell the positions file names (half a cell from its centre)."""
    p = read_parameters(settled)
    times = readers.cloud_times(settled)
    assert [float(t) for t in times] == pytest.approx([2e-3, 4e-3])
    cc = readers.cell_centres(settled)
    half = np.array([p["Lx"] / p["nx"], p["Ly"] / p["ny"], p["vibratingHeight"] / p["nzVibrating"]]) / 2
    for t in times:
        cl = readers.read_cloud(settled, t)
        P = cl.particles
        assert len(P) == N and len(cl.records) == N
        assert sorted(P["origId"]) == list(range(N))
        assert np.allclose(P["d"], p["dParticle"])
        cell = readers.read_list(settled / t / "lagrangian" / "kinematicCloud" / "positions", 4)[:, 3]
        off = np.abs(P[["x", "y", "z"]].to_numpy() - cc[cell.astype(int)])
        assert (off <= half * (1 + 1e-9)).all()


def test_record_contacts_agree_with_geometry(settled):
    """Every overlapping pair holds a record (the model creates one on
    touch), and every recorded pair is closer than the JKR separation
    distance; so the coordination numbers of touching pairs agree."""
    p = read_parameters(settled)
    sep = separation_overlap_of(p)
    cl = readers.read_cloud(settled, readers.cloud_times(settled)[-1])
    P = cl.particles
    xyz, d = P[["x", "y", "z"]].to_numpy(), P["d"].to_numpy()
    rec = contacts_from_records(P["origProcId"], P["origId"], cl.records)
    touching = contacts_geometric(xyz, d, 0.0)
    assert len(touching) >= 20
    rec_set, touch_set = set(map(tuple, rec)), set(map(tuple, touching))
    assert touch_set <= rec_set
    gap = np.linalg.norm(xyz[rec[:, 0]] - xyz[rec[:, 1]], axis=1) - 0.5 * (d[rec[:, 0]] + d[rec[:, 1]])
    assert (gap < -sep).all()
    cn_rec_touching = coordination_numbers(np.array([q for q in rec if tuple(q) in touch_set]), N)
    assert np.array_equal(cn_rec_touching, coordination_numbers(touching, N))
    assert set(map(tuple, contacts_geometric(xyz, d, sep))) >= rec_set


def test_analysis_and_report_of_the_run(settled, tmp_path):
    from fbald.report import write_report

    a = analyse(settled)
    assert a.criterion == "records" and a.values["particles"] == N
    assert a.cn_time["time"].tolist() == pytest.approx([2e-3, 4e-3])
    assert a.cn_dist["count"].sum() == N and a.size_dist["particle_fraction"].sum() == pytest.approx(1)
    # the cloud's particle volume per slab and 1 - alpha.gas are the same
    # numbers (voidFraction deposits a parcel's volume in its cell)
    assert a.profiles["solid_particles"].to_numpy() == pytest.approx(a.profiles["solid_gas"].to_numpy(), rel=1e-6)
    md = write_report([settled], tmp_path / "report")
    text = md.read_text()
    for name in ("fig4a_pressure_drop.png", "fig10_distributions.png", "fig11_cn_x.png"):
        assert (tmp_path / "report" / name).stat().st_size > 10_000 and name in text
    assert (tmp_path / "report" / "report.html").is_file()
    # two written times: too few for the mean CN's check, so the statistics
    # are the latest written time's and the report says the window is not steady
    assert not a.window.steady and a.window.samples["cn"] == 2
    assert a.window_times == pytest.approx([4e-3])
    assert "not steady" in text
    # the compact copy (fbald.results) reports the same claims and cases
    from fbald import results
    saved = results.save_case(a, settled, tmp_path / "saved" / settled.name)
    again = write_report([saved], tmp_path / "again")
    assert (tmp_path / "again" / "claims.md").read_text() == (tmp_path / "report" / "claims.md").read_text()
    cases = lambda md: md.read_text().split("## Cases", 1)[1].split("## Figures", 1)[0]  # noqa: E731
    assert cases(again) == cases(md)
