"""Sensitivity of the closed loop to the controller's parameter errors (SPEC §2, §5).

Three studies, each run made of independent tasks (one co-simulation each, so they can run in
parallel processes):

(a) SPEC §2's 3-5 % error set;
(b) one parameter at a time at -5 %, -3 %, +3 %, +5 %, for each of the 13 parameters;
(c) a seeded Monte Carlo: every parameter off by a random 3-5 % of random sign.

Each run is summed up by three figures: the largest error after the first 1.5 s, the error at
the end, and the largest change of any torque against the exact-parameter run. A baseline file
(``baseline.json`` beside this module) turns them into regression checks.
"""

import json
import multiprocessing
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from mobman.fmu import find_fmus, read_description
from mobman.master import ClosedLoop
from mobman.scenario import paper_relative_errors, parameter_error_set, parameter_names

BASELINE = Path(__file__).with_name("baseline.json")
SETTLED_AFTER = 1.5
LEVELS = (-0.05, -0.03, 0.03, 0.05)


def nominal_parameters(fmus=None):
    """The plant's true parameters: the start values its model description declares."""
    paths = find_fmus(fmus) if not isinstance(fmus, dict) else fmus
    md = read_description(paths["plant"])
    names = parameter_names(paths)
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in names}
    return {n: start[n] for n in names}


def summarize(result, reference_torques=None):
    """The three figures of one run (m, m, N m)."""
    e = np.abs(result.errors())
    after = result.time >= SETTLED_AFTER
    out = {"max_error_after_1_5_s": float(e[after].max()), "error_at_end": float(e[-1].max())}
    if reference_torques is not None:
        out["max_torque_change"] = float(np.abs(result.torques() - reference_torques).max())
    return out


def run_case(task):
    """One task: ``(label, relative errors by name, options)`` -> ``(label, figures)``."""
    label, errors, options = task
    nominal = nominal_parameters(options.get("fmus"))
    loop = ClosedLoop(
        fmus=options.get("fmus"),
        step=options.get("step", 1e-3),
        parameters={"controller": parameter_error_set(nominal, errors)},
    )
    result = loop.run(options.get("stop_time", 8.0))
    return label, summarize(result, options.get("reference_torques"))


def tasks_one_at_a_time(options):
    names = parameter_names(options.get("fmus"))
    return [(f"{name} {level:+.0%}", {name: level}, options) for name in names for level in LEVELS]


def tasks_monte_carlo(samples, seed, options):
    rng = np.random.default_rng(seed)
    names = parameter_names(options.get("fmus"))
    tasks = []
    for i in range(samples):
        signs = rng.choice([-1.0, 1.0], size=len(names))
        sizes = rng.uniform(0.03, 0.05, size=len(names))
        tasks.append((f"sample {i}", dict(zip(names, signs * sizes, strict=True)), options))
    return tasks


def _progress(done, total, label, stream):
    width = 30
    filled = int(width * done / total)
    stream.write(f"\r  [{'#' * filled}{'.' * (width - filled)}] {done}/{total} {label:<16}")
    if done == total:
        stream.write("\n")
    stream.flush()


def run_tasks(tasks, jobs=1, progress=None):
    """Runs tasks (in ``jobs`` processes when > 1); ``{label: figures}`` in task order."""
    # A bar only on a terminal; logs get the table at the end.
    stream = progress if progress is not None and progress.isatty() else None
    results = {}
    if jobs > 1:
        # Fresh interpreters: a fork would inherit the parent's loaded FMU libraries and threads.
        with ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn")) as pool:
            for i, (label, figs) in enumerate(pool.map(run_case, tasks)):
                results[label] = figs
                if stream:
                    _progress(i + 1, len(tasks), label, stream)
    else:
        for i, task in enumerate(tasks):
            label, figs = run_case(task)
            results[label] = figs
            if stream:
                _progress(i + 1, len(tasks), label, stream)
    return results


def distribution(results):
    """Minimum, median and maximum of each figure over Monte Carlo samples."""
    keys = next(iter(results.values())).keys()
    return {
        k: {
            "min": float(np.min([r[k] for r in results.values()])),
            "median": float(np.median([r[k] for r in results.values()])),
            "max": float(np.max([r[k] for r in results.values()])),
        }
        for k in keys
    }


def study(samples=20, seed=1, jobs=1, step=1e-3, fmus=None, progress=sys.stderr):
    """All three studies. Returns a dict shaped like ``baseline.json``'s ``figures``."""
    options = {"fmus": fmus, "step": step}
    exact = ClosedLoop(fmus=fmus, step=step).run(8.0)
    options["reference_torques"] = exact.torques()
    exact_figs = summarize(exact, options["reference_torques"])
    paper = run_case(("paper", paper_relative_errors(options.get("fmus")), options))[1]
    if progress:
        progress.write("one parameter at a time:\n")
    single = run_tasks(tasks_one_at_a_time(options), jobs, progress)
    if progress:
        progress.write(f"Monte Carlo, {samples} samples, seed {seed}:\n")
    mc = run_tasks(tasks_monte_carlo(samples, seed, options), jobs, progress)
    return {
        "exact": exact_figs,
        "paper_set": paper,
        "one_at_a_time": single,
        "monte_carlo": {"samples": samples, "seed": seed, "distribution": distribution(mc)},
    }


def load_baseline(path=BASELINE):
    return json.loads(Path(path).read_text())


def write_baseline(figures, path=BASELINE):
    """Stores ``figures`` as the new baseline, keeping the tolerances and their reasons."""
    old = load_baseline(path) if Path(path).exists() else {}
    data = {"tolerances": old.get("tolerances", DEFAULT_TOLERANCES), "figures": figures}
    Path(path).write_text(json.dumps(data, indent=2, sort_keys=False) + "\n")


#: Bands of the regression checks, with why they are this wide.
DEFAULT_TOLERANCES = {
    "relative": 1e-3,
    "absolute": 1e-9,
    "why": (
        "The runs are deterministic: the same FMUs and inputs give the same numbers to rounding. "
        "The plant integrator is accurate to 1e-10 relative, i.e. to about 1e-9 m on positions of "
        "metres, so a change within that accuracy may move the nanometre errors at 8 s by up to "
        "1e-9 m (the absolute band) and the millimetre figures by far less than 1e-3 relative. A "
        "change of the model, the controller, the planner or the master's wiring moves the "
        "millimetre errors and the torque changes by percents, well outside 1e-3 relative."
    ),
}


def compare(figures, baseline):
    """Figures outside their band: a list of ``(path, value, baseline value)``."""
    tol = baseline["tolerances"]
    rel, ab = tol["relative"], tol["absolute"]
    out = []

    def walk(cur, ref, path):
        if isinstance(ref, dict):
            for k, v in ref.items():
                if k not in cur:
                    out.append((f"{path}/{k}", None, v))
                else:
                    walk(cur[k], v, f"{path}/{k}")
        elif isinstance(ref, (int, float)) and not isinstance(ref, bool):
            if abs(cur - ref) > ab + rel * abs(ref):
                out.append((path, cur, ref))

    walk(figures, baseline["figures"], "")
    return out


def format_study(figures):
    """The tables ``mobman sensitivity`` prints."""
    lines = [f"{'case':<20}{'max |e| t>=1.5 s':>18}{'|e(8 s)|':>12}{'max |d tau|':>14}"]

    def row(label, f):
        return (
            f"{label:<20}{f['max_error_after_1_5_s'] * 1e3:>15.4f} mm{f['error_at_end']:>12.2e}"
            f"{f.get('max_torque_change', 0.0):>10.4f} N m"
        )

    lines.append(row("exact", figures["exact"]))
    lines.append(row("paper 3-5 % set", figures["paper_set"]))
    lines += [row(label, f) for label, f in figures["one_at_a_time"].items()]
    mc = figures["monte_carlo"]
    lines.append(f"Monte Carlo ({mc['samples']} samples, seed {mc['seed']}): min / median / max")
    for k, d in mc["distribution"].items():
        lines.append(f"  {k:<24}{d['min']:>12.4e}{d['median']:>12.4e}{d['max']:>12.4e}")
    return "\n".join(lines)
