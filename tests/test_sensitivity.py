"""Sensitivity regression: the studies of ``mobman sensitivity`` against the stored baseline."""

import copy

import pytest

from mobman.scenario.facts import parameter_names
from mobman.studies.sensitivity.baseline import compare, load_baseline
from mobman.studies.sensitivity.study import LEVELS, study

# Whole runs, studies or other engines: `make test-quick` leaves these out.
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def figures():
    stored = load_baseline()["figures"]["monte_carlo"]
    return study(samples=stored["samples"], seed=stored["seed"], jobs=2, progress=None)


def test_figures_stay_in_their_baseline_bands(figures):
    bad = compare(figures, load_baseline())
    assert not bad, "\n".join(f"{p}: {v} (baseline {r})" for p, v, r in bad)


def test_the_bands_catch_a_one_percent_change(figures):
    baseline = load_baseline()
    moved = copy.deepcopy(figures)
    moved["paper_set"]["max_error_after_1_5_s"] *= 1.01
    assert [p for p, _, _ in compare(moved, baseline)] == ["/paper_set/max_error_after_1_5_s"]


def test_every_single_error_converges_and_grows_with_its_size(figures):
    single = figures["one_at_a_time"]
    assert len(single) == len(parameter_names()) * len(LEVELS)
    for f in single.values():
        assert f["error_at_end"] <= 1e-5
    for name in parameter_names():
        for sign in (-1, 1):
            small, large = single[f"{name} {sign * 0.03:+.0%}"], single[f"{name} {sign * 0.05:+.0%}"]
            assert large["max_error_after_1_5_s"] > small["max_error_after_1_5_s"], name
            assert large["max_torque_change"] > small["max_torque_change"], name


def test_the_paper_set_and_the_monte_carlo_converge(figures):
    assert figures["paper_set"]["error_at_end"] <= 1e-5
    assert 1e-3 <= figures["paper_set"]["max_error_after_1_5_s"] <= 1e-2
    assert figures["monte_carlo"]["distribution"]["error_at_end"]["max"] <= 1e-5


# ---- spec §8: the car-like loop's regression study ------------------------------------------------


@pytest.fixture(scope="module")
def car_figures():
    stored = load_baseline(platform="car")["figures"]["monte_carlo"]
    return study(samples=stored["samples"], seed=stored["seed"], jobs=2, progress=None, platform="car")


def test_car_figures_stay_in_their_baseline_bands(car_figures):
    bad = compare(car_figures, load_baseline(platform="car"))
    assert not bad, "\n".join(f"{p}: {v} (baseline {r})" for p, v, r in bad)


def test_car_single_errors_converge_and_grow_with_their_size(car_figures):
    # The car's 14 parameters (no b; J_s and l): each one off converges; a larger error moves
    # the errors and torques more. r and l do not enter P or its rate (formed from measured
    # quantities), only the model terms.
    single = car_figures["one_at_a_time"]
    names = parameter_names(platform="car")
    assert "b" not in names and {"J_s", "l"} <= set(names)
    assert len(single) == len(names) * len(LEVELS)
    for f in single.values():
        assert f["error_at_end"] <= 1e-5
    for name in names:
        for sign in (-1, 1):
            small, large = single[f"{name} {sign * 0.03:+.0%}"], single[f"{name} {sign * 0.05:+.0%}"]
            assert large["max_torque_change"] > small["max_torque_change"], name
    assert car_figures["paper_set"]["error_at_end"] <= 1e-5
    assert 1e-3 <= car_figures["paper_set"]["max_error_after_1_5_s"] <= 1e-2
