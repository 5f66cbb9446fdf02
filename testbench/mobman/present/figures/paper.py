"""The paper's figures of the differential drive (spec §5) from co-simulation results, as PNG
files: the planned paths, snapshots of the motion, the torques, the errors, the constraint's
residual and the errors against the design.
"""

import math

import matplotlib.pyplot as plt
import numpy as np

from mobman.core.docstrings import parameters
from mobman.present.figures.common import EXACT, IMAGE, PLAN, PLATE, RESULT, WHEEL, _rot, _save


@parameters(PLAN, IMAGE)
def fig4_paths(p, path):
    """Fig. 4: the desired paths of the end effector E (the crack) and of the platform point F."""
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(p["x_E_d"], p["y_E_d"], label="end effector E (crack)")
    ax.plot(p["x_F_d"], p["y_F_d"], "--", label="platform point F")
    ax.plot(p["x_E_d"][0], p["y_E_d"][0], "o", color="C0")
    ax.plot(p["x_F_d"][0], p["y_F_d"][0], "o", color="C1")
    ax.set(xlabel="x (m)", ylabel="y (m)", title="Fig. 4: desired platform and end-effector paths")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return _save(fig, path)


@parameters(PLAN)
def planned_pose(p, i):
    """The planned pose at sample ``i`` of a plan: ``(x_F, y_F, phi, theta_1, theta_2, gamma)``.

    Parameters
    ----------
    i : int
        The sample's index.

    Returns
    -------
    tuple of float
    """
    gamma = p["gamma_d"][i] if "gamma_d" in p.dtype.names else 0.0
    return (p["x_F_d"][i], p["y_F_d"][i], p["phi_d"][i], p["theta_1_d"][i], p["theta_2_d"][i], gamma)


@parameters(RESULT)
def simulated_pose(result, i):
    """The plant's pose at communication point ``i`` of a closed-loop result (the car's steering
    angle last; 0 for the differential drive).

    Parameters
    ----------
    i : int

    Returns
    -------
    tuple of float
    """
    names = ("x_F", "y_F", "phi", "theta_1", "theta_2")
    gamma = result["plant.gamma"][i] if "plant.gamma" in result.names else 0.0
    return (*(result[f"plant.{n}"][i] for n in names), gamma)


def _draw_pose(ax, pose, platform, geometry, alpha, color="C3", body="0.35", lw=1.0):
    x_f, y_f, phi, th1, th2, gamma = pose
    f = np.array([x_f, y_f])
    heading = np.array([math.cos(phi), math.sin(phi)])
    r = _rot(phi)
    if platform == 1:
        centre = f - geometry["l_G"] * heading
        length, width = PLATE
        back = -length / 2
    else:
        centre = f - geometry["l"] / 2 * heading
        length, width = geometry["l"] + 0.15, PLATE[1]
        back = -length / 2 + 0.05
    corners = np.array(
        [
            [back, -width / 2],
            [back + length, -width / 2],
            [back + length, width / 2],
            [back, width / 2],
            [back, -width / 2],
        ]
    )
    outline = centre + corners @ r.T
    ax.plot(outline[:, 0], outline[:, 1], color=body, lw=0.8 * lw, alpha=alpha)
    axle = f - (geometry["l_G"] if platform == 1 else geometry["l"]) * heading
    left = np.array([-math.sin(phi), math.cos(phi)])
    half = geometry["b"] / 2 if platform == 1 else width / 2
    for side in (1, -1):
        w = axle + side * half * left
        seg = np.array([w - WHEEL * heading, w + WHEEL * heading])
        ax.plot(seg[:, 0], seg[:, 1], color="k", lw=2.0 * lw, alpha=alpha)
    if platform == 2:
        steer = _rot(phi + gamma) @ np.array([1.0, 0.0])
        seg = np.array([f - WHEEL * steer, f + WHEEL * steer])
        ax.plot(seg[:, 0], seg[:, 1], color="k", lw=2.0 * lw, alpha=alpha)
    elbow = f + geometry["l_1"] * np.array([math.cos(phi + th1), math.sin(phi + th1)])
    tip = elbow + geometry["l_2"] * np.array([math.cos(phi + th1 + th2), math.sin(phi + th1 + th2)])
    arm = np.array([f, elbow, tip])
    ax.plot(arm[:, 0], arm[:, 1], "-o", color=color, lw=1.5 * lw, ms=2.5, alpha=alpha)
    return f


@parameters(PLAN)
def snapshot_indices(p, count):
    """Indices of ``count`` samples of the plan ``p`` evenly spaced along the path of F, from
    start to goal: the rest-to-rest time law crowds poses equally spaced in time at both ends,
    so these are spaced by distance travelled.

    Parameters
    ----------
    count : int
        How many samples, the start and the goal among them.

    Returns
    -------
    list of int
    """
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(p["x_F_d"]), np.diff(p["y_F_d"])))])
    return [int(np.searchsorted(arc, a)) for a in np.linspace(0.0, arc[-1], count)]


@parameters(PLAN, IMAGE)
def fig_snapshots(p, platform, geometry, path, count=7, simulated=None):
    """Figs. 5-6: ``count`` snapshots drawn to scale, evenly spaced along the path of F (so they
    do not pile up where the motion starts and stops), each labelled with its time, over both
    paths: the plan, and with ``simulated`` (a closed-loop result) the simulated robot in front
    of the planned poses. The planned paths are drawn last, thin, so that the simulated ones
    under them never hide them.

    Parameters
    ----------
    platform : {"diff", "car"}
    geometry : dict
        The trajectory's geometry parameters (:func:`mobman.scenario.runs.geometry`).
    count : int
    simulated : mobman.scenario.result.Result, optional
    """
    fig, ax = plt.subplots(figsize=(7.5, 7.5))
    for i in snapshot_indices(p, count):
        t = p["time"][i]
        if simulated is None:
            f = _draw_pose(ax, planned_pose(p, i), platform, geometry, alpha=0.85)
        else:
            _draw_pose(ax, planned_pose(p, i), platform, geometry, alpha=0.35, color="0.6", body="0.75")
            k = min(round(t / (simulated.time[1] - simulated.time[0])), len(simulated.time) - 1)
            f = _draw_pose(ax, simulated_pose(simulated, k), platform, geometry, alpha=0.95)
        ax.annotate(f"{t:.2f} s", f, xytext=(-16, -14), textcoords="offset points", fontsize=8, color="0.2")
    if simulated is not None:
        ax.plot(
            simulated["plant.x_E"],
            simulated["plant.y_E"],
            color="C3",
            lw=2.4,
            alpha=0.45,
            label="end effector (simulated)",
        )
    ax.plot(p["x_E_d"], p["y_E_d"], color="C0", lw=0.9, zorder=5, label="end-effector path (plan)")
    ax.plot(p["x_F_d"], p["y_F_d"], "--", color="C1", lw=0.9, zorder=5, label="path of F (plan)")
    if simulated is not None:
        ax.plot([], [], color="C3", label=f"simulated robot, {count} poses along the path")
        ax.plot([], [], color="0.6", label="planned pose")
        what = "simulated (closed loop, exact parameters) over the plan"
    else:
        ax.plot([], [], color="C3", label=f"planned arm, {count} poses along the path")
        ax.plot([], [], color="0.35", label="platform")
        what = "the plan"
    name = "differential drive" if platform == 1 else "car-like platform"
    number = 5 if platform == 1 else 6
    ax.set(xlabel="x (m)", ylabel="y (m)", title=f"Fig. {number}: {name}, {what}")
    ax.title.set_fontsize(10)
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    return _save(fig, path)


@parameters(RESULT, IMAGE, EXACT)
def fig_torques(result, joints, title, path, exact=None):
    """Figs. 7-8, 10-11: wheel or joint torques; with ``exact`` (the exact-parameter run) also
    its torques, dashed, so that the change the parameter errors make can be seen. On the car
    (spec §8) the platform's torques are the drive ``tau_w`` and the steering ``tau_g``.

    Parameters
    ----------
    joints : bool
        The joints' torques (else the platform's).
    title : str
    """
    car = getattr(result, "platform", "diff") == "car"
    if joints:
        names, labels = ("tau_1", "tau_2"), ("shoulder tau_1", "elbow tau_2")
    elif car:
        names, labels = ("tau_w", "tau_g"), ("front-wheel drive tau_w", "steering tau_g")
    else:
        names, labels = ("tau_l", "tau_r"), ("left wheel tau_l", "right wheel tau_r")
    fig, ax = plt.subplots(figsize=(7, 4))
    for k, (n, label) in enumerate(zip(names, labels, strict=True)):
        ax.plot(result.time, result[f"controller.{n}"], color=f"C{k}", label=label)
        if exact is not None:
            ax.plot(
                exact.time,
                exact[f"controller.{n}"],
                "--",
                color=f"C{k}",
                lw=0.9,
                alpha=0.8,
                label=f"{label}, exact",
            )
    ax.set(xlabel="time (s)", ylabel="torque (N m)", title=title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    return _save(fig, path)


@parameters(RESULT, IMAGE, EXACT)
def fig9_errors(result, path, exact=None):
    """Fig. 9: position errors of E and F with parameter errors; with ``exact`` (the
    exact-parameter run) its errors dashed beside them (they vanish as the design says).
    """
    fig, ax = plt.subplots(figsize=(7, 4))
    for k, (n, label) in enumerate(
        (("e_x_E", "e x_E"), ("e_y_E", "e y_E"), ("e_x_F", "e x_F"), ("e_y_F", "e y_F"))
    ):
        ax.plot(result.time, 1e3 * result[f"controller.{n}"], color=f"C{k}", label=label)
        if exact is not None:
            ax.plot(exact.time, 1e3 * exact[f"controller.{n}"], "--", color=f"C{k}", lw=0.8, alpha=0.7)
    if exact is not None:
        ax.plot([], [], "--", color="0.4", lw=0.8, label="exact parameters")
    ax.set(
        xlabel="time (s)",
        ylabel="error (mm)",
        title="Fig. 9: position errors with 3-5 % parameter errors" + (" (dashed: exact)" if exact else ""),
    )
    ax.grid(True, alpha=0.3)
    ax.legend()
    return _save(fig, path)


@parameters(IMAGE)
def fig_error_vs_design(result, path, axes, design_response):
    """Each axis of e(t) with exact parameters and python-control's designed response from the
    same e(0), e_dot(0): the curves lie on each other; the gap (right axis) is the sample and hold.

    Parameters
    ----------
    result : mobman.scenario.result.Result
        The run with exact estimates.
    axes : sequence of str
        The designed axes, in the order of ``result.errors()``
        (:data:`mobman.analysis.design.PLATFORM_AXES`).
    design_response : callable
        ``design_response(t, e0, e_dot0)``: the designed error from ``e(0) = e0``,
        ``e_dot(0) = e_dot0`` at the times ``t``
        (:func:`mobman.analysis.design.design_response`).
    """
    e = result.errors()
    t = result.time
    rates = np.gradient(e, t[1] - t[0], axis=0)
    fig, (ax, gap) = plt.subplots(1, 2, figsize=(10, 4))
    for i, axis in enumerate(axes):
        want = design_response(t, e[0, i], rates[0, i])
        ax.plot(t, 1e3 * e[:, i], color=f"C{i}", label=f"e {axis}")
        ax.plot(t, 1e3 * want, ":", color="k", lw=0.8)
        gap.semilogy(t, np.abs(e[:, i] - want) + 1e-16, color=f"C{i}", label=axis)
    ax.plot([], [], ":", color="k", label="designed response")
    ax.set(xlim=(0, 2), xlabel="time (s)", ylabel="error (mm)", title="errors, exact parameters")
    gap.axhline(1e-4, color="C3", lw=0.8, ls="--", label="1e-4 m")
    gap.set(xlabel="time (s)", ylabel="|e - design| (m)", title="gap to python-control's design")
    for a in (ax, gap):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    return _save(fig, path)


#: The window of the constraint figure's maxima (s): the residual is rounding noise, a sample
#: at a time would fill the plot as a solid band.
CONSTRAINT_WINDOW = 0.04


def window_maxima(t, values, window):
    """``(start times, maxima)`` of ``values`` over consecutive windows of ``window`` s.

    Parameters
    ----------
    t : numpy.ndarray
    values : numpy.ndarray
    window : float
        The window (s).

    Returns
    -------
    tuple of numpy.ndarray
    """
    n = max(1, round(window / (t[1] - t[0])))
    count = -(-len(values) // n)
    padded = np.full(count * n, -np.inf)
    padded[: len(values)] = values
    return t[::n], padded.reshape(count, n).max(axis=1)


@parameters(IMAGE)
def fig_constraint(exact, with_errors, path):
    """The nonholonomic constraint's residual ``|A(q) q_dot|`` in both runs, against 1e-12 m/s.

    Parameters
    ----------
    exact, with_errors : mobman.scenario.result.Result
        The two runs.
    """
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for r, label, style in ((exact, "exact parameters", "-"), (with_errors, "3-5 % errors", "--")):
        t, peak = window_maxima(r.time, np.abs(r["plant.constraint_residual"]), CONSTRAINT_WINDOW)
        ax.semilogy(t, np.maximum(peak, 1e-20), style, lw=1.2, drawstyle="steps-post", label=label)
    ax.axhline(1e-12, color="C3", ls=":", lw=1.0, label="1e-12 m/s")
    ax.text(
        0.01,
        0.03,
        f"largest |A q_dot| in each {1e3 * CONSTRAINT_WINDOW:g} ms",
        transform=ax.transAxes,
        fontsize=8,
    )
    ax.set(xlabel="time (s)", ylabel="|A(q) q_dot| (m/s)", title="the nonholonomic constraint holds")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)
