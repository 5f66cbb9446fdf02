"""The ``mobman`` command on short runs: each checks a figure of what it wrote or printed."""

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from conftest import mobman
from mobman.analysis.design import design_response

# Whole runs, studies or other engines: `make test-quick` leaves these out.
pytestmark = pytest.mark.slow

run = mobman


def test_run_writes_results_and_figures(tmp_path):
    out = tmp_path / "exact"
    r = run("run", "--stop", "1.0", "--out", str(out))
    assert r.returncode == 0, r.stderr
    data = np.genfromtxt(out / "exact.csv", delimiter=",", names=True, deletechars="")
    assert len(data) == 1001 and data["time"][-1] == 1.0
    # The written error is the designed response to within the sample-and-hold's 1e-4 m.
    e = data["controller.e_x_E"]
    assert np.abs(e - design_response(data["time"], e[0], 0.0)).max() <= 1e-4
    for name in (
        "fig4_paths",
        "fig5_snapshots_differential_drive",
        "fig6_snapshots_car_like",
        "fig7_wheel_torques",
        "fig8_joint_torques",
    ):
        assert (out / f"{name}.png").stat().st_size > 10_000, name
    assert "exact" in r.stdout and "wrote" in r.stdout


def test_run_with_parameter_errors(tmp_path):
    r = run("run", "--param-error", "--stop", "2.0", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    data = np.genfromtxt(tmp_path / "param_error.csv", delimiter=",", names=True, deletechars="")
    after = data["time"] >= 1.5
    e = np.column_stack([data[f"controller.e_{a}"] for a in ("x_E", "y_E", "x_F", "y_F")])
    # Tenths of a millimetre already by 2 s: over ten times the exact-parameter 0.03 mm.
    assert 5e-4 <= np.abs(e[after]).max() <= 1e-2
    for n in (9, 10, 11):
        assert any(tmp_path.glob(f"fig{n}_*.png"))


def test_poles_command(tmp_path):
    r = run("poles", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert "left half-plane: True" in r.stdout
    gaps = [
        float(line.split()[-2].rstrip("%")) for line in r.stdout.splitlines() if line.strip().endswith("%")
    ]
    assert len(gaps) == 24 and max(gaps) <= 1.0  # percent, against the design pair
    assert (tmp_path / "poles.png").exists()


def test_bad_arguments_are_reported_not_raised(tmp_path):
    r = run("--fmus", str(tmp_path), "run", "--out", str(tmp_path))
    assert r.returncode == 2 and "make fmus" in r.stderr


def test_sensitivity_check_against_the_baseline(tmp_path):
    r = run("sensitivity", "--check", "--jobs", "2", "--out", str(tmp_path))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "baseline check: passed" in r.stdout
    import json

    figs = json.loads((tmp_path / "sensitivity.json").read_text())
    assert figs["paper_set"]["error_at_end"] <= 1e-5


def test_bench_prints_runs_per_minute_for_one_and_two_workers():
    # Issue 22: figures only (they depend on the machine's load); every study's runs all ran.
    r = run("bench", "--repeat", "1", "--studies", "12")
    assert r.returncode == 0, r.stderr
    rows = [line for line in r.stdout.splitlines() if "runs/min" in line and "whole command" not in line]
    assert len(rows) == 2 and "1 local (1 worker)" in rows[0] and "2 local (2 workers)" in rows[1], r.stdout
    assert "x one worker" in rows[1] and "studies of 12 runs" in r.stdout
    # Issue 35: beside the runs' own figure, the whole command's for the same study.
    whole = [line for line in r.stdout.splitlines() if "the whole command" in line]
    assert len(whole) == 2 and "--samples 12 --jobs 1" in whole[0] and "--jobs 2" in whole[1], r.stdout
    assert all("runs/min" in line for line in whole)
    assert r.stdout.count("a run:") == 2 and "loop" in r.stdout


def test_bench_measures_both_shares_on_their_own():
    # Issue 14: the master's share (FMUs replaced by a no-op) and the FMUs' share (the same calls
    # from a Rust master) are two separate measurements, each printed. Figures only: how they
    # compare depends on the machine's load (a loaded CI machine once timed the master alone
    # above the whole loop), so nothing here orders them.
    r = run("bench", "--repeat", "3", "--studies", "0")
    assert r.returncode == 0, r.stderr
    assert "runs/min" not in r.stdout
    ms = {}
    keys = ("stepping loop", "the master alone", "the FMUs alone after a reset", "the FMUs alone")
    for line in r.stdout.splitlines():
        key = next((k for k in keys if line.strip().startswith(k)), None)
        if key is not None:
            ms[key] = float(line.split(":")[1].split("ms")[0])
    assert set(ms) == set(keys), r.stdout
    assert all(0.0 < v < 10_000 for v in ms.values()), ms


def test_ssp_command_writes_a_valid_package(tmp_path):
    out = tmp_path / "loop.ssp"
    r = run("ssp", "--out", str(out))
    assert r.returncode == 0 and "schema check: passed" in r.stdout, r.stdout + r.stderr
    from mobman.scenario.ssp import validate

    assert validate(out) == []


def test_poles_by_the_exact_jacobian(tmp_path):
    import json

    r = run("poles", "--method", "jacobian", "--json", str(tmp_path / "poles.json"))
    assert r.returncode == 0, r.stderr
    gap = float(r.stdout.rsplit("largest relative gap", 1)[1].split()[0])
    assert gap <= 1e-9, r.stdout
    assert "the heading phi" in r.stdout
    doc = json.loads((tmp_path / "poles.json").read_text())
    rest = np.array([complex(*p) for p in doc["jacobian"]["rest"]["poles"]])
    assert len(rest) == 9 and (np.abs(rest + 6) < 1e-5).sum() == 8 and np.abs(rest).min() < 1e-9
    assert [a["t"] for a in doc["jacobian"]["along_the_motion"]] == [1.0, 2.5, 4.0, 5.5]


# Issue 8: a command line that matches its README, and one clear line for every bad input.


def _one_clear_line(r, *needles):
    assert r.returncode == 2, r.stdout + r.stderr
    assert "Traceback" not in r.stderr, r.stderr
    last = r.stderr.strip().splitlines()[-1]
    for n in needles:
        assert n in last, r.stderr


def test_options_go_before_or_after_the_command_and_set_any_parameter(tmp_path):
    import json

    before = run("--step", "0.002", "run", "--stop", "0.2", "--out", str(tmp_path / "a"))
    after = run(
        "run",
        "--stop",
        "0.2",
        "--step",
        "0.002",
        "--out",
        str(tmp_path / "b"),
        "--set",
        "controller.k_p=25",
        "--set",
        "controller.k_v=10",
        "--json",
        str(tmp_path / "b.json"),
    )
    assert before.returncode == 0 and after.returncode == 0, before.stderr + after.stderr
    a = np.genfromtxt(tmp_path / "a" / "exact.csv", delimiter=",", names=True, deletechars="")
    b = np.genfromtxt(tmp_path / "b" / "exact.csv", delimiter=",", names=True, deletechars="")
    assert len(a) == len(b) == 101  # 0.2 s at 2 ms, either way round
    doc = json.loads((tmp_path / "b.json").read_text())
    assert doc["parameters"] == {"controller": {"k_p": 25.0, "k_v": 10.0}}
    # Softer gains: a larger error at the end (it decays as exp(-5 t), not exp(-6 t)).
    assert doc["error_at_end"] == pytest.approx(
        float(np.abs([b[f"controller.e_{x}"][-1] for x in ("x_E", "y_E", "x_F", "y_F")]).max())
    )
    assert doc["error_at_end"] > float(
        np.abs([a[f"controller.e_{x}"][-1] for x in ("x_E", "y_E", "x_F", "y_F")]).max()
    )
    assert doc["max_error_after_1_5_s"] is None and "nan" not in after.stdout


def test_version():
    r = run("--version")
    assert r.returncode == 0 and r.stdout.startswith("mobman ")


def test_bad_numbers_are_refused_up_front():
    _one_clear_line(run("run", "--step", "0.003", "--stop", "1"), "whole number of --step")
    _one_clear_line(run("run", "--step", "-1"), "--step", "must be > 0")
    _one_clear_line(run("sensitivity", "--samples", "0"), "--samples", "must be > 0")
    _one_clear_line(run("bench", "--repeat", "0"), "--repeat", "must be > 0")
    _one_clear_line(run("run", "--set", "plant"), "fmu.name=value")
    _one_clear_line(run("run", "--set", "robot.m_0=3"), "robot")
    _one_clear_line(run("sensitivity", "--check", "--samples", "3"), "baseline's regression study")


def test_a_corrupt_fmu_and_the_car_like_closed_loop_get_one_line(tmp_path):
    import shutil

    from conftest import DIST

    for f in DIST.glob("mobman_*"):
        if f.is_file():
            shutil.copy(f, tmp_path)
    (tmp_path / "mobman_plant.fmu").write_bytes((DIST / "mobman_plant.fmu").read_bytes()[:1000])
    _one_clear_line(
        run("run", "--fmus", str(tmp_path), "--stop", "0.1"), "mobman_plant.fmu", "not a valid .fmu"
    )
    _one_clear_line(
        run("run", "--set", "trajectory.platform=2", "--stop", "0.1"), "run it with --platform car"
    )
    _one_clear_line(
        run("run", "--platform", "car", "--set", "trajectory.platform=1"), "leave out --platform car"
    )


def test_usage_errors_are_one_line(tmp_path):
    # Issue 20: argparse's 3-9 lines of usage before the error became one line with the hint.
    for args in (("run", "--nonsense"), ("--platform", "bogus", "run"), ("frobnicate",), ()):
        r = run(*args, cwd=tmp_path)
        assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert "--help" in r.stderr and "usage:" not in r.stderr, r.stderr


def test_a_variable_of_the_other_platform_is_named_with_its_option(tmp_path):
    r = run("run", "--set", "plant.gamma_start=1", cwd=tmp_path)
    _one_clear_line(r, "mobman_plant has no variable gamma_start", "mobman_car_plant has it (--platform car)")
    _one_clear_line(run("run", "--set", "plant.nonsense=1", cwd=tmp_path), "has no variable nonsense")


@pytest.mark.parametrize("method", ["oat", "monte-carlo"])
def test_check_is_refused_with_one_rule_for_the_studies_without_a_baseline(method, tmp_path):
    r = run("sensitivity", "--method", method, "--check", cwd=tmp_path)
    _one_clear_line(r, "--method regression, sobol, morris", f"--method {method} has no baseline")


def test_second_order_indices_are_refused_where_they_cannot_be_made_or_checked(tmp_path):
    for method in ("morris", "monte-carlo"):
        r = run("sensitivity", "--method", method, "--second-order", cwd=tmp_path)
        _one_clear_line(r, "--second-order is a Sobol design's", f"not {method}'s")
    r = run("sensitivity", "--method", "sobol", "--second-order", "--check", cwd=tmp_path)
    _one_clear_line(r, "another design than the baseline's", "leave out --check")


def test_output_folders_are_made_and_checked_before_the_work(tmp_path):
    r = run(
        "sensitivity", "--method", "monte-carlo", "--samples", "1", "--output", "a/b/x.jsonl", cwd=tmp_path
    )
    assert r.returncode == 0, r.stderr
    assert len((tmp_path / "a/b/x.jsonl").read_text().splitlines()) == 1
    assert (tmp_path / "out/sensitivity/sensitivity.json").exists()  # the command's own default folder
    blocker = tmp_path / "file"
    blocker.write_text("")
    r = run("poles", "--json", str(blocker / "x.json"), cwd=tmp_path)
    _one_clear_line(r, "--json", f"cannot make the folder {blocker}")
    assert r.stdout == ""  # refused before any work
    r = run("run", "--stop", "0.1", cwd=tmp_path)
    assert r.returncode == 0 and (tmp_path / "out/run/exact.csv").exists(), r.stderr


def test_a_baseline_of_ones_own_round_trips_and_the_packaged_one_stays(tmp_path):
    import json

    from mobman.studies.sensitivity.baseline import BASELINE

    shipped = BASELINE.read_bytes()
    mine = tmp_path / "mine.json"
    r = run(
        "sensitivity",
        "--samples",
        "1",
        "--jobs",
        "2",
        "--update-baseline",
        "--baseline",
        str(mine),
        "--out",
        str(tmp_path),
    )
    assert r.returncode == 0, r.stderr
    assert json.loads(mine.read_text())["figures"]["monte_carlo"]["samples"] == 1
    r = run(
        "sensitivity",
        "--check",
        "--jobs",
        "2",
        "--baseline",
        str(mine),
        "--out",
        str(tmp_path),
        "--json",
        str(tmp_path / "s.json"),
    )
    assert r.returncode == 0 and "baseline check: passed" in r.stdout, r.stdout + r.stderr
    assert json.loads((tmp_path / "s.json").read_text())["monte_carlo"]["samples"] == 1
    assert BASELINE.read_bytes() == shipped


@pytest.mark.parametrize("platform", ["diff", "car"])
def test_plan_runs_the_planner_alone_for_either_platform(platform, tmp_path):
    # Issue 8: `mobman plan --platform car`. The plan ends where the trajectory FMU's own
    # parameters put E and F (read from its model description), never crosses the arm's
    # singularity, and the car-like plan turns the fork through the cusp (|gamma| -> 90 deg).
    from fmpy import read_model_description

    from mobman.fmi.description import find_fmus

    r = run("plan", "--platform", platform, "--out", str(tmp_path), "--json", str(tmp_path / "plan.json"))
    assert r.returncode == 0, r.stderr
    doc = json.loads((tmp_path / "plan.json").read_text())
    md = read_model_description(str(find_fmus()["trajectory"]))
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None}
    assert doc["end_effector_end"] == pytest.approx([start["x_E_end"], start["y_E_end"]], abs=1e-9)
    assert doc["arm_base_end"] == pytest.approx([start["x_F_end"], start["y_F_end"]], abs=1e-9)
    assert doc["min_abs_det_J"] > 0
    name = "differential_drive" if platform == "diff" else "car_like"
    assert (tmp_path / f"plan_{name}_snapshots.png").stat().st_size > 10_000
    data = np.genfromtxt(tmp_path / f"plan_{name}.csv", delimiter=",", names=True)
    assert len(data) == 8001
    if platform == "car":
        assert 85.0 < doc["max_abs_steering_angle_deg"] <= 90.0 + 1e-9
    bad = run("plan", "--set", "plant.m_0=3", "--out", str(tmp_path))
    assert bad.returncode == 2 and "Traceback" not in bad.stderr


def test_animate_writes_the_simulated_robot_moving_then_at_rest(tmp_path):
    # Issue 8: a GIF, one frame per 0.1 s of the 8 s run; the robot moves during the 6 s motion
    # and rests at the goal after it (nothing in the drawing moves but the title's time).
    from PIL import Image

    r = run("animate", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    im = Image.open(tmp_path / "robot_exact.gif")
    assert im.n_frames == 81 and im.info["duration"] == 100
    frames = []
    for i in range(im.n_frames):
        im.seek(i)
        rgb = np.asarray(im.convert("RGB"), dtype=int)
        frames.append(rgb[rgb.shape[0] // 10 :])  # below the title
    change = [np.abs(a - b).sum() for a, b in itertools.pairwise(frames)]
    # At rest the drawing barely changes from frame to frame (measured: 1/25 of the change while
    # moving; 1/19 when each frame had a palette of its own).
    moving, resting = np.mean(change[5:55]), np.mean(change[66:])
    assert moving > 0 and resting < moving / 10, (moving, resting)


def test_the_car_like_loop_from_the_command_line(tmp_path):
    # spec §8: `mobman run --platform car` runs the car FMUs on the car-like plan; its table
    # and JSON report the designed errors of [E, P] and F's error apart.
    r = run("run", "--platform", "car", "--out", str(tmp_path), "--json", str(tmp_path / "car.json"))
    assert r.returncode == 0, r.stderr
    assert "|e_F(end)|" in r.stdout
    doc = json.loads((tmp_path / "car.json").read_text())
    assert doc["platform"] == "car" and doc["case"] == "exact"
    assert doc["error_at_end"] <= 1e-8 and doc["max_base_error_after_2_s"] <= 2e-5
    data = np.genfromtxt(tmp_path / "car_exact.csv", delimiter=",", names=True, deletechars="")
    assert "controller.e_x_P" in data.dtype.names and "plant.gamma" in data.dtype.names
    for name in ("car_paths", "car_snapshots", "car_errors", "car_steering", "car_platform_torques"):
        assert (tmp_path / f"{name}.png").stat().st_size > 10_000, name
    r = run(
        "run",
        "--platform",
        "car",
        "--param-error",
        "--stop",
        "8",
        "--out",
        str(tmp_path),
        "--json",
        str(tmp_path / "e.json"),
    )
    assert r.returncode == 0, r.stderr
    doc = json.loads((tmp_path / "e.json").read_text())
    assert doc["error_at_end"] <= 1e-5 and 1e-3 <= doc["max_error_after_1_5_s"] <= 1e-2
    assert doc["parameters"]["controller"]["J_s"] == pytest.approx(0.05 * 1.05)
    r = run("poles", "--platform", "car", "--out", str(tmp_path), "--json", str(tmp_path / "p.json"))
    assert r.returncode == 0, r.stderr
    assert "x_P" in r.stdout and "left half-plane: True" in r.stdout
    # The exact linearization of the car loop: (s^2 + 12 s + 36)^4 s^2 at rest.
    assert "in the plant's 10 states" in r.stdout and "^4 s^2" in r.stdout
    gap = json.loads((tmp_path / "p.json").read_text())["jacobian"]["rest"]["polynomial_gap"]
    assert gap <= 1e-8
    r = run("sensitivity", "--platform", "car", "--check", "--jobs", "2", "--out", str(tmp_path))
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "baseline check: passed" in r.stdout
    r = run("ssp", "--platform", "car", "--out", str(tmp_path / "car.ssp"))
    assert r.returncode == 0 and "schema check: passed" in r.stdout, r.stdout + r.stderr


def test_the_car_demo_and_animation(tmp_path):
    # spec §8: `mobman demo --platform car` prints the car's table for both cases; `mobman
    # animate --platform car` draws the simulated car (fork included) moving, then at rest.
    from PIL import Image

    r = run("demo", "--platform", "car", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert "|e_F(end)|" in lines[0] and lines[1].startswith("exact") and lines[2].startswith("param_error")
    r = run("animate", "--platform", "car", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    im = Image.open(tmp_path / "car_robot_exact.gif")
    assert im.n_frames == 81
    frames = []
    for i in (0, 30, 70, 80):
        im.seek(i)
        rgb = np.asarray(im.convert("RGB"), dtype=int)
        frames.append(rgb[rgb.shape[0] // 10 :])
    assert np.abs(frames[0] - frames[1]).sum() > 10 * np.abs(frames[2] - frames[3]).sum()


def test_a_command_is_a_library_call_the_command_line_only_prints(tmp_path, capsys):
    # Issue 21: `mobman plan` and `mobman ssp` are `planning.command` and `ssp.command`, whose
    # Outcome holds what the command line prints and writes.
    from mobman import cli
    from mobman.core.outcome import Outcome
    from mobman.fmi.description import find_fmus
    from mobman.scenario import planning, ssp
    from mobman.scenario.runs import Setup

    done = planning.command(Setup(None, "diff", 0.01), 1.0, tmp_path / "plan")
    assert isinstance(done, Outcome) and not done.failed
    assert done.text.startswith("plan, diff platform, 0 to 1 s every 0.01 s:")
    assert all(Path(f).exists() for f in done.files) and done.files
    package = ssp.command(tmp_path / "loop.ssp", find_fmus())
    assert package.text.endswith("(SSP 1.0 schema check: passed)") and (tmp_path / "loop.ssp").exists()
    # The command line prints that text and the files, and gives the exit status.
    args = cli.parser().parse_args(["plan", "--stop", "1", "--step", "0.01", "--out", str(tmp_path / "p")])
    assert cli.main(["plan", "--stop", "1", "--step", "0.01", "--out", str(tmp_path / "p")]) == 0
    printed = capsys.readouterr().out
    assert (
        printed.startswith(done.text.split("\n")[0])
        and f"wrote {Path(args.out) / Path(done.files[0]).name}" in printed
    )
