"""The packaged FMUs in the eyes of importers: fmpy's validation, fmpy's simulation and CLI,
and a second importer built on the FMI Library (libcosim, through libcosimpy)."""

import os
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import DIST, assert_matches_the_shipped_reference, shipped_reference


def _edition(fmu_path):
    return 3 if fmu_path.parent.name == "fmi3" else 2


def test_package_layout(fmu_path):
    """The zip holds what an importer looks for, named after the model identifier, in the
    edition's folder names (FMI 3.0: x86_64-linux, x86_64-windows, aarch64-linux)."""
    ident, edition = fmu_path.stem, _edition(fmu_path)
    names = set(zipfile.ZipFile(fmu_path).namelist())
    folders = ["linux64", "win64"] if edition == 2 else ["x86_64-linux", "x86_64-windows", "aarch64-linux"]
    suffixes = {"win64": "dll", "x86_64-windows": "dll"}
    binaries = {f"binaries/{f}/{ident}.{suffixes.get(f, 'so')}" for f in folders}
    assert {n for n in names if n.startswith("binaries/")} == binaries
    assert {
        "modelDescription.xml",
        "documentation/index.html",
        f"documentation/{ident}_ref.csv",
    } <= names
    md = read_model_description(str(fmu_path))
    assert md.fmiVersion == f"{edition}.0"
    assert md.coSimulation.modelIdentifier == ident
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert float(md.defaultExperiment.stopTime) == 8.0 and float(md.defaultExperiment.stepSize) == 0.001


def test_fmpy_validation_reports_nothing(fmu_path):
    assert validate_fmu(str(fmu_path)) == []


def test_default_experiment_matches_the_shipped_reference(fmu_path):
    # Issue 14: each FMU's default experiment, run by fmpy, against the reference result it
    # ships (documentation/<id>_ref.csv), which mobman.scenario.reference computes independently of the
    # Rust code (closed forms of spec §2, forward kinematics, Eq. 12).
    from mobman.scenario.reference import OUTPUT_INTERVAL

    result = simulate_fmu(str(fmu_path), output_interval=OUTPUT_INTERVAL)
    assert_matches_the_shipped_reference(fmu_path, {n: result[n] for n in result.dtype.names})


@pytest.mark.parametrize(
    ("fmu_id", "edition"),
    [(f, e) for e in (2, 3) for f in ("mobman_plant", "mobman_car_plant")],
    ids=lambda p: str(p) if isinstance(p, str) else f"fmi{p}",
)
def test_model_exchange_matches_the_shipped_reference(fmu_id, edition):
    # The plants' Model Exchange interface in fmpy (its CVode) on the default experiment.
    from mobman.scenario.reference import OUTPUT_INTERVAL

    fmu_path = (DIST if edition == 2 else DIST / "fmi3") / f"{fmu_id}.fmu"
    result = simulate_fmu(str(fmu_path), fmi_type="ModelExchange", output_interval=OUTPUT_INTERVAL)
    assert_matches_the_shipped_reference(fmu_path, {n: result[n] for n in result.dtype.names})


def test_shipped_reference_is_the_independent_computation(fmu_path):
    # The file in the .fmu is what mobman.scenario.reference computes now (regenerate with
    # `make references`): no hand edits, no stale reference. Bit for bit, because the
    # computation uses only IEEE arithmetic and correctly rounded functions, whatever the CPU
    # (issue 20; the next test shows it).
    from mobman.scenario.reference import reference

    t_ref, ref = shipped_reference(fmu_path)
    t, columns = reference(fmu_path)
    assert np.array_equal(t, t_ref) and list(columns) == list(ref)
    for name in ref:
        assert np.array_equal(columns[name], ref[name]), name


def test_the_reference_does_not_depend_on_the_cpus_vector_units(tmp_path):
    # Issue 20: NumPy picks its sin, cos and power kernels by the CPU's features (AVX-512 or
    # not), and the two paths differ in the last bit; the reference computed with every
    # dispatched feature switched off must be the one computed with them, bit for bit.
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    found = [f for f in __cpu_dispatch__ if __cpu_features__.get(f)]
    if not found:
        pytest.skip("NumPy dispatches no CPU feature on this machine: one path only")
    out = {}
    for label, env in (("all", {}), ("baseline", {"NPY_DISABLE_CPU_FEATURES": " ".join(found)})):
        run = subprocess.run(
            [sys.executable, "-m", "mobman.scenario.reference", "--out", str(tmp_path / label)],
            cwd=DIST.parent,
            env={**os.environ, **env},
            capture_output=True,
            text=True,
            timeout=300,
            check=False,
        )
        assert run.returncode == 0, run.stderr
        out[label] = sorted((tmp_path / label).rglob("*_ref.csv"))
    assert len(out["all"]) == 5
    for a, b in zip(out["all"], out["baseline"], strict=True):
        assert a.read_bytes() == b.read_bytes(), a.name


def test_fmpy_command_line(fmu_path, tmp_path):
    out = tmp_path / "result.csv"
    run = subprocess.run(
        [str(Path(sys.executable).parent / "fmpy"), "simulate", str(fmu_path), "--output-file", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert run.returncode == 0, run.stderr
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert len(data) > 100
    assert all(np.all(np.isfinite(data[n])) for n in data.dtype.names)


def libcosim_run(fmu, real_inputs, outputs, stop=1.0, step=1e-3):
    """Co-simulates one FMU alone in libcosim; returns the outputs at ``stop``."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=round(step * 1e9))
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name=fmu.stem))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    for name, value in real_inputs.items():
        execution.real_initial_value(index, refs[name], value)
    assert execution.simulate_until(round(stop * 1e9))
    return dict(zip(outputs, observer.last_real_values(index, [refs[n] for n in outputs]), strict=True))


def test_plant_agrees_between_libcosim_and_fmpy():
    """Same FMU, same held torques, two independent importers: the same state after 1 s."""
    fmu = DIST / "mobman_plant.fmu"
    torques = {"tau_l": 1.0, "tau_r": -0.5, "tau_1": 0.2, "tau_2": -0.1}
    outputs = ["x_E", "y_E", "x_F", "y_F", "phi", "theta_l_dot", "kinetic_energy"]
    cosim = libcosim_run(fmu, torques, outputs)
    ref = simulate_fmu(str(fmu), stop_time=1.0, step_size=1e-3, output_interval=1e-3, start_values=torques)
    for name in outputs:
        assert cosim[name] == pytest.approx(float(ref[name][-1]), rel=1e-12, abs=1e-12), name
    assert cosim["kinetic_energy"] > 0.1, "the torques must move the plant"


def test_trajectory_and_controller_step_in_libcosim():
    plan = libcosim_run(DIST / "mobman_trajectory.fmu", {}, ["x_E_d", "x_F_d", "phi_d", "det_J_d"], stop=3.0)
    assert all(np.isfinite(v) for v in plan.values())
    assert plan["det_J_d"] < 0  # the elbow stays on the theta_2 < 0 branch
    ctl = libcosim_run(
        DIST / "mobman_controller.fmu",
        {"theta_2": -0.5, "x_E_d": 0.01},
        ["tau_l", "tau_r", "tau_1", "tau_2", "e_x_E"],
    )
    assert ctl["e_x_E"] == pytest.approx(0.01)
    assert all(np.isfinite(v) for v in ctl.values()) and any(v != 0 for v in ctl.values())


def test_documentation_is_rendered_and_self_contained(fmu_path):
    # Issue 8: the readme rendered from Markdown (no raw Markdown in <pre>), and no reference to
    # material the .fmu does not carry.
    with zipfile.ZipFile(fmu_path) as z:
        html = z.read("documentation/index.html").decode()
    assert "<code>" in html and "`" not in html and "<pre>#" not in html
    # Issue 15: the page says which edition the file is.
    assert f"<strong>FMI {_edition(fmu_path)}.0</strong> edition" in html
    assert "SPEC" not in html
    srcs = re.findall(r'(?:src|href)="([^"#]+)"', html)
    assert "frames.svg" in srcs
    for src in srcs:
        assert src.startswith("http") or f"documentation/{src}" in z.namelist(), src


def test_drawing_and_icon(fmu_path, tmp_path):
    # Issue 8: each .fmu carries the drawing of the frames and angles and an icon (FMI 2.0:
    # model.png; FMI 3.0: terminalsAndIcons/icon.png too); they are what mobman.present.drawing makes.
    from PIL import Image

    from mobman.present import drawing

    with zipfile.ZipFile(fmu_path) as z:
        svg = z.read("documentation/frames.svg").decode()
        icons = ["model.png"] + (["terminalsAndIcons/icon.png"] if _edition(fmu_path) == 3 else [])
        for name in icons:
            (tmp_path / "icon.png").write_bytes(z.read(name))
            assert Image.open(tmp_path / "icon.png").size == (256, 256), name
    car = fmu_path.stem.startswith("mobman_car_")
    drawing.frames_svg(tmp_path / "frames.svg", car=car)
    fresh = (tmp_path / "frames.svg").read_text()
    assert svg == fresh, "the .fmu carries the drawing of its platform, as `make drawings` makes it"
    labels = ["φ", "θ₁", "θ₂", "l_G", "l₁", "l₂", "F", "E", "G", "x", "y"]
    # spec §8: the car's steering angle, wheelbase and look-ahead point.
    labels += ["\N{GREEK SMALL LETTER GAMMA}", "P", "car-like"] if car else ["b"]
    for label in labels:
        assert label in svg, label


def test_the_readme_quotes_the_shipped_sizes():
    # Issue 20: the sizes the platforms page gives are what `make fmus` ships (and `mobman bench` prints).
    from conftest import ROOT
    from mobman.fmi.artifacts import format_sizes, sizes

    text = " ".join((ROOT / "docs" / "explanation" / "platforms.md").read_text().split())
    for edition, kinds in ((2, 3), (3, 4)):
        # One decimal: the page stays true through changes of a few kilobytes.
        measured = format_sizes(sizes(DIST if edition == 2 else DIST / "fmi3"), digits=1)
        assert measured.count("MB") == kinds, measured
        assert measured in text, f"docs/explanation/platforms.md should say (FMI {edition}.0): {measured}"


def _units(fmu_path):
    """``{name: (unit, displayUnit)}`` of every real variable, as fmpy reads it: through the
    variable's declared type (where importers such as fmi-sim read units), never on the variable."""
    md = read_model_description(str(fmu_path))
    defined = {u.name: u for u in md.unitDefinitions}
    out = {}
    for v in md.modelVariables:
        if v.type not in ("Real", "Float64") or v.name == "time":
            continue
        assert v.unit is None and v.displayUnit is None, f"{v.name} carries its unit itself"
        if v.declaredType is None:
            out[v.name] = (None, None)
            continue
        unit, display = v.declaredType.unit, v.declaredType.displayUnit
        assert unit in defined, f"{v.name}: unit {unit} is not in UnitDefinitions"
        assert display is None or display in {d.name for d in defined[unit].displayUnits}, v.name
        out[v.name] = (unit, display)
    return out


@pytest.mark.parametrize(
    "fmu_id",
    ["mobman_plant", "mobman_controller", "mobman_trajectory", "mobman_car_plant", "mobman_car_controller"],
)
def test_units_come_through_type_definitions_the_same_in_both_editions(fmu_id):
    two, three = _units(DIST / f"{fmu_id}.fmu"), _units(DIST / "fmi3" / f"{fmu_id}.fmu")
    assert two == three
    # Spot checks against the physics: angles in rad shown in degrees, torques in N.m, lengths in m.
    for name, want in (("phi", ("rad", "deg")), ("tau_1", ("N.m", None)), ("x_F_d", ("m", None))):
        if name in two:
            assert two[name] == want, (name, two[name])
    assert sum(u is not None for u, _ in two.values()) >= len(two) - 2, "nearly every real has a unit"
