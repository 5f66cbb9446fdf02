"""The paper's case: the facts of spec §2 (:mod:`mobman.scenario.facts`, re-exported here), the
closed loop's master and its result, the loop as an SSP package and in other engines, the
planner alone, the runs the commands make and the independent reference results."""

from mobman.scenario.facts import (
    PLATFORMS,
    SCENARIO_FILE,
    configuration_names,
    initial_offset,
    look_ahead,
    nominal_parameters,
    paper_relative_errors,
    parameter_error_set,
    parameter_names,
    plant_start_names,
    scenario,
)

__all__ = [
    "PLATFORMS",
    "SCENARIO_FILE",
    "configuration_names",
    "initial_offset",
    "look_ahead",
    "nominal_parameters",
    "paper_relative_errors",
    "parameter_error_set",
    "parameter_names",
    "plant_start_names",
    "scenario",
]
