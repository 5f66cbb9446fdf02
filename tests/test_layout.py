"""Issue 32: the code is laid out like its architecture. The test-bench's layers hold (and a
planted upward import or circle breaks them), no test-bench module is over 500 lines, the paths
scripts import keep working, and no two files of a Rust crate import each other in a circle."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

TESTBENCH = ROOT / "testbench"
LINT_IMPORTS = Path(sys.executable).parent / "lint-imports"


def lint_imports(package_root):
    """import-linter's contracts (testbench/pyproject.toml) over the package below ``package_root``."""
    return subprocess.run(
        [str(LINT_IMPORTS), "--no-cache", "--config", str(TESTBENCH / "pyproject.toml")],
        cwd=package_root,
        env={"PYTHONPATH": str(package_root), "PATH": str(Path(sys.executable).parent)},
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )


def test_the_layers_hold():
    r = lint_imports(TESTBENCH)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "3 kept, 0 broken" in r.stdout, r.stdout


@pytest.mark.parametrize(
    ("module", "planted", "broken"),
    [
        # fmi knows nothing of the analyses above it.
        ("fmi/description.py", "from mobman.analysis import design", "mobman.fmi is not allowed to import"),
        # present draws what it is given: it loads no FMU.
        (
            "present/figures/common.py",
            "from mobman.fmi import instance",
            "mobman.present is not allowed to import",
        ),
        # A layer never imports the paths kept for scripts.
        ("scenario/runs.py", "import mobman.fmu", "No layer imports the re-exports kept for scripts"),
        # A circle inside a package: the study's module and the command's.
        (
            "studies/sensitivity/study.py",
            "from mobman.studies.sensitivity import command",
            "No circle of imports",
        ),
    ],
    ids=["upward", "present-loads-fmus", "kept-path", "circle"],
)
def test_a_planted_import_breaks_the_contracts(tmp_path, module, planted, broken):
    shutil.copytree(TESTBENCH / "mobman", tmp_path / "mobman", ignore=shutil.ignore_patterns("__pycache__"))
    with (tmp_path / "mobman" / module).open("a") as f:
        f.write(f"\n{planted}  # planted by the test\n")
    r = lint_imports(tmp_path)
    assert r.returncode != 0, r.stdout
    broken_part = r.stdout.split("Broken contracts", 1)[-1]
    assert broken in broken_part, r.stdout


def test_no_testbench_module_is_over_500_lines():
    long = {
        str(p.relative_to(TESTBENCH)): n
        for p in (TESTBENCH / "mobman").rglob("*.py")
        if (n := len(p.read_text().splitlines())) > 500
    }
    assert not long, long


def test_the_paths_scripts_import_keep_working():
    # The README's and earlier releases' paths: thin re-exports of where the code lives now.
    from mobman import ClosedLoop, FmuInstance, parameter_error_set
    from mobman.analysis.linearize import Linearizer
    from mobman.engines import run_ecos
    from mobman.fmu import result
    from mobman.linearize import Linearizer as KeptLinearizer
    from mobman.linearize import frozen_time, transition
    from mobman.master import ClosedLoop as KeptClosedLoop
    from mobman.robustness import study as robustness_study
    from mobman.scenario import nominal_parameters
    from mobman.scenario.engines import run_ecos as moved_run_ecos
    from mobman.scenario.master import ClosedLoop as MovedClosedLoop
    from mobman.sensitivity import nominal_parameters as kept_nominal
    from mobman.studies import run_tasks, summarize
    from mobman.studies.robustness.study import study as moved_study

    assert KeptLinearizer is Linearizer and KeptClosedLoop is MovedClosedLoop is ClosedLoop
    assert kept_nominal is nominal_parameters and robustness_study is moved_study
    assert run_ecos is moved_run_ecos
    assert all(callable(f) for f in (FmuInstance, parameter_error_set, result, frozen_time, transition))
    assert all(callable(f) for f in (run_tasks, summarize))
    import mobman.robustness
    import mobman.sensitivity

    for kept in (mobman.sensitivity, mobman.robustness):
        assert kept.__all__ and all(hasattr(kept, name) for name in kept.__all__), kept.__name__


# ---- Rust: within a crate, `crate::` paths between files -----------------------------------


def _crate_edges(src):
    """``{file: {file it names through crate::...}}`` of one crate's ``src/`` (macro bodies'
    ``$crate::`` paths are the caller's, not the file's; the crate root's re-exports resolve to
    the file that defines the item)."""
    files = {p.stem: p for p in src.glob("*.rs") if p.stem not in ("lib", "main")}
    root = src / "lib.rs"
    reexported = {}
    if root.exists():
        text = re.sub(r"//.*", "", root.read_text())
        for m in re.finditer(r"pub use (?:self::|crate::)?([a-z_0-9]+)::(\{[^}]*\}|[A-Za-z_0-9]+)", text):
            for item in re.split(r"[,{}\s]+", m.group(2)):
                if item:
                    reexported[item.split(" as ")[-1]] = m.group(1)
    edges = {}
    for name, path in files.items():
        text = re.sub(r"//.*", "", path.read_text())
        named = set()
        for m in re.finditer(r"(?<!\$)\bcrate::(\{[^}]*\}|[A-Za-z_0-9]+)", text):
            for part in re.split(r"[,{}\s]+", m.group(1)):
                head = part.split("::")[0]
                named.add(reexported.get(head, head))
        edges[name] = {n for n in named if n in files and n != name}
    return edges


def _circles(edges):
    """The strongly connected components of more than one file (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in edges:
        if v not in index:
            visit(v)
    return out


def test_no_two_files_of_a_rust_crate_import_each_other_in_a_circle():
    crates = sorted((ROOT / "fmu").glob("*/src"))
    assert len(crates) >= 10
    circles = {src.parent.name: c for src in crates if (c := _circles(_crate_edges(src)))}
    assert not circles, circles


def test_the_rust_circle_check_sees_a_circle(tmp_path):
    # The check above fails for the right reason: the circle fmi2 had (state <-> xml), planted.
    src = tmp_path / "src"
    shutil.copytree(ROOT / "fmu" / "fmi2" / "src", src)
    with (src / "state.rs").open("a") as f:
        f.write("\nfn planted() -> usize { crate::xml::model_description::<()>().len() }\n")
    assert _circles(_crate_edges(src)) == [["state", "xml"]]
