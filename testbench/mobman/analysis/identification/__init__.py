"""Identification: the plant's parameters from a logged motion, to hand the controller estimates
that give the exact case back.

The reduced dynamics are linear in a few combinations of the inertial parameters once the
geometry is known, and the geometry shows in the kinematics of the logged motion; so three linear
fits (:mod:`mobman.analysis.identification.stages`) on the regressors of the model crate
(:mod:`mobman.analysis.identification.regressor`) give every parameter, say which the motion does
not determine (and in which combinations it determines them) and give standard errors from the
residuals::

    from mobman import identify
    found = identify("out/run/param_error.csv")
    found.estimates["m_0"], found.standard_errors["m_0"]

"""

from mobman.analysis.identification.estimate import identify, identify_motion
from mobman.analysis.identification.log import Motion, parse_columns, read_motion
from mobman.analysis.identification.result import Identification

__all__ = ["Identification", "Motion", "identify", "identify_motion", "parse_columns", "read_motion"]
