"""Shared fixtures: the built FMUs in dist/ (``make fmus`` writes them)."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"
FMU_IDS = ["mobman_plant", "mobman_controller", "mobman_trajectory"]


@pytest.fixture(params=FMU_IDS)
def fmu_path(request):
    """Path of each built ``.fmu`` in turn."""
    path = DIST / f"{request.param}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    return path
