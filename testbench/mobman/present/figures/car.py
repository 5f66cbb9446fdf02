"""The car-like platform's figures (spec §8) from co-simulation results, as PNG files."""

import matplotlib.pyplot as plt
import numpy as np

from mobman.core.docstrings import parameters
from mobman.present.figures.common import EXACT, IMAGE, RESULT, _save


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
