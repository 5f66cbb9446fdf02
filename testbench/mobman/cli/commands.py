"""What each command of the ``mobman`` command line does: its arguments turned into a call of
the library, and the :class:`mobman.core.outcome.Outcome` printed and written."""

import json
import sys
from pathlib import Path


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


def _cmd_verify(args):
    """Every experiment of the FMUs' FMI-LS-REF manifests, one line each."""
    from mobman.evidence.verify import verify, write_junit

    done = verify(args.paths, args.tolerance, echo=print)
    if args.junit:
        write_junit(args.junit, done)
        _wrote(args.junit)
    for line in done.refused + done.empty:
        print(f"mobman verify: {line}", file=sys.stderr)
    passed = sum(o.passed for o in done.outcomes)
    print(f"{passed} of {len(done.outcomes)} passed, {len(done.warnings)} warnings")
    return done.code
