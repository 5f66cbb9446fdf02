"""The path ``mobman.linearize`` of earlier releases, kept for scripts: its functions now live in
:mod:`mobman.analysis.linearize`, :mod:`mobman.analysis.transition`, :mod:`mobman.analysis.exact`."""

from mobman.analysis.exact import ALONG, EXACT_REPORT, exact_report, exact_report_json, format_exact_report
from mobman.analysis.linearize import TORQUES, Linearizer, require_fmi2
from mobman.analysis.transition import (
    FROZEN,
    OPERATIONAL,
    OPERATIONAL_RATES,
    axis_poles,
    designed_rest_polynomial,
    frozen_time,
    rest_poles,
    transition,
    transition_poles,
)

__all__ = [
    "ALONG",
    "EXACT_REPORT",
    "FROZEN",
    "OPERATIONAL",
    "OPERATIONAL_RATES",
    "TORQUES",
    "Linearizer",
    "axis_poles",
    "designed_rest_polynomial",
    "exact_report",
    "exact_report_json",
    "format_exact_report",
    "frozen_time",
    "require_fmi2",
    "rest_poles",
    "transition",
    "transition_poles",
]
