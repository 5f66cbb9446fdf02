"""The figures of the paper, the car-like platform, the analyses and the animation, as PNG and
GIF files; each submodule's public functions re-exported here (``figures.fig4_paths``)."""

from mobman.present.figures.analysis import fig_identification_noise, fig_robustness, pole_zero
from mobman.present.figures.animation import ANIMATION_DPI, ANIMATION_PIXELS, animate
from mobman.present.figures.car import fig_car_errors, fig_car_paths, fig_car_steering
from mobman.present.figures.common import EXACT, IMAGE, PLAN, PLATE, RESULT, WHEEL
from mobman.present.figures.paper import (
    CONSTRAINT_WINDOW,
    fig4_paths,
    fig9_errors,
    fig_constraint,
    fig_error_vs_design,
    fig_snapshots,
    fig_torques,
    planned_pose,
    simulated_pose,
    snapshot_indices,
    window_maxima,
)

__all__ = [
    "ANIMATION_DPI",
    "ANIMATION_PIXELS",
    "CONSTRAINT_WINDOW",
    "EXACT",
    "IMAGE",
    "PLAN",
    "PLATE",
    "RESULT",
    "WHEEL",
    "animate",
    "fig4_paths",
    "fig9_errors",
    "fig_car_errors",
    "fig_car_paths",
    "fig_car_steering",
    "fig_constraint",
    "fig_error_vs_design",
    "fig_identification_noise",
    "fig_robustness",
    "fig_snapshots",
    "fig_torques",
    "planned_pose",
    "pole_zero",
    "simulated_pose",
    "snapshot_indices",
    "window_maxima",
]
