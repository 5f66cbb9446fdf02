"""Issues 8 and 33: every example of the README and of the documentation's pages runs as
written. Each ``sh`` block's commands run in the order written, and each ``python`` block as a
script, in a fresh folder of its own that has only the checkout's ``.venv``, ``dist`` and
``examples`` (what the quick start makes and the repository ships); a line that is the installed
``mobman`` and plain words (no pipe, redirection, variable or pattern) runs as that command's
``main`` in this process, its words split as the shell splits them (a process per command
started Python and imported the test-bench and its libraries again: the console script itself
runs in test_wheel and test_cli); ``console``, ``text`` and
``yaml`` blocks are not run (what they show needs a server or a tool CI cannot install, and the
pages say so). ``make`` lines are not run here either: the README's are the quick start's own
(CI runs ``make test``; ``make demo`` is the ``mobman report`` below), the pages' are targets
``make test`` runs itself. Issue 20: nothing they write lands outside ``out/``."""

import os
import re
import shlex
import subprocess

import pytest

from conftest import ROOT, mobman

pytestmark = pytest.mark.slow

#: What a fresh folder holds before a block runs.
GIVEN = (".venv", "dist", "examples")

#: The pages whose examples run: the README and the documentation site's (not what a build
#: generates).
_DOCS = sorted(
    p for p in (ROOT / "docs").rglob("*.md") if "generated" not in p.relative_to(ROOT / "docs").parts
)
PAGES = [ROOT / "README.md", *_DOCS]

#: What makes a line more than a command and its words: the shell runs such lines.
SHELL_SYNTAX = re.compile(r"[|&;<>()$`*?\[\]{}~\\]")

#: The installed command, as the pages write it.
INSTALLED = ".venv/bin/mobman "


def in_process(line):
    """The ``mobman`` arguments of a line the test runs in this process, or None."""
    if line.startswith(INSTALLED) and not SHELL_SYNTAX.search(line):
        return shlex.split(line)[1:]
    return None


#: The make targets the pages may show, and why they are not run here.
MAKE_LINES = {"make demo", "make test", "make fmus", "make fmus-win", "make fmus-arm"}


def blocks(page, language="sh"):
    """The page's blocks of ``language``: for ``sh`` each a list of commands (continuation lines
    joined, comments dropped), for ``python`` each its text."""
    text = page.read_text()
    found = re.findall(rf"```{language}\n(.*?)```", text, re.S)
    if language != "sh":
        return found
    out = []
    for block in found:
        lines = []
        for raw in block.replace("\\\n", " ").splitlines():
            line = raw.split("  #")[0].split(" # ")[0].strip()
            if line and not line.startswith("#"):
                lines.append(line)
        out.append(lines)
    return out


def _name(page):
    return page.relative_to(ROOT).as_posix()


def examples():
    """``(page, block, kind, text)`` of every example to run, in the pages' order."""
    out = []
    for page in PAGES:
        for k, lines in enumerate(blocks(page)):
            out += [(_name(page), f"sh{k}", "sh", line) for line in lines if not line.startswith("make ")]
        out += [(_name(page), f"py{k}", "python", text) for k, text in enumerate(blocks(page, "python"))]
    return out


def test_the_pages_have_the_examples_they_promise():
    readme = ROOT / "README.md"
    assert len(readme.read_text().splitlines()) <= 150, "the README is to stay within 150 lines"
    made = {line for lines in blocks(readme) for line in lines if line.startswith("make ")}
    assert made == {"make demo", "make test"}, made
    every = [line for page in PAGES for lines in blocks(page) for line in lines]
    assert {line.split("  ")[0] for line in every if line.startswith("make ")} <= MAKE_LINES
    assert sum(line.startswith(".venv/bin/mobman") for line in every) >= 10
    assert sum(line.startswith(".venv/bin/fmpy") for line in every) >= 4
    assert sum(1 for page in PAGES for _ in blocks(page, "python")) >= 5
    # What the shell would read otherwise than as words goes to the shell.
    assert in_process(".venv/bin/mobman run --out 'out/a b'") == ["run", "--out", "out/a b"]
    assert (
        in_process(".venv/bin/mobman run > out/log") is None and in_process(".venv/bin/fmpy info x") is None
    )
    for needed in ("tutorial/index.md", "how-to/omsimulator.md", "how-to/ecos.md", "how-to/libcosim.md"):
        assert (ROOT / "docs" / needed).exists(), needed


_FOLDERS = {}


@pytest.fixture
def folder(request, tmp_path_factory):
    """The block's folder, made for its first command and kept for the rest."""
    page, block = request.node.callspec.params["example"][:2]
    key = (page, block)
    if key not in _FOLDERS:
        path = tmp_path_factory.mktemp(f"example_{len(_FOLDERS)}")
        for name in GIVEN:
            os.symlink(ROOT / name, path / name)
        _FOLDERS[key] = path
    return _FOLDERS[key]


@pytest.mark.parametrize("example", examples(), ids=lambda e: f"{e[0]} {e[1]}: {e[3].splitlines()[0][:50]}")
def test_every_example_runs_as_written(example, folder, monkeypatch):
    page, _, kind, text = example
    words = in_process(text) if kind == "sh" else None
    if words is not None:
        monkeypatch.delenv("MOBMAN_FMUS", raising=False)
        r = mobman(*words, cwd=folder)
    else:
        env = {k: v for k, v in os.environ.items() if k != "MOBMAN_FMUS"}
        if kind == "sh":
            args, given = ["bash", "-c", text], None
        else:
            args, given = [str(ROOT / ".venv" / "bin" / "python"), "-"], text
        r = subprocess.run(
            args, cwd=folder, env=env, input=given, capture_output=True, text=True, timeout=900, check=False
        )
    assert r.returncode == 0, f"{page}: {text}\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    stray = sorted(p.name for p in folder.iterdir() if p.name not in (*GIVEN, "out"))
    assert not stray, f"{page}: {text} wrote {stray} outside out/"


def test_the_readmes_figures_are_what_the_runs_print(tmp_path):
    # The quick start quotes the demo's table: each row is what `mobman run` prints for its case.
    text = (ROOT / "README.md").read_text()
    for case, extra in (("exact", []), ("param_error", ["--param-error"])):
        r = mobman("run", *extra, "--out", tmp_path / case)
        assert r.returncode == 0, r.stderr
        row = next(line for line in r.stdout.splitlines() if line.startswith(case + " "))
        quoted = re.sub(r"\s+\(\d+ steps.*$", "", row).rstrip()
        assert quoted in text, f"the README should quote: {quoted}"
