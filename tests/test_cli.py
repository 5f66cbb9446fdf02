"""The ``mobman`` command on short runs: each checks a figure of what it wrote or printed."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mobman.poles import design_response

# Whole runs, studies or other engines: `make test-quick` leaves these out.
pytestmark = pytest.mark.slow

MOBMAN = str(Path(sys.executable).parent / "mobman")


def run(*args, cwd=None):
    return subprocess.run([MOBMAN, *args], capture_output=True, text=True, timeout=600, check=False, cwd=cwd)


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


def test_bench_measures_both_shares_on_their_own():
    # Issue 14: the master's share (FMUs replaced by a no-op) and the FMUs' share (the same calls
    # from a Rust master) are two separate measurements, so each can be wrong on its own; each
    # is real time and, being part of the loop, shorter than it.
    r = run("bench", "--repeat", "3")
    assert r.returncode == 0, r.stderr
    ms = {}
    for line in r.stdout.splitlines():
        for key in ("stepping loop", "the master alone", "the FMUs alone"):
            if line.strip().startswith(key):
                ms[key] = float(line.split(":")[1].split("ms")[0])
    assert set(ms) == {"stepping loop", "the master alone", "the FMUs alone"}, r.stdout
    assert 0.0 < ms["the master alone"] < ms["stepping loop"], ms
    assert 0.0 < ms["the FMUs alone"] < ms["stepping loop"], ms


def test_ssp_command_writes_a_valid_package(tmp_path):
    out = tmp_path / "loop.ssp"
    r = run("ssp", "--out", str(out))
    assert r.returncode == 0 and "schema check: passed" in r.stdout, r.stdout + r.stderr
    from mobman.ssp import validate

    assert validate(out) == []


def test_poles_by_the_exact_jacobian():
    r = run("poles", "--method", "jacobian")
    assert r.returncode == 0, r.stderr
    gap = float(r.stdout.rsplit("largest relative gap", 1)[1].split()[0])
    assert gap <= 1e-9, r.stdout
    assert "the heading phi" in r.stdout
