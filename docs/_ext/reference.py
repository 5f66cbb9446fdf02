"""The reference pages, generated from the code at every build so that they cannot drift: the
command line from its argument parser, the Python API from the package's modules, every FMU's
variables from the model descriptions the variable tables write (``modelDescription/``), and the
columns of the CSV files the commands write.

They are written into ``docs/reference/generated/`` (ignored by git) when the builder starts.
"""

import argparse
import importlib
import pkgutil
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1]
ROOT = DOCS.parent
OUT = DOCS / "reference" / "generated"

#: The paths earlier releases and the README name, kept as thin re-exports (documented where
#: the code lives).
KEPT = (
    "mobman.fmu",
    "mobman.master",
    "mobman.sensitivity",
    "mobman.robustness",
    "mobman.linearize",
    "mobman.engines",
)

# Packages present only in a wheel (the FMUs and the executor as package data).
DATA = ("mobman.fmus", "mobman.lib")

#: The pages written into ``docs/reference/generated/`` besides the API's module pages.
PAGES = ("cli.md", "api.md", "fmus.md", "files.md")

FMU_IDS = (
    "mobman_plant",
    "mobman_controller",
    "mobman_trajectory",
    "mobman_car_plant",
    "mobman_car_controller",
)


def _cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def _table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def _option_rows(actions):
    rows = []
    for a in actions:
        if isinstance(a, argparse._SubParsersAction) or a.help == argparse.SUPPRESS:
            continue
        flags = ", ".join(f"`{f}`" for f in a.option_strings) or f"`{a.dest}`"
        if a.choices:
            value = " or ".join(f"`{c}`" for c in a.choices)
        elif a.nargs == 0:
            value = ""
        else:
            value = f"`{a.metavar or a.dest.upper()}`"
        default = a.default
        shown = "" if default in (None, False, [], argparse.SUPPRESS) or a.nargs == 0 else f"`{default}`"
        rows.append((flags, value, shown, (a.help or "").replace("%%", "%")))
    return rows


def cli_page():
    """The ``mobman`` command: the options every command takes, then each command's."""
    from mobman import cli

    parser = cli.parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    header = ("option", "value", "default", "what")
    text = [
        "# The `mobman` command",
        "",
        "Generated from the command's argument parser (`mobman.cli.parser`) at every build.",
        "",
        "```text",
        parser.format_usage().strip(),
        "```",
        "",
        "## Options every command takes",
        "",
        "Before or after the command's name.",
        "",
        _table(header, _option_rows(parser._actions)),
    ]
    helps = {c.dest: c.help for c in sub._choices_actions}
    for name, command in sub.choices.items():
        own = [
            a
            for a in command._actions
            if a.dest not in {b.dest for b in parser._actions} and a.dest != "help"
        ]
        text += ["", f"## `mobman {name}`", "", f"{helps.get(name, '')}.", ""]
        text += [_table(header, _option_rows(own)) if own else "No options of its own."]
    return "\n".join(text) + "\n"


def public_modules():
    """The test-bench's public modules, in import order of their names (kept paths and the
    wheel's data packages left out)."""
    import mobman

    names = ["mobman"]
    for info in pkgutil.walk_packages(mobman.__path__, "mobman."):
        parts = info.name.split(".")
        if any(p.startswith("_") for p in parts) or info.name in KEPT or info.name.startswith(DATA):
            continue
        names.append(info.name)
    return sorted(names)


def api_pages():
    """``{file name: text}``: an index and one page per module."""
    pages = {}
    modules = public_modules()
    for name in modules:
        module = importlib.import_module(name)
        title = f"`{name}`"
        body = [f"{title}", "=" * len(title), "", f".. automodule:: {name}"]
        if hasattr(module, "__path__"):  # a package: its docstring, and what it re-exports
            body += ["   :no-members:", ""]
            exported = [n for n in getattr(module, "__all__", []) if not n.startswith("_")]
            if exported:
                body += ["Names it re-exports:", ""]
                for n in exported:
                    obj = getattr(module, n)
                    home = getattr(obj, "__module__", name)
                    body.append(f"- ``{n}``: from :mod:`{home}`" if home != name else f"- ``{n}``")
        pages[f"{name}.rst"] = "\n".join(body) + "\n"
    kept = "\n".join(f"- `{k}`: {' '.join((importlib.import_module(k).__doc__ or '').split())}" for k in KEPT)
    index = [
        "# The Python API",
        "",
        "Generated from the package's modules and their numpydoc docstrings at every build.",
        "",
        "Kept for scripts of earlier releases (thin re-exports, documented where the code lives):",
        "",
        kept,
        "",
        "```{toctree}",
        ":maxdepth: 1",
        "",
        *[f"api/{n}" for n in modules],
        "```",
    ]
    return "\n".join(index) + "\n", pages


def _unit(md, v):
    if v.unit:
        return v.unit
    declared = getattr(v, "declaredType", None)
    return getattr(declared, "unit", "") or ""


def fmus_page():
    """Every FMU's variables in both editions, from ``modelDescription/``."""
    from fmpy import read_model_description

    text = [
        "# The FMUs' variables",
        "",
        "Generated at every build from the model descriptions the variable tables write",
        "(`modelDescription/*.xml`, `modelDescription/fmi3/*.xml`: what `make fmus` packs).",
        "The FMI 3.0 edition has the same variables, except the independent variable `time` it",
        "declares; its types are `Float64` and `Int32` where the 2.0 edition's are `Real` and",
        "`Integer`.",
    ]
    header = ("name", "causality", "variability", "type", "unit", "start", "min", "max", "description")
    for fmu in FMU_IDS:
        for edition, folder in ((2, ROOT / "modelDescription"), (3, ROOT / "modelDescription" / "fmi3")):
            md = read_model_description(str(folder / f"{fmu}.xml"), validate=False)
            rows = [
                (
                    f"`{v.name}`",
                    v.causality,
                    v.variability,
                    v.type,
                    _unit(md, v),
                    "" if v.start is None else v.start,
                    "" if getattr(v, "min", None) is None else v.min,
                    "" if getattr(v, "max", None) is None else v.max,
                    v.description or "",
                )
                for v in md.modelVariables
            ]
            kinds = " and ".join(
                k for k, t in (("Co-Simulation", md.coSimulation), ("Model Exchange", md.modelExchange)) if t
            )
            text += [
                "",
                f"## `{fmu}`, FMI {edition}.0",
                "",
                f"{md.description or ''} {kinds}; {len(rows)} variables.",
                "",
                _table(header, rows),
            ]
    return "\n".join(text) + "\n"


def files_page():
    """The columns of the CSV files a run writes, per platform."""
    from fmpy import read_model_description

    from mobman.scenario.master import ClosedLoop

    class _Described:  # what ClosedLoop.layout reads of an instance, from its model description
        def __init__(self, path):
            self.md = read_model_description(str(path), validate=False)

        def names(self, causality):
            return [v.name for v in self.md.modelVariables if v.causality == causality]

    roles = {
        "diff": ("mobman_plant", "mobman_controller"),
        "car": ("mobman_car_plant", "mobman_car_controller"),
    }
    text = [
        "# The files the commands write",
        "",
        "Generated at every build. A run's CSV (`mobman run`: `out/run/exact.csv` or",
        "`param_error.csv`, the car's `car_*.csv`) has one row per communication point and one column",
        "per signal, every value in full precision (the shortest digits that read back as the same",
        "double). Its columns, in order: the time, then each FMU's outputs, named `role.variable`,",
        "each group starting with the signals another FMU reads, in that FMU's input order:",
    ]
    for platform, (plant, controller) in roles.items():
        folder = ROOT / "modelDescription"
        fmus = {
            "plant": _Described(folder / f"{plant}.xml"),
            "trajectory": _Described(folder / "mobman_trajectory.xml"),
            "controller": _Described(folder / f"{controller}.xml"),
        }
        columns, _ = ClosedLoop.layout(fmus)
        names = ["time" if r == "" else f"{r}.{n}" for r, n in columns]
        text += ["", f"## The {'differential drive' if platform == 'diff' else 'car-like platform'}", ""]
        text += [f"{len(names)} columns: " + ", ".join(f"`{n}`" for n in names) + "."]
    return "\n".join(text) + "\n"


#: The function whose result each command's ``--json`` writes (its Returns section says the keys).
JSON = {
    "run": "mobman.scenario.runs.scenario",
    "poles": "mobman.analysis.poles.command",
    "sensitivity": "mobman.studies.sensitivity.study.study",
    "robustness": "mobman.studies.robustness.study.study",
    "plan": "mobman.scenario.planning.command",
    "identify": "mobman.analysis.identification.result.Identification.to_json",
}


def json_section():
    """What each command's ``--json`` holds: the function that makes it."""
    rows = [(f"`mobman {c} --json FILE`", f"{{py:func}}`{f}`") for c, f in JSON.items()]
    intro = [
        "",
        "## The JSON files",
        "",
        "`--json FILE` writes the figures a command printed; each is the result of a function of the",
        "API, whose documentation lists its keys (`mobman sensitivity --method sobol` and `morris`:",
        "{py:func}`mobman.studies.global_sensitivity.study`).",
        "",
    ]
    return "\n".join(intro) + _table(("command", "what it holds"), rows) + "\n"


def write_reference(_app=None):
    """Writes every generated page into ``docs/reference/generated/``."""
    (OUT / "api").mkdir(parents=True, exist_ok=True)
    index, pages = api_pages()
    written = dict(zip(PAGES, (cli_page(), index, fmus_page(), files_page() + json_section()), strict=True))
    written |= {f"api/{name}": text for name, text in pages.items()}
    for name, text in written.items():
        path = OUT / name
        if not path.exists() or path.read_text() != text:  # unchanged pages keep their time
            path.write_text(text)
    for stale in (OUT / "api").glob("*.rst"):
        if f"api/{stale.name}" not in written:
            stale.unlink()


def setup(app):
    app.connect("builder-inited", write_reference)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
