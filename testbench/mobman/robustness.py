"""The path ``mobman.robustness`` of earlier releases, kept for scripts: its functions now live in
:mod:`mobman.studies.robustness`."""

from mobman.studies.robustness import *  # noqa: F403
from mobman.studies.robustness import __all__  # noqa: F401
