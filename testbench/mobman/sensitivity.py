"""The path ``mobman.sensitivity`` of earlier releases, kept for scripts: its functions now live in
:mod:`mobman.studies.sensitivity`, :func:`~mobman.scenario.facts.nominal_parameters` in
:mod:`mobman.scenario.facts` and :func:`~mobman.studies.runner.exact_run` in
:mod:`mobman.studies.runner`."""

from mobman.scenario.facts import nominal_parameters
from mobman.studies.runner import exact_run
from mobman.studies.sensitivity import *  # noqa: F403
from mobman.studies.sensitivity import __all__ as _moved

__all__ = [*_moved, "exact_run", "nominal_parameters"]
