"""Shared fixtures: the built FMUs in dist/ (FMI 2.0) and dist/fmi3/ (FMI 3.0), which
``make fmus`` writes."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"
FMU_IDS = [
    "mobman_plant",
    "mobman_controller",
    "mobman_trajectory",
    "mobman_car_plant",
    "mobman_car_controller",
]


DIST3 = DIST / "fmi3"
EDITIONS = {2: DIST, 3: DIST3}


@pytest.fixture(params=[(i, e) for e in EDITIONS for i in FMU_IDS], ids=lambda p: f"{p[0]}-fmi{p[1]}")
def fmu_path(request):
    """Path of each built ``.fmu``, both editions, in turn."""
    ident, edition = request.param
    path = EDITIONS[edition] / f"{ident}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    return path
