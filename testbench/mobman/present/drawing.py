"""The drawing of the model's frames and angles (``documentation/frames.svg`` of every FMU) and
its icon (``model.png`` / ``terminalsAndIcons/icon.png``), from the model's default geometry: the
differential drive (``frames.svg``, ``model.png``) and the car-like platform of the car FMUs
(``car_frames.svg``, ``car_model.png``).

``python -m mobman.drawing --out fmu/common/assets`` (``make drawings``) writes the checked-in
copies the packager puts in each ``.fmu``.

"""

import argparse
import math
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

matplotlib.use("Agg")


# spec §1's default geometry (m) and a pose that shows every angle.
L_G, L_1, L_2, B, R = 0.25, 0.30, 0.35, 0.30, 0.10


PHI, THETA_1, THETA_2 = math.radians(25), math.radians(40), math.radians(-55)


PLATE = (0.5, 0.3)


# spec §8's car: wheelbase l (F to the rear axle), look-ahead d_look, and a steering angle.
L_CAR, D_LOOK, GAMMA = 0.50, 0.12, math.radians(-35)


# The car's arm is drawn turned further, so that its angles and the fork's stand apart.
THETA_1_CAR, THETA_2_CAR = math.radians(75), math.radians(-80)


def _pose():
    """Points of the drawing: G (axle midpoint), F (arm base), the elbow and E (end effector)."""
    heading = np.array([math.cos(PHI), math.sin(PHI)])
    g = np.array([0.35, 0.30])
    f = g + L_G * heading
    elbow = f + L_1 * np.array([math.cos(PHI + THETA_1), math.sin(PHI + THETA_1)])
    e = elbow + L_2 * np.array([math.cos(PHI + THETA_1 + THETA_2), math.sin(PHI + THETA_1 + THETA_2)])
    return g, f, elbow, e, heading


def _robot(ax, labels):
    g, f, elbow, e, heading = _pose()
    left = np.array([-heading[1], heading[0]])
    centre = g + (PLATE[0] / 2 - 0.1) * heading
    corners = [
        centre + sx * PLATE[0] / 2 * heading + sy * PLATE[1] / 2 * left
        for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1))
    ]
    ax.plot(*np.array(corners).T, color="0.3", lw=1.2)
    for side in (1, -1):
        w = g + side * B / 2 * left
        ax.plot(*np.array([w - R * heading, w + R * heading]).T, color="k", lw=4, solid_capstyle="butt")
    ax.plot(*np.array([f, elbow, e]).T, "-o", color="#c0392b", lw=2.5, ms=5)
    if not labels:
        return
    for p, name, off in (
        (g, "G", (-0.07, -0.02)),
        (f, "F", (0.02, -0.05)),
        (elbow, "", (0, 0)),
        (e, "E", (0.02, 0.01)),
    ):
        if name:
            ax.annotate(name, p, xytext=p + np.array(off), fontsize=12, weight="bold")
    # Lengths.
    ax.plot(*g, "o", color="0.3", ms=4)
    ax.plot(*np.array([g, f]).T, color="0.3", lw=1)
    ax.annotate("l_G", (g + f) / 2 - 0.07 * left, fontsize=10, color="0.2")
    ax.annotate("l₁", (f + elbow) / 2 - 0.05 * left, fontsize=11, color="#c0392b")
    ax.annotate("l₂", (elbow + e) / 2 + 0.03 * left, fontsize=11, color="#c0392b")
    ax.annotate("b", g + B / 2 * left + 0.03 * heading, fontsize=10, color="0.2")
    # The heading phi from the world x axis, at G; theta_1 from the heading, at F; theta_2 from
    # the upper arm, at the elbow.
    _angle(ax, g, 0.0, PHI, 0.16, "φ")
    _angle(ax, f, PHI, THETA_1, 0.12, "θ₁")
    _angle(ax, elbow, PHI + THETA_1, THETA_2, 0.10, "θ₂")
    ax.plot(*np.array([f, f + 0.5 * heading]).T, "--", color="0.5", lw=0.8)


def _car_pose():
    """Points of the car drawing: the rear axle's midpoint, G, F (front wheel, steering axis, arm
    base), the elbow, E and the look-ahead point P."""
    heading = np.array([math.cos(PHI), math.sin(PHI)])
    rear = np.array([0.2, 0.2])
    f = rear + L_CAR * heading
    g = f - L_G * heading
    a1, a2 = PHI + THETA_1_CAR, PHI + THETA_1_CAR + THETA_2_CAR
    elbow = f + L_1 * np.array([math.cos(a1), math.sin(a1)])
    e = elbow + L_2 * np.array([math.cos(a2), math.sin(a2)])
    beta = PHI + GAMMA
    p = f + D_LOOK * np.array([math.cos(beta), math.sin(beta)])
    return rear, g, f, elbow, e, p, heading


def _angle(ax, centre, start, extent, radius, name):
    a = np.linspace(start, start + extent, 30)
    ax.plot(centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a), color="#2c7fb8", lw=1)
    ax.plot(
        *np.array([centre, centre + (radius + 0.06) * np.array([math.cos(start), math.sin(start)])]).T,
        ":",
        color="#2c7fb8",
        lw=1,
    )
    m = start + extent / 2
    ax.annotate(
        name, centre + (radius + 0.03) * np.array([math.cos(m), math.sin(m)]), fontsize=12, color="#2c7fb8"
    )


def _car_robot(ax, labels):
    rear, g, f, elbow, e, p, heading = _car_pose()
    left = np.array([-heading[1], heading[0]])
    corners = [
        c + sy * PLATE[1] / 2 * left
        for c, sy in (
            (rear - 0.05 * heading, -1),
            (f + 0.05 * heading, -1),
            (f + 0.05 * heading, 1),
            (rear - 0.05 * heading, 1),
            (rear - 0.05 * heading, -1),
        )
    ]
    ax.plot(*np.array(corners).T, color="0.3", lw=1.2)
    for side in (1, -1):
        w = rear + side * B / 2 * left
        ax.plot(*np.array([w - R * heading, w + R * heading]).T, color="k", lw=4, solid_capstyle="butt")
    beta = PHI + GAMMA
    u = np.array([math.cos(beta), math.sin(beta)])
    ax.plot(*np.array([f - R * u, f + R * u]).T, color="k", lw=4, solid_capstyle="butt")
    ax.plot(*np.array([f, elbow, e]).T, "-o", color="#c0392b", lw=2.5, ms=5)
    ax.plot(*p, "o", color="#27ae60", ms=5)
    if not labels:
        return
    for q, name, off in (
        (rear, "", (0, 0)),
        (g, "G", (-0.02, -0.07)),
        (f, "F", (0.03, -0.06)),
        (e, "E", (0.02, 0.01)),
        (p, "P", (0.02, -0.04)),
    ):
        if name:
            ax.annotate(name, q, xytext=q + np.array(off), fontsize=12, weight="bold")
    ax.plot(*rear, "o", color="0.3", ms=4)
    ax.plot(*g, "o", color="0.3", ms=4)
    ax.plot(*np.array([rear, f]).T, color="0.3", lw=1)
    ax.annotate("l", (rear + g) / 2 - 0.06 * left, fontsize=11, color="0.2")
    ax.annotate("l_G", (g + f) / 2 - 0.07 * left, fontsize=10, color="0.2")
    ax.annotate("d", (f + p) / 2 - 0.06 * left, fontsize=10, color="#27ae60")
    ax.annotate("l₁", (f + elbow) / 2 + np.array([0.03, 0.0]), fontsize=11, color="#c0392b")
    ax.annotate("l₂", (elbow + e) / 2 + 0.03 * left, fontsize=11, color="#c0392b")
    # phi from the world x axis at the rear axle; gamma from the heading at F (beta = phi +
    # gamma the direction the front wheel rolls); theta_1 from the heading; theta_2 from the
    # upper arm.
    _angle(ax, rear, 0.0, PHI, 0.16, "φ")
    _angle(ax, f, PHI, GAMMA, 0.2, "\N{GREEK SMALL LETTER GAMMA}")
    _angle(ax, f, PHI, THETA_1_CAR, 0.12, "θ₁")
    _angle(ax, elbow, PHI + THETA_1_CAR, THETA_2_CAR, 0.10, "θ₂")
    ax.plot(*np.array([f, f + 0.35 * heading]).T, "--", color="0.5", lw=0.8)
    ax.plot(*np.array([f, f + 0.3 * u]).T, ":", color="#27ae60", lw=0.8)


def _axes(ax):
    ax.annotate("", xy=(0.45, 0), xytext=(0, 0), arrowprops={"arrowstyle": "->"})
    ax.annotate("", xy=(0, 0.45), xytext=(0, 0), arrowprops={"arrowstyle": "->"})
    ax.annotate("x", (0.46, -0.02), fontsize=12)
    ax.annotate("y", (-0.04, 0.46), fontsize=12)


def frames_svg(path, car=False):
    """The frames and angles: world axes x, y; the platform's heading phi; the arm's angles
    theta_1 (from the heading) and theta_2 (from the upper arm); the lengths. ``car``: the
    car-like platform, with the steering angle gamma, the wheelbase l and the look-ahead point P.

    Parameters
    ----------
    path : str or path-like
        The SVG written.
    car : bool

    Returns
    -------
    pathlib.Path
    """
    plt.rcParams["svg.fonttype"] = "none"  # labels stay text (searchable, selectable)
    plt.rcParams["svg.hashsalt"] = "mobman"
    fig, ax = plt.subplots(figsize=(6, 5))
    _axes(ax)
    (_car_robot if car else _robot)(ax, labels=True)
    ax.set_aspect("equal")
    ax.set(xlim=(-0.1, 1.25), ylim=(-0.1, 1.05))
    ax.axis("off")
    what = "car-like mobile manipulator" if car else "mobile manipulator"
    ax.set_title(f"{what}: frames, angles and lengths (default geometry)", fontsize=10)
    fig.savefig(path, format="svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)
    return path


def icon_png(path, size=256, car=False):
    """The icon: the robot alone, square.

    Parameters
    ----------
    path : str or path-like
        The PNG written.
    size : int
        Its side (px).
    car : bool

    Returns
    -------
    pathlib.Path
    """
    fig = plt.figure(figsize=(size / 100, size / 100), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    if car:
        _car_robot(ax, labels=False)
        rear, _, _, _, e, _, _ = _car_pose()
        c = (rear + e) / 2
    else:
        _robot(ax, labels=False)
        g, _, _, e, _ = _pose()
        c = (g + e) / 2
    ax.set(xlim=(c[0] - 0.45, c[0] + 0.45), ylim=(c[1] - 0.45, c[1] + 0.45))
    ax.set_aspect("equal")
    ax.axis("off")
    fig.savefig(path, dpi=100, metadata={"Software": None})
    plt.close(fig)
    return path


def main(argv=None):
    """``python -m mobman.drawing [--out DIR]``: writes the drawings and icons the ``.fmu`` files carry.

    Parameters
    ----------
    argv : list of str, optional
    """
    p = argparse.ArgumentParser(description="the FMUs' drawing (frames.svg) and icon (model.png)")
    p.add_argument("--out", default="fmu/common/assets", help="directory (default: fmu/common/assets)")
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    made = [frames_svg(out / "frames.svg"), icon_png(out / "model.png")]
    made += [frames_svg(out / "car_frames.svg", car=True), icon_png(out / "car_model.png", car=True)]
    for m in made:
        print(f"wrote {m}")


if __name__ == "__main__":
    main()
