"""Issue 37: every broken FMU and impossible request gets one line naming it and exit status 2,
before any work.

Each case spoils a copy of the shipped FMUs here (nothing broken is stored), runs the command
line, and checks the exit status, that standard error is one line naming the file, the part at
fault and what is wrong, and that nothing was written to ``--out``.
"""

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import DIST, EDITIONS
from mobman import cli
from mobman.core.files import expect, read_json
from mobman.core.memory import TooLarge, refuse_unless_fits, size
from mobman.fmi.binary import PLATFORM, library_fault
from mobman.present.progress import Runs, duration

MOBMAN = str(Path(sys.executable).parent / "mobman")

LIBRARY = {2: "linux64", 3: "x86_64-linux"}


def spoiled(tmp_path, fmu, change, edition=2):
    """A copy of the edition's FMUs and scenario file in ``tmp_path/fmus`` with ``change``
    applied to ``fmu``'s members (``{name: bytes}`` -> ``{name: bytes}``)."""
    folder = tmp_path / "fmus"
    folder.mkdir()
    for f in EDITIONS[edition].glob("mobman_*"):
        if f.is_file():
            shutil.copy(f, folder)
    path = folder / f"{fmu}.fmu"
    with zipfile.ZipFile(path) as z:
        members = {n: z.read(n) for n in z.namelist()}
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in change(members).items():
            z.writestr(name, data)
    return folder


def binary(fmu, edition=2):
    return f"binaries/{LIBRARY[edition]}/{fmu}.so"


def replacing(member, make):
    """A change that replaces ``member`` by ``make(its bytes)``."""
    return lambda members: {n: make(d) if n == member else d for n, d in members.items()}


def refused(tmp_path, capsys, *args):
    """``mobman ARGS --out tmp_path/out`` in this process: its one line of standard error,
    after checking exit status 2 and that nothing was written."""
    out = tmp_path / "out"
    status = cli.main([*args, "--out", str(out)])
    err = capsys.readouterr().err
    assert status == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert not [p for p in out.rglob("*") if p.is_file()], list(out.rglob("*"))
    return lines[0]


def run_refused(tmp_path, *args, env=None):
    """The same in a process of its own (for what could take a process down)."""
    out = tmp_path / "out"
    r = subprocess.run(
        [MOBMAN, *args, "--out", str(out)], capture_output=True, text=True, timeout=300, env=env, check=False
    )
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert not [p for p in out.rglob("*") if p.is_file()]
    return lines[0]


@pytest.mark.parametrize("edition", [2, 3])
def test_an_fmu_without_a_binary_for_this_machine_names_what_it_has(tmp_path, capsys, edition):
    here = PLATFORM[edition]
    fmus = spoiled(
        tmp_path, "mobman_plant", lambda m: {n: d for n, d in m.items() if f"/{here}/" not in n}, edition
    )
    line = refused(tmp_path, capsys, "run", "--fmi", str(edition), "--fmus", str(fmus), "--stop", "0.1")
    assert (
        "mobman_plant.fmu has no binary for this machine" in line and f"use an FMU built for {here}" in line
    )
    assert ("win64" if edition == 2 else "x86_64-windows") in line, line


def test_a_binary_of_garbage_bytes_is_not_loaded(tmp_path, capsys):
    fmus = spoiled(tmp_path, "mobman_plant", replacing(binary("mobman_plant"), lambda d: b"garbage!" * 4096))
    line = refused(tmp_path, capsys, "run", "--fmus", str(fmus), "--stop", "0.1")
    assert f"mobman_plant.fmu: {binary('mobman_plant')} is not a shared library" in line, line


@pytest.mark.parametrize("edition", [2, 3])
def test_a_binary_cut_short_does_not_take_the_command_down(tmp_path, edition):
    # Loaded, such a file is mapped and faults on the first page past its end (SIGBUS): the
    # header is checked first. A process of its own, so that a regression cannot kill the tests.
    so = binary("mobman_trajectory", edition)
    fmus = spoiled(tmp_path, "mobman_trajectory", replacing(so, lambda d: d[: len(d) // 2]), edition)
    line = run_refused(tmp_path, "run", "--fmi", str(edition), "--fmus", str(fmus), "--stop", "0.1")
    assert f"mobman_trajectory.fmu: {so} is cut short" in line and "rebuild" in line, line


def test_a_binary_for_another_processor_says_which(tmp_path, capsys):
    with zipfile.ZipFile(EDITIONS[3] / "mobman_plant.fmu") as z:
        arm = z.read("binaries/aarch64-linux/mobman_plant.so")
    fmus = spoiled(tmp_path, "mobman_plant", replacing(binary("mobman_plant"), lambda d: arm))
    line = refused(tmp_path, capsys, "run", "--fmus", str(fmus), "--stop", "0.1")
    assert "is built for aarch64, this machine is x86_64" in line, line


def test_a_library_the_loader_refuses_gives_the_loaders_reason(tmp_path, capsys):
    # A real shared object of this machine without the FMI functions: the loader's own words.
    import _ctypes

    other = Path(_ctypes.__file__).read_bytes()
    fmus = spoiled(tmp_path, "mobman_plant", replacing(binary("mobman_plant"), lambda d: other))
    line = refused(tmp_path, capsys, "run", "--fmus", str(fmus), "--stop", "0.1")
    assert f"{binary('mobman_plant')} does not load (" in line and "fmi2" in line, line
    assert "/tmp/mobman_" not in line  # the loader's reason, not the path of fmpy's copy


@pytest.mark.parametrize("edition", [2, 3])
def test_a_model_description_of_another_build_shows_the_fmus_own_message(tmp_path, capsys, edition):
    token = {2: b'guid="{', 3: b'instantiationToken="{'}[edition]
    xml = replacing("modelDescription.xml", lambda d: d.replace(token, token + b"0"))
    fmus = spoiled(tmp_path, "mobman_controller", xml, edition)
    line = refused(tmp_path, capsys, "run", "--fmi", str(edition), "--fmus", str(fmus), "--stop", "0.1")
    call = {2: "fmi2Instantiate", 3: "fmi3InstantiateCoSimulation"}[edition]
    assert "mobman_controller.fmu" in line and f"{call} made no instance: [Error|" in line, line
    assert "does not match" in line, line  # what the FMU logged before it refused


def test_a_model_description_cut_in_half_says_where_it_breaks(tmp_path, capsys):
    fmus = spoiled(tmp_path, "mobman_plant", replacing("modelDescription.xml", lambda d: d[: len(d) // 2]))
    line = refused(tmp_path, capsys, "run", "--fmus", str(fmus), "--stop", "0.1")
    assert "mobman_plant.fmu: modelDescription.xml breaks at line " in line and ", column " in line, line


def test_a_model_description_of_another_fmi_version_says_which(tmp_path, capsys):
    old = replacing("modelDescription.xml", lambda d: d.replace(b'fmiVersion="2.0"', b'fmiVersion="1.0"'))
    fmus = spoiled(tmp_path, "mobman_plant", old)
    line = refused(tmp_path, capsys, "run", "--fmus", str(fmus), "--stop", "0.1")
    assert 'modelDescription.xml declares fmiVersion="1.0"' in line and "FMI 2.0 and 3.0" in line, line


def test_a_model_description_the_schema_refuses_names_the_first_objection(tmp_path, capsys):
    bad = replacing(
        "modelDescription.xml", lambda d: d.replace(b"<ModelVariables>", b"<ModelVariables><Nonsense/>")
    )
    fmus = spoiled(tmp_path, "mobman_plant", bad)
    line = refused(tmp_path, capsys, "run", "--fmus", str(fmus), "--stop", "0.1")
    assert "modelDescription.xml breaks the FMI 2.0 schema: " in line and "Nonsense" in line, line


def test_a_scenario_file_cut_short_is_named_with_what_it_holds(tmp_path, capsys):
    fmus = spoiled(tmp_path, "mobman_plant", lambda m: m)
    scenario = fmus / "mobman_scenario.json"
    scenario.write_text(scenario.read_text()[:100])
    line = refused(tmp_path, capsys, "run", "--fmus", str(fmus), "--stop", "0.1")
    assert f"{scenario} is not valid JSON (" in line and "line " in line and "`make fmus` writes it" in line


def test_a_run_that_would_not_fit_in_memory_is_refused_with_the_largest_that_does(tmp_path, capsys):
    line = refused(tmp_path, capsys, "run", "--stop", "1e12")
    assert "a run to 1e+12 s" in line and "would need" in line and "PiB of memory" in line, line
    largest = float(line.split("--stop ")[-1].split()[0])
    assert 0 < largest < 1e12 and "is the largest that fits" in line


def test_a_run_whose_csv_would_not_fit_on_the_disk_is_refused(tmp_path, capsys, monkeypatch):
    # 100 s at 1 ms: 1e5 points of 55 signals, about 90 MB of CSV; the disk here says 1 MB free.
    usage = shutil.disk_usage(tmp_path)
    monkeypatch.setattr(shutil, "disk_usage", lambda path: usage._replace(free=2**20))
    line = refused(tmp_path, capsys, "run", "--stop", "100")
    assert "would need" in line and f"on the disk of {tmp_path / 'out'}" in line, line
    assert "1 MiB is free there: --stop " in line and "is the largest that fits" in line, line


@pytest.mark.parametrize(
    "args",
    [
        ("sensitivity", "--method", "sobol", "--samples", "1000000000"),
        ("sensitivity", "--method", "monte-carlo", "--samples", "1000000000"),
        ("robustness", "--samples", "1000000000"),
    ],
    ids=["sobol", "monte-carlo", "robustness"],
)
def test_a_study_that_would_not_fit_is_refused_before_it_starts(tmp_path, capsys, args):
    line = refused(tmp_path, capsys, *args)
    assert "--samples 1000000000" in line and "runs) would need" in line, line
    assert int(line.split("--samples ")[-1].split()[0]) > 0 and "is the largest that fits" in line


def test_values_in_messages_read_as_numbers(tmp_path, capsys):
    line = refused(tmp_path, capsys, "run", "--set", "plant.m_0=1e308", "--stop", "0.1")
    assert "m_0 = 1e308 is outside" in line and "0" * 20 not in line, line


def test_a_truncated_baseline_is_named_with_what_it_should_hold(tmp_path, capsys):
    from mobman.studies.sensitivity import BASELINE

    cut = tmp_path / "cut.json"
    cut.write_text(BASELINE.read_text()[:12])
    line = refused(tmp_path, capsys, "sensitivity", "--check", "--baseline", str(cut))
    assert f"{cut} is not valid JSON (" in line and "line 2" in line and "sensitivity baseline" in line, line
    shaped = tmp_path / "shaped.json"
    shaped.write_text(json.dumps({"tolerances": {"relative": "0.1", "absolute": 0}}))
    line = refused(tmp_path, capsys, "sensitivity", "--check", "--baseline", str(shaped))
    assert f"{shaped}: /tolerances/relative is a string, not a number" in line, line
    empty = tmp_path / "empty.json"
    empty.write_text("")
    line = refused(tmp_path, capsys, "robustness", "--check", "--baseline", str(empty))
    assert f"{empty} is empty: it should hold a baseline with a robustness section" in line, line
    line = refused(tmp_path, capsys, "robustness", "--check", "--baseline", str(tmp_path / "none.json"))
    assert "none.json is missing" in line


def test_shapes_are_checked_where_they_break():
    with pytest.raises(ValueError, match=r"f.json: /a/b has no 'c'"):
        expect({"a": {"b": {}}}, {"a": {"b": {"c": float}}}, "f.json", "x")
    with pytest.raises(ValueError, match=r"/a is true or false, not a number"):
        expect({"a": True}, {"a": float}, "f.json", "x")
    expect({"a": 1}, {"a": float, "b?": dict}, "f.json", "x")  # a whole number is a number


def test_read_json_names_a_folder_and_a_binary_file(tmp_path):
    with pytest.raises(ValueError, match="is a folder"):
        read_json(tmp_path, "x")
    (tmp_path / "b.json").write_bytes(b"\xff\xfe\x00")
    with pytest.raises(ValueError, match="is not a text file"):
        read_json(tmp_path / "b.json", "x")


def test_the_binary_checks_read_windows_and_arm_libraries_as_well():
    # The test-bench runs on Windows too: the PE reading is checked on the shipped win64 DLL.
    with zipfile.ZipFile(DIST / "mobman_plant.fmu") as z:
        dll = z.read("binaries/win64/mobman_plant.dll")
    with zipfile.ZipFile(EDITIONS[3] / "mobman_plant.fmu") as z:
        arm = z.read("binaries/aarch64-linux/mobman_plant.so")
    assert library_fault(dll, "mobman_plant.dll", "x86_64") is None
    assert "is cut short" in library_fault(dll[: len(dll) - 1], "mobman_plant.dll", "x86_64")
    assert library_fault(dll, "mobman_plant.dll", "aarch64") == "is built for x86_64, this machine is aarch64"
    assert library_fault(arm, "mobman_plant.so", "aarch64") is None
    assert "is cut short" in library_fault(arm[:4096], "mobman_plant.so", "aarch64")
    assert library_fault(b"MZ" + bytes(100), "x.dll", "x86_64") == "is not a Windows DLL (no PE header)"


def test_memory_refusals_give_the_size_needed_and_the_largest_that_fits():
    assert size(391 * 2**50) == "391 PiB" and size(512) == "512 B" and size(1536) == "1.5 KiB"
    with pytest.raises(TooLarge, match=r"^x would need 1 KiB of memory; 512 B is free here: at most 64$"):
        refuse_unless_fits(128, 8, "x", lambda n: f"at most {n}", free=512)
    refuse_unless_fits(64, 8, "x", lambda n: "", free=512)


class _Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


def test_a_long_study_says_how_long_first_then_a_line_every_few_seconds(capsys, monkeypatch):
    monkeypatch.setenv("MOBMAN_PROGRESS_SECONDS", "5")
    clock = _Clock()

    class Log:  # not a terminal, as a CI log
        write = sys.stderr.write
        flush = sys.stderr.flush

    runs = Runs(1000, Log(), clock)
    for _ in range(60):
        clock.now += 0.125  # exact in binary: the times below are whole
        runs.update()
    runs.close()
    lines = capsys.readouterr().err.strip().splitlines()
    # After 2 s (16 runs): the whole, 1000 runs at 0.125 s; at 5 s (40 runs) the first line, at 7.5 s none.
    assert lines[0] == "mobman: 1000 runs, about 2 min 05 s in all (125 ms a run over the first 16)", lines
    assert lines[1] == "mobman: 40 of 1000 runs in 5 s, about 2 min 00 s left", lines
    assert len(lines) == 2
    assert duration(7260) == "2 h 01 min"


def test_a_study_on_a_ci_log_reports_progress_in_lines(tmp_path):
    env = {**os.environ, "MOBMAN_PROGRESS_SECONDS": "0.3"}
    args = ["sensitivity", "--method", "monte-carlo", "--samples", "60", "--out", str(tmp_path)]
    r = subprocess.run([MOBMAN, *args], capture_output=True, text=True, timeout=300, env=env, check=False)
    assert r.returncode == 0, r.stderr
    progress = [line for line in r.stderr.splitlines() if " of 60 runs in " in line]
    assert progress and all(line.startswith("mobman: ") for line in progress), r.stderr
    assert "\r" not in r.stderr  # no bar drawn into a log
