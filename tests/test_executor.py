"""Issue 11: the compiled executor of the master's call schedule gives the Python loop's results
bit for bit (every signal, both editions, with and without the Jacobi delay, with parameter
errors), keeps each FMU message with the time it came at, and stops at a failing call exactly
where the Python loop does, naming the same FMU, call and time."""

import numpy as np
import pytest

from mobman.fmi.executor import library_path
from mobman.fmi.instance import FmuError
from mobman.scenario.facts import nominal_parameters, parameter_error_set
from mobman.scenario.master import ClosedLoop


@pytest.fixture(scope="module", autouse=True)
def built():
    if library_path() is None:
        pytest.fail("the executor library is missing: `make build` (cargo build --release) builds it")


def both(**kw):
    return [ClosedLoop(executor=e, **kw) for e in ("python", "compiled")]


@pytest.mark.parametrize(
    ("fmi_version", "errors", "jacobi"),
    [(2, False, False), (2, True, False), (2, False, True), (3, False, False), (3, True, True)],
)
def test_compiled_loop_is_the_python_loop_bit_for_bit(fmi_version, errors, jacobi):
    params = {"controller": parameter_error_set(nominal_parameters(None))} if errors else None
    py, co = (loop.run(8.0) for loop in both(parameters=params, jacobi=jacobi, fmi_version=fmi_version))
    assert (py.timing["executor"], co.timing["executor"]) == ("python", "compiled")
    assert py.names == co.names
    for name in py.names:
        assert np.array_equal(py[name].view(np.uint64), co[name].view(np.uint64)), name
    assert np.abs(co.errors()[-1]).max() <= (1e-5 if errors else 1e-8)


def test_messages_keep_their_time_under_the_compiled_loop():
    # The controller warns at t = 0 (elbow almost stretched): the executor stops there, the
    # master reads the message, finishes the point and lets the executor go on.
    py, co = (loop.run(0.05) for loop in both(parameters={"plant": {"theta_2_start": 0.01}}))
    pick = [[(t, f, m.status, m.text) for t, f, m in r.warnings()] for r in (py, co)]
    assert pick[0] == pick[1] and len(pick[1]) == 1 and pick[1][0][0] == 0.0
    for name in py.names:
        assert np.array_equal(py[name], co[name]), name


def test_a_failure_is_reported_where_the_python_loop_reports_it():
    # The largest gains the controller accepts make the 1 ms loop diverge until a call fails.
    errs = []
    for loop in both(parameters={"controller": {"k_p": 1e6, "k_v": 1e6}}):
        with pytest.raises(FmuError) as err:
            loop.run(1.0)
        errs.append(err.value)
    assert [(e.fmu, e.call, e.time, e.status) for e in errs[:1]] == [
        (e.fmu, e.call, e.time, e.status) for e in errs[1:]
    ]
    assert errs[1].time > 0.0


def test_perturb_runs_in_python_and_compiled_refuses_it():
    calls = []
    r = ClosedLoop().run(0.01, perturb=lambda row, t: calls.append(t))
    assert r.timing["executor"] == "python" and len(calls) == 11
    with pytest.raises(ValueError, match="perturb"):
        ClosedLoop(executor="compiled").run(0.01, perturb=lambda row, t: None)
