"""The paper's scenario as the commands run it: what to run it on (:class:`Setup`), one run with
its CSV and figures (:func:`run_case`), the summary figures of a run and their table row, and
the animation.

The command line (:mod:`mobman.cli`) builds a :class:`Setup` from its options and calls these;
a script can do the same::

    from mobman.scenario.runs import Setup, run_case
    row, files, result = run_case(Setup(platform="car"), param_error=True, stop=8.0, out="out")

"""

import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from mobman.core.docstrings import PARAM_ERROR, SETUP, STOP_AND_OUT, parameters
from mobman.core.outcome import Outcome
from mobman.fmi.description import find_fmus
from mobman.present import figures
from mobman.scenario import planning
from mobman.scenario.facts import paper_relative_errors, parameter_error_set
from mobman.scenario.master import ClosedLoop
from mobman.scenario.planning import geometry
from mobman.scenario.result import summarize


@dataclass(frozen=True)
class Setup:
    """What a command runs on.

    Parameters
    ----------
    fmus : str or None
        The directory of the ``.fmu`` files of the edition in use (see :func:`mobman.fmi.description.fmu_dir`).
    platform : {"diff", "car"}
        The paper's differential drive or the car-like platform.
    step : float
        Communication step (s).
    settings : tuple of (role, name, value)
        Parameters set by name, after the case's own (``--set``).
    quiet, verbose : bool
        Print no FMU warnings; print every message the FMUs log.
    estimates : tuple of (name, value)
        The controller's estimates, e.g. identified (``--estimates``): the case ``estimates``,
        set before the settings.
    """

    fmus: str | None = None
    platform: str = "diff"
    step: float = 1e-3
    settings: tuple = field(default_factory=tuple)
    quiet: bool = False
    verbose: bool = False
    estimates: tuple = field(default_factory=tuple)

    def on(self, platform):
        """The same setup on another platform.

        Parameters
        ----------
        platform : {"diff", "car"}

        Returns
        -------
        Setup
        """
        return replace(self, platform=platform)

    def paths(self):
        """The three FMUs of the platform."""
        return find_fmus(self.fmus, platform=self.platform)

    def parameters(self, param_error=False):
        """``{fmu: {name: value}}``: the 3-5 % estimates with ``param_error``, then the settings.

        Parameters
        ----------
        param_error : bool
            The controller's estimates off by the paper's 3-5 % set.

        Returns
        -------
        dict
        """
        parameters = {}
        if param_error:
            from mobman.scenario.facts import nominal_parameters

            parameters["controller"] = parameter_error_set(
                nominal_parameters(self.fmus, self.platform), paper_relative_errors(self.fmus, self.platform)
            )
        for name, value in self.estimates:
            parameters.setdefault("controller", {})[name] = value
        for role, name, value in self.settings:
            parameters.setdefault(role, {})[name] = value
        return parameters

    def case(self, param_error=False):
        """The case's name: ``param_error``, ``estimates`` (with :attr:`estimates`) or ``exact``.

        Parameters
        ----------
        param_error : bool
            As for :meth:`parameters`.

        Returns
        -------
        str
        """
        return "param_error" if param_error else "estimates" if self.estimates else "exact"

    def loop(self, param_error=False, **options):
        """The closed loop of this setup (``options`` go to :class:`ClosedLoop`).

        Parameters
        ----------
        param_error : bool
            As for :meth:`parameters`.
        **options
            More arguments of :class:`mobman.scenario.master.ClosedLoop`.

        Returns
        -------
        mobman.scenario.master.ClosedLoop
        """
        return ClosedLoop(
            fmus=self.fmus,
            step=self.step,
            parameters=self.parameters(param_error),
            platform=self.platform,
            **options,
        )


def run_summary(result):
    """The figures of one run: :func:`mobman.scenario.result.summarize`'s (the settled error is None for
    a run shorter than 1.5 s), the stop time, the largest torques and constraint residual, the
    warnings; on the car also F's error (internal dynamics) after 2 s and at the end.

    Parameters
    ----------
    result : mobman.scenario.result.Result

    Returns
    -------
    dict
        ``stop_time`` (s); ``max_error_after_1_5_s`` and ``error_at_end`` (m), as
        :func:`mobman.scenario.result.summarize` gives them; ``max_wheel_torque`` and
        ``max_joint_torque`` (N m); ``max_constraint_residual`` (m/s); ``warnings`` (how many
        the FMUs logged); on the car also ``platform``, ``max_base_error_after_2_s`` and
        ``base_error_at_end`` (m).
    """
    tau = np.abs(result.torques())
    doc = {
        "stop_time": float(result.time[-1]),
        **summarize(result),
        "max_wheel_torque": float(tau[:, :2].max()),
        "max_joint_torque": float(tau[:, 2:].max()),
        "max_constraint_residual": float(np.abs(result["plant.constraint_residual"]).max()),
        "warnings": len(result.warnings()),
    }
    if result.platform == "car":
        e_f = np.abs(result.base_errors())
        later = result.time >= 2.0
        doc["platform"] = "car"
        doc["max_base_error_after_2_s"] = float(e_f[later].max()) if later.any() else None
        doc["base_error_at_end"] = float(e_f[-1].max())
    return doc


SUMMARY_HEADER = (
    f"{'case':<12}{'max|e| t>=1.5s':>15}{'|e(end)|':>14}{'|tau_lr|':>10}{'|tau_12|':>10}{'|A q_dot|':>12}"
)


#: The car's table: e is E's and P's, the platform torques are tau_w and tau_g, and F's error at
#: the end is reported.
CAR_SUMMARY_HEADER = (
    f"{'case':<12}{'max|e_EP| 1.5s':>15}{'|e_EP(end)|':>14}{'|tau_wg|':>10}{'|tau_12|':>10}{'|A q_dot|':>12}"
    f"{'|e_F(end)|':>14}"
)


def summary_header(platform):
    """The header of the summary table of ``platform``.

    Parameters
    ----------
    platform : {"diff", "car"}

    Returns
    -------
    str
    """
    return CAR_SUMMARY_HEADER if platform == "car" else SUMMARY_HEADER


def summary_line(name, result):
    """One row of the summary table: the run ``name`` and its :func:`run_summary`.

    Parameters
    ----------
    name : str
    result : mobman.scenario.result.Result

    Returns
    -------
    str
    """
    f = run_summary(result)
    settled = f["max_error_after_1_5_s"]
    settled = f"{settled * 1e3:>12.4f} mm" if settled is not None else f"{'n/a (< 1.5 s)':>15}"
    line = (
        f"{name:<12}{settled}{f['error_at_end']:>12.2e} m{f['max_wheel_torque']:>10.3f}"
        f"{f['max_joint_torque']:>10.3f}{f['max_constraint_residual']:>12.1e}"
    )
    if f.get("platform") == "car":
        line += f"{f['base_error_at_end']:>12.2e} m"
    return line


def report_messages(result, verbose=False, stream=None):
    """Prints the FMUs' warnings of a run (spec §4), or every message with ``verbose``.

    Parameters
    ----------
    result : mobman.scenario.result.Result
    verbose : bool
        Every message, not only warnings and worse.
    stream : file-like, optional
        Where to print (default: standard error).
    """
    stream = sys.stderr if stream is None else stream
    for t, fmu, m in result.messages:
        if verbose or m.status >= 1:
            print(f"{fmu} at t = {t:g} s: {m.level}: {m.text}", file=stream)


#: A run of this many points says what it is doing (its CSV alone takes tens of seconds).
LONG_RUN = 10**6


class _Quiet:
    """The stages of a short run: nothing to say."""

    def __call__(self, what):
        pass

    def close(self):
        pass


def _stages(stop, step, param_error):
    """What a long run says it is doing (:class:`mobman.present.progress.Stages`), stage by stage."""
    points = round(stop / step) + 1
    if points < LONG_RUN:
        return _Quiet()
    from mobman.present.progress import Stages

    stage = Stages("run", 4 if param_error else 3)
    stage(f"a run of {points:.3g} points to {stop:g} s")
    return stage


@parameters(STOP_AND_OUT, SETUP)
def run_case(setup, param_error, stop, out):
    """One run of the scenario, exact or with the 3-5 % set; writes its CSV and figures into
    ``out`` (the car's files named ``car_*``).

    Parameters
    ----------
    param_error : bool
        The controller with the 3-5 % estimates (the exact run is made too, for the figures).

    Returns
    -------
    tuple
        ``(row, files, result)``: the summary table's row, the files written, the
        :class:`mobman.scenario.result.Result`.
    """
    car = setup.platform == "car"
    paths = setup.paths()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    loop = setup.loop(param_error)
    name = setup.case(param_error)
    csv_path = out / f"{'car_' if car else ''}{name}.csv"
    stage = _stages(stop, setup.step, param_error)
    start = time.perf_counter()
    result = loop.run(stop)
    wall = time.perf_counter() - start
    if not setup.quiet:
        report_messages(result, setup.verbose)
    stage(f"writing {csv_path}")
    result.to_csv(csv_path)
    # The exact run beside the one with errors, so the figures show what the errors change.
    if param_error:
        stage("the exact run, to draw beside it")
    exact = setup.loop(False).run(stop) if param_error else None
    stage("drawing the figures")
    draw = car_figures if car else paper_figures
    made = [csv_path, *draw(result, exact, paths, loop, out)]
    stage.close()
    line = (
        summary_line(name, result) + f"   ({result.timing['steps']} steps of {loop.step:g} s, {wall:.2f} s)"
    )
    return line, made, result


def paper_figures(result, exact, paths, loop, out):
    """Figs. 4-8 of the exact run, or Figs. 9-11 with the 3-5 % errors (``exact`` beside).

    Parameters
    ----------
    result : mobman.scenario.result.Result
        The run drawn.
    exact : mobman.scenario.result.Result or None
        The exact run, drawn beside a run with errors.
    paths : dict
        The FMUs by role.
    loop : mobman.scenario.master.ClosedLoop
        The loop that ran ``result``.
    out : pathlib.Path
        The folder written.

    Returns
    -------
    list of pathlib.Path
    """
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
    shape = geometry(paths)
    p1, p2 = planning.plan(1, paths), planning.plan(2, paths)
    return [
        figures.fig4_paths(p1, out / "fig4_paths.png"),
        figures.fig_snapshots(p1, 1, shape, out / "fig5_snapshots_differential_drive.png", simulated=result),
        figures.fig_snapshots(p2, 2, shape, out / "fig6_snapshots_car_like.png"),
        figures.fig_torques(result, False, "Fig. 7: driving wheel torques", out / "fig7_wheel_torques.png"),
        figures.fig_torques(result, True, "Fig. 8: manipulator torques", out / "fig8_joint_torques.png"),
    ]


def car_figures(result, exact, paths, loop, out):
    """The car-like loop's figures (spec §8): paths of E, P, F, snapshots with the fork, the
    errors, the steering through the cusp and the torques; with the 3-5 % errors the errors and
    torques with ``exact`` beside.

    Parameters
    ----------
    result, exact, paths, loop, out
        As for :func:`paper_figures`.

    Returns
    -------
    list of pathlib.Path
    """
    from mobman.scenario.facts import look_ahead

    case = "_param_error" if exact is not None else ""
    made = [figures.fig_car_errors(result, out / f"car_errors{case}.png", exact=exact)]
    if exact is None:
        d_look = look_ahead(paths, loop.parameters["controller"])
        plan = planning.plan(2, paths)
        made += [
            figures.fig_car_paths(result, d_look, out / "car_paths.png"),
            figures.fig_snapshots(plan, 2, geometry(paths), out / "car_snapshots.png", simulated=result),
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


def animation(setup, result, out, name="exact", fps=10):
    """The GIF of a run of ``setup`` (the car's named ``car_robot_*``): the file written.

    Parameters
    ----------
    setup : Setup
    result : mobman.scenario.result.Result
    out : pathlib.Path
        The folder written.
    name : str
        The run's name in the file name.
    fps : int
        Frames per second.

    Returns
    -------
    pathlib.Path
    """
    paths = setup.paths()
    code, prefix = (2, "car_") if setup.platform == "car" else (1, "")
    path = Path(out) / f"{prefix}robot_{name}.gif"
    return figures.animate(result, planning.plan(code, paths), geometry(paths), path, fps=fps)


@parameters(SETUP, PARAM_ERROR, STOP_AND_OUT)
def scenario(setup, param_error, stop, out):
    """What ``mobman run`` does: one run of the scenario (:func:`run_case`), its summary table
    and what its JSON holds: ``case`` (``"exact"``, ``"param_error"`` or ``"estimates"``), ``platform``, ``step``
    (s), ``parameters`` (what was set, by FMU), and the figures of :func:`run_summary`.


    Returns
    -------
    mobman.core.outcome.Outcome
    """
    line, made, result = run_case(setup, param_error, stop, out)
    doc = {
        "case": setup.case(param_error),
        "platform": setup.platform,
        "step": setup.step,
        "parameters": setup.parameters(param_error),
        **run_summary(result),
    }
    return Outcome(doc, f"{summary_header(setup.platform)}\n{line}", made)


@parameters(STOP_AND_OUT, SETUP)
def demo(setup, stop, out):
    """What ``mobman demo`` does: the scenario exact and with the 3-5 % errors, one table.


    Returns
    -------
    mobman.core.outcome.Outcome
        Its figures empty: the runs' files are listed in its text.
    """
    rows, made = [], []
    for param_error in (False, True):
        line, files, _ = run_case(setup, param_error, stop, out)
        rows.append(line)
        made += files
    listed = "\n".join(f"  {m}" for m in made)
    return Outcome(
        {}, f"{summary_header(setup.platform)}\n" + "\n".join(rows) + f"\nfigures and results:\n{listed}"
    )


@parameters(STOP_AND_OUT, SETUP, PARAM_ERROR)
def animate(setup, param_error, stop, out, fps=10):
    """What ``mobman animate`` does: the scenario, exact or with the 3-5 % errors, run to
    ``stop`` and drawn as a GIF (:func:`animation`).

    Parameters
    ----------
    fps : int
        Frames per second.

    Returns
    -------
    mobman.core.outcome.Outcome
    """
    result = setup.loop(param_error).run(stop)
    name = setup.case(param_error)
    return Outcome({}, "", [animation(setup, result, out, name, fps=fps)])
