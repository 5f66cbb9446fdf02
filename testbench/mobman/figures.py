"""The paper's figures (SPEC §5) from co-simulation results, as PNG files."""

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from fmpy import simulate_fmu

from mobman.fmu import find_fmus

# Drawing sizes (m): the platform as SPEC §1's 0.5 m x 0.3 m plate (J_0), wheels of radius r.
PLATE = (0.5, 0.3)
WHEEL = 0.10


def plan(platform, fmus=None, interval=0.01, stop_time=6.5):
    """The trajectory FMU alone (``platform`` 1 or 2), sampled every ``interval`` s."""
    paths = fmus if isinstance(fmus, dict) else find_fmus(fmus)
    return simulate_fmu(
        str(paths["trajectory"]),
        start_values={"platform": platform},
        stop_time=stop_time,
        step_size=interval,
        output_interval=interval,
    )


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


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


def _draw_pose(ax, row, platform, geometry, alpha):
    x_f, y_f, phi = row["x_F_d"], row["y_F_d"], row["phi_d"]
    th1, th2 = row["theta_1_d"], row["theta_2_d"]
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
    ax.plot(outline[:, 0], outline[:, 1], color="0.35", lw=0.8, alpha=alpha)
    axle = f - (geometry["l_G"] if platform == 1 else geometry["l"]) * heading
    left = np.array([-math.sin(phi), math.cos(phi)])
    half = geometry["b"] / 2 if platform == 1 else width / 2
    for side in (1, -1):
        w = axle + side * half * left
        seg = np.array([w - WHEEL * heading, w + WHEEL * heading])
        ax.plot(seg[:, 0], seg[:, 1], color="k", lw=2.0, alpha=alpha)
    if platform == 2:
        steer = _rot(phi + row["gamma_d"]) @ np.array([1.0, 0.0])
        seg = np.array([f - WHEEL * steer, f + WHEEL * steer])
        ax.plot(seg[:, 0], seg[:, 1], color="k", lw=2.0, alpha=alpha)
    elbow = f + geometry["l_1"] * np.array([math.cos(phi + th1), math.sin(phi + th1)])
    tip = elbow + geometry["l_2"] * np.array([math.cos(phi + th1 + th2), math.sin(phi + th1 + th2)])
    arm = np.array([f, elbow, tip])
    ax.plot(arm[:, 0], arm[:, 1], "-o", color="C3", lw=1.5, ms=2.5, alpha=alpha)


def fig_snapshots(p, platform, geometry, path, every=0.5):
    """Figs. 5-6: snapshots of the planned motion, drawn to scale, with both paths."""
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.plot(p["x_E_d"], p["y_E_d"], color="C0", lw=1, label="end-effector path")
    ax.plot(p["x_F_d"], p["y_F_d"], "--", color="C1", lw=1, label="path of F")
    t = p["time"]
    marks = [int(i) for i in np.round(np.arange(0.0, min(t[-1], 6.0) + 1e-9, every) / (t[1] - t[0]))]
    for k, i in enumerate(marks):
        _draw_pose(ax, p[i], platform, geometry, alpha=0.35 + 0.65 * k / max(1, len(marks) - 1))
    ax.plot([], [], color="C3", label=f"arm (every {every:.1f} s)")
    ax.plot([], [], color="0.35", label="platform")
    name = "differential drive" if platform == 1 else "car-like"
    number = 5 if platform == 1 else 6
    ax.set(xlabel="x (m)", ylabel="y (m)", title=f"Fig. {number}: motion of the {name} mobile manipulator")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    return _save(fig, path)


def fig_torques(result, joints, title, path):
    """Figs. 7-8, 10-11: wheel or joint torques."""
    names = ("tau_1", "tau_2") if joints else ("tau_l", "tau_r")
    labels = ("shoulder tau_1", "elbow tau_2") if joints else ("left wheel tau_l", "right wheel tau_r")
    fig, ax = plt.subplots(figsize=(7, 4))
    for n, label in zip(names, labels, strict=True):
        ax.plot(result.time, result[f"controller.{n}"], label=label)
    ax.set(xlabel="time (s)", ylabel="torque (N m)", title=title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    return _save(fig, path)


def fig9_errors(result, path):
    """Fig. 9: position errors of E and F with parameter errors."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for n, label in (("e_x_E", "e x_E"), ("e_y_E", "e y_E"), ("e_x_F", "e x_F"), ("e_y_F", "e y_F")):
        ax.plot(result.time, 1e3 * result[f"controller.{n}"], label=label)
    ax.set(
        xlabel="time (s)", ylabel="error (mm)", title="Fig. 9: position errors with 3-5 % parameter errors"
    )
    ax.grid(True, alpha=0.3)
    ax.legend()
    return _save(fig, path)


def pole_zero(report, path):
    """Pole-zero map: the design, the sample-and-hold prediction and the measured poles."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    lin = np.concatenate([x["poles"] for x in report["linearized"]])
    ident = np.ravel(report["identified"])
    ax.plot(lin.real, lin.imag, "o", mfc="none", label="linearized through FMU states")
    ax.plot(ident.real, ident.imag, "s", mfc="none", label="identified from e(t)")
    ax.plot(report["sampled"].real, report["sampled"].imag, "+", ms=12, label="design under sample and hold")
    d = report["design"]["poles"]
    ax.plot(d.real, d.imag, "x", ms=12, color="k", label="design (python-control)")
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set(xlabel="Re (1/s)", ylabel="Im (1/s)", title="Closed-loop error poles")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)
