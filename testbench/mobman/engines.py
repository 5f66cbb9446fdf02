"""The path ``mobman.engines`` of earlier releases, kept for scripts: its functions now live in
:mod:`mobman.scenario.engines`."""

from mobman.scenario.engines import CAR_SIGNALS, SIGNALS, gaps, read_ssd, run_ecos, run_libcosim, signals

__all__ = ["CAR_SIGNALS", "SIGNALS", "gaps", "read_ssd", "run_ecos", "run_libcosim", "signals"]
