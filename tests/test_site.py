"""Issue 33: the documentation site `make docs` builds (into site/) has a reference generated
from the code that lists every command and option (the parser), every public module, class and
function (the package), every FMU variable of both editions (the model descriptions), and the
Rust crates' pages; its pages link only to pages and headings that exist."""

import argparse
import html
import importlib
import inspect
import re
import sys

import pytest

from conftest import FMU_IDS, ROOT

pytestmark = pytest.mark.slow

SITE = ROOT / "site"
sys.path.insert(0, str(ROOT / "docs" / "_ext"))


@pytest.fixture(scope="module")
def built():
    if not (SITE / "index.html").exists():
        pytest.fail("site/ is not built: run `make docs` first")
    return SITE


def text(path):
    """A page's text, tags dropped and spaces collapsed."""
    return " ".join(html.unescape(re.sub(r"<[^>]+>", " ", path.read_text())).split())


def test_every_command_and_option_is_in_the_reference(built):
    from mobman import cli

    page = text(built / "reference" / "generated" / "cli.html")
    parser = cli.parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, command in sub.choices.items():
        assert f"mobman {name}" in page, name
        for action in command._actions:
            for flag in action.option_strings:
                assert flag in page, f"mobman {name} {flag}"


def test_every_public_module_class_and_function_is_in_the_reference(built):
    from reference import KEPT, public_modules

    missing = []
    for name in public_modules():
        page = (built / "reference" / "generated" / "api" / f"{name}.html").read_text()
        module = importlib.import_module(name)
        for attr, obj in vars(module).items():
            own = getattr(obj, "__module__", None) == name and not attr.startswith("_")
            if (
                own
                and (inspect.isfunction(obj) or inspect.isclass(obj))
                and f'id="{name}.{attr}"' not in page
            ):
                missing.append(f"{name}.{attr}")
    assert not missing, missing
    assert (
        "mobman.scenario.master.ClosedLoop"
        in (built / "reference" / "generated" / "api" / "mobman.scenario.master.html").read_text()
    )
    assert all(k in text(built / "reference" / "generated" / "api.html") for k in KEPT)


def test_every_fmu_variable_of_both_editions_is_in_the_reference(built):
    from fmpy import read_model_description

    page = text(built / "reference" / "generated" / "fmus.html")
    for fmu in FMU_IDS:
        for folder in (ROOT / "modelDescription", ROOT / "modelDescription" / "fmi3"):
            md = read_model_description(str(folder / f"{fmu}.xml"), validate=False)
            for v in md.modelVariables:
                assert v.name in page, f"{fmu}: {v.name}"
            edition = "3.0" if folder.name == "fmi3" else "2.0"
            assert f"{fmu} , FMI {edition}" in page or f"{fmu}, FMI {edition}" in page, (fmu, edition)


def test_the_rust_crates_pages_are_beside_the_site(built):
    for crate in ("mobman_model", "mobman_fmi", "mobman_fmi2", "mobman_fmi3", "mobman_fmu_common"):
        assert (built / "rust" / crate / "index.html").exists(), crate
    rust = (built / "reference" / "rust.html").read_text()
    for target in re.findall(r'href="(\.\./rust/[^"]+)"', rust):
        assert (built / "reference" / target).resolve().exists(), target


def test_every_link_of_the_site_resolves(built):
    bad = []
    for page in built.rglob("*.html"):
        if "rust" in page.relative_to(built).parts or "_static" in page.relative_to(built).parts:
            continue
        for target in re.findall(r'href="([^"#:]+\.html)(?:#([^"]*))?"', page.read_text()):
            path, anchor = target
            dest = (page.parent / path).resolve()
            if not dest.exists():
                bad.append(f"{page.relative_to(built)}: {path}")
            elif anchor and f'id="{anchor}"' not in dest.read_text():
                bad.append(f"{page.relative_to(built)}: {path}#{anchor}")
    assert not bad, bad[:20]


def test_every_command_with_json_names_the_function_whose_result_it_writes(built):
    from reference import JSON

    from mobman import cli

    parser = cli.parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    with_json = {n for n, c in sub.choices.items() if any("--json" in a.option_strings for a in c._actions)}
    assert with_json == set(JSON), with_json ^ set(JSON)
    page = (built / "reference" / "generated" / "files.html").read_text()
    for function in [*JSON.values(), "mobman.studies.global_sensitivity.study"]:
        assert f'#{function}"' in page, f"no link to {function}"  # a cross-reference that resolved


def test_the_keys_of_a_runs_json_are_documented(built, tmp_path):
    import json

    from conftest import mobman

    out = tmp_path / "run.json"
    for extra in ([], ["--platform", "car"]):
        r = mobman("run", *extra, "--stop", "0.1", "--out", tmp_path, "--json", out)
        assert r.returncode == 0, r.stderr
        page = text(built / "reference" / "generated" / "api" / "mobman.scenario.runs.html")
        missing = [key for key in json.loads(out.read_text()) if key not in page]
        assert not missing, missing
