"""Test-bench of the mobman FMUs: co-simulation master, paper figures, poles, sensitivity.

The usual entry point is :class:`mobman.master.ClosedLoop`::

    from mobman import ClosedLoop
    loop = ClosedLoop()                  # dist/*.fmu, spec §2 scenario, 1 ms
    result = loop.run(stop_time=8.0)     # NumPy structured array, one field per signal
    car = ClosedLoop(platform="car")     # the car-like platform's loop (spec §8)

"spec §N" in these docstrings is section N of the project's specification,
``docs/specification.md`` in the repository.
"""

from mobman.fmu import FmuError, FmuInstance, find_fmus
from mobman.master import ClosedLoop, Result
from mobman.scenario import (
    initial_offset,
    paper_relative_errors,
    parameter_error_set,
    parameter_names,
)

__all__ = [
    "ClosedLoop",
    "FmuError",
    "FmuInstance",
    "Result",
    "find_fmus",
    "initial_offset",
    "paper_relative_errors",
    "parameter_error_set",
    "parameter_names",
]
