"""Issue 20: the repository stands on its own. Every link of its Markdown pages (the README, the
specification in docs/, the crates' and the test-bench's pages) resolves inside the checkout, to
a file that exists and, for ``#anchor``, to a heading of that file; no page sends its reader to
a path outside the repository."""

import re
import unicodedata

import pytest

from conftest import ROOT

PAGES = sorted(
    p
    for p in ROOT.rglob("*.md")
    if not p.is_relative_to(ROOT / "docs" / "reference" / "generated")
    and not any(
        part.startswith(".") or part in ("target", "dist", "out", "site")
        for part in p.relative_to(ROOT).parts
    )
)
GENERATED = ROOT / "docs" / "reference" / "generated"


def generated_pages():
    """The reference pages a docs build generates (their names, from the generator)."""
    import sys

    sys.path.insert(0, str(ROOT / "docs" / "_ext"))
    from reference import PAGES

    return PAGES


LINK = re.compile(r"(?<!!)\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)\)")


def slug(heading):
    """GitHub's anchor of a heading: the rendered text, lower case, punctuation dropped, spaces
    to hyphens."""
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link renders as its text
    text = text.replace("`", "").strip().lower()
    kept = "".join(c for c in text if c in " -_" or unicodedata.category(c)[0] in "LMN")
    return kept.replace(" ", "-")


def anchors(page):
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
    return {slug(m) for m in re.findall(r"^#{1,6}\s+(.*?)\s*#*$", text, re.M)}


def links(page):
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
    return LINK.findall(text)


def test_the_pages_to_check_include_the_readme_and_the_specification():
    names = {p.relative_to(ROOT).as_posix() for p in PAGES}
    assert {"README.md", "docs/specification.md"} <= names
    assert links(ROOT / "README.md"), "the README links to nothing: the check would check nothing"


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_every_link_resolves_inside_the_repository(page):
    bad = []
    for target in links(page):
        path, _, anchor = target.partition("#")
        if re.match(r"[a-z][a-z0-9+.-]*:", path):
            bad.append(f"{target}: leaves the repository")
            continue
        dest = (page.parent / path).resolve() if path else page
        if dest.parent == GENERATED and dest.name in generated_pages():
            continue  # written by every docs build (docs/_ext/reference.py), not in a checkout
        if not dest.is_relative_to(ROOT):
            bad.append(f"{target}: outside the repository")
        elif not dest.exists():
            bad.append(f"{target}: no such file")
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            bad.append(f"{target}: no heading #{anchor} in {dest.relative_to(ROOT)}")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_no_page_names_a_path_outside_the_checkout(page):
    # Paths in code spans count too: `../shared/...` is a link a reader follows by hand.
    outside = re.findall(r"\.\./[\w./-]+", page.read_text())
    outside = [p for p in outside if not (page.parent / p).resolve().is_relative_to(ROOT)]
    assert not outside, outside


def test_the_slug_follows_githubs_rule():
    # Checked by hand against GitHub's rendering of these headings.
    assert slug("1. System and parameters") == "1-system-and-parameters"
    assert slug("3.2 The plants as Model Exchange FMUs") == "32-the-plants-as-model-exchange-fmus"
    assert slug("`mobman_plant`: the reduced dynamics") == "mobman_plant-the-reduced-dynamics"
    assert (
        slug("The car-like platform ([spec §8](docs/specification.md#8))") == "the-car-like-platform-spec-8"
    )


def _public_functions():
    """``(module, qualified name, function)`` of every public function of the test-bench that
    takes arguments (methods of public classes included), as ``help()`` shows them."""
    import importlib
    import inspect

    package = ROOT / "testbench"
    for path in sorted((package / "mobman").rglob("*.py")):
        if path.stem.startswith("_"):
            continue
        module = importlib.import_module(".".join(path.relative_to(package).with_suffix("").parts))
        owned = [(n, f) for n, f in vars(module).items() if getattr(f, "__module__", None) == module.__name__]
        for name, obj in owned:
            if name.startswith("_"):
                continue
            members = [(name, obj)] if inspect.isfunction(obj) else []
            if inspect.isclass(obj):
                members = [
                    (f"{name}.{m}", f)
                    for m, f in vars(obj).items()
                    if not m.startswith("_") and inspect.isfunction(getattr(f, "__func__", f))
                ]
            for qualified, member in members:
                f = getattr(member, "__func__", member)
                args = [p for p in inspect.signature(f).parameters.values() if p.name not in ("self", "cls")]
                if args:
                    yield module.__name__, qualified, f, args


def test_every_public_function_of_the_testbench_documents_its_parameters():
    # numpydoc: a "Parameters" section naming each argument (issue 21).
    import inspect

    bad = []
    for module, name, f, args in _public_functions():
        doc = inspect.getdoc(f) or ""
        if "Parameters\n----------" not in doc:
            bad.append(f"{module}.{name}: no Parameters section")
            continue
        section = doc.split("Parameters\n----------", 1)[1]
        listed = set(re.findall(r"^([*\w][\w, *]*?)(?: :|$)", section, re.M))
        listed = {n.strip() for entry in listed for n in entry.split(",")}
        star = {inspect.Parameter.VAR_POSITIONAL: "*", inspect.Parameter.VAR_KEYWORD: "**"}
        missing = [star.get(p.kind, "") + p.name for p in args if star.get(p.kind, "") + p.name not in listed]
        if missing:
            bad.append(f"{module}.{name}: {missing} not in its Parameters section")
    assert not bad, "\n".join(bad)


def test_shared_parameter_descriptions_join_the_functions_own():
    from mobman.core.docstrings import parameters

    @parameters("b : int\n    Second.\n")
    def f(a, b):
        """Summary.

        Parameters
        ----------
        a : int
            First.

        Returns
        -------
        int
        """

    @parameters("x : float\n    Only.\n")
    def g(x):
        """Summary.

        Returns
        -------
        float
        """

    assert f.__doc__.split("Returns")[0].endswith("a : int\n    First.\nb : int\n    Second.\n\n")
    assert g.__doc__.startswith("Summary.\n\nParameters\n----------\nx : float\n    Only.\n\nReturns")


def test_shared_parameter_descriptions_take_the_signatures_place():
    from mobman.core.docstrings import parameters

    @parameters("p : dict\n    A plan.\n")
    def h(p, i, *rest):
        """Summary.

        Parameters
        ----------
        i : int
            The sample.
        *rest : float
            More.
        """

    assert h.__doc__.endswith("p : dict\n    A plan.\ni : int\n    The sample.\n*rest : float\n    More.")
