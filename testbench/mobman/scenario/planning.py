"""The planner alone (``mobman plan``): the trajectory FMU's plan for either platform, as a CSV,
its paths and snapshots, and a summary of what a user checks first (the ends, the smallest
``|det J|``, the largest wheel rate and steering angle).
"""

from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

from mobman.core.docstrings import FMUS, PLATFORM, STOP_AND_OUT, parameters
from mobman.core.outcome import Outcome
from mobman.fmi.description import find_fmus, read_description
from mobman.present import figures

#: The trajectory's ``platform`` parameter of each platform.
CODES = {"diff": 1, "car": 2}


@parameters(STOP_AND_OUT)
def plan_report(setup, stop, out):
    """The plan of ``setup.platform`` sampled every ``setup.step`` s to ``stop``.

    Parameters
    ----------
    setup : mobman.scenario.runs.Setup
        Its settings may only name the trajectory (the planner runs alone).

    Returns
    -------
    tuple
        ``(summary, files)``: the summary dict, the files written.

    Raises
    ------
    ValueError
        If a setting names another FMU than the trajectory.
    """
    platform = CODES[setup.platform]
    settings = setup.parameters()
    unknown = set(settings) - {"trajectory"}
    if unknown:
        raise ValueError(
            f"mobman plan runs the trajectory FMU alone: --set {sorted(unknown)[0]}.* has no FMU here"
        )
    paths = setup.paths()
    p = plan(platform, paths, interval=setup.step, stop_time=stop, parameters=settings.get("trajectory"))
    out = Path(out)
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
        figures.fig_snapshots(p, platform, geometry(paths), out / f"plan_{name}_snapshots.png"),
    ]
    rates = ("theta_l_dot_d", "theta_r_dot_d") if platform == 1 else ("omega_d",)
    doc = {
        "platform": setup.platform,
        "end_effector_end": [float(p["x_E_d"][-1]), float(p["y_E_d"][-1])],
        "arm_base_end": [float(p["x_F_d"][-1]), float(p["y_F_d"][-1])],
        "min_abs_det_J": float(np.abs(p["det_J_d"]).min()),
        "max_wheel_rate": float(max(np.abs(p[r]).max() for r in rates)),
    }
    if platform == 2:
        doc["max_abs_steering_angle_deg"] = float(np.degrees(np.abs(p["gamma_d"]).max()))
    return doc, made


@parameters(STOP_AND_OUT)
def command(setup, stop, out):
    """What ``mobman plan`` does: :func:`plan_report` and its summary as text.

    Parameters
    ----------
    setup : mobman.scenario.runs.Setup
        As for :func:`plan_report`.

    Returns
    -------
    mobman.core.outcome.Outcome
        Its figures (what ``--json`` writes): ``platform``, ``end_effector_end`` and
        ``arm_base_end`` (m), ``min_abs_det_J`` (the smallest ``|det J|`` along the plan) and
        ``max_wheel_rate`` (rad/s).
    """
    doc, made = plan_report(setup, stop, out)
    lines = [f"plan, {setup.platform} platform, 0 to {stop:g} s every {setup.step:g} s:"]
    lines += [f"  {key:<28}{value}" for key, value in doc.items() if key != "platform"]
    return Outcome(doc, "\n".join(lines), made)


@parameters(FMUS, PLATFORM)
def plan(platform, fmus=None, interval=0.01, stop_time=6.5, parameters=None):
    """The trajectory FMU alone (``platform`` 1 or 2, any other ``parameters`` by name),
    sampled every ``interval`` s.

    Parameters
    ----------
    interval : float
        The sampling interval (s).
    stop_time : float
    parameters : dict, optional
        The trajectory's other parameters, by name.

    Returns
    -------
    dict
        ``{output: numpy.ndarray}`` and ``time``.
    """
    paths = fmus if isinstance(fmus, dict) else find_fmus(fmus)
    return simulate_fmu(
        str(paths["trajectory"]),
        start_values={**(parameters or {}), "platform": platform},
        stop_time=stop_time,
        step_size=interval,
        output_interval=interval,
    )


#: The trajectory's geometry parameters the drawings need.
GEOMETRY = ("r", "b", "l_G", "l_1", "l_2", "l")


def geometry(paths):
    """The trajectory's geometry parameters by name, for the drawings.

    Parameters
    ----------
    paths : dict
        The FMUs by role.

    Returns
    -------
    dict
    """
    md = read_description(paths["trajectory"])
    return {v.name: float(v.start) for v in md.modelVariables if v.name in GEOMETRY}
