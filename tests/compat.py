"""The compatibility page (``docs/compatibility.md``) from real runs: ``make compat`` runs the
importer tests of the suite with a JUnit report, and this module turns the report and the
importers' versions into the page. Each cell of the page names the tests that decide it; a cell
is *passed* when all of them passed, *failed* when one failed, *not supported* where the FMU or
the edition has no such interface or platform.

``python compat.py OUT.md`` (in ``tests/``; what ``make compat`` runs) runs the tests of
:data:`FILES` and writes the page; ``python compat.py REPORT.xml OUT.md`` writes it from an
existing JUnit report. ``tests/test_compat.py`` checks that the committed page is what an
all-passed run with the installed importers writes, and that every test a cell names exists.
"""

import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from importlib.metadata import version
from pathlib import Path

from conftest import FMU_IDS, ROOT

#: The test files ``make compat`` runs.
FILES = [
    "test_fmus.py",
    "test_importers.py",
    "test_windows.py",
    "test_arm.py",
    "test_ssp.py",
    "test_fmi3.py",
    "test_verify.py",
]
PLANTS = {"mobman_plant", "mobman_car_plant"}
CAR = {"mobman_car_plant", "mobman_car_controller"}


def _per_fmu(test, fmu_id, edition):
    return f"test_fmus.py::{test}[{fmu_id}-fmi{edition}]"


def _evidence(fmu_id, edition):
    """The tests of an .fmu's FMI-LS-REF evidence, and `mobman verify` of every FMU."""
    folder = "dist" if edition == 2 else "fmi3"
    return [
        f"test_verify.py::{name}[{fmu_id}-{folder}]"
        for name in (
            "test_the_manifest_follows_the_layered_standard",
            "test_the_parameter_sets_are_the_tables_and_the_papers_estimates",
            "test_the_experiments_are_what_the_fmu_offers",
        )
    ] + ["test_verify.py::test_verify_passes_every_shipped_fmu_of_both_editions"]


def _fmi_sim(fmu_id, edition, interface):
    name = "test_fmi_sim_runs_the_default_experiment_and_matches_the_shipped_reference"
    return f"test_importers.py::{name}[{edition}-{fmu_id}-{interface}]"


#: The columns: a heading and, per FMU and edition, the tests that decide the cell (``None``:
#: not supported).
COLUMNS = [
    (
        "fmpy, Co-Simulation",
        lambda f, e: [_per_fmu("test_default_experiment_matches_the_shipped_reference", f, e)],
    ),
    (
        "fmpy, Model Exchange",
        lambda f, e: (
            [_per_fmu("test_model_exchange_matches_the_shipped_reference", f, e)] if f in PLANTS else None
        ),
    ),
    ("fmpy validate", lambda f, e: [_per_fmu("test_fmpy_validation_reports_nothing", f, e)]),
    ("FMI-LS-REF, `mobman verify`", _evidence),
    ("fmi-sim, Co-Simulation", lambda f, e: [_fmi_sim(f, e, "co-simulation")]),
    ("fmi-sim, Model Exchange", lambda f, e: [_fmi_sim(f, e, "model-exchange")] if f in PLANTS else None),
    ("fmutool -check", lambda f, e: [f"test_importers.py::test_fmutool_finds_no_problem[{f}-fmi{e}]"]),
    (
        "win64 under Wine",
        lambda f, e: [
            "test_windows.py::test_the_windows_binaries_pass_the_conformance_checks_under_wine",
            "test_windows.py::test_the_windows_closed_loop_is_the_linux_one_bit_for_bit",
        ],
    ),
    (
        "aarch64-linux under qemu",
        lambda f, e: (
            [
                "test_arm.py::test_the_arm_binaries_pass_the_conformance_checks_under_qemu",
                "test_arm.py::test_the_arm_closed_loop_is_the_linux_one_bit_for_bit",
            ]
            if e == 3
            else None
        ),
    ),
]

#: The SSP packages and, per engine, the tests that run them.
SSP = [
    (
        "dist/mobman_closed_loop.ssp (FMI 2.0)",
        {
            "fmpy's SSD reader": ["test_ssp.py::test_each_system_binds_exactly_its_case[paper]"],
            "ecos": ["test_ssp.py::test_ecos_is_the_bench_with_one_step_of_delay[paper]"],
            "libcosim": ["test_ssp.py::test_libcosim_and_ecos_agree[paper]"],
        },
    ),
    (
        "dist/fmi3/mobman_closed_loop.ssp (FMI 3.0)",
        {"ecos": ["test_fmi3.py::test_ecos_runs_the_fmi3_ssp_as_the_fmi2_one"]},
    ),
    (
        "dist/mobman_car_closed_loop.ssp (FMI 2.0)",
        {
            "fmpy's SSD reader": [
                "test_ssp.py::test_car_package_binds_the_car_plan_start_and_estimates[paper]"
            ],
            "ecos": [
                "test_ssp.py::test_ecos_runs_the_car_package_as_the_bench_with_one_step_of_delay[paper]"
            ],
            "libcosim": ["test_ssp.py::test_libcosim_runs_the_car_package_as_ecos"],
        },
    ),
]


def every_test():
    """Every test a cell names, once."""
    names = []
    for edition in (2, 3):
        for fmu_id in FMU_IDS:
            for _, tests in COLUMNS:
                names += tests(fmu_id, edition) or []
    for _, engines in SSP:
        for tests in engines.values():
            names += tests
    return sorted(set(names))


def results(report):
    """``{test id: "passed" | "failed" | "skipped"}`` from a pytest JUnit report."""
    out = {}
    for case in ET.parse(report).getroot().iter("testcase"):
        module = case.get("classname", "").split(".")[-1]
        test_id = f"{module}.py::{case.get('name')}"
        kinds = {child.tag for child in case}
        out[test_id] = (
            "failed" if kinds & {"failure", "error"} else "skipped" if "skipped" in kinds else "passed"
        )
    return out


def _cell(tests, outcome):
    if tests is None:
        return "not supported"
    seen = [outcome.get(t, "not run") for t in tests]
    for word in ("failed", "not run", "skipped"):
        if word in seen:
            return word
    return "passed"


def _version_of(command):
    """The first version number `command` prints (some tools print it to stderr)."""
    try:
        proc = subprocess.run(command, check=False, capture_output=True, text=True, timeout=60)
    except OSError:
        return "not installed"
    text = (proc.stdout + proc.stderr).strip()
    found = re.search(r"\d+\.\d+(\.\d+)?", text)
    return found.group(0) if found else "unknown"


def versions():
    """``{importer: version}`` of what the cells ran with."""
    wine = shutil.which("wine64") or "/usr/lib/wine/wine64"
    return {
        "fmpy": version("fmpy"),
        "fmi-sim": _version_of([str(ROOT / "target" / "tools" / "bin" / "fmi-sim"), "--version"]),
        "fmutool (fmu-manipulation-toolbox)": version("fmu-manipulation-toolbox"),
        "ecos (ecospy)": version("ecospy"),
        "libcosim (libcosimpy)": version("libcosimpy"),
        "Wine": _version_of([wine, "--version"]),
        "qemu-aarch64": _version_of(["qemu-aarch64", "--version"]),
    }


def render(outcome, found_versions):
    """The page's Markdown from the tests' outcomes and the importers' versions."""
    lines = [
        "# Compatibility",
        "",
        "Written by `make compat` from real runs of the test suite (`tests/compat.py` maps each",
        "cell to the tests that decide it); never edited by hand. *passed*: every test of the cell",
        "passed; *not supported*: the FMU or the edition has no such interface or platform (only",
        "the plants offer Model Exchange; FMI 2.0 names no ARM platform). fmpy, fmi-sim, fmutool,",
        "ecos and libcosim run the x86-64 Linux binaries; the win64 binaries run in a Windows",
        "process under Wine, the aarch64-linux ones in an ARM process under qemu (the testkit's",
        "conformance checks, the smoke test each .fmu carries and the closed loop, bit for bit the",
        "x86-64 run). *FMI-LS-REF*: the manifest follows the layered standard, the parameter sets",
        "are the FMU's, and `mobman verify` (fmpy) passes every experiment the FMU carries.",
        "",
        "Importers and versions:",
        "",
        *[f"- {name}: {v}" for name, v in found_versions.items()],
        "",
    ]
    heads = [head for head, _ in COLUMNS]
    for edition in (2, 3):
        lines += [f"## FMI {edition}.0 editions", ""]
        lines.append("| FMU | " + " | ".join(heads) + " |")
        lines.append("|---" * (len(heads) + 1) + "|")
        for fmu_id in FMU_IDS:
            cells = [_cell(tests(fmu_id, edition), outcome) for _, tests in COLUMNS]
            lines.append(f"| `{fmu_id}` | " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["## SSP engines", "", "| package | engine | result |", "|---|---|---|"]
    for package, engines in SSP:
        for engine, tests in engines.items():
            lines.append(
                f"| `{package.split(' ')[0]}` {package.split(' ', 1)[1]} | {engine} | {_cell(tests, outcome)} |"
            )
    lines.append("")
    lines += [
        "## Reported by hand",
        "",
        REPORTED_NOTE,
        "",
        "| package | engine | result |",
        "|---|---|---|",
    ]
    lines += [f"| `{package}` | {engine} | {result} |" for package, engine, result in REPORTED]
    lines.append("")
    return "\n".join(lines)


#: What the suite cannot run (the tool cannot be installed from a package registry), as reported.
REPORTED_NOTE = (
    "Tools CI cannot install, as tried by hand on 2026-12-23 (OMSimulator built from its public\n"
    "sources; its PyPI package downloads its binaries at install time). Not decided by any test."
)
REPORTED = [
    (
        "dist/mobman_closed_loop.ssp",
        "OMSimulator v3.0.0.post114",
        "runs; matches the paper's loop to 3e-14 m",
    ),
    (
        "dist/fmi3/mobman_closed_loop.ssp",
        "OMSimulator v3.0.0.post114",
        "stops in OMSimulator's initialization: it reads FMI 3.0 `dependencies` as FMI 2.0 "
        "one-based indices, sees an algebraic loop between plant and controller, and looks for "
        "the FMI 2.0 attribute `providesDirectionalDerivative` to solve it",
    ),
]


def main(argv):
    if len(argv) == 1:
        report = ROOT / "out" / "compat" / "junit.xml"
        report.parent.mkdir(parents=True, exist_ok=True)
        # A failing test is a "failed" cell on the page, not the end of the command.
        subprocess.run(
            [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", f"--junitxml={report}", *FILES],
            check=False,
            cwd=Path(__file__).parent,
        )
        argv = [str(report), argv[0]]
    report, out = argv
    Path(out).write_text(render(results(report), versions()))
    print(out)


if __name__ == "__main__":
    main(sys.argv[1:])
