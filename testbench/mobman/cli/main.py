"""``mobman``'s entry point: the arguments parsed and checked together (one line and exit
status 2 for what cannot be done, before any work), then the command."""

import sys
import zipfile
from pathlib import Path

from mobman.cli.options import _NO_SETTINGS, parser
from mobman.fmi.status import FmuError


def _outputs(args):
    """``(option, folder)`` of every folder the command writes into (``--out``, the folders of
    ``--json``, ``--output`` and a written ``--baseline``); ``--out`` gets its default."""
    if args.command not in ("ssp", "identify", "verify") and getattr(args, "out", "") is None:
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
    if args.command in ("identify", "verify"):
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
