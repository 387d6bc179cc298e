# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""The diffusion smoothing of the coupling fields (libfbaldCouplingSmoothing),
driven by tests/smoothingDriver on box meshes.

References, all independent of the C++:

- a particle's volume deposited in its cell and diffused over the pseudo-time
  T = b^2/2 is, in free space, the cell's box convolved with the Gaussian of
  standard deviation b per direction (the heat kernel); the cell averages of
  that convolution are written here with erf;
- at a plane wall a zero-flux boundary gives the same kernel plus its mirror
  image (the method of images);
- the cell field of that kernel has the second moment b^2 + h^2/6 per
  direction (the Gaussian's and the two cell boxes' h^2/12 each), computed
  here from the reference field itself;
- the integral of the density is conserved (zero-flux boundaries).
"""
from pathlib import Path

import numpy as np
import pytest
from scipy.special import erf

from fbald.foam import FoamError, run_app
from fbald.post.readers import read_cell_field

pytestmark = pytest.mark.foam

VOLUME = np.pi / 6 * 40e-6**3       # one paper particle
FORCE = np.array([0.0, 0.0, 1e-9])  # its force on the gas [N]
BANDWIDTH = 100e-6                  # kernel standard deviation [m]
LENGTH = 1e-3                       # box edge: five bandwidths each side

HEADER = "FoamFile {{ version 2.0; format ascii; class dictionary; object {}; }}\n"


def write_box(case: Path, cells: int, particles, smoothing="diffusion",
              coeffs=None):
    """A cube of edge LENGTH with cells^3 uniform cells, walls all round."""
    (case / "system").mkdir(parents=True, exist_ok=True)
    (case / "constant").mkdir(exist_ok=True)
    (case / "system/controlDict").write_text(
        HEADER.format("controlDict")
        + "application smoothingDriver; startFrom startTime; startTime 0;"
          " stopAt endTime; endTime 1; deltaT 1; writeControl timeStep;"
          " writeInterval 1; writeFormat ascii; writePrecision 17;\n")
    (case / "system/fvSchemes").write_text(
        HEADER.format("fvSchemes")
        + "ddtSchemes { default Euler; } gradSchemes { default Gauss linear; }"
          " divSchemes { default none; }"
          " laplacianSchemes { default Gauss linear corrected; }"
          " interpolationSchemes { default linear; }"
          " snGradSchemes { default corrected; }\n")
    (case / "system/fvSolution").write_text(HEADER.format("fvSolution"))
    (case / "system/decomposeParDict").write_text(
        HEADER.format("decomposeParDict")
        + "numberOfSubdomains 2; method simple;"
          " coeffs { n (2 1 1); delta 0.001; }\n")
    L = LENGTH * 1e3
    (case / "system/blockMeshDict").write_text(
        HEADER.format("blockMeshDict")
        + f"convertToMeters 1e-3;\nvertices ( (0 0 0) ({L} 0 0) ({L} {L} 0)"
          f" (0 {L} 0) (0 0 {L}) ({L} 0 {L}) ({L} {L} {L}) (0 {L} {L}) );\n"
          f"blocks ( hex (0 1 2 3 4 5 6 7) ({cells} {cells} {cells})"
          " simpleGrading (1 1 1) );\n"
          "boundary ( walls { type wall; faces ( (0 4 7 3) (1 2 6 5)"
          " (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7) ); } );\n")
    entries = " ".join(f"{k} {v};" for k, v in
                       (coeffs or {"bandwidth": BANDWIDTH}).items())
    (case / "constant/couplingProperties").write_text(
        HEADER.format("couplingProperties")
        + f"smoothing {smoothing};\n{smoothing}Coeffs {{ {entries} }}\n")
    rows = " ".join(
        f"{{ position ({x!r} {y!r} {z!r}); volume {VOLUME!r};"
        f" force ({FORCE[0]} {FORCE[1]} {FORCE[2]}); }}"
        for x, y, z in particles)
    (case / "constant/smoothingDriverProperties").write_text(
        HEADER.format("smoothingDriverProperties") + f"particles ( {rows} );\n")


def smooth(case: Path, cells: int, particles, parallel=False, **kw):
    """Mesh, deposit, smooth; return (theta, force, centres, log text)."""
    write_box(case, cells, particles, **kw)
    run_app("blockMesh", case)
    if parallel:
        run_app("decomposePar", case)
        log = run_app("mpirun", case, "-np", "2", "smoothingDriver", "-parallel",
                      log="log.smoothingDriver")
        run_app("reconstructPar", case, "-withZero")
    else:
        log = run_app("smoothingDriver", case)
    n = cells**3
    return (read_cell_field(case, "0", "theta", n),
            read_cell_field(case, "0", "force", n),
            read_cell_field(case, "0", "C", n), log.read_text())


def totals(log: str):
    """The driver's (before, after) totals of theta*V and of force_z*V."""
    line = next(l for l in log.splitlines() if l.startswith("sum theta*V"))
    vol = [float(v) for v in line.split()[2:4]]
    line = next(l for l in log.splitlines() if l.startswith("sum force*V"))
    nums = [float(v) for v in line.replace("(", " ").replace(")", " ").split()[2:]]
    return vol, (nums[2], nums[5])


def box_gauss(x, centre, h, b=BANDWIDTH):
    """Cell averages (cells of width h at x) of a box of width h at centre
    convolved with the Gaussian of standard deviation b, per unit length."""
    s, w = np.polynomial.legendre.leggauss(40)
    s = s * h / 2
    w = w / 2
    out = np.zeros_like(x)
    for si, wi in zip(s, w):
        hi = (x + h / 2 - centre - si) / (np.sqrt(2) * b)
        lo = (x - h / 2 - centre - si) / (np.sqrt(2) * b)
        out += wi * 0.5 * (erf(hi) - erf(lo)) / h
    return out


def kernel(C, centre, h, mirror_x=None):
    """The free-space kernel of a cell deposit, with its image in the plane
    x = mirror_x if given, times the particle's volume."""
    k = np.ones(len(C))
    for d in range(3):
        g = box_gauss(C[:, d], centre[d], h)
        if d == 0 and mirror_x is not None:
            g = g + box_gauss(C[:, d], 2 * mirror_x - centre[d], h)
        k *= g
    return VOLUME * k


@pytest.mark.parametrize("per_band", [1, 2, 3, 5])
def test_one_particle_kernel(tmp_path, per_band):
    """One particle near the box centre: the total volume and force conserved
    to 1e-12, and the field the heat kernel's cell field within 2 % of its
    peak at every mesh from one to five cells per bandwidth, with that
    field's width within 1 %."""
    cells = int(round(LENGTH / BANDWIDTH * per_band))
    h = LENGTH / cells
    centre_cell = (cells // 2 + 0.5) * h
    p = centre_cell + 0.1 * h     # off the cell centre, inside the cell
    theta, force, C, log = smooth(tmp_path, cells, [(p, p, p)])

    (v0, v1), (f0, f1) = totals(log)
    assert v0 == pytest.approx(VOLUME, rel=1e-14)
    assert abs(v1 - v0) < 1e-12 * v0
    assert abs(f1 - f0) < 1e-12 * abs(f0)
    assert abs(np.sum(force[:, 2]) * h**3 - FORCE[2]) < 1e-12 * FORCE[2]

    ref = kernel(C, [centre_cell] * 3, h)

    # Width: second moment about the deposit's cell centre, per direction,
    # against the reference field's own (b^2 + h^2/6 but for the box's ends)
    w = theta * h**3 / VOLUME
    w_ref = ref * h**3 / VOLUME
    for d in range(3):
        var = np.sum(w * (C[:, d] - centre_cell) ** 2)
        var_ref = np.sum(w_ref * (C[:, d] - centre_cell) ** 2)
        assert var_ref == pytest.approx(BANDWIDTH**2 + h**2 / 6, rel=1e-3)
        assert np.sqrt(var) == pytest.approx(np.sqrt(var_ref), rel=0.01), d

    err = np.abs(theta - ref).max() / ref.max()
    print(f"cells per bandwidth {per_band}: largest deviation from the heat"
          f" kernel {err:.4f} of its peak")
    assert err < 0.02
    # the smoothed volume fraction stays positive (to round-off) and below
    # the deposit's
    assert theta.min() >= -1e-14 * theta.max()
    assert theta.max() < VOLUME / h**3


def test_implicit_integration(tmp_path):
    """The implicit (BDF2) pseudo-time steps give the same kernel: conserved
    to 1e-12 and within 2.5 % of the heat kernel at five cells per bandwidth."""
    cells = int(round(LENGTH / BANDWIDTH * 5))
    h = LENGTH / cells
    c = (cells // 2 + 0.5) * h
    theta, _, C, log = smooth(tmp_path, cells, [(c, c, c)], coeffs={
        "bandwidth": BANDWIDTH, "integration": "implicit", "nSteps": 8})
    (v0, v1), _ = totals(log)
    assert abs(v1 - v0) < 1e-12 * v0
    ref = kernel(C, [c] * 3, h)
    err = np.abs(theta - ref).max() / ref.max()
    print(f"implicit, 5 cells per bandwidth: deviation {err:.4f}")
    assert err < 0.025


def test_mesh_convergence(tmp_path):
    """The deviation from the heat kernel shrinks with the cells as a
    fourth-order scheme's ((5/1.5)^4 = 123): at least 30x from 1.5 to 5
    cells per bandwidth (a second-order one gives 11x)."""
    errs = []
    for per_band in (1.5, 5):
        cells = int(round(LENGTH / BANDWIDTH * per_band))
        h = LENGTH / cells
        c = (cells // 2 + 0.5) * h
        theta, _, C, _ = smooth(tmp_path / str(per_band), cells, [(c, c, c)])
        ref = kernel(C, [c] * 3, h)
        errs.append(np.abs(theta - ref).max() / ref.max())
    print(f"deviation at 1.5 and 5 cells per bandwidth: {errs}")
    assert errs[1] < errs[0] / 30


def test_wall_reflects_kernel(tmp_path):
    """A particle 0.5 b from a wall: none of its volume leaves the box, and
    the field is the kernel plus its mirror image in the wall."""
    cells = 50
    h = LENGTH / cells
    x = 2.5 * h                       # a cell centre, 0.5 b from x = 0
    c = (cells // 2 + 0.5) * h
    theta, _, C, log = smooth(tmp_path, cells, [(x, c, c)])
    (v0, v1), _ = totals(log)
    assert abs(v1 - v0) < 1e-12 * v0
    ref = kernel(C, [x, c, c], h, mirror_x=0.0)
    err = np.abs(theta - ref).max() / ref.max()
    print(f"near the wall: largest deviation from the reflected kernel {err:.4f}")
    assert err < 0.02
    # without the image the field at the wall would be about half as large
    free = kernel(C, [x, c, c], h)
    at_wall = C[:, 0] < h
    assert np.sum(theta[at_wall]) > 1.5 * np.sum(free[at_wall])


def test_parallel_equals_serial(tmp_path):
    """Two ranks split through the particle's kernel give the serial fields
    to the linear solver's round-off."""
    cells = 20
    h = LENGTH / cells
    c = (cells // 2 + 0.5) * h
    parts = [(c - 0.3 * h, c, c), (c + 1.2 * h, c + h, c - h)]
    serial, fs, _, _ = smooth(tmp_path / "serial", cells, parts)
    par, fp, _, log = smooth(tmp_path / "parallel", cells, parts, parallel=True)
    assert np.abs(par - serial).max() < 1e-10 * serial.max()
    assert np.abs(fp - fs).max() < 1e-10 * np.abs(fs).max()
    (v0, v1), _ = totals(log)
    assert abs(v1 - v0) < 1e-12 * v0


@pytest.mark.parametrize("entry, text", [
    ({"smoothing": "gaussian"}, "Unknown smoothing gaussian"),
    ({"bandwidth": -1e-4}, "bandwidth"),
    ({"bandwidth": 1e-4, "nSteps": 0}, "nSteps"),
    ({"bandwidth": 1e-4, "integration": "rk4"}, "integration"),
])
def test_bad_entries(tmp_path, entry, text):
    """An unknown model or an entry out of range stops with FatalIOError
    naming it and what is allowed."""
    smoothing = entry.pop("smoothing", "diffusion")
    with pytest.raises(FoamError) as err:
        smooth(tmp_path, 4, [(5e-4, 5e-4, 5e-4)], smoothing=smoothing,
               coeffs=entry or {"bandwidth": 1e-4})
    msg = str(err.value)
    assert "FOAM FATAL IO ERROR" in msg and text in msg and "allowed" in msg
