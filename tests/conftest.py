"""Shared fixtures: the built FMUs in dist/ (FMI 2.0) and dist/fmi3/ (FMI 3.0), which
``make fmus`` writes, and the command line run in the test's process."""

import contextlib
import io
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"
FMU_IDS = [
    "mobman_plant",
    "mobman_controller",
    "mobman_trajectory",
    "mobman_car_plant",
    "mobman_car_controller",
]


DIST3 = DIST / "fmi3"
EDITIONS = {2: DIST, 3: DIST3}

#: The modules that keep one worker longest (seconds of one worker, quiet, 2026-12-25: readme
#: 67, robustness 64, cli 41, studies 37, report 30, identify 27, verify 15; of
#: pytest-platform's, in `make test`: wheel 57-85, windows 21-26 for its Wine run, site 11-20),
#: longest first: the Makefile's pytest runs them first (``--no-loadscope-reorder``;
#: pytest-xdist would order by the count of tests), so that the two workers end together;
#: ordered by count, test_report's one test ran alone for the last 30 s.
LONGEST = (
    "test_readme.py",
    "test_robustness.py",
    "test_wheel.py",
    "test_cli.py",
    "test_studies.py",
    "test_report.py",
    "test_identify.py",
    "test_windows.py",
    "test_site.py",
    "test_verify.py",
)


def pytest_collection_modifyitems(items):
    """The longest modules first, the others after them as collected."""
    rank = {name: i for i, name in enumerate(LONGEST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))


#: The installed command, as the pages' examples (test_readme) and the process-level tests run it.
MOBMAN = str(Path(sys.executable).parent / "mobman")


def mobman(*args, cwd=None):
    """``mobman *args`` in this process: the command line's ``main`` with its output captured,
    as a ``CompletedProcess``. A process per command would start Python and import the
    test-bench each time (test_cli: 95 s of CPU time against 49 s, 2026-12-25); what needs a
    process of its own (the installed script, a crash, the environment) runs ``MOBMAN``.

    Parameters
    ----------
    *args
        The command line (each turned into a string).
    cwd : path-like, optional
        The working directory the command runs in.

    Returns
    -------
    subprocess.CompletedProcess
    """
    from mobman.cli import main

    args = [str(a) for a in args]
    out, err = io.StringIO(), io.StringIO()
    with (
        contextlib.chdir(cwd or Path.cwd()),
        contextlib.redirect_stdout(out),
        contextlib.redirect_stderr(err),
    ):
        try:
            code = main(args)
        except SystemExit as exc:  # argparse's refusals and --help
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    return subprocess.CompletedProcess([MOBMAN, *args], code, out.getvalue(), err.getvalue())


@pytest.fixture(params=[(i, e) for e in EDITIONS for i in FMU_IDS], ids=lambda p: f"{p[0]}-fmi{p[1]}")
def fmu_path(request):
    """Path of each built ``.fmu``, both editions, in turn."""
    ident, edition = request.param
    path = EDITIONS[edition] / f"{ident}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    return path


def shipped_reference(fmu_path):
    """The reference result an .fmu ships (``documentation/<id>_ref.csv``): its times and
    ``{name: column}``."""
    import zipfile

    import numpy as np

    with zipfile.ZipFile(fmu_path) as z:
        text = z.read(f"documentation/{fmu_path.stem}_ref.csv").decode()
    rows = [line.split(",") for line in text.strip().splitlines()]
    data = np.array(rows[1:], dtype=float)
    return data[:, 0], {name: data[:, k + 1] for k, name in enumerate(rows[0][1:])}


def assert_matches_the_shipped_reference(fmu_path, result):
    """``result`` (``{"time": ..., name: column}``, an importer's run of the default experiment
    at the reference's output interval) agrees with the shipped reference to 1e-12 of each
    signal's scale, at the same times, in every column the reference has."""
    import numpy as np

    t_ref, ref = shipped_reference(fmu_path)
    t = np.asarray(result["time"])
    assert len(t) == len(t_ref) and np.allclose(t, t_ref, rtol=0, atol=1e-9), (len(t), len(t_ref))
    assert set(ref) <= set(result), set(ref) - set(result)
    for name, column in ref.items():
        scale = max(1.0, float(np.abs(column).max()))
        gap = float(np.abs(np.asarray(result[name]) - column).max())
        assert gap <= 1e-12 * scale, f"{fmu_path.stem}.{name}: {gap:.3e}"
