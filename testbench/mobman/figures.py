"""The paper's figures (spec §5) from co-simulation results, as PNG files."""

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from fmpy import simulate_fmu

from mobman._docstrings import FMUS, PLATFORM, parameters
from mobman.fmu import find_fmus

#: The exact run beside a run with errors.
EXACT = """\
exact : mobman.master.Result, optional
    The run with exact estimates, drawn dashed beside it.
"""

#: Where a figure goes.
IMAGE = """\
path : str or path-like
    The image written.
"""

#: A run, as the figures of one take it.
RESULT = """\
result : mobman.master.Result
    A closed-loop run.
"""

#: A plan, as most figures take it.
PLAN = """\
p : dict
    A :func:`plan`.
"""

# Drawing sizes (m): the platform as spec §1's 0.5 m x 0.3 m plate (J_0), wheels of radius r.
PLATE = (0.5, 0.3)
WHEEL = 0.10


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


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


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


def _rot(phi):
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[c, -s], [s, c]])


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
        The trajectory's geometry parameters (:func:`mobman.runs.geometry`).
    count : int
    simulated : mobman.master.Result, optional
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
def pole_zero(report, path, title="Closed-loop error poles"):
    """Pole-zero map: the design, the sample-and-hold prediction and the measured poles; the
    legend below the axes, clear of the poles.

    Parameters
    ----------
    report : dict
        A :func:`mobman.poles.pole_report`.
    title : str
    """
    fig, ax = plt.subplots(figsize=(6.5, 5.5))
    lin = np.concatenate([x["poles"] for x in report["linearized"]])
    ident = np.ravel(report["identified"])
    ax.plot(lin.real, lin.imag, "o", mfc="none", label="linearized through FMU states")
    ax.plot(ident.real, ident.imag, "s", mfc="none", label="identified from e(t)")
    ax.plot(report["sampled"].real, report["sampled"].imag, "+", ms=12, label="design under sample and hold")
    d = report["design"]["poles"]
    ax.plot(d.real, d.imag, "x", ms=12, color="k", label="design (python-control)")
    ax.axvline(0.0, color="0.5", lw=0.8)
    # One scale on both axes: unequal ones make a tiny imaginary part look like an oscillation.
    ax.set_aspect("equal", adjustable="datalim")
    ax.set(xlabel="Re (1/s)", ylabel="Im (1/s)", title=title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    return _save(fig, path)


#: The animations' size: ``ANIMATION_PIXELS`` square at ``ANIMATION_DPI``.
ANIMATION_PIXELS, ANIMATION_DPI = 840, 120


@parameters(RESULT, IMAGE)
def animate(result, plan_p, geometry, path, fps=10, every=0.1):
    """A GIF of the simulated robot (a closed-loop result, either platform) over its plan:
    one frame every ``every`` s of simulated time, played at ``fps`` frames per second.

    Parameters
    ----------
    plan_p : dict
        Its :func:`plan`.
    geometry : dict
    fps : int
    every : float
        Simulated seconds per frame.
    """
    platform = 2 if getattr(result, "platform", "diff") == "car" else 1
    from matplotlib.animation import FuncAnimation, PillowWriter

    fig, ax = plt.subplots(figsize=(ANIMATION_PIXELS / ANIMATION_DPI,) * 2)
    h = result.time[1] - result.time[0]
    stride = max(1, round(every / h))
    frames = list(range(0, len(result.time), stride))
    pad = 0.6
    xs = np.concatenate([plan_p["x_E_d"], plan_p["x_F_d"]])
    ys = np.concatenate([plan_p["y_E_d"], plan_p["y_F_d"]])
    limits = (xs.min() - pad, xs.max() + pad, ys.min() - pad, ys.max() + pad)

    def draw(k):
        ax.clear()
        ax.plot(plan_p["x_E_d"], plan_p["y_E_d"], color="C0", lw=0.8)
        ax.plot(plan_p["x_F_d"], plan_p["y_F_d"], "--", color="C1", lw=0.8)
        ax.plot(result["plant.x_E"][: k + 1], result["plant.y_E"][: k + 1], color="C3", lw=1.2)
        _draw_pose(ax, simulated_pose(result, k), platform, geometry, alpha=1.0)
        ax.set(xlim=limits[:2], ylim=limits[2:], xlabel="x (m)", ylabel="y (m)")
        ax.set_aspect("equal")
        ax.grid(True, alpha=0.3)
        ax.set_title(f"simulated robot, t = {result.time[k]:.1f} s", fontsize=10)

    anim = FuncAnimation(fig, draw, frames=frames)
    anim.save(path, writer=PillowWriter(fps=fps), dpi=ANIMATION_DPI)
    plt.close(fig)
    return path


@parameters(IMAGE)
def fig_error_vs_design(result, path):
    """Each axis of e(t) with exact parameters and python-control's designed response from the
    same e(0), e_dot(0): the curves lie on each other; the gap (right axis) is the sample and hold.

    Parameters
    ----------
    result : mobman.master.Result
        The run with exact estimates.
    """
    from mobman.poles import PLATFORM_AXES, design_response

    e = result.errors()
    t = result.time
    rates = np.gradient(e, t[1] - t[0], axis=0)
    fig, (ax, gap) = plt.subplots(1, 2, figsize=(10, 4))
    for i, axis in enumerate(PLATFORM_AXES[getattr(result, "platform", "diff")]):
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
    """The nonholonomic constraint's residual |A(q) q_dot| in both runs, against 1e-12 m/s.

    Parameters
    ----------
    exact, with_errors : mobman.master.Result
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


# ---- the car-like closed loop (spec §8) -------------------------------------------------------


def _look_ahead_points(x, y, beta, d):
    return x + d * np.cos(beta), y + d * np.sin(beta)


@parameters(RESULT, IMAGE)
def fig_car_paths(result, d_look, path):
    """The car-like loop's paths: E, the look-ahead point P and F, planned and simulated.

    Parameters
    ----------
    d_look : float
        The look-ahead distance (m).
    """
    fig, ax = plt.subplots(figsize=(7, 7))
    r = result
    p_d = _look_ahead_points(r["trajectory.x_F_d"], r["trajectory.y_F_d"], r["trajectory.beta_d"], d_look)
    p = _look_ahead_points(r["plant.x_F"], r["plant.y_F"], r["plant.phi"] + r["plant.gamma"], d_look)
    for (xd, yd), (x, y), label, k in (
        ((r["trajectory.x_E_d"], r["trajectory.y_E_d"]), (r["plant.x_E"], r["plant.y_E"]), "E", 0),
        (p_d, p, f"P (d_look = {d_look:g} m)", 2),
        ((r["trajectory.x_F_d"], r["trajectory.y_F_d"]), (r["plant.x_F"], r["plant.y_F"]), "F", 1),
    ):
        ax.plot(xd, yd, ":", color=f"C{k}", lw=1.5, label=f"{label}, plan")
        ax.plot(x, y, color=f"C{k}", lw=0.9, label=f"{label}, simulated")
        ax.plot(x[0], y[0], "o", color=f"C{k}", ms=4)
    ax.set(
        xlabel="x (m)", ylabel="y (m)", title="car-like closed loop: paths of E, P and F (exact parameters)"
    )
    ax.title.set_fontsize(10)
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)


@parameters(RESULT, IMAGE, EXACT)
def fig_car_errors(result, path, exact=None):
    """The car-like loop's errors: ``e_E`` and ``e_P`` (designed) and ``e_F`` (reported, the
    fork's internal dynamics); with ``exact`` its designed errors dashed beside them.
    """
    fig, (ax, base) = plt.subplots(1, 2, figsize=(11, 4))
    for k, n in enumerate(("e_x_E", "e_y_E", "e_x_P", "e_y_P")):
        ax.plot(result.time, 1e3 * result[f"controller.{n}"], color=f"C{k}", label=n.replace("_", " ", 1))
        if exact is not None:
            ax.plot(exact.time, 1e3 * exact[f"controller.{n}"], "--", color=f"C{k}", lw=0.8, alpha=0.7)
    for k, n in enumerate(("e_x_F", "e_y_F")):
        base.semilogy(
            result.time, np.abs(result[f"controller.{n}"]) + 1e-16, color=f"C{k + 4}", label=f"|{n}|"
        )
        if exact is not None:
            base.semilogy(
                exact.time, np.abs(exact[f"controller.{n}"]) + 1e-16, "--", color=f"C{k + 4}", lw=0.8
            )
    case = "3-5 % parameter errors" if exact is not None else "exact parameters"
    if exact is not None:
        ax.plot([], [], "--", color="0.4", lw=0.8, label="exact parameters")
    ax.set(xlabel="time (s)", ylabel="error (mm)", title=f"designed errors e_E, e_P, {case}")
    base.axhline(2e-5, color="C3", ls=":", lw=0.8, label="2e-5 m")
    base.set(xlabel="time (s)", ylabel="|e_F| (m)", title="F's error (internal dynamics, reported)")
    for a in (ax, base):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    return _save(fig, path)


@parameters(RESULT, IMAGE)
def fig_car_steering(result, path):
    """The steering angle through the cusp and ``det J`` (spec §8: gamma passes -90 deg while
    det J, which does not depend on it, stays away from 0).
    """
    fig, (ax, det) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    ax.plot(result.time, np.degrees(result["plant.gamma"]), label="gamma (plant)")
    ax.plot(
        result.time,
        np.degrees(np.unwrap(result["trajectory.beta_d"] - result["trajectory.phi_d"])),
        ":",
        label="beta_d - phi_d (plan)",
    )
    ax.axhline(-90.0, color="0.5", lw=0.8)
    # The cusp: where the plan's signed steering angle in (-90, 90] jumps.
    for k in np.nonzero(np.abs(np.diff(result["trajectory.gamma_d"])) > 1.0)[0]:
        for a in (ax, det):
            a.axvline(result.time[k], color="C3", ls=":", lw=0.8)
        ax.annotate("cusp", (result.time[k], -170.0), xytext=(4, 0), textcoords="offset points", color="C3")
    ax.set(ylabel="steering angle (deg)", title="car-like closed loop: steering through the cusp")
    det.plot(result.time, result["controller.det_J"], color="C2", label="det J")
    det.axhline(0.0, color="0.5", lw=0.8)
    det.set(xlabel="time (s)", ylabel="det J (m4)")
    for a in (ax, det):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    return _save(fig, path)


def fig_robustness(result, traces, path):
    """The robustness study on one figure: left, the largest error over time of the worst
    estimates beside the exact run, the paper's 3-5 % set and the Monte Carlo envelope; right,
    the frozen-time error dynamics' largest real part along the motion against the design.

    Parameters
    ----------
    result : dict
        A :func:`mobman.robustness.study` result.
    traces : dict
        Its :func:`mobman.robustness.trajectories`.
    path : str or path-like
        The PNG to write.

    Returns
    -------
    path
    """
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    t = traces["time"]
    mc = traces["monte_carlo"]
    left.fill_between(
        t, mc["low"], mc["high"], color="0.8", label=f"Monte Carlo envelope ({mc['samples']} points)"
    )
    left.semilogy(t, traces["exact"], "k", lw=0.8, label="exact estimates")
    left.semilogy(t, traces["paper_set"], "C0", label="paper's 3-5 % set")
    for k, (name, trace) in enumerate(traces["worst"].items()):
        left.semilogy(t, trace, f"C{k + 1}", lw=1.0, label=f"worst of {name}")
    margin = result.get("margin")
    if margin:
        left.hlines(
            margin["max_error"], 1.5, t[-1], color="C3", ls=":", lw=0.8, label="specification after 1.5 s"
        )
    left.axvline(1.5, color="0.5", ls=":", lw=0.8)
    left.set_xlabel("t (s)")
    left.set_ylabel("max |e_i| (m)")
    left.set_title(f"Worst case over ±{100 * result['box']:g} % ({result['platform']})")
    left.legend(fontsize=7)
    ft = result["frozen_time"]
    times = [e["t"] for e in ft]
    right.plot(times, [e["max_real"] for e in ft], "o-C3", label="worst estimate of the largest error")
    right.plot(times, [e["exact_max_real"] for e in ft], "s-k", ms=3, lw=0.8, label="exact estimates")
    right.axhline(ft[0]["design_max_real"], color="C0", ls="--", label="design")
    right.set_xlabel("t (s)")
    right.set_ylabel("largest real part (1/s)")
    right.set_title("Frozen-time error dynamics along the motion")
    right.legend(fontsize=7)
    return _save(fig, path)
