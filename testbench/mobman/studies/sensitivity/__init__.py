"""Sensitivity of the closed loop to the controller's parameter errors (spec §2, §5, §6): the
regression study (:mod:`~mobman.studies.sensitivity.study`), its baseline and checks
(:mod:`~mobman.studies.sensitivity.baseline`) and the command
(:mod:`~mobman.studies.sensitivity.command`), re-exported here."""

from mobman.studies.sensitivity.baseline import (
    BASELINE,
    DEFAULT_TOLERANCES,
    band,
    check_lines,
    checks,
    compare,
    junit_cases,
    load_baseline,
    write_baseline,
    write_global_baseline,
)
from mobman.studies.sensitivity.command import BASELINE_METHODS, DEFAULT_SAMPLES, baseline_study, command
from mobman.studies.sensitivity.study import (
    LEVELS,
    distribution,
    format_study,
    part,
    study,
    tasks_monte_carlo,
    tasks_one_at_a_time,
)

__all__ = [
    "BASELINE",
    "BASELINE_METHODS",
    "DEFAULT_SAMPLES",
    "DEFAULT_TOLERANCES",
    "LEVELS",
    "band",
    "baseline_study",
    "check_lines",
    "checks",
    "command",
    "compare",
    "distribution",
    "format_study",
    "junit_cases",
    "load_baseline",
    "part",
    "study",
    "tasks_monte_carlo",
    "tasks_one_at_a_time",
    "write_baseline",
    "write_global_baseline",
]
