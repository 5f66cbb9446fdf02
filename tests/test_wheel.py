"""Issue 8: the test-bench installs anywhere. `make wheel` builds a wheel that carries the
FMUs, the SSP and mobman_scenario.json; installed with pip into a fresh venv outside the
checkout, `mobman demo` runs the paper's scenario from there."""

import os
import subprocess
import sys

import pytest

from conftest import DIST, ROOT

# Whole runs, studies or other engines: `make test-quick` leaves these out.
pytestmark = pytest.mark.slow


def _wheels():
    wheels = {w.name.rsplit("-", 1)[-1].removesuffix(".whl"): w for w in DIST.glob("mobman_testbench-*.whl")}
    if not wheels:
        pytest.fail(f"no wheel in {DIST}: run `make wheel`")
    return wheels


def test_one_wheel_per_platform_tagged_for_it():
    # Issue 20: a wheel carrying a Linux x86-64 library is not py3-none-any.
    import re
    import zipfile

    wheels = _wheels()
    linux = [t for t in wheels if re.fullmatch(r"manylinux_2_\d+_x86_64", t)]
    assert len(linux) == 1 and set(wheels) == {linux[0], "win_amd64"}, sorted(wheels)
    for tag, wheel in wheels.items():
        with zipfile.ZipFile(wheel) as z:
            names = set(z.namelist())
            meta = next(n for n in names if n.endswith(".dist-info/WHEEL"))
            assert f"Tag: py3-none-{tag}" in z.read(meta).decode()
        assert {"mobman/fmus/mobman_plant.fmu", "mobman/fmus/fmi3/mobman_car_plant.fmu"} <= names
        assert ("mobman/lib/libmobman_executor.so" in names) == (tag != "win_amd64"), tag
        assert ("mobman/lib/libmobman_identify.so" in names) == (tag != "win_amd64"), tag
        assert not any(n.endswith(".dll") for n in names), tag  # the executor is not shipped untested


def test_the_wheel_installs_into_a_fresh_venv_and_runs_the_demo(tmp_path):
    wheel = next(w for tag, w in _wheels().items() if tag.startswith("manylinux"))
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    pip = subprocess.run(
        # --no-compile: the question is whether the wheel installs and runs, not pip's byte
        # compilation of every dependency (SciPy, matplotlib, dask: half the install's time).
        [str(venv / "bin" / "python"), "-m", "pip", "install", "-q", "--no-compile", str(wheel)],
        capture_output=True,
        text=True,
        check=False,
        timeout=900,
    )
    assert pip.returncode == 0, pip.stderr[-3000:]
    env = {k: v for k, v in os.environ.items() if k not in ("MOBMAN_FMUS", "PYTHONPATH")}
    work = tmp_path / "elsewhere"
    work.mkdir()

    def installed(*args):
        """One command of the installed package, from ``work``, without this checkout."""
        r = subprocess.run(
            [str(venv / "bin" / args[0]), *args[1:]],
            cwd=work,
            env=env,
            capture_output=True,
            text=True,
            check=False,
            timeout=600,
        )
        assert r.returncode == 0, r.stderr[-3000:]
        return r

    demo = installed("mobman", "demo", "--out", "out")
    assert "exact" in demo.stdout and "param_error" in demo.stdout
    assert (work / "out" / "fig7_wheel_torques.png").stat().st_size > 10_000
    # The FMUs came from the wheel, not from this checkout.
    where = installed(
        "python", "-c", "from mobman.fmi.description import fmu_dir; print(fmu_dir())"
    ).stdout.strip()
    assert str(ROOT) not in where and where.endswith("mobman/fmus")
    # Issue 15: the FMI 3.0 editions travel in the wheel too.
    installed("mobman", "run", "--fmi", "3", "--stop", "1", "--out", "out3")
    assert (work / "out3" / "fig7_wheel_torques.png").exists()
    # Issue 34: the identification's library travels in the Linux wheel: identify the demo's log.
    found = installed("mobman", "identify", "out/param_error.csv", "--json", "id.json")
    assert "not identified" in found.stdout and (work / "id.json").exists()
