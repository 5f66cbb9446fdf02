"""The command line of the mobman test-bench: the FMUs' closed loop, its figures and studies.

Every command reads the .fmu files of dist/ (or --fmus DIR), runs the paper's scenario or a
study of it through fmpy, and writes what it made under out/<command>/ (or --out DIR).
`mobman <command> --help` lists a command's options; a bad argument gets one line and exit
status 2.
"""

import argparse
import json
import os
import sys
import time
import zipfile
from pathlib import Path

import numpy as np

from mobman import figures
from mobman.fmu import FmuError, find_fmus, read_description
from mobman.master import ClosedLoop
from mobman.scenario import paper_relative_errors, parameter_error_set


def _geometry(paths):
    md = read_description(paths["trajectory"])
    return {
        v.name: float(v.start) for v in md.modelVariables if v.name in ("r", "b", "l_G", "l_1", "l_2", "l")
    }


def _parameters(args):
    """``{fmu: {name: value}}``: spec §2's estimates with ``--param-error``, then every ``--set``."""
    parameters = {}
    if getattr(args, "param_error", False):
        from mobman.sensitivity import nominal_parameters

        platform = args.platform
        parameters["controller"] = parameter_error_set(
            nominal_parameters(args.fmus, platform), paper_relative_errors(args.fmus, platform)
        )
    for role, name, value in getattr(args, "settings", []):
        parameters.setdefault(role, {})[name] = value
    return parameters


def _loop(args):
    return ClosedLoop(fmus=args.fmus, step=args.step, parameters=_parameters(args), platform=args.platform)


def summary(result):
    """The figures of one run: the largest error after 1.5 s (None for a shorter run), the
    error at the end, the largest torques, the largest constraint residual."""
    e = np.abs(result.errors())
    tau = np.abs(result.torques())
    after = result.time >= 1.5
    doc = {
        "stop_time": float(result.time[-1]),
        "max_error_after_1_5_s": float(e[after].max()) if after.any() else None,
        "error_at_end": float(e[-1].max()),
        "max_wheel_torque": float(tau[:, :2].max()),
        "max_joint_torque": float(tau[:, 2:].max()),
        "max_constraint_residual": float(np.abs(result["plant.constraint_residual"]).max()),
        "warnings": len(result.warnings()),
    }
    if result.platform == "car":
        # spec §8: the errors above are E's and P's; F's is reported (internal dynamics).
        e_f = np.abs(result.base_errors())
        later = result.time >= 2.0
        doc["platform"] = "car"
        doc["max_base_error_after_2_s"] = float(e_f[later].max()) if later.any() else None
        doc["base_error_at_end"] = float(e_f[-1].max())
    return doc


def summary_line(name, result):
    """One row of the summary table."""
    f = summary(result)
    settled = f["max_error_after_1_5_s"]
    settled = f"{settled * 1e3:>12.4f} mm" if settled is not None else f"{'n/a (< 1.5 s)':>15}"
    line = (
        f"{name:<12}{settled}{f['error_at_end']:>12.2e} m{f['max_wheel_torque']:>10.3f}"
        f"{f['max_joint_torque']:>10.3f}{f['max_constraint_residual']:>12.1e}"
    )
    if f.get("platform") == "car":
        line += f"{f['base_error_at_end']:>12.2e} m"
    return line


SUMMARY_HEADER = (
    f"{'case':<12}{'max|e| t>=1.5s':>15}{'|e(end)|':>14}{'|tau_lr|':>10}{'|tau_12|':>10}{'|A q_dot|':>12}"
)
#: The car's table (spec §8): e is E's and P's, the platform torques are tau_w and tau_g, and
#: F's error at the end is reported.
CAR_SUMMARY_HEADER = (
    f"{'case':<12}{'max|e_EP| 1.5s':>15}{'|e_EP(end)|':>14}{'|tau_wg|':>10}{'|tau_12|':>10}{'|A q_dot|':>12}"
    f"{'|e_F(end)|':>14}"
)


def summary_header(platform):
    return CAR_SUMMARY_HEADER if platform == "car" else SUMMARY_HEADER


def report_messages(result, verbose=False, stream=None):
    """Prints the FMUs' warnings of a run (spec §4), or every message with ``verbose``."""
    stream = sys.stderr if stream is None else stream
    for t, fmu, m in result.messages:
        if verbose or m.status >= 1:
            print(f"{fmu} at t = {t:g} s: {m.level}: {m.text}", file=stream)


def run_scenario(args, param_error):
    """One run of the scenario on ``args.platform``; writes the CSV and its figures (the car's
    files named ``car_*``). Returns ``(row, files, result)``."""
    car = args.platform == "car"
    paths = find_fmus(args.fmus, platform=args.platform)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    args.param_error = param_error
    loop = _loop(args)
    start = time.perf_counter()
    result = loop.run(args.stop)
    wall = time.perf_counter() - start
    if not getattr(args, "quiet", False):
        report_messages(result, getattr(args, "verbose", False))
    name = "param_error" if param_error else "exact"
    csv_path = out / f"{'car_' if car else ''}{name}.csv"
    result.to_csv(csv_path)
    exact = None
    if param_error:
        # The exact run beside it, so the figures show what the errors change.
        args.param_error = False
        exact = _loop(args).run(args.stop)
        args.param_error = True
    draw = _car_figures if car else _paper_figures
    made = [csv_path, *draw(result, exact, paths, loop, out)]
    line = (
        summary_line(name, result) + f"   ({result.timing['steps']} steps of {loop.step:g} s, {wall:.2f} s)"
    )
    return line, made, result


def _paper_figures(result, exact, paths, loop, out):
    """Figs. 4-8 of the exact run, or Figs. 9-11 with the 3-5 % errors (``exact`` beside)."""
    if exact is not None:
        return [
            figures.fig9_errors(result, out / "fig9_errors_param_error.png", exact=exact),
            figures.fig_torques(
                result,
                False,
                "Fig. 10: wheel torques with 3-5 % parameter errors (dashed: exact)",
                out / "fig10_wheel_torques_param_error.png",
                exact=exact,
            ),
            figures.fig_torques(
                result,
                True,
                "Fig. 11: manipulator torques with 3-5 % parameter errors (dashed: exact)",
                out / "fig11_joint_torques_param_error.png",
                exact=exact,
            ),
        ]
    geometry = _geometry(paths)
    p1, p2 = figures.plan(1, paths), figures.plan(2, paths)
    return [
        figures.fig4_paths(p1, out / "fig4_paths.png"),
        figures.fig_snapshots(
            p1, 1, geometry, out / "fig5_snapshots_differential_drive.png", simulated=result
        ),
        figures.fig_snapshots(p2, 2, geometry, out / "fig6_snapshots_car_like.png"),
        figures.fig_torques(result, False, "Fig. 7: driving wheel torques", out / "fig7_wheel_torques.png"),
        figures.fig_torques(result, True, "Fig. 8: manipulator torques", out / "fig8_joint_torques.png"),
    ]


def _car_figures(result, exact, paths, loop, out):
    """The car-like loop's figures (spec §8): paths of E, P, F, snapshots with the fork, the
    errors, the steering through the cusp and the torques; with the 3-5 % errors the errors and
    torques with ``exact`` beside."""
    from mobman.poles import look_ahead

    case = "_param_error" if exact is not None else ""
    made = [figures.fig_car_errors(result, out / f"car_errors{case}.png", exact=exact)]
    if exact is None:
        d_look = look_ahead(paths, loop.parameters["controller"])
        plan = figures.plan(2, paths)
        made += [
            figures.fig_car_paths(result, d_look, out / "car_paths.png"),
            figures.fig_snapshots(plan, 2, _geometry(paths), out / "car_snapshots.png", simulated=result),
            figures.fig_car_steering(result, out / "car_steering.png"),
        ]
    with_errors = " with 3-5 % parameter errors (dashed: exact)" if exact is not None else ""
    for joints, what in ((False, "drive and steering"), (True, "manipulator")):
        made.append(
            figures.fig_torques(
                result,
                joints,
                f"car-like: {what} torques{with_errors}",
                out / f"car_{'joint' if joints else 'platform'}_torques{case}.png",
                exact=exact,
            )
        )
    return made


def cmd_run(args):
    line, made, result = run_scenario(args, args.param_error)
    print(summary_header(args.platform))
    print(line)
    for m in made:
        print(f"wrote {m}")
    if args.json:
        case = "param_error" if args.param_error else "exact"
        doc = {
            "case": case,
            "platform": args.platform,
            "step": args.step,
            "parameters": _parameters(args),
            **summary(result),
        }
        Path(args.json).write_text(json.dumps(doc, indent=2) + "\n")
        print(f"wrote {args.json}")
    return 0


def cmd_demo(args):
    """The paper's scenario with exact parameters and with spec §2's errors: one table."""
    rows, made = [], []
    for param_error in (False, True):
        line, files, _ = run_scenario(args, param_error)
        rows.append(line)
        made += files
    print(summary_header(args.platform))
    print("\n".join(rows))
    print("figures and results:")
    for m in made:
        print(f"  {m}")
    return 0


def _complex(values):
    """Poles as ``[re, im]`` pairs, for JSON."""
    return [[float(np.real(p)), float(np.imag(p))] for p in np.ravel(values)]


def jacobian_report(args):
    """The exact linearization (spec §3.3), at rest and along the motion: ``(text, data)``."""
    from mobman.linearize import Linearizer, designed_rest_polynomial, rest_poles
    from mobman.poles import default_gains

    params = _parameters(args).get("controller", {})
    from mobman.linearize import transition
    from mobman.poles import sampled_design

    car = args.platform == "car"
    lin = Linearizer(args.fmus, controller_parameters=params, platform=args.platform)
    motion = ClosedLoop(fmus=args.fmus, parameters={"controller": params}, platform=args.platform).run(5.6)
    along = []
    try:
        poles, poly = rest_poles(lin)
        for t0 in (1.0, 2.5, 4.0, 5.5):
            k = round(t0 / (motion.time[1] - motion.time[0]))
            x0 = np.array([motion[f"plant.{n}"][k] for n in lin.states])
            cont = transition(lin, x0, t0, delta=0.1)
            held = transition(lin, x0, t0, delta=0.1, hold=1e-3)
            along.append((t0, cont, held))
    finally:
        lin.free()
    k_p, k_v = default_gains(lin.paths)
    k_p, k_v = params.get("k_p", k_p), params.get("k_v", k_v)
    free = 2 if car else 1
    want = designed_rest_polynomial(k_p, k_v, free=free)
    gap = float(np.max(np.abs(poly - want) / np.maximum(1.0, np.abs(want))))
    errors = poles[np.abs(poles) > 1e-6]
    zero = ", ".join(f"{p.real:.1e}" for p in poles[np.abs(poles) <= 1e-6])
    if car:
        unrestored = f"  2 poles at {zero}: the heading phi and the fork's turn about P, which nothing restores at rest"
    else:
        unrestored = f"  1 pole at {zero}: the heading phi, which nothing restores while F is held"
    lines = [
        "exact linearization (fmi2GetDirectionalDerivative) of the continuous closed loop, at rest",
        f"in the plan's end configuration, in the plant's {lin.n} states:",
        "  8 error poles: " + ", ".join(f"{p.real:.6f}{p.imag:+.1e}j" for p in errors),
        unrestored,
        f"  characteristic polynomial vs (s^2 + {k_v:g} s + {k_p:g})^4 s^{free}: largest relative gap {gap:.1e}",
        "along the motion: the 8 error poles log(eig(Phi_z)) / 0.1 s of the transition matrix over",
        "0.1 s in z = [e, e_dot] (real parts; a double pole shows as a close pair):",
    ]

    def fmt(phi_z):
        p = np.sort_complex(np.log(np.linalg.eigvals(phi_z).astype(complex)) / 0.1)
        return " ".join(f"{x.real:7.3f}" for x in p)

    def eig(phi_z):
        return np.sort_complex(np.log(np.linalg.eigvals(phi_z).astype(complex)) / 0.1)

    for t0, cont, held in along:
        lines.append(f"  t = {t0:g} s, continuous control:  {fmt(cont)}")
        lines.append(f"  t = {t0:g} s, 1 ms sample and hold: {fmt(held)}")
    sampled = sampled_design(k_p, k_v, 1e-3).real
    lines.append(f"  python-control c2d of the design under the 1 ms hold: {sampled[0]:.3f}/{sampled[1]:.3f}")
    data = {
        "rest": {"poles": _complex(poles), "polynomial_gap": gap},
        "along_the_motion": [
            {"t": t0, "continuous": _complex(eig(cont)), "hold_1ms": _complex(eig(held))}
            for t0, cont, held in along
        ],
        "c2d_design_1ms": _complex(sampled),
    }
    return "\n".join(lines), data


def cmd_poles(args):
    from mobman import poles

    doc = {"param_error": bool(args.param_error), "platform": args.platform}
    stable = True
    if args.method in ("jacobian", "both"):
        text, doc["jacobian"] = jacobian_report(args)
        print(text)
    if args.method in ("measured", "both"):
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        report = poles.pole_report(_loop(args))
        print(poles.format_report(report))
        name = "poles_param_error" if args.param_error else "poles"
        case = "with 3-5 % parameter errors" if args.param_error else "exact parameters"
        if args.platform == "car":
            name, case = f"car_{name}", f"car-like, {case}"
        figure = figures.pole_zero(report, out / f"{name}.png", f"Closed-loop error poles, {case}")
        print(f"wrote {figure}")
        stable = poles.stable(report)
        print(f"all measured poles in the left half-plane: {stable}")
        doc["measured"] = {
            "linearized": [{"t": lin["t"], "poles": _complex(lin["poles"])} for lin in report["linearized"]],
            "identified": _complex(report["identified"]),
            "stable": bool(stable),
        }
    if args.json:
        Path(args.json).write_text(json.dumps(doc, indent=2) + "\n")
        print(f"wrote {args.json}")
    return 0 if stable else 1


#: The studies a baseline stores, so the ones --check and --update-baseline work with.
BASELINE_METHODS = ("regression", "sobol", "morris")


def cmd_sensitivity(args):
    from mobman import sensitivity

    if args.method not in BASELINE_METHODS and (args.check or args.update_baseline):
        raise ValueError(
            f"--check and --update-baseline work with --method {', '.join(BASELINE_METHODS)} (what a "
            f"baseline stores); --method {args.method} has no baseline"
        )
    if args.method in ("sobol", "morris"):
        return _global_sensitivity(args)
    if args.samples is None and not args.check:
        args.samples = 20
    if args.update_baseline and not args.baseline:
        raise ValueError(
            "--update-baseline writes where you say: add --baseline FILE (in the checkout the "
            f"one the package ships is {sensitivity.BASELINE})"
        )
    baseline = Path(args.baseline) if args.baseline else sensitivity.BASELINE
    if args.check:
        stored = sensitivity.load_baseline(baseline, args.platform)["figures"]["monte_carlo"]
        if args.samples not in (None, stored["samples"]) or args.seed != stored["seed"]:
            raise ValueError(
                f"--check compares with the baseline's study ({stored['samples']} samples, seed "
                f"{stored['seed']}): leave --samples and --seed out, or use those"
            )
        args.samples, args.seed = stored["samples"], stored["seed"]
    run = {
        "samples": args.samples,
        "seed": args.seed,
        "jobs": args.jobs,
        "step": args.step,
        "fmus": args.fmus,
        "scheduler": args.scheduler,
        "output": args.output,
        "platform": args.platform,
    }
    prefix = "car_" if args.platform == "car" else ""
    if args.method in ("oat", "monte-carlo"):
        figs = sensitivity.part(args.method, **run)
        print(sensitivity.format_study(figs))
        return _write_json(figs, args, f"{prefix}sensitivity.json")
    figs = sensitivity.study(**run)
    print(sensitivity.format_study(figs))
    _write_json(figs, args, f"{prefix}sensitivity.json")
    if args.update_baseline:
        sensitivity.write_baseline(figs, baseline, args.platform)
        print(f"updated {baseline}")
        return 0
    if args.check:
        bad = sensitivity.compare(figs, sensitivity.load_baseline(baseline, args.platform))
        for path, value, ref in bad:
            print(f"outside its band: {path}: {value} (baseline {ref})")
        print("baseline check:", "passed" if not bad else f"{len(bad)} figure(s) out of band")
        return 1 if bad else 0
    return 0


def _write_json(doc, args, name):
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for target in [out / name] + ([Path(args.json)] if args.json else []):
        target.write_text(json.dumps(doc, indent=2) + "\n")
        print(f"wrote {target}")
    return 0


def _global_sensitivity(args):
    from mobman import global_sensitivity as gs
    from mobman import sensitivity

    if args.update_baseline and not args.baseline:
        raise ValueError("--update-baseline writes where you say: add --baseline FILE")
    baseline = Path(args.baseline) if args.baseline else sensitivity.BASELINE
    samples = args.samples or (16 if args.method == "sobol" else 10)
    stored = None
    if args.check:
        stored = sensitivity.load_baseline(baseline, args.platform).get("global", {}).get(args.method)
        if stored is None:
            raise ValueError(f"{baseline} holds no {args.method} indices (store them with --update-baseline)")
        if args.samples not in (None, stored["samples"]) or args.seed != stored["seed"]:
            raise ValueError(
                f"--check compares with the baseline's {args.method} study (N = {stored['samples']}, seed "
                f"{stored['seed']}): leave --samples and --seed out, or use those"
            )
        samples = stored["samples"]
    result = gs.study(
        args.method,
        samples=samples,
        seed=args.seed,
        jobs=args.jobs,
        step=args.step,
        fmus=args.fmus,
        progress=sys.stderr,
        scheduler=args.scheduler,
        output=args.output,
        platform=args.platform,
    )
    print(gs.format_study(result))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    prefix = "car_" if args.platform == "car" else ""
    print(f"wrote {gs.bar_chart(result, out / f'{prefix}{args.method}_indices.png')}")
    _write_json(result, args, f"{prefix}{args.method}.json")
    if args.update_baseline:
        sensitivity.write_global_baseline(result, gs.WHY, baseline, args.platform)
        print(f"updated {baseline} ({args.method} indices)")
    if stored is not None:
        bad = gs.compare(result, stored)
        for output, name, key, value, ref in bad:
            print(f"outside its band: {output}/{name}/{key}: {value:.4g} (baseline {ref:.4g})")
        print("baseline check:", "passed" if not bad else f"{len(bad)} index(es) out of band")
        return 1 if bad else 0
    return 0


def master_overhead(steps):
    """Seconds the master's loop costs with the FMUs taken out: the same nine C calls per step,
    with the same arguments (the FMI 2.0 edition's, and the loop's empty ``*extra``), to a C
    function that does nothing (libc's ``abs``)."""
    import ctypes

    from mobman.fmu import _DO_STEP, _REALS

    libc = ctypes.CDLL(None)
    addr = ctypes.cast(libc.abs, ctypes.c_void_p).value
    g, d, x = _REALS[2](addr), _DO_STEP[2](addr), ()
    rows = np.zeros((steps + 1, 52))
    base, stride, h = rows.ctypes.data, rows.strides[0], 1e-3
    start = time.perf_counter()
    for k in range(steps + 1):
        row = base + k * stride
        a = g(0, 0, 18, row + 8, *x)
        b = g(0, 0, 24, row + 152, *x)
        c = g(0, 0, 15, row + 8, *x)
        e = g(0, 0, 12, row + 152, *x)
        f = g(0, 0, 9, row + 344, *x)
        y = g(0, 0, 4, row + 344, *x)
        t = k * h
        if (a | b | c | e | f | y) > 1:
            raise RuntimeError
        if k == steps:
            break
        a = d(0, t, h, 1, *x)
        b = d(0, t, h, 1, *x)
        c = d(0, t, h, 1, *x)
        if (a | b | c) > 1:
            raise RuntimeError
    return time.perf_counter() - start


def fmu_share(repeat):
    """Milliseconds the same 8 s loop takes through the FMUs' C ABI with a Rust master
    (``fmu-loop`` of the repository's ``target/release``, or ``$MOBMAN_FMU_LOOP``): the FMUs'
    share measured on its own; ``None`` where the tool is not built."""
    import os
    import subprocess

    tool = (
        os.environ.get("MOBMAN_FMU_LOOP") or Path(__file__).resolve().parents[2] / "target/release/fmu-loop"
    )
    if not Path(tool).exists():
        return None
    out = subprocess.run([str(tool), "--repeat", str(repeat)], capture_output=True, text=True, check=True)
    return float(out.stdout.split(":")[1].split("ms")[0])


def cmd_bench(args):
    """The paper scenario end to end, and its two shares, each measured on its own; the
    stepping loop by the Python master and by the compiled executor of the same schedule."""
    loop = ClosedLoop(fmus=args.fmus, step=args.step, executor="python", platform=args.platform)
    totals, loops, masters = [], [], []
    for _ in range(args.repeat):
        start = time.perf_counter()
        result = loop.run(8.0)
        totals.append(time.perf_counter() - start)
        loops.append(result.timing["loop"])
        masters.append(master_overhead(result.timing["steps"]))
    steps = result.timing["steps"]
    best, master = min(loops), min(masters)
    # The two shares are measured on the differential drive's loop (its call counts; `fmu-loop`
    # runs its FMUs); for the car they are not this loop's.
    diff = args.platform == "diff"
    inside = fmu_share(args.repeat) if loop.step == 1e-3 and diff else None
    which = "car-like closed loop" if args.platform == "car" else "paper scenario"
    print(f"{which}, 8 s at {loop.step:g} s ({steps} steps), best of {args.repeat}:")
    print(f"  end to end (unzip, instantiate, initialize, run, free): {min(totals) * 1e3:8.1f} ms")
    print(
        f"  stepping loop, Python master:                           {best * 1e3:8.1f} ms ({best / steps * 1e6:.2f} us per step)"
    )
    if diff:
        print(f"    the master alone (Python, ctypes; FMUs replaced):     {master * 1e3:8.1f} ms")
    if inside is not None:
        print(f"    the FMUs alone (the same calls from a Rust master):   {inside:8.1f} ms")
    elif not diff:
        print("    the master's and the FMUs' shares: measured on the differential drive (--platform diff)")
    else:
        print("    the FMUs alone: not measured (build target/release/fmu-loop: cargo build --release)")
    from mobman.executor import library_path

    if library_path() is not None:
        compiled = ClosedLoop(fmus=args.fmus, step=args.step, executor="compiled", platform=args.platform)
        fast = min(compiled.run(8.0).timing["loop"] for _ in range(args.repeat))
        print(
            f"  stepping loop, compiled executor (same calls, same bits): {fast * 1e3:6.1f} ms ({best / fast:.1f}x faster)"
        )
    else:
        print("  stepping loop, compiled executor: not measured (build it: make build)")
    from mobman.studies import Runner

    runner = Runner(fmus=args.fmus, step=args.step, platform=args.platform)
    try:
        for _ in range(args.repeat + 1):
            runner.run({}, 8.0)
    finally:
        runner.close()
    reused = sorted(runner.overhead[1:])[len(runner.overhead[1:]) // 2]
    print(
        f"  a study's run after the first (reset, parameters, initialize; median): {reused * 1e3:6.2f} ms "
        f"outside the loop, against {min(totals) * 1e3 - best * 1e3:6.1f} ms for a fresh run's"
    )
    from mobman.artifacts import format_sizes, sizes

    print(f"  shipped sizes (FMI {args.fmi}.0 editions): {format_sizes(sizes(args.fmus))}")
    return 0


class _Stages:
    """What a long command is doing: a tqdm bar of its stages on a terminal, else one line per
    stage on stderr, so that a minute of work is never silent."""

    def __init__(self, command, total):
        from tqdm import tqdm

        self.command, self.total, self.done = command, total, 0
        self.tty = sys.stderr.isatty()
        self.bar = tqdm(total=total, unit="stage", file=sys.stderr, disable=not self.tty, leave=False)

    def __call__(self, what):
        """Starts the next stage, ``what``."""
        if self.done:
            self.bar.update(1)
        self.done += 1
        if self.tty:
            self.bar.set_description(what)
        else:
            print(f"mobman {self.command} [{self.done}/{self.total}]: {what}", file=sys.stderr, flush=True)

    def close(self):
        self.bar.update(1)
        self.bar.close()


def cmd_report(args):
    """The demo, the animation, the poles and the sensitivity study on one HTML page with the
    spec §5 checks marked passed or failed."""
    from mobman import poles, report, sensitivity

    paths = find_fmus(args.fmus)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    stage = _Stages("report", 12)
    rows, made, results = [], [], {}
    for param_error in (False, True):
        stage(f"the paper's scenario, {'3-5 % parameter errors' if param_error else 'exact parameters'}")
        line, files, results[param_error] = run_scenario(args, param_error)
        rows.append(line)
        made += files
    exact, with_errors = results[False], results[True]
    table = "\n".join([SUMMARY_HEADER, *rows])
    print(table, flush=True)
    stage("the animation and the error and constraint figures")
    gif = figures.animate(exact, figures.plan(1, paths), _geometry(paths), out / "robot_exact.gif")
    error_fig = figures.fig_error_vs_design(exact, out / "error_vs_design.png")
    residual_fig = figures.fig_constraint(exact, with_errors, out / "constraint_residual.png")
    reports, pole_figs = {}, []
    for param_error in (False, True):
        stage(f"the measured poles, {'3-5 % parameter errors' if param_error else 'exact parameters'}")
        args.param_error = param_error
        reports[param_error] = poles.pole_report(_loop(args), result=results[param_error])
        case = "with 3-5 % parameter errors" if param_error else "exact parameters"
        name = "poles_param_error" if param_error else "poles"
        pole_figs.append(
            figures.pole_zero(reports[param_error], out / f"{name}.png", f"Closed-loop error poles, {case}")
        )
    stage(f"the sensitivity study ({args.jobs} worker(s))")
    figs = sensitivity.study(samples=8, seed=1, jobs=args.jobs, step=args.step, fmus=args.fmus, progress=None)
    bad = sensitivity.compare(figs, sensitivity.load_baseline())
    car_checks, car_sections = _car_report(args, out, stage)
    stage.close()
    checks = [
        *report.error_checks(exact, with_errors, error_fig),
        *report.pole_checks(reports[False], reports[True], pole_figs),
        *report.invariant_checks(exact, with_errors, residual_fig),
        report.Check(
            "sensitivity figures within the regression baseline's bands",
            not bad,
            f"{len(bad)} figure(s) out of band" if bad else "all within 1e-3 relative, 1e-9 m",
        ),
        *car_checks,
    ]
    page = report.write(
        out / "report.html",
        checks,
        [
            ("The paper's scenario (demo)", table, [m for m in made if str(m).endswith(".png")]),
            ("The closed loop following the crack", "", [gif]),
            ("Poles, exact parameters", poles.format_report(reports[False]), []),
            ("Poles, 3-5 % parameter errors", poles.format_report(reports[True]), []),
            ("Sensitivity (8 Monte Carlo samples, seed 1)", sensitivity.format_study(figs), []),
            *car_sections,
        ],
    )
    for c in checks:
        print(f"{'passed' if c.passed else 'FAILED'}: {c.name} ({c.detail})")
    print(f"wrote {page}")
    return 0 if all(c.passed for c in checks) else 1


def _car_exact_poles(args, exact):
    """The car loop's exact linearization: the rest polynomial's gap to the design and, at points
    of the exact run, each axis' pair mean (continuous control)."""
    from mobman.linearize import Linearizer, axis_poles, designed_rest_polynomial, rest_poles, transition
    from mobman.poles import default_gains

    lin = Linearizer(args.fmus, platform="car")
    try:
        _, poly = rest_poles(lin)
        k_p, k_v = default_gains(lin.paths)
        want = designed_rest_polynomial(k_p, k_v, free=2)
        gap = float(np.max(np.abs(poly - want) / np.maximum(1.0, np.abs(want))))
        along = []
        for t0 in (1.0, 2.5, 4.0, 5.5):
            k = round(t0 / (exact.time[1] - exact.time[0]))
            x0 = np.array([exact[f"plant.{n}"][k] for n in lin.states])
            along.append((t0, [mean for _, mean in axis_poles(transition(lin, x0, t0, delta=0.1), 0.1)]))
    finally:
        lin.free()
    return gap, along


def _car_report(args, out, stage):
    """The car-like loop's part of the report (spec §8): its demo, figures, poles and checks."""
    from mobman import poles, report

    platform, param_error = args.platform, getattr(args, "param_error", False)
    args.platform = "car"
    try:
        rows, made, results, reports, pole_figs = [], [], {}, {}, []
        for case in (False, True):
            stage(f"the car-like loop, {'3-5 % parameter errors' if case else 'exact parameters'}")
            line, files, results[case] = run_scenario(args, case)
            rows.append(line)
            made += files
        for case in (False, True):
            stage(
                f"the car-like loop's measured poles, {'3-5 % parameter errors' if case else 'exact parameters'}"
            )
            args.param_error = case
            reports[case] = poles.pole_report(_loop(args), result=results[case])
            name, what = (
                ("car_poles_param_error", "3-5 % parameter errors") if case else ("car_poles", "exact")
            )
            pole_figs.append(
                figures.pole_zero(reports[case], out / f"{name}.png", f"Car-like loop: error poles, {what}")
            )
        stage("the car-like loop's figures and animation")
        error_fig = figures.fig_error_vs_design(results[False], out / "car_error_vs_design.png")
        paths = find_fmus(args.fmus, platform="car")
        gif = figures.animate(
            results[False], figures.plan(2, paths), _geometry(paths), out / "car_robot_exact.gif"
        )
        errors, steering = (out / "car_errors.png", out / "car_steering.png")
        stage("the car-like loop's exact linearization")
        checks = [
            *report.error_checks(results[False], results[True], error_fig, prefix="car-like: "),
            *report.pole_checks(reports[False], reports[True], pole_figs, prefix="car-like: "),
            *report.exact_pole_checks(*_car_exact_poles(args, results[False]), prefix="car-like: "),
            *report.car_checks(results[False], results[True], [errors, steering]),
        ]
        table = "\n".join([CAR_SUMMARY_HEADER, *rows])
        print(table)
        sections = [
            (
                "The car-like platform (spec §8): look-ahead control of [E, P]",
                table,
                [m for m in made if str(m).endswith(".png")],
            ),
            ("The car-like loop following the crack", "", [gif]),
            ("Car-like poles, exact parameters", poles.format_report(reports[False]), []),
            ("Car-like poles, 3-5 % parameter errors", poles.format_report(reports[True]), []),
        ]
        return checks, sections
    finally:
        args.platform, args.param_error = platform, param_error


def cmd_animate(args):
    """The paper's scenario (exact, or with --param-error) as a GIF of the simulated robot."""
    paths = find_fmus(args.fmus, platform=args.platform)
    result = _loop(args).run(args.stop)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    name = "param_error" if args.param_error else "exact"
    code, prefix = (2, "car_") if args.platform == "car" else (1, "")
    made = figures.animate(
        result, figures.plan(code, paths), _geometry(paths), out / f"{prefix}robot_{name}.gif", fps=args.fps
    )
    print(f"wrote {made}")
    return 0


def cmd_plan(args):
    """The planner alone (the trajectory FMU) for either platform: CSV, paths and snapshots."""
    platform = {"diff": 1, "car": 2}[args.platform]
    settings = _parameters(args)
    unknown = set(settings) - {"trajectory"}
    if unknown:
        raise ValueError(
            f"mobman plan runs the trajectory FMU alone: --set {sorted(unknown)[0]}.* has no FMU here"
        )
    paths = find_fmus(args.fmus)
    p = figures.plan(
        platform, paths, interval=args.step, stop_time=args.stop, parameters=settings.get("trajectory")
    )
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    name = "differential_drive" if platform == 1 else "car_like"
    csv_path = out / f"plan_{name}.csv"
    np.savetxt(
        csv_path,
        np.column_stack([p[n] for n in p.dtype.names]),
        delimiter=",",
        header=",".join(p.dtype.names),
        comments="",
        fmt="%.17g",
    )
    made = [
        csv_path,
        figures.fig4_paths(p, out / f"plan_{name}_paths.png"),
        figures.fig_snapshots(p, platform, _geometry(paths), out / f"plan_{name}_snapshots.png"),
    ]
    rates = ("theta_l_dot_d", "theta_r_dot_d") if platform == 1 else ("omega_d",)
    doc = {
        "platform": args.platform,
        "end_effector_end": [float(p["x_E_d"][-1]), float(p["y_E_d"][-1])],
        "arm_base_end": [float(p["x_F_d"][-1]), float(p["y_F_d"][-1])],
        "min_abs_det_J": float(np.abs(p["det_J_d"]).min()),
        "max_wheel_rate": float(max(np.abs(p[r]).max() for r in rates)),
    }
    if platform == 2:
        doc["max_abs_steering_angle_deg"] = float(np.degrees(np.abs(p["gamma_d"]).max()))
    print(f"plan, {args.platform} platform, 0 to {args.stop:g} s every {args.step:g} s:")
    for key, value in doc.items():
        if key != "platform":
            print(f"  {key:<28}{value}")
    for m in made:
        print(f"wrote {m}")
    if args.json:
        Path(args.json).write_text(json.dumps(doc, indent=2) + "\n")
        print(f"wrote {args.json}")
    return 0


def cmd_ssp(args):
    from mobman import ssp

    name = "mobman_car_closed_loop.ssp" if args.platform == "car" else "mobman_closed_loop.ssp"
    out = ssp.write_ssp(args.out or Path("dist") / name, fmus=args.fmus, platform=args.platform)
    problems = ssp.validate(out)
    for p in problems:
        print(f"SSP 1.0 schema: {p}", file=sys.stderr)
    print(f"wrote {out} (SSP 1.0 schema check: {'passed' if not problems else 'FAILED'})")
    return 1 if problems else 0


def _positive(kind):
    """An argparse type: a finite number > 0 (``kind`` float or int), else a clear error."""

    def convert(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not (value > 0 and np.isfinite(value)):
            raise argparse.ArgumentTypeError(f"{text} must be > 0")
        return value

    return convert


def _setting(text):
    """``--set fmu.name=value``: ``(fmu, name, value)``."""
    from mobman.master import ROLES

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


def _common(defaults):
    """The options every command takes, before or after its name. With ``defaults`` False
    (the subcommands' copy) an option not given leaves the main parser's value alone."""
    keep = {} if defaults else {"default": argparse.SUPPRESS}
    c = _Parser(add_help=False)
    c.add_argument(
        "--fmus",
        help="directory of the .fmu files (default: $MOBMAN_FMUS, else the repository's dist/)",
        **({"default": None} if defaults else keep),
    )
    c.add_argument(
        "--fmi",
        type=int,
        choices=(2, 3),
        help="FMI edition of the FMUs: 2 (dist/) or 3 (dist/fmi3/) (default: 2)",
        **({"default": 2} | keep),
    )
    c.add_argument(
        "--platform",
        choices=("diff", "car"),
        help="diff: the paper's differential drive; car: the car-like platform of spec §8 (its "
        "plant and controller FMUs on the car-like plan) (default: diff)",
        **({"default": "diff"} | keep),
    )
    c.add_argument(
        "--step",
        type=_positive(float),
        help="communication step, s (default: 0.001)",
        **({"default": 1e-3} | keep),
    )
    c.add_argument(
        "--set",
        dest="settings",
        action="append",
        type=_setting,
        metavar="FMU.NAME=VALUE",
        help="set a parameter of an FMU, e.g. controller.k_p=25 (repeatable)",
        **({"default": []} | keep),
    )
    c.add_argument(
        "-v",
        "--verbose",
        action="store_true",
        help="print every message the FMUs log",
        **({"default": False} | keep),
    )
    c.add_argument(
        "-q", "--quiet", action="store_true", help="print no FMU warnings", **({"default": False} | keep)
    )
    c.add_argument(
        "--debug", action="store_true", help="show the traceback of an error", **({"default": False} | keep)
    )
    return c


def parser():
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

    def command(name, **kw):
        return sub.add_parser(name, parents=[common], **kw)

    r = command("run", help="the paper's scenario: results and figures")
    r.add_argument("--param-error", action="store_true", help="the controller uses spec §2's 3-5 %% errors")
    r.add_argument("--out", help="output directory (default: out/run; made if missing)")
    r.add_argument("--stop", type=_positive(float), default=8.0, help="stop time, s (default: 8)")
    r.add_argument("--json", metavar="FILE", help="also write the summary as JSON to FILE")
    r.set_defaults(func=cmd_run)
    q = command("poles", help="closed-loop error poles against python-control")
    q.add_argument("--param-error", action="store_true", help="the controller uses spec §2's 3-5 %% errors")
    q.add_argument(
        "--method",
        choices=("both", "measured", "jacobian"),
        default="both",
        help="measured: linearized co-simulations and identification; jacobian: the exact "
        "linearization from the FMUs' directional derivatives, at rest and along the motion; "
        "both (default)",
    )
    q.add_argument("--out", help="output directory (default: out/poles; made if missing)")
    q.add_argument("--json", metavar="FILE", help="also write the poles as JSON to FILE")
    q.set_defaults(func=cmd_poles)
    s = command("sensitivity", help="parameter-error studies and the baseline check")
    s.add_argument(
        "--samples",
        type=_positive(int),
        default=None,
        help="Monte Carlo samples (default 20; with --check the baseline's); SALib's N for sobol "
        "(a power of 2, default 16) and morris (trajectories, default 10)",
    )
    s.add_argument(
        "--method",
        choices=("regression", "oat", "monte-carlo", "sobol", "morris"),
        default="regression",
        help="regression: the paper's set, one at a time and Monte Carlo (the baseline's study); "
        "oat or monte-carlo: one of them; sobol: first-order and total indices; morris: screening "
        "(default: regression)",
    )
    s.add_argument("--seed", type=int, default=1, help="sampling seed (default: 1)")
    s.add_argument(
        "--jobs",
        type=_positive(int),
        default=1,
        help="worker processes of a local dask cluster; 1 runs in this process (default: 1)",
    )
    s.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on an existing dask cluster, e.g. tcp://host:8786 (the .fmu files travel with the job)",
    )
    s.add_argument(
        "--output",
        metavar="FILE.jsonl",
        help="append every finished run to FILE as JSON lines; a rerun with the same FILE runs only what is missing",
    )
    s.add_argument("--out", help="output directory (default: out/sensitivity; made if missing)")
    s.add_argument("--json", metavar="FILE", help="also write the figures as JSON to FILE")
    g = s.add_mutually_exclusive_group()
    g.add_argument("--check", action="store_true", help="compare with the stored baseline")
    g.add_argument("--update-baseline", action="store_true", help="store these figures as the baseline")
    s.add_argument(
        "--baseline",
        metavar="FILE",
        help="the baseline --check reads (default: the one the package ships) and --update-baseline writes",
    )
    s.set_defaults(func=cmd_sensitivity)
    m = command("demo", help="the paper's scenario, exact and with parameter errors: table and figures")
    m.add_argument("--out", help="output directory (default: out/demo; made if missing)")
    m.add_argument("--stop", type=_positive(float), default=8.0, help="stop time, s (default: 8)")
    m.set_defaults(func=cmd_demo)
    p_ = command(
        "report", help="one HTML page: every figure, the tables, the spec §5 checks passed or failed"
    )
    p_.add_argument("--out", help="output directory (default: out/report; made if missing)")
    p_.add_argument("--stop", type=_positive(float), default=8.0, help="stop time, s (default: 8)")
    p_.add_argument(
        "--jobs", type=_positive(int), default=2, help="workers of the sensitivity study (default: 2)"
    )
    p_.set_defaults(func=cmd_report)
    a = command("animate", help="the simulated robot of the paper's scenario as a GIF")
    a.add_argument("--param-error", action="store_true", help="the controller uses spec §2's 3-5 %% errors")
    a.add_argument("--stop", type=_positive(float), default=8.0, help="stop time, s (default: 8)")
    a.add_argument(
        "--fps", type=_positive(int), default=10, help="frames per second, one frame per 0.1 s (default: 10)"
    )
    a.add_argument("--out", help="output directory (default: out/animate; made if missing)")
    a.set_defaults(func=cmd_animate)
    n = command("plan", help="the planner alone (trajectory FMU), either platform: CSV and figures")
    n.add_argument("--stop", type=_positive(float), default=8.0, help="stop time, s (default: 8)")
    n.add_argument("--out", help="output directory (default: out/plan; made if missing)")
    n.add_argument("--json", metavar="FILE", help="also write the summary as JSON to FILE")
    n.set_defaults(func=cmd_plan)
    x = command("ssp", help="the closed loop as an SSP 1.0 package (the paper case and its variant)")
    x.add_argument(
        "--out",
        default=None,
        help="the .ssp to write (default: dist/mobman_closed_loop.ssp, with --platform car "
        "dist/mobman_car_closed_loop.ssp)",
    )
    x.set_defaults(func=cmd_ssp)
    b = command("bench", help="timing of the co-simulation (prints figures, asserts nothing)")
    b.add_argument("--repeat", type=_positive(int), default=5, help="runs, the best counts (default: 5)")
    b.set_defaults(func=cmd_bench)
    return p


def _resolve_fmus(args):
    """``args.fmus`` becomes the directory of the chosen edition (``--fmi``); a directory of the
    other edition is refused with a line saying where the right one is."""
    from mobman.fmu import fmu_dir, read_description

    given = args.fmus
    args.fmus = str(fmu_dir(given, args.fmi))
    plant = Path(args.fmus) / "mobman_plant.fmu"
    if plant.exists():
        found = 3 if read_description(plant).fmiVersion.startswith("3") else 2
        if found != args.fmi:
            hint = f"; the FMI 3.0 editions are in {Path(args.fmus) / 'fmi3'}" if args.fmi == 3 else ""
            raise ValueError(f"--fmi {args.fmi}, but {plant} is the FMI {found}.0 edition{hint}")


#: What ``--set trajectory.platform=N`` plans, and the option that runs that plan.
_PLATFORM_OPTION = {
    1: ("diff", "the differential drive", "leave out --platform car"),
    2: ("car", "the car-like platform", "run it with --platform car"),
}


def _check_settings(args):
    """``--set`` names a variable of the FMU that runs: a plan of the other platform, or a
    variable only the other platform's FMU has, is refused naming the option that runs it."""
    from mobman.fmu import MODEL_IDENTIFIERS

    if not args.settings:
        return
    other = "car" if args.platform == "diff" else "diff"
    for role, name, value in args.settings:
        if role == "trajectory" and name == "platform" and value in _PLATFORM_OPTION:
            platform, what, fix = _PLATFORM_OPTION[int(value)]
            if platform != args.platform:
                raise ValueError(f"--set trajectory.platform={value:g} plans {what}: {fix}")
            continue
        names = _variable_names(args, args.platform, role)
        if names is None or name in names:
            continue
        hint = ""
        if name in (_variable_names(args, other, role) or ()):
            hint = f"; {MODEL_IDENTIFIERS[other][role]} has it (--platform {other})"
        raise ValueError(
            f"--set {role}.{name}: {MODEL_IDENTIFIERS[args.platform][role]} has no variable {name}{hint}"
        )


def _variable_names(args, platform, role):
    """The variable names of ``role``'s FMU on ``platform``, or None when it is not there (the
    run then says what is missing)."""
    try:
        return {
            v.name for v in read_description(find_fmus(args.fmus, args.fmi, platform)[role]).modelVariables
        }
    except (OSError, ValueError, KeyError, zipfile.BadZipFile):
        return None


#: Options that name a file the command writes.
_OUTPUT_FILES = ("json", "output")


def _prepare_outputs(args):
    """Every folder the command will write into exists and is writable before any work starts
    (``--out``, the folders of ``--json`` and ``--output``, and ``--baseline`` when it is
    written): a path that cannot be written costs one line at once, not a finished study."""
    if args.command != "ssp" and getattr(args, "out", "") is None:
        args.out = str(Path("out") / args.command)
    folders = []
    if args.command == "ssp":
        folders.append(("--out", Path(args.out).parent if args.out else None))
    elif hasattr(args, "out"):
        folders.append(("--out", Path(args.out)))
    for option in _OUTPUT_FILES:
        if getattr(args, option, None):
            folders.append((f"--{option}", Path(getattr(args, option)).parent))
    if getattr(args, "update_baseline", False) and args.baseline:
        folders.append(("--baseline", Path(args.baseline).parent))
    for option, folder in folders:
        if folder is None:
            continue
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise ValueError(f"{option}: cannot make the folder {folder} ({exc.strerror})") from None
        if not os.access(folder, os.W_OK):
            raise ValueError(f"{option}: the folder {folder} is not writable")


def _check(args):
    """Checks of the arguments that need several of them: one clear line, no traceback."""
    _resolve_fmus(args)
    _check_settings(args)
    _prepare_outputs(args)
    stop = getattr(args, "stop", None)
    if stop is not None:
        steps = stop / args.step
        if abs(steps - round(steps)) > 1e-9 * max(1.0, steps):
            raise ValueError(f"--stop {stop:g} is not a whole number of --step {args.step:g} (k h, spec §2)")


def main(argv=None):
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
