"""Issue 8: every command of the README's ``sh`` blocks runs exactly as written, in the order
written, each block in a fresh folder of its own that has only the checkout's ``.venv``,
``dist`` and ``examples`` (what the quick start makes and the repository ships), except the
quick start's own ``make demo`` and ``make test`` (CI runs the latter; the former is the same
``mobman report`` run below). Issue 20: nothing they write lands outside ``out/``."""

import os
import re
import subprocess

import pytest

from conftest import ROOT

pytestmark = pytest.mark.slow

#: What a fresh folder holds before a block runs.
GIVEN = (".venv", "dist", "examples")


def blocks():
    """The README's shell blocks, each a list of commands: continuation lines joined, comments
    dropped."""
    text = (ROOT / "README.md").read_text()
    out = []
    for block in re.findall(r"```sh\n(.*?)```", text, re.S):
        lines = []
        for raw in block.replace("\\\n", " ").splitlines():
            line = raw.split("  #")[0].split(" # ")[0].strip()
            if line and not line.startswith("#"):
                lines.append(line)
        out.append(lines)
    return out


def commands():
    """``(block, line)`` of every command but ``make``'s, in the README's order."""
    return [(k, line) for k, lines in enumerate(blocks()) for line in lines if not line.startswith("make ")]


def test_the_readme_has_the_commands_it_promises():
    lines = [line for b in blocks() for line in b]
    assert {line for line in lines if line.startswith("make ")} == {"make demo", "make test"}
    assert sum(line.startswith(".venv/bin/mobman") for line in lines) >= 10
    assert sum(line.startswith(".venv/bin/fmpy") for line in lines) >= 4


_FOLDERS = {}


@pytest.fixture
def folder(request, tmp_path_factory):
    """The block's folder, made for its first command and kept for the rest."""
    block = request.node.callspec.params["command"][0]
    if block not in _FOLDERS:
        path = tmp_path_factory.mktemp(f"readme_block_{block}")
        for name in GIVEN:
            os.symlink(ROOT / name, path / name)
        _FOLDERS[block] = path
    return _FOLDERS[block]


@pytest.mark.parametrize("command", commands(), ids=lambda c: f"{c[0]}: {c[1][:60]}")
def test_readme_command_runs_as_written(command, folder):
    line = command[1]
    env = {k: v for k, v in os.environ.items() if k != "MOBMAN_FMUS"}
    r = subprocess.run(
        ["bash", "-c", line], cwd=folder, env=env, capture_output=True, text=True, timeout=900, check=False
    )
    assert r.returncode == 0, f"{line}\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    stray = sorted(p.name for p in folder.iterdir() if p.name not in (*GIVEN, "out"))
    assert not stray, f"{line} wrote {stray} outside out/"
