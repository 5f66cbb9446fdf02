"""Robustness of the closed loop to the controller's estimate errors (``mobman robustness``):
the worst case over a box (:mod:`~mobman.studies.robustness.search`), the margin where the
specification breaks (:mod:`~mobman.studies.robustness.margin`), the study that puts them
together with the frozen-time error dynamics (:mod:`~mobman.studies.robustness.study`), its
baseline and check (:mod:`~mobman.studies.robustness.baseline`) and the command
(:mod:`~mobman.studies.robustness.command`), re-exported here."""

from mobman.studies.robustness.baseline import (
    BANDS,
    DEFAULTS,
    SETTINGS,
    checks,
    load_baseline,
    settings,
    write_baseline,
)
from mobman.studies.robustness.command import command, format_study, plot, trajectories
from mobman.studies.robustness.margin import margin
from mobman.studies.robustness.search import (
    CRITERIA,
    END_ERROR,
    MAX_ERROR,
    SEARCH,
    Evaluator,
    figure_value,
    label,
    search,
    uniform_points,
    vertices,
    violation,
    worst_case,
)
from mobman.studies.robustness.study import study

__all__ = [
    "BANDS",
    "CRITERIA",
    "DEFAULTS",
    "END_ERROR",
    "MAX_ERROR",
    "SEARCH",
    "SETTINGS",
    "Evaluator",
    "checks",
    "command",
    "figure_value",
    "format_study",
    "label",
    "load_baseline",
    "margin",
    "plot",
    "search",
    "settings",
    "study",
    "trajectories",
    "uniform_points",
    "vertices",
    "violation",
    "worst_case",
    "write_baseline",
]
