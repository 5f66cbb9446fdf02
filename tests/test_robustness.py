"""The robustness study (``mobman robustness``): the worst case over the box is at least what
independent points give, it is reproduced bit for bit by a fresh closed loop, the margin
brackets the specification's break, the frozen-time error dynamics are the design's with exact
estimates, and the JUnit files CI servers read."""

import json

import numpy as np
import pytest
from junitparser import JUnitXml

from mobman.analysis.transition import frozen_time
from mobman.cli import main
from mobman.scenario.facts import (
    nominal_parameters,
    paper_relative_errors,
    parameter_error_set,
    parameter_names,
)
from mobman.scenario.master import ClosedLoop
from mobman.scenario.result import FIGURES, summarize
from mobman.studies import robustness
from mobman.studies.cluster import run_tasks
from mobman.studies.runner import exact_run

pytestmark = pytest.mark.slow

#: A sub-box of five estimates: 32 vertices, so that the margin's searches stay short.
VARYING = ("m_0", "J_0", "r", "b", "l_1")


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    output = tmp_path_factory.mktemp("robustness") / "runs.jsonl"
    result = robustness.study(varying=VARYING, samples=32, seed=3, output=output, progress=None)
    return json.loads(json.dumps(result)), output


def _figures_of(points, platform="diff"):
    """Every point's figures, by the studies' runner (independent of the search's labels)."""
    _, torques = exact_run(platform=platform)
    options = {"step": 1e-3, "reference_torques": torques, "stop_time": 8.0, "platform": platform}
    tasks = [(f"check {i}", p) for i, p in enumerate(points)]
    records = run_tasks(tasks, nominal_parameters(platform=platform), options)
    return [records[label]["figures"] for label, _ in tasks]


def _independent_points(names, box, seed):
    rng = np.random.default_rng(seed)
    corners = rng.choice([-box, box], size=(100, len(names)))
    inside = rng.uniform(-box, box, size=(100, len(names)))
    return [dict(zip(names, map(float, row), strict=True)) for row in np.vstack([corners, inside])]


def test_the_json_has_the_issue_s_keys(small):
    result, _ = small
    names = parameter_names()
    assert {"platform", "box", "figures", "margin", "frozen_time"} <= result.keys()
    assert result["platform"] == "diff" and result["box"] == 0.05
    assert set(result["figures"]) == set(FIGURES)
    for f in result["figures"].values():
        assert {"worst", "vertices", "monte_carlo_max", "monte_carlo_samples"} <= f.keys()
        assert set(f["worst"]) >= {"value", "errors"} and tuple(f["worst"]["errors"]) == names
        assert f["vertices"] == 2 ** len(VARYING) and f["monte_carlo_samples"] == 32
        fixed = {k: v for k, v in f["worst"]["errors"].items() if k not in VARYING}
        assert all(v == 0.0 for v in fixed.values())
        assert max(abs(v) for v in f["worst"]["errors"].values()) <= 0.05
    margin = result["margin"]
    assert {"rho", "max_error", "broken_by"} <= margin.keys() and margin["max_error"] == 0.01
    assert {"errors", "criterion"} <= margin["broken_by"].keys()
    assert [e["t"] for e in result["frozen_time"]] == [0.5 * k for k in range(17)]
    assert all("max_real" in e for e in result["frozen_time"])


def test_the_worst_case_is_at_least_every_independent_point(small):
    result, _ = small
    found = _figures_of(_independent_points(VARYING, 0.05, seed=20261222))
    for name in FIGURES:
        worst = result["figures"][name]["worst"]["value"]
        assert worst >= max(f[name] for f in found), name
        # ... and at least the Monte Carlo comparison, which is what sampling would report.
        assert worst >= result["figures"][name]["monte_carlo_max"], name


def test_a_fresh_closed_loop_reproduces_each_worst_figure_bit_for_bit(small):
    result, _ = small
    nominal = nominal_parameters()
    exact = ClosedLoop().run(8.0).torques()
    for name in FIGURES:
        worst = result["figures"][name]["worst"]
        loop = ClosedLoop(parameters={"controller": parameter_error_set(nominal, worst["errors"])})
        assert summarize(loop.run(8.0), exact)[name] == worst["value"], name


def test_the_margin_brackets_the_break_of_the_specification(small, tmp_path):
    result, _ = small
    margin = result["margin"]
    rho, broken = margin["rho"], margin["broken_by"]
    assert 0.05 <= rho <= 0.5
    # Just inside: the worst case over 0.98 rho keeps the specification ...
    nominal = nominal_parameters()
    _, torques = exact_run()
    options = {"step": 1e-3, "reference_torques": torques, "stop_time": 8.0, "platform": "diff"}
    evaluator = robustness.Evaluator(parameter_names(), nominal, options)
    try:
        inside = robustness.search(evaluator, VARYING, 0.98 * rho, lambda r: robustness.violation(r)[0])
    finally:
        evaluator.close()
    assert inside["value"] <= 1.0
    # ... and the reported breaking estimate, within 1.02 rho, breaks it, as it says.
    assert max(abs(v) for v in broken["errors"].values()) <= 1.02 * rho
    loop = ClosedLoop(parameters={"controller": parameter_error_set(nominal, broken["errors"])})
    figures = summarize(loop.run(8.0), ClosedLoop().run(8.0).torques())
    bound = {"max_error_after_1_5_s": margin["max_error"], "error_at_end": margin["end_error"]}
    assert figures[broken["criterion"]] > bound[broken["criterion"]]


def test_a_rerun_with_the_output_runs_nothing_and_gives_the_same(small):
    result, output = small
    again = robustness.study(varying=VARYING, samples=32, seed=3, output=output, progress=None)
    assert sum(again["runs"].values()) == 0
    # Every point the first study ran is evaluated again, read from the output (the report
    # counts them; it once printed a negative number of local-search runs here).
    assert again["evaluated"] == result["evaluated"] == result["runs"]
    line = next(x for x in robustness.format_study(again).splitlines() if x.startswith("time:"))
    made = sum(result["runs"].values())
    assert f"{made} of the {made} runs read from the output" in line
    assert f"local searches ({result['evaluated']['worst_case'] - 2 ** len(VARYING) - 32} points)" in line
    again = json.loads(json.dumps(again))
    assert again["figures"] == result["figures"] and again["margin"] == result["margin"]


def test_two_workers_find_the_same_worst_case_bit_for_bit():
    kw = {"varying": ("m_0", "r", "l_1"), "samples": 16, "seed": 4, "with_margin": False, "progress": None}
    serial, parallel = robustness.study(**kw), robustness.study(**kw, jobs=2)
    assert serial["figures"] == parallel["figures"]


@pytest.mark.parametrize("platform", ["diff", "car"])
def test_frozen_time_error_dynamics_are_the_design_with_exact_estimates(platform):
    # Feedback linearization with exact estimates makes the error dynamics the design's
    # e'' + k_v e' + k_p e = 0 (poles -6) at every point of the motion, not only at rest: a
    # wrong sign or a missing rate term of the error map would show here.
    along = frozen_time(platform=platform)
    for entry in along:
        assert np.allclose(entry["eigenvalues"], -6.0, atol=1e-4), entry["t"]
    # The paper's 3-5 % errors move them, towards the imaginary axis at most by a bounded amount.
    estimates = parameter_error_set(
        nominal_parameters(platform=platform), paper_relative_errors(platform=platform)
    )
    moved = [e["max_real"] for e in frozen_time(platform=platform, controller_parameters=estimates)]
    assert max(moved) > -5.9 and max(moved) < 0.0


def test_car_worst_case_over_a_sub_box():
    result = robustness.study(
        platform="car", varying=("m_0", "J_s", "l"), samples=8, with_margin=False, progress=None
    )
    assert tuple(result["figures"]["error_at_end"]["worst"]["errors"]) == parameter_names(platform="car")
    found = _figures_of(_independent_points(("m_0", "J_s", "l"), 0.05, seed=8)[:40], platform="car")
    for name in FIGURES:
        assert result["figures"][name]["worst"]["value"] >= max(f[name] for f in found), name


# ---- the command, its baseline check and the JUnit file ------------------------------------


def _cases(path):
    return [case for suite in JUnitXml.fromfile(str(path)) for case in suite]


def test_robustness_check_passes_against_its_own_baseline_and_fails_a_moved_band(tmp_path):
    baseline = tmp_path / "baseline.json"
    # The checks read the study's runs from the output the baseline's run kept, as a CI job
    # that keeps it does: the comparison with the baseline is what is tested here.
    common = ["robustness", "--vary", "m_0,r,l_1", "--samples", "8", "--no-margin", "--out", str(tmp_path)]
    common += ["--output", str(tmp_path / "runs.jsonl")]
    assert main([*common, "--update-baseline", "--baseline", str(baseline)]) == 0
    junit = tmp_path / "robustness.xml"
    assert main([*common, "--check", "--baseline", str(baseline), "--junit", str(junit)]) == 0
    cases = _cases(junit)
    names = {c.name for c in cases}
    assert "worst/max_error_after_1_5_s" in names and "specification/error_at_end <= 1e-05 m" in names
    assert all(c.is_passed for c in cases)
    doc = json.loads(baseline.read_text())
    doc["robustness"]["diff"]["figures"]["max_torque_change"]["worst"] *= 1.01
    baseline.write_text(json.dumps(doc))
    assert main([*common, "--check", "--baseline", str(baseline), "--junit", str(junit)]) == 1
    failed = [c for c in _cases(junit) if not c.is_passed]
    assert [c.name for c in failed] == ["worst/max_torque_change"]
    assert "outside" in failed[0].result[0].message


def test_robustness_check_refuses_other_settings_than_the_baseline_s(tmp_path, capsys):
    baseline = tmp_path / "baseline.json"
    common = ["robustness", "--vary", "m_0,r", "--samples", "4", "--no-margin", "--out", str(tmp_path)]
    assert main([*common, "--update-baseline", "--baseline", str(baseline)]) == 0
    capsys.readouterr()
    assert main([*common, "--box", "0.04", "--check", "--baseline", str(baseline)]) == 2
    assert "baseline's study (box 0.05)" in capsys.readouterr().err
    assert main(["robustness", "--junit", str(tmp_path / "x.xml")]) == 2


def test_sensitivity_check_writes_junit_and_a_moved_band_fails_its_case(tmp_path):
    from mobman.studies.sensitivity.baseline import BASELINE

    junit = tmp_path / "sensitivity.xml"
    assert main(["sensitivity", "--check", "--out", str(tmp_path), "--junit", str(junit)]) == 0
    cases = _cases(junit)
    assert len(cases) > 100 and all(c.is_passed for c in cases)
    doc = json.loads(BASELINE.read_text())
    doc["figures"]["paper_set"]["max_error_after_1_5_s"] *= 1.01
    moved = tmp_path / "moved.json"
    moved.write_text(json.dumps(doc))
    assert (
        main(
            [
                "sensitivity",
                "--check",
                "--baseline",
                str(moved),
                "--out",
                str(tmp_path),
                "--junit",
                str(junit),
            ]
        )
        == 1
    )
    failed = [c for c in _cases(junit) if not c.is_passed]
    assert [c.name for c in failed] == ["paper_set/max_error_after_1_5_s"]


def test_what_the_study_cannot_use_is_refused_in_one_line(tmp_path, capsys):
    # The frozen-time part linearizes through fmpy's FMI 2.0 Model Exchange API; a --set would
    # be overwritten by the study's estimates; neither may pass silently.
    for argv, why in (
        (["robustness", "--fmi", "3", "--vary", "m_0"], "run it without --fmi 3"),
        (["poles", "--fmi", "3", "--method", "jacobian"], "run it without --fmi 3"),
        (["robustness", "--set", "controller.k_p=25"], "--set does not apply here"),
        (["sensitivity", "--set", "controller.k_p=25"], "--set does not apply here"),
        (["robustness", "--vary", "m_0,x_9"], "no estimate named x_9"),
    ):
        assert main([*argv, "--out", str(tmp_path)]) == 2, argv
        err = capsys.readouterr().err
        assert why in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.parametrize("platform", ["diff", "car"])
def test_the_shipped_baseline_s_worst_estimates_still_give_its_figures(platform):
    # The full study (2^13 or 2^14 vertices) is too long for every CI run; what it found is
    # not: each stored worst estimate, run through a fresh closed loop, still gives its stored
    # figure within the band, within the specification, and the stored breaking estimate,
    # within the margin plus its tolerance, still breaks it.
    stored = robustness.load_baseline(platform=platform)
    settings, bands = stored["settings"], stored["bands"]
    nominal = nominal_parameters(platform=platform)
    exact = ClosedLoop(platform=platform).run(8.0).torques()

    def figures_of(errors):
        estimates = parameter_error_set(nominal, errors)
        return summarize(ClosedLoop(platform=platform, parameters={"controller": estimates}).run(8.0), exact)

    bound = {"max_error_after_1_5_s": settings["max_error"], "error_at_end": settings["end_error"]}
    for name, f in stored["figures"].items():
        assert max(abs(v) for v in f["errors"].values()) <= settings["box"]
        value = figures_of(f["errors"])[name]
        assert abs(value - f["worst"]) <= bands["absolute"] + bands["relative"] * abs(f["worst"]), name
        assert f["monte_carlo_max"] <= f["worst"] and value <= bound.get(name, np.inf), name
    broken = stored["broken_by"]
    assert (
        settings["box"] <= stored["rho"]
        and broken["radius"] <= stored["rho"] + 1.000001 * settings["tolerance"]
    )
    assert figures_of(broken["errors"])[broken["criterion"]] > bound[broken["criterion"]]


@pytest.mark.parametrize("platform", ["diff", "car"])
def test_no_independent_point_of_the_full_box_beats_the_shipped_worst_case(platform):
    # The issue's check on the whole box (13 or 14 estimates), without its 2^13 or 2^14
    # vertices in every CI run: 100 vertices and 100 interior points drawn here, run on two
    # workers, stay at or below each worst value the shipped baseline's full study found.
    stored = robustness.load_baseline(platform=platform)
    names = parameter_names(platform=platform)
    box = stored["settings"]["box"]
    _, torques = exact_run(platform=platform)
    options = {"step": 1e-3, "reference_torques": torques, "stop_time": 8.0, "platform": platform}
    points = _independent_points(names, box, seed=20261223)
    tasks = [(f"full box {i}", p) for i, p in enumerate(points)]
    records = run_tasks(tasks, nominal_parameters(platform=platform), options, jobs=2)
    for name, f in stored["figures"].items():
        found = max(records[label]["figures"][name] for label, _ in tasks)
        assert found <= f["worst"], (name, found, f["worst"])
