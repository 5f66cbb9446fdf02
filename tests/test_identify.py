"""Issue 34: identification, from a logged motion to the estimates that give the exact case back.

The regressor is the model crate's, checked here against the plant FMUs' own derivatives (Model
Exchange); the loop is closed through the FMUs (the plant holds the truth, the controller the
3-5 % set, the log is identified, the controller gets the estimates, the error falls back to the
exact case's); the standard errors are held to their coverage over many noise seeds; and every
bad log gets one line.
"""

import ctypes
import json

import numpy as np
import pytest

from conftest import mobman
from mobman import ClosedLoop, parameter_error_set
from mobman.analysis.identification import identify, identify_motion, parameters, read_motion
from mobman.analysis.identification.log import COLUMNS
from mobman.analysis.identification.regressor import Regressors
from mobman.analysis.linearize import Linearizer
from mobman.fmi.description import find_fmus
from mobman.scenario.facts import nominal_parameters, paper_relative_errors, parameter_names
from mobman.scenario.result import summarize

PLATFORMS = ("diff", "car")


def truth(platform):
    return nominal_parameters(None, platform)


def run(platform, plant=None, controller=None, jacobi=False):
    """The closed loop with the plant's and the controller's parameters given."""
    parameters = {"plant": dict(plant or {}), "controller": dict(controller or {})}
    return ClosedLoop(platform=platform, parameters=parameters, jacobi=jacobi).run(8.0)


def max_error(result):
    return summarize(result)["max_error_after_1_5_s"]


@pytest.fixture(scope="module", params=PLATFORMS)
def logged(request, tmp_path_factory):
    """The paper's run with the 3-5 % estimates, as ``mobman run`` logs it."""
    platform = request.param
    estimates = parameter_error_set(truth(platform), paper_relative_errors(None, platform))
    path = tmp_path_factory.mktemp(platform) / "param_error.csv"
    run(platform, controller=estimates).to_csv(path)
    return platform, path


@pytest.mark.parametrize("platform", PLATFORMS)
def test_the_regressor_is_the_plant_fmus_own_dynamics(platform):
    # Y(q, v, v_dot) pi(theta) = tau at random states and torques, v_dot the Model Exchange
    # plant's der(...) of the rates.
    lin = Linearizer(platform=platform)
    regressors = Regressors(platform)
    theta = truth(platform)
    pi, _ = regressors.base([theta[n] for n in regressors.names])
    rng = np.random.default_rng(34)
    n_q = regressors.n_q
    try:
        worst = 0.0
        for _ in range(50):
            q = rng.uniform(-1.5, 1.5, n_q)
            q[-1] = rng.choice([-1, 1]) * rng.uniform(0.3, 2.8)  # the elbow away from straight
            v = rng.uniform(-3.0, 3.0, 4)
            tau = rng.uniform(-5.0, 5.0, 4)
            lin._at(np.concatenate([q, v]), tau)
            ders = (ctypes.c_double * len(lin.states))()
            lin._me.getDerivatives(ders, len(lin.states))
            # The der(...) variables read the same (fmi2GetReal, as importers that log them do).
            assert lin._me.getReal([lin.p_vr[d] for d in lin.derivatives]) == list(ders)
            v_dot = np.array(ders[n_q:])
            y = regressors.regressor([theta[n] for n in regressors.names], [q], [v], [v_dot])[0]
            worst = max(worst, float(np.abs(y @ pi - tau).max()))
        assert worst <= 1e-10, worst
    finally:
        lin.free()


@pytest.mark.parametrize("platform", PLATFORMS)
def test_the_names_are_the_model_crates_and_the_fmus(platform):
    regressors = Regressors(platform)
    assert regressors.base_names == parameters.base_names(platform)
    assert regressors.names == tuple(parameter_names(find_fmus(platform=platform), platform))


def test_the_loop_closes_back_to_the_exact_case(logged):
    platform, path = logged
    found = identify(path, platform)
    theta = truth(platform)
    # What the motion determines is the truth to the quadrature's error; the rest is
    # reported as not identified, with no number.
    assert found.identified and found.not_identified
    for name in found.identified:
        assert abs(found.estimates[name] - theta[name]) <= 1e-5 * abs(theta[name]), name
    for name in found.not_identified:
        assert found.estimates[name] is None and found.standard_errors[name] is None
    assert found.dynamics.combinations, "the unidentified masses are named in combination"
    exact = max_error(run(platform))
    again = max_error(run(platform, controller=found.controller))
    assert abs(again - exact) <= 0.01 * exact, (again, exact)


@pytest.mark.parametrize("platform", PLATFORMS)
def test_the_loop_closes_for_plants_anywhere_in_the_box(platform, tmp_path):
    # The plant drawn in the +-5 % box, the controller with the 3-5 % set of the nominal
    # values, the prior of the unidentified ones the nominal values too.
    nominal = truth(platform)
    estimates = parameter_error_set(nominal, paper_relative_errors(None, platform))
    rng = np.random.default_rng(5)
    for draw in range(2):
        plant = {n: v * (1.0 + rng.uniform(-0.05, 0.05)) for n, v in nominal.items()}
        path = tmp_path / f"draw{draw}.csv"
        run(platform, plant, estimates).to_csv(path)
        found = identify(path, platform, prior=nominal)
        exact = max_error(run(platform, plant, plant))
        again = max_error(run(platform, plant, found.controller))
        assert abs(again - exact) <= 0.01 * exact, (draw, again, exact)


def test_the_hold_of_a_jacobi_engine_shows_in_the_fit(tmp_path):
    path = tmp_path / "jacobi.csv"
    run("diff", jacobi=True).to_csv(path)
    found = identify(path)
    assert found.hold.startswith("previous"), found.hold
    assert found.alternative_rms > 1e3 * found.residual_rms()
    same = identify(path, hold="same")
    assert same.residual_rms() > 1e3 * found.residual_rms()


@pytest.mark.slow
def test_the_standard_errors_cover_the_truth_about_95_percent_of_the_time(logged):
    # Over 40 noise seeds the truth lies within two standard errors of each identified
    # parameter about 95 % of the time: neither too small (over-confident) nor too large.
    platform = logged[0]
    motion = read_motion(logged[1], platform)
    theta = truth(platform)
    noise = {"q": 1e-4, "v": 1e-3, "tau": 1e-2}
    within = {}
    for seed in range(40):
        found = identify_motion(motion.with_noise(noise, seed), theta, "same")
        for name in found.identified:
            z = (found.estimates[name] - theta[name]) / found.standard_errors[name]
            within.setdefault(name, []).append(abs(z) < 2.0)
    pooled = np.mean([w for ws in within.values() for w in ws])
    assert 0.88 <= pooled <= 0.99, (pooled, {n: np.mean(w) for n, w in within.items()})
    assert all(np.mean(w) >= 0.7 for w in within.values()), {n: np.mean(w) for n, w in within.items()}


@pytest.mark.slow
def test_the_command_writes_json_ssv_and_the_loop_reads_them(logged, tmp_path):
    from fmpy.ssp.ssd import validate_tree
    from lxml import etree

    platform, path = logged
    out = tmp_path / "id.json"
    r = mobman("identify", path, "--platform", platform, "--json", out, "--ssv", tmp_path / "c.ssv")
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    keys = {"estimates", "standard_errors", "identified", "not_identified", "rank", "condition_number"}
    assert keys | {"residual_rms", "samples"} <= set(doc)
    assert doc["samples"] == 8001 and doc["rank"] < len(doc["base_parameters"]["names"])
    assert {n for n, v in doc["estimates"].items() if v is None} == set(doc["not_identified"]["names"])
    validate_tree(etree.parse(str(tmp_path / "c.ssv")).getroot(), "SystemStructureParameterValues.xsd")
    r = mobman(
        "run",
        "--platform",
        platform,
        "--estimates",
        out,
        "--out",
        tmp_path / "run",
        "--json",
        tmp_path / "r.json",
    )
    assert r.returncode == 0, r.stderr
    run_doc = json.loads((tmp_path / "r.json").read_text())
    assert run_doc["case"] == "estimates" and run_doc["parameters"]["controller"] == doc["controller"]
    ssp = tmp_path / "loop.ssp"
    r = mobman("ssp", "--platform", platform, "--estimates", out, "--out", ssp)
    assert r.returncode == 0, r.stdout + r.stderr
    import zipfile

    assert "identified.ssd" in zipfile.ZipFile(ssp).namelist()


def _spoil(tmp_path, logged, change):
    """A copy of the log with ``change(header, rows)`` applied."""
    platform, path = logged
    lines = path.read_text().splitlines()
    header, rows = lines[0].split(","), [line.split(",") for line in lines[1:]]
    header, rows = change(header, rows)
    bad = tmp_path / "bad.csv"
    bad.write_text("\n".join([",".join(header)] + [",".join(r) for r in rows]) + "\n")
    return platform, bad


def _column(header, name):
    return header.index(name)


def _set(name, row, value):
    def change(header, rows):
        rows[row][_column(header, name)] = value
        return header, rows

    return change


#: Every platform's rates.
RATES = {n for p in COLUMNS.values() for n in p["v"]}


def _rename(header, rows):
    return [h.replace("plant.theta_2_dot", "elbow_rate") for h in header], rows


BAD = {
    "missing column": (_rename, "has no column 'plant.theta_2_dot'"),
    "time not increasing": (_set("time", 100, "0.0985"), "does not increase"),
    "time not on one step": (_set("time", 100, "0.10005"), "a step of"),
    "NaN": (_set("plant.phi", 50, "nan"), "line 52: plant.phi is nan"),
    "infinite": (_set("controller.tau_1", 70, "inf"), "line 72: controller.tau_1 is inf"),
    "not a number": (_set("plant.x_F", 10, "abc"), "could not convert"),
    "too few samples": (lambda h, r: (h, r[:300]), "samples are too few"),
    "excites nothing": (
        lambda h, r: (h, [["0.0" if n in RATES else x for n, x in zip(h, row, strict=True)] for row in r]),
        "excites nothing",
    ),
}


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_log_gets_one_line_and_exit_2(logged, tmp_path, case):
    change, words = BAD[case]
    platform, bad = _spoil(tmp_path, logged, change)
    r = mobman("identify", bad, "--platform", platform, "--json", tmp_path / "x.json")
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1, r.stderr
    assert words in lines[0] and "Traceback" not in r.stderr
    assert not (tmp_path / "x.json").exists()


@pytest.mark.slow
def test_columns_named_otherwise_are_mapped(logged, tmp_path):
    if logged[0] != "diff":
        pytest.skip("the differential drive's column names")
    _, bad = _spoil(tmp_path, logged, _rename)
    r = mobman("identify", bad, "--columns", "plant.theta_2_dot=elbow_rate")
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize(
    "args, words",
    [
        (["--noise", "q=-1"], "a standard deviation is a finite number >= 0"),
        (["--noise", "x=1"], "is not q=, v= or tau=SIGMA"),
        (["--columns", "nothing"], "is not NAME=COLUMN"),
    ],
)
def test_bad_options_get_one_line(args, words, tmp_path):
    r = mobman("identify", tmp_path / "none.csv", *args)
    assert r.returncode == 2 and words in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_estimates_of_the_other_platform_are_refused(tmp_path):
    f = tmp_path / "car.json"
    f.write_text(json.dumps({"platform": "car", "controller": {"m_0": 50.0}}))
    r = mobman("run", "--estimates", f, "--out", tmp_path / "out")
    assert r.returncode == 2 and "not of the 'diff' loop" in r.stderr, r.stderr
    assert not (tmp_path / "out" / "estimates.csv").exists()
