"""Analyses of the closed loop: the designed error dynamics (python-control), the exact
linearizations from the FMUs' directional derivatives, the error poles measured on the
co-simulated FMUs and the exact-linearization report."""
