"""The command line of the mobman test-bench: the FMUs' closed loop, its figures and studies.

Every command reads the .fmu files of dist/ (or --fmus DIR), runs the paper's scenario or a
study of it through fmpy, and writes what it made under out/<command>/ (or --out DIR).
`mobman <command> --help` lists a command's options; a bad argument gets one line and exit
status 2.

"""

import argparse
import json
import math
import sys
import zipfile
from pathlib import Path

from mobman.fmi.status import FmuError


def _setup(args):
    from mobman.scenario.runs import Setup

    estimates = ()
    if getattr(args, "estimates", None):
        from mobman.analysis.identification.result import read_estimates

        estimates = tuple(read_estimates(args.estimates, args.platform).items())
    settings = tuple(args.settings)
    return Setup(args.fmus, args.platform, args.step, settings, args.quiet, args.verbose, estimates)


def _wrote(*paths):
    for path in paths:
        print(f"wrote {path}")


def _cmd_run(args):
    from mobman.scenario.runs import scenario

    return _show(scenario(_setup(args), args.param_error, args.stop, args.out), args)


def _cmd_demo(args):
    """The paper's scenario with exact parameters and with the 3-5 % errors: one table."""
    from mobman.scenario.runs import demo

    return _show(demo(_setup(args), args.stop, args.out), args)


def _cmd_poles(args):
    from mobman.analysis import poles

    return _show(poles.command(_setup(args), args.method, args.param_error, args.out), args)


def _cmd_sensitivity(args):
    from mobman.studies import sensitivity

    run = {"jobs": args.jobs, "step": args.step, "fmus": args.fmus, "scheduler": args.scheduler}
    run |= {"output": args.output, "platform": args.platform, "progress": sys.stderr}
    given = {"samples": args.samples, "seed": args.seed, "check": args.check, "baseline": args.baseline}
    given["second_order"] = args.second_order
    done = sensitivity.command(args.method, args.out, update_baseline=args.update_baseline, **given, **run)
    return _show(done, args)


def _cmd_robustness(args):
    from mobman.studies import robustness

    given = {"box": args.box, "samples": args.samples, "seed": args.seed, "max_error": args.max_error}
    given |= {"end_error": args.end_error, "tolerance": args.tolerance, "varying": args.vary}
    given["with_margin"] = False if args.no_margin else None
    run = {"jobs": args.jobs, "scheduler": args.scheduler, "output": args.output, "fmus": args.fmus}
    done = robustness.command(
        args.platform, args.out, given, args.check, args.update_baseline, args.baseline, args.step, **run
    )
    return _show(done, args)


def _show(done, args):
    """Prints a command's :class:`mobman.core.outcome.Outcome` and writes its files; its exit
    status."""
    if done.text:
        print(done.text)
    _wrote(*done.files)
    for path in (done.json, getattr(args, "json", None)) if done.figures else ():
        if path:
            Path(path).write_text(json.dumps(done.figures, indent=2) + "\n")
            _wrote(path)
    if done.updated:
        print(f"updated {done.updated}")
    if done.check is not None:
        print("\n".join(done.check))
        if args.junit:
            from mobman.present import junit

            junit.write(args.junit, done.suite, done.cases)
            _wrote(args.junit)
    return 1 if done.failed else 0


def _cmd_bench(args):
    """The paper scenario end to end, and its two shares, each measured on its own; the
    stepping loop by the Python master and by the compiled executor of the same schedule."""
    from mobman.studies.bench import bench, format_bench
    from mobman.studies.scaling import format_throughput, throughput

    setup = _setup(args)
    print(format_bench(bench(setup, args.repeat, args.fmi), args.fmi))
    if args.studies > 0:
        print(format_throughput(throughput(setup, args.studies, scheduler=args.scheduler)), flush=True)
    return 0


def _cmd_report(args):
    """The demo, the animation, the poles and the sensitivity study on one HTML page with the
    spec §5 and §8 checks marked passed or failed."""
    from mobman import report

    return _show(report.command(_setup(args), args.out, args.stop, args.jobs, args.robustness), args)


def _cmd_animate(args):
    """The paper's scenario (exact, or with --param-error) as a GIF of the simulated robot."""
    from mobman.scenario.runs import animate

    return _show(animate(_setup(args), args.param_error, args.stop, args.out, args.fps), args)


def _cmd_plan(args):
    """The planner alone (the trajectory FMU) for either platform: CSV, paths and snapshots."""
    from mobman.scenario.planning import command

    return _show(command(_setup(args), args.stop, args.out), args)


def _cmd_ssp(args):
    from mobman.scenario import ssp

    estimates = dict(_setup(args).estimates) or None
    return _show(ssp.command(args.out, args.fmus, args.platform, estimates), args)


def _cmd_identify(args):
    """The plant's parameters from a logged motion (a CSV of `mobman run`'s columns)."""
    from mobman.analysis.identification import identify

    found = identify(
        args.data,
        args.platform,
        args.columns,
        args.hold,
        args.window,
        args.noise,
        args.seed,
        fmus=args.fmus,
    )
    print(found.report())
    if args.json:
        Path(args.json).write_text(json.dumps(found.to_json(), indent=2) + "\n")
        _wrote(args.json)
    if args.ssv:
        Path(args.ssv).write_text(found.ssv_text())
        _wrote(args.ssv)
    return 0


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
            "--jobs", type=_positive(int), default=1, help="local dask workers; 1: this process (default)"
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

    try:
        release = version("mobman-testbench")
    except PackageNotFoundError:
        release = "unknown"
    p = _Parser(
        prog="mobman",
        description=__doc__,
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


def _outputs(args):
    """``(option, folder)`` of every folder the command writes into (``--out``, the folders of
    ``--json``, ``--output`` and a written ``--baseline``); ``--out`` gets its default."""
    if args.command not in ("ssp", "identify") and getattr(args, "out", "") is None:
        args.out = str(Path("out") / args.command)
    out = getattr(args, "out", None)
    folders = [("--out", Path(out).parent if args.command == "ssp" else Path(out))] if out else []
    files = {"--json": getattr(args, "json", None), "--output": getattr(args, "output", None)}
    files["--junit"] = getattr(args, "junit", None)
    files["--ssv"] = getattr(args, "ssv", None)
    files["--baseline"] = args.baseline if getattr(args, "update_baseline", False) else None
    return folders + [(option, Path(f).parent) for option, f in files.items() if f]


#: The commands that write their runs' CSV files into ``--out``.
_WRITES_CSV = ("run", "demo", "report")


def _check(args):
    """Checks of the arguments that need several of them: one clear line, no traceback."""
    from mobman.core.files import writable_folders
    from mobman.core.memory import refuse_unless_room
    from mobman.fmi.binary import check_loadable
    from mobman.fmi.description import check_settings, edition_dir, find_fmus
    from mobman.scenario.master import signals

    args.fmus = str(edition_dir(args.fmus, args.fmi))
    writable_folders(_outputs(args))
    if args.settings and args.command in _NO_SETTINGS:
        raise ValueError(f"--set does not apply here: {_NO_SETTINGS[args.command]}")
    if getattr(args, "estimates", None) and getattr(args, "param_error", False):
        raise ValueError("--estimates and --param-error both set the controller's estimates: give one")
    if args.command == "identify":
        return
    loop = find_fmus(args.fmus, args.fmi, args.platform)
    check_loadable(loop)
    check_settings(args.settings, args.fmus, args.fmi, args.platform)
    if getattr(args, "junit", None) and not args.check:
        raise ValueError("--junit writes what --check finds: add --check")
    if getattr(args, "update_baseline", False) and not args.baseline and args.command == "robustness":
        raise ValueError("--update-baseline writes where you say: add --baseline FILE")
    stop = getattr(args, "stop", None)
    if stop is not None:
        steps = stop / args.step
        if abs(steps - round(steps)) > 1e-9 * max(1.0, steps):
            raise ValueError(f"--stop {stop:g} is not a whole number of --step {args.step:g} (k h, spec §2)")
        # A run with errors is drawn beside the exact one: two results are held at once.
        out = args.out if args.command in _WRITES_CSV else None
        refuse_unless_room(stop, args.step, signals(loop), runs=2, option="--stop", out=out)


def main(argv=None):
    """The ``mobman`` command: parses ``argv``, runs the command, prints.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status: 0, 1 for a failed check, 2 for bad input (one line on standard error).
    """
    args = parser().parse_args(argv)
    try:
        _check(args)
        return args.func(args)
    except (FmuError, FileNotFoundError, KeyError, ValueError, zipfile.BadZipFile, OSError) as exc:
        if args.debug:
            raise
        why = f"{exc.args[0] if isinstance(exc, KeyError) and exc.args else exc}"
        if isinstance(exc, zipfile.BadZipFile):
            why = f"an .fmu is not a readable zip archive ({exc}); rebuild it with `make fmus`"
        print(f"mobman {args.command}: {why}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
