"""Issue 21: restructuring the FMUs' code changes no bit of what they compute. Every signal of
both platforms' closed loops in both editions (exact and with the 3-5 % set), and the Model
Exchange plants' and the controllers' exact Jacobians along the exact run, against fingerprints
recorded before the restructuring (``python fingerprints.py --write`` records new ones, on
purpose only)."""

import json

import pytest
from fingerprints import STORED, fingerprints

# Whole runs: `make test-quick` leaves these out.
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def found():
    return fingerprints()


def test_every_signal_of_every_closed_loop_is_the_recorded_one(found):
    stored = json.loads(STORED.read_text())["closed_loop"]
    assert set(found["closed_loop"]) == set(stored) == {"fmi2", "fmi3"}
    for edition, runs in stored.items():
        assert set(found["closed_loop"][edition]) == set(runs)
        for run, signals in runs.items():
            got = found["closed_loop"][edition][run]
            assert set(got) == set(signals), f"{edition} {run}: other signals"
            changed = [name for name in signals if got[name] != signals[name]]
            assert not changed, f"{edition} {run}: {changed}"


def test_the_jacobians_are_the_recorded_ones(found):
    assert found["model_exchange"] == json.loads(STORED.read_text())["model_exchange"]


def test_the_editions_agree_so_the_fingerprints_can_fail():
    # The two editions' fingerprints are equal (FMI 3.0 = FMI 2.0 bit for bit) and each run's
    # differ from the others': a changed bit anywhere changes its digest.
    stored = json.loads(STORED.read_text())["closed_loop"]
    assert stored["fmi2"] == stored["fmi3"]
    runs = stored["fmi2"]
    assert runs["diff/exact"]["plant.x_E"] != runs["diff/param_error"]["plant.x_E"]
