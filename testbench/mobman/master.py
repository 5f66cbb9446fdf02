"""The path ``mobman.master`` of earlier releases, kept for scripts: its functions now live in
:mod:`mobman.scenario.master`, :mod:`mobman.scenario.result`."""

from mobman.scenario.master import PLATFORM_CODES, ROLES, ClosedLoop, connections, wiring
from mobman.scenario.result import ERRORS, FIGURES, TORQUES, Result, settled_key, summarize

__all__ = [
    "ERRORS",
    "FIGURES",
    "PLATFORM_CODES",
    "ROLES",
    "TORQUES",
    "ClosedLoop",
    "Result",
    "connections",
    "settled_key",
    "summarize",
    "wiring",
]
