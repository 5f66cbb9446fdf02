"""The ``mobman`` command line's options: their types (each refusing a bad value in one line),
the options every command shares, and each command's own, as :func:`parser` puts them
together."""

import argparse
import math

from mobman.cli.commands import (
    _cmd_animate,
    _cmd_bench,
    _cmd_demo,
    _cmd_identify,
    _cmd_plan,
    _cmd_poles,
    _cmd_report,
    _cmd_robustness,
    _cmd_run,
    _cmd_sensitivity,
    _cmd_ssp,
    _cmd_verify,
)


def _positive(kind):
    """An argparse type: a finite number > 0 (``kind`` float or int), else a clear error."""

    def convert(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not (value > 0 and math.isfinite(value)):
            raise argparse.ArgumentTypeError(f"{text} must be > 0")
        return value

    return convert


def _names(text):
    """``--vary m_0,J_0``: the names, each once."""
    names = [n.strip() for n in text.split(",") if n.strip()]
    if not names or len(set(names)) != len(names):
        raise argparse.ArgumentTypeError(f"{text!r} is not a list of distinct names (e.g. m_0,J_0)")
    return names


def _noise(text):
    """``--noise q=1e-4,v=1e-3,tau=0.01``: ``{"q": 1e-4, ...}``."""
    out = {}
    for pair in filter(None, (p.strip() for p in text.split(","))):
        key, sep, value = pair.partition("=")
        if key not in ("q", "v", "tau") or not sep:
            raise argparse.ArgumentTypeError(f"{pair!r} is not q=, v= or tau=SIGMA (e.g. q=1e-4,v=1e-3)")
        try:
            sigma = float(value)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{value!r} (for {key}) is not a number") from None
        if not (sigma >= 0 and math.isfinite(sigma)):
            raise argparse.ArgumentTypeError(f"{key}={value}: a standard deviation is a finite number >= 0")
        out[key] = sigma
    if not out:
        raise argparse.ArgumentTypeError(f"{text!r} names no noise (e.g. q=1e-4,v=1e-3,tau=0.01)")
    return out


def _columns(text):
    """``--columns plant.x_F=x,...``: the mapping."""
    from mobman.analysis.identification.log import parse_columns

    try:
        return parse_columns(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _setting(text):
    """``--set fmu.name=value``: ``(fmu, name, value)``."""
    from mobman.scenario.master import ROLES

    target, sep, value = text.partition("=")
    role, dot, name = target.partition(".")
    if not (sep and dot and name):
        raise argparse.ArgumentTypeError(f"{text!r} is not fmu.name=value (e.g. controller.k_p=25)")
    if role not in ROLES:
        raise argparse.ArgumentTypeError(f"{role!r} is not one of the FMUs {', '.join(ROLES)}")
    try:
        number = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{value!r} (for {target}) is not a number") from None
    return role, name, number


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line: what is wrong, and where help is."""

    def error(self, message):
        self.exit(2, f"{self.prog}: {message} (see `{self.prog} --help`)\n")


def _option(*flags, **kw):
    return flags, kw


_FLAG = {"action": "store_true"}


#: The options every command takes, before or after its name, with their defaults.
_COMMON = (
    (_option("--fmus", help="directory of the .fmu files (default: $MOBMAN_FMUS, else dist/)"), None),
    (
        _option(
            "--fmi", type=int, choices=(2, 3), help="FMI edition: 2 (dist/) or 3 (dist/fmi3/) (default: 2)"
        ),
        2,
    ),
    (
        _option(
            "--platform", choices=("diff", "car"), help="the differential drive or the car-like platform"
        ),
        "diff",
    ),
    (_option("--step", type=_positive(float), help="communication step, s (default: 0.001)"), 1e-3),
    (
        _option(
            "--set",
            dest="settings",
            action="append",
            type=_setting,
            metavar="FMU.NAME=VALUE",
            help="e.g. plant.m_0=52",
        ),
        [],
    ),
    (_option("-v", "--verbose", **_FLAG, help="print every message the FMUs log"), False),
    (_option("-q", "--quiet", **_FLAG, help="print no FMU warnings"), False),
    (_option("--debug", **_FLAG, help="show the traceback of an error"), False),
)


def _common(defaults):
    """The common options; with ``defaults`` False (the subcommands' copy) an option not given
    leaves the main parser's value alone."""
    c = _Parser(add_help=False)
    for (flags, kw), default in _COMMON:
        c.add_argument(*flags, default=default if defaults else argparse.SUPPRESS, **kw)
    return c


_PARAM_ERROR = _option("--param-error", **_FLAG, help="the controller's estimates off by spec §2's 3-5 %%")


_ESTIMATES = _option(
    "--estimates", metavar="FILE", help="the controller's estimates from `mobman identify --json FILE`"
)


_STOP = _option("--stop", type=_positive(float), default=8.0, help="stop time, s (default: 8)")


_OUT = _option("--out", help="output directory (default: out/COMMAND; made if missing)")


_JSON = _option("--json", metavar="FILE", help="also write the figures as JSON to FILE")


_SCHEDULER = _option("--scheduler", metavar="ADDRESS", help="an existing dask cluster, e.g. tcp://host:8786")


_METHODS = ("regression", "oat", "monte-carlo", "sobol", "morris")


def _studies(check):
    """The options of a study's runs and of its baseline (``check``: what ``--check`` does)."""
    return [
        _option(
            "--jobs",
            type=_positive(int),
            default=1,
            help="local workers: threads with the compiled executor, else dask processes "
            "($MOBMAN_WORKERS=threads|processes); 1: this process alone (default)",
        ),
        _SCHEDULER,
        _option("--output", metavar="FILE.jsonl", help="every run appended as it ends; a rerun resumes"),
        _option("--check", **_FLAG, help=check),
        _option("--update-baseline", **_FLAG, help="store the result in --baseline FILE"),
        _option("--baseline", metavar="FILE", help="the baseline (default: the one the package ships)"),
        _JUNIT,
    ]


#: The commands that take no ``--set``, and why.
_NO_SETTINGS = {
    "sensitivity": "a study sets the controller's estimates of each run itself",
    "robustness": "a study sets the controller's estimates of each run itself",
    "ssp": "the package wires the FMUs with their own defaults",
    "identify": "the identification reads a logged motion, it runs no FMU",
    "verify": "an FMU's experiments name their own parameter sets",
}


_JUNIT = _option("--junit", metavar="FILE", help="with --check: the checks as JUnit XML for CI servers")


#: Each command: its function, its help and its options.
_COMMANDS = {
    "run": (
        _cmd_run,
        "the paper's scenario: results and figures",
        [_PARAM_ERROR, _ESTIMATES, _OUT, _STOP, _JSON],
    ),
    "poles": (
        _cmd_poles,
        "closed-loop error poles against python-control",
        [
            _PARAM_ERROR,
            _ESTIMATES,
            _OUT,
            _JSON,
            _option("--method", choices=("both", "measured", "jacobian"), default="both"),
        ],
    ),
    "sensitivity": (
        _cmd_sensitivity,
        "parameter-error studies and the baseline check",
        [
            _OUT,
            _JSON,
            _option("--method", choices=_METHODS, default="regression", help="the study (regression)"),
            _option("--samples", type=_positive(int), help="Monte Carlo samples or SALib's N (method's)"),
            _option("--seed", type=int, default=1, help="sampling seed (default: 1)"),
            _option("--second-order", **_FLAG, help="sobol: also every pair's index (N (2k + 2) runs)"),
            *_studies("compare with the baseline (regression, sobol, morris)"),
        ],
    ),
    "robustness": (
        _cmd_robustness,
        "worst case over the estimates' error box, the margin, the frozen-time poles",
        [
            _OUT,
            _JSON,
            _option("--box", type=_positive(float), help="half-width of the box, relative (default: 0.05)"),
            _option(
                "--vary", type=_names, metavar="NAMES", help="the estimates that vary, e.g. m_0,J_0 (all)"
            ),
            _option(
                "--samples",
                type=_positive(int),
                help="uniform points to compare (default: as many as vertices)",
            ),
            _option("--seed", type=int, help="their seed (default: 1)"),
            _option(
                "--max-error", type=_positive(float), help="bound of max |e| after 1.5 s, m (default: 0.01)"
            ),
            _option("--end-error", type=_positive(float), help="bound of |e(8 s)|, m (default: 1e-05)"),
            _option("--tolerance", type=_positive(float), help="the margin's precision (default: 0.001)"),
            _option("--no-margin", **_FLAG, help="the worst case only, no margin"),
            *_studies("check the specification and the baseline's bands"),
        ],
    ),
    "demo": (
        _cmd_demo,
        "the paper's scenario, exact and with parameter errors: table and figures",
        [_OUT, _STOP],
    ),
    "report": (
        _cmd_report,
        "one HTML page: every figure, the tables, the spec §5 and §8 checks",
        [
            _OUT,
            _STOP,
            _option("--jobs", type=_positive(int), default=2, help="sensitivity workers (default: 2)"),
            _option(
                "--robustness",
                action="append",
                metavar="FILE",
                help="a `mobman robustness` JSON to show (default: those in out/robustness/)",
            ),
        ],
    ),
    "animate": (
        _cmd_animate,
        "the simulated robot of the paper's scenario as a GIF",
        [
            _PARAM_ERROR,
            _ESTIMATES,
            _STOP,
            _OUT,
            _option("--fps", type=_positive(int), default=10, help="frames per second"),
        ],
    ),
    "plan": (
        _cmd_plan,
        "the planner alone (trajectory FMU), either platform: CSV and figures",
        [_STOP, _OUT, _JSON],
    ),
    "ssp": (
        _cmd_ssp,
        "the closed loop as an SSP 1.0 package",
        [_option("--out", help="the .ssp (default: dist/)"), _ESTIMATES],
    ),
    "identify": (
        _cmd_identify,
        "the plant's parameters from a logged motion: estimates, what is identified, errors",
        [
            _option("data", metavar="DATA.csv", help="the log: `mobman run`'s CSV, or any with --columns"),
            _option("--columns", type=_columns, metavar="MAP", help="e.g. plant.x_F=x,plant.y_F=y"),
            _option(
                "--hold",
                choices=("auto", "same", "previous"),
                default="auto",
                help="where the held torques were logged: same point, the one before, or auto (the fit)",
            ),
            _option("--window", type=_positive(float), default=0.05, help="fit window, s (default: 0.05)"),
            _option("--noise", type=_noise, metavar="q=S,v=S,tau=S", help="add Gaussian noise first"),
            _option("--seed", type=int, default=1, help="the noise's seed (default: 1)"),
            _JSON,
            _option("--ssv", metavar="FILE", help="also write the controller's estimates as SSP 1.0 SSV"),
        ],
    ),
    "verify": (
        _cmd_verify,
        "run the experiments an FMU carries (FMI-LS-REF) against its reference results",
        [
            _option("paths", nargs="+", metavar="FMU", help="the .fmu files (ours or anyone's)"),
            _option(
                "--tolerance",
                type=_positive(float),
                help="every comparison's relative tolerance (default: each experiment's own; 1e-06)",
            ),
            _option("--junit", metavar="FILE", help="the outcomes as JUnit XML for CI servers"),
        ],
    ),
    "bench": (
        _cmd_bench,
        "timing of the co-simulation (prints figures, asserts nothing)",
        [
            _option("--repeat", type=_positive(int), default=5, help="runs, the best counts (default: 5)"),
            _option("--studies", type=int, default=400, help="runs per throughput study (400; 0: none)"),
            _SCHEDULER,
        ],
    ),
}


def parser():
    """The argument parser of the ``mobman`` command (what ``--help`` prints and the reference
    page lists).

    Returns
    -------
    argparse.ArgumentParser
    """
    from importlib.metadata import PackageNotFoundError, version

    import mobman.cli  # the command's description is its package's docstring

    try:
        release = version("mobman-testbench")
    except PackageNotFoundError:
        release = "unknown"
    p = _Parser(
        prog="mobman",
        description=mobman.cli.__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        parents=[_common(True)],
    )
    p.add_argument("--version", action="version", version=f"mobman {release}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)
    common = _common(False)
    for name, (func, what, options) in _COMMANDS.items():
        c = sub.add_parser(name, parents=[common], help=what)
        for flags, kw in options:
            c.add_argument(*flags, **kw)
        c.set_defaults(func=func)
    return p
