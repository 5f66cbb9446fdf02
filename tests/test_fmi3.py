"""Issue 15: the FMI 3.0 editions (dist/fmi3/) in the eyes of importers: the closed loop through
fmpy's FMI 3.0 classes gives the 2.0 run bit for bit (the same library and model underneath),
fmpy's Model Exchange run of the 3.0 plant equals the 2.0 one, the 3.0 partial derivatives are
the 2.0 ones and the adjoint is the transpose, and ecos runs the 3.0 SSP."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from bench_helpers import fmpy_slave
from fmpy import simulate_fmu

from conftest import DIST, DIST3
from mobman.scenario.engines import run_ecos
from mobman.scenario.master import ClosedLoop


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


@pytest.mark.parametrize("case", ["exact", "param_error"])
def test_closed_loop_through_fmi3_is_the_fmi2_run_bit_for_bit(case):
    from mobman.scenario.facts import nominal_parameters, parameter_error_set

    params = {"controller": parameter_error_set(nominal_parameters(None))} if case == "param_error" else None
    r2 = ClosedLoop(parameters=params).run(8.0)
    r3 = ClosedLoop(parameters=params, fmi_version=3).run(8.0)
    assert {f.stem for f in ClosedLoop(fmi_version=3).paths.values()} == {
        "mobman_plant",
        "mobman_controller",
        "mobman_trajectory",
    }
    assert all(p.parent == DIST3 for p in ClosedLoop(fmi_version=3).paths.values())
    assert r2.names == r3.names and len(r2.names) > 40
    for name in r2.names:
        assert np.array_equal(bits(r2[name]), bits(r3[name])), name
    # Not two copies of nothing: the loop converges as the paper's does.
    assert np.abs(r3.errors()[-1]).max() <= (1e-8 if case == "exact" else 1e-5)


def test_mobman_run_fmi3_prints_the_same_summary(tmp_path):
    mobman = str(Path(sys.executable).parent / "mobman")
    docs = {}
    for fmi in ("2", "3"):
        out = tmp_path / f"summary{fmi}.json"
        run = subprocess.run(
            [mobman, "run", "--fmi", fmi, "--stop", "2", "--out", str(tmp_path / fmi), "--json", str(out)],
            capture_output=True,
            text=True,
            timeout=300,
            check=False,
        )
        assert run.returncode == 0, run.stderr
        docs[fmi] = json.loads(out.read_text())
    assert docs["2"] == docs["3"]
    wrong = subprocess.run(
        [mobman, "run", "--fmi", "3", "--fmus", str(DIST), "--stop", "1"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert wrong.returncode == 2 and "FMI 2.0 edition" in wrong.stderr and "Traceback" not in wrong.stderr


def test_model_exchange_plant_fmi3_equals_fmi2():
    runs = [
        simulate_fmu(
            str(d / "mobman_plant.fmu"), fmi_type="ModelExchange", stop_time=1.0, output_interval=0.01
        )
        for d in (DIST, DIST3)
    ]
    assert len(runs[0]) == len(runs[1]) == 101
    for name in ("x_F", "y_F", "phi", "theta_1", "theta_2", "theta_l_dot", "kinetic_energy"):
        assert np.array_equal(bits(runs[0][name]), bits(runs[1][name])), name
    assert abs(runs[1]["x_F"][-1] - runs[1]["x_F"][0]) < 1.0  # a finite, moving state


def _jacobians(fmu_path, unknowns, knowns, inputs):
    """``(J from directional derivatives, J^T from adjoints)`` of the 3.0 edition at ``inputs``
    (Step Mode after initialization), one seed vector at a time."""
    _, vr, fmu = fmpy_slave(fmu_path, "partials")
    try:
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.setFloat64([vr[n] for n in inputs], list(inputs.values()))
        u, k = [vr[n] for n in unknowns], [vr[n] for n in knowns]
        eye_k, eye_u = np.eye(len(k)), np.eye(len(u))
        jac = np.column_stack([fmu.getDirectionalDerivative(u, k, list(e)) for e in eye_k])
        # seed^T J has one entry per known (fmpy's default nSensitivity is len(unknowns), which
        # the FMU refuses when the counts differ: it is passed explicitly).
        adj = np.column_stack([fmu.getAdjointDerivative(u, k, list(e), nSensitivity=len(k)) for e in eye_u])
        return jac, adj
    finally:
        fmu.terminate()
        fmu.freeInstance()


def test_adjoint_derivatives_are_the_transposed_directional_ones():
    torques = ("tau_l", "tau_r", "tau_1", "tau_2")
    # The plant's outputs have no feedthrough from the torques; its accelerations do.
    outs = ("der(theta_l_dot)", "der(theta_r_dot)", "der(theta_1_dot)", "der(theta_2_dot)", "der(phi)")
    # The controller at a measurement off the singularity: its torques against its inputs.
    ctl_in = {"theta_2": -0.6, "x_E_d": 0.05, "y_F_dot_d": 0.02, "x_E_ddot_d": 0.3}
    for path, unknowns, knowns, inputs in [
        (DIST3 / "mobman_plant.fmu", outs, torques, dict(zip(torques, (0.3, -0.2, 0.1, 0.05), strict=True))),
        (DIST3 / "mobman_controller.fmu", torques, tuple(ctl_in), ctl_in),
    ]:
        jac, adj = _jacobians(path, unknowns, knowns, inputs)
        assert np.abs(jac).max() > 0, path.stem
        # seed^T J for the unit seeds are J's rows: the adjoint is exactly the transpose.
        assert np.allclose(adj, jac.T, rtol=1e-14, atol=0), path.stem


def test_ecos_runs_the_fmi3_ssp_as_the_fmi2_one():
    # ecos (fmi4c) loads FMI 3.0 FMUs: the same engine on the two SSPs gives the same numbers.
    ssp3 = DIST3 / "mobman_closed_loop.ssp"
    assert ssp3.exists(), "make ssp writes dist/fmi3/mobman_closed_loop.ssp"
    r2 = run_ecos(DIST / "mobman_closed_loop.ssp", "paper", stop_time=2.0)
    r3 = run_ecos(ssp3, "paper", stop_time=2.0)
    assert set(r2) == set(r3) and len(r2) > 10
    for name in r2:
        assert np.array_equal(bits(r2[name]), bits(r3[name])), name
