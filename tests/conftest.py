"""Shared pytest fixtures: copies of OpenFOAM cases in a scratch folder."""
import shutil
from pathlib import Path

import pytest

from fbald.foam import ROOT

TEST_CASES = ROOT / "tests" / "cases"


@pytest.fixture
def case_copy(tmp_path):
    """Return a function that copies a case folder into tmp_path and returns it.

    ``case_copy("name")`` takes ``tests/cases/name``; an absolute or
    root-relative path may be given instead.
    """
    def copy(name, dest=None):
        src = Path(name)
        if not src.is_absolute():
            src = TEST_CASES / name if (TEST_CASES / name).is_dir() else ROOT / name
        dst = tmp_path / (dest or src.name)
        shutil.copytree(src, dst, ignore=shutil.ignore_patterns("log.*", "processor*"))
        return dst
    return copy
