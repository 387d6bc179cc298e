"""A case's parameters: ``system/caseParameters`` read with PyFoam."""
from __future__ import annotations

from pathlib import Path

from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

PARAMETERS = Path("system") / "caseParameters"


def read_parameters(case: Path | str) -> dict:
    """Return the case's parameters as a plain dict of Python values."""
    parsed = ParsedParameterFile(str(Path(case) / PARAMETERS), noHeader=False)
    return dict(parsed.content)


def set_parameters(case: Path | str, **values) -> None:
    """Change entries of the case's caseParameters in place (PyFoam)."""
    parsed = ParsedParameterFile(str(Path(case) / PARAMETERS), noHeader=False)
    for key, value in values.items():
        if key not in parsed.content:
            raise KeyError(f"{key} is not a parameter of {case}")
        parsed[key] = value
    parsed.writeFile()
