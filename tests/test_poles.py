"""Closed-loop error poles measured from the FMUs against python-control's design."""

import numpy as np
import pytest

from mobman import ClosedLoop, parameter_error_set
from mobman.analysis.design import design, sampled_design
from mobman.analysis.poles import pair_gap, pole_gap, pole_report, stable
from mobman.scenario.facts import nominal_parameters

# Whole runs, studies or other engines: `make test-quick` leaves these out.
pytestmark = pytest.mark.slow


def test_design_is_a_critically_damped_double_pole_at_minus_6():
    _, d = design(36.0, 12.0)
    assert np.allclose(d["poles"], [-6.0, -6.0], atol=1e-6)
    assert np.allclose(d["damping"], 1.0, atol=1e-6)
    # "about 1 s settling" (spec §2): the 2 % settling time of (1 + 6 t) exp(-6 t).
    assert d["settling_time"] == pytest.approx(0.973, abs=0.01)


def test_sample_and_hold_splits_the_double_pole_by_first_order_theory():
    # Half a step of delay in the loop: (1 - k_v h/2) s^2 + (k_v - k_p h/2) s + k_p = 0.
    h = 1e-3
    expected = np.roots([1 - 12 * h / 2, 12 - 36 * h / 2, 36])
    assert pole_gap(sampled_design(36.0, 12.0, h), expected) < 2e-3
    assert pole_gap(sampled_design(36.0, 12.0, 1e-6), [-6.0, -6.0]) < 2e-3


@pytest.fixture(scope="module")
def exact_report():
    return pole_report(ClosedLoop())


def test_measured_poles_agree_with_the_design_to_one_percent(exact_report):
    target = exact_report["target"]
    for lin in exact_report["linearized"]:
        for pair in lin["axes"]:
            assert pair_gap(pair, target) <= 0.01, (lin["t"], pair)
            # ... and with the design under sample and hold, pole by pole.
            assert pole_gap(pair, exact_report["sampled"]) <= 0.015, (lin["t"], pair)
        # Exact parameters decouple the axes: the map is block diagonal by axis.
        phi = lin["phi"]
        mask = np.ones((8, 8), bool)
        for a in range(4):
            mask[np.ix_([a, a + 4], [a, a + 4])] = False
        assert np.abs(phi[mask]).max() <= 1e-3 * np.abs(phi).max()
    for pair in exact_report["identified"]:
        assert pair_gap(pair, target) <= 0.01, pair
    assert stable(exact_report)


def test_parameter_errors_shift_the_poles_but_keep_them_stable(exact_report):
    report = pole_report(ClosedLoop(parameters={"controller": parameter_error_set(nominal_parameters())}))
    assert stable(report)
    shift = max(pair_gap(p, report["target"]) for lin in report["linearized"] for p in lin["axes"])
    assert shift > 0.02, "3-5 % errors must move the poles"
    for lin in report["linearized"]:
        assert lin["poles"].real.max() < 0
