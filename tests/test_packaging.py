# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""What a non-editable install of the package holds: setuptools' build_py
(the step a wheel is built from, offline) on pyproject.toml, and the built
package run from outside the repository."""
import subprocess
import sys

from fbald.foam import ROOT


def test_built_package_has_post_and_its_tables(tmp_path):
    lib = tmp_path / "lib"
    subprocess.run([sys.executable, "-c", "from setuptools import setup; setup()", "-q",
                    "build_py", "--build-lib", str(lib)], cwd=ROOT, check=True,
                   capture_output=True)
    built = {p.relative_to(lib).as_posix() for p in lib.rglob("*") if p.is_file()}
    source = {p.relative_to(ROOT).as_posix() for p in (ROOT / "fbald").rglob("*")
              if p.is_file() and p.suffix in (".py", ".csv", ".txt", ".toml")
              and "__pycache__" not in p.parts}
    assert {"fbald/post/__init__.py", "fbald/post/readers.py",
            "fbald/data/compressible_gas.csv", "fbald/data/paper.toml"} <= built
    assert built == source
    # from outside the repository: the tables come from the built package
    out = subprocess.run([sys.executable, "-c",
                          "from fbald import tables; print(tables.DATA); "
                          "print(len(tables.compressible_gas()))"],
                         cwd=tmp_path, env={"PYTHONPATH": str(lib)}, check=True,
                         capture_output=True, text=True).stdout.split()
    assert out[0] == str(lib / "fbald" / "data") and int(out[1]) > 0
