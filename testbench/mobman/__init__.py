"""Test-bench of the mobman FMUs: co-simulation master, paper figures, poles, sensitivity.

The usual entry point is :class:`mobman.scenario.master.ClosedLoop`::

    from mobman import ClosedLoop
    loop = ClosedLoop()                  # dist/*.fmu, spec §2 scenario, 1 ms
    result = loop.run(stop_time=8.0)     # NumPy structured array, one field per signal
    car = ClosedLoop(platform="car")     # the car-like platform's loop (spec §8)

and :func:`mobman.analysis.identification.identify` estimates the plant's parameters from a
logged run (``from mobman import identify``).

The package is in layers, each importing only those below it (``make lint`` checks this):
:mod:`mobman.cli` parses the command line; :mod:`mobman.report` puts everything on one page;
:mod:`mobman.studies` runs many closed loops (sensitivity, global sensitivity, robustness);
:mod:`mobman.analysis` linearizes and measures poles; :mod:`mobman.scenario` is the paper's
case (its facts, the master, the SSP, the runs the commands make); :mod:`mobman.fmi` finds,
loads and calls FMUs and :mod:`mobman.present` draws, both on :mod:`mobman.core`.

"spec §N" in these docstrings is section N of the project's specification,
``docs/specification.md`` in the repository.
"""

from mobman.fmi.description import find_fmus
from mobman.fmi.instance import FmuError, FmuInstance
from mobman.scenario.facts import initial_offset, paper_relative_errors, parameter_error_set, parameter_names
from mobman.scenario.master import ClosedLoop
from mobman.scenario.result import Result


def __getattr__(name):
    # ``identify`` is loaded when first asked for: its modules (the fits, the SSV writer) cost a
    # command that does not identify a fifth of a second of start-up.
    if name == "identify":
        from mobman.analysis.identification import identify

        return identify
    raise AttributeError(f"module 'mobman' has no attribute {name!r}")


__all__ = [
    "ClosedLoop",
    "FmuError",
    "FmuInstance",
    "Result",
    "find_fmus",
    "identify",
    "initial_offset",
    "paper_relative_errors",
    "parameter_error_set",
    "parameter_names",
]
