"""SPEC §2: the paper's scenario as far as the master needs it (the physics is in the FMUs)."""

import math

#: The 13 model parameters, as the plant and controller FMUs name them (SPEC §1).
PARAMETER_NAMES = ("m_0", "m_1", "m_2", "J_0", "J_1", "J_2", "r", "b", "l_G", "l_1", "l_2", "l_c1", "l_c2")

#: SPEC §2's 3-5 % errors of the controller's estimates, by parameter.
PAPER_RELATIVE_ERRORS = {
    "m_0": 0.05,
    "m_1": -0.03,
    "m_2": 0.04,
    "J_0": -0.05,
    "J_1": 0.03,
    "J_2": -0.04,
    "r": 0.03,
    "b": -0.03,
    "l_G": 0.04,
    "l_1": -0.03,
    "l_2": 0.03,
    "l_c1": -0.03,
    "l_c2": 0.03,
}

#: Names of the plant's start parameters, in the order of q = [x_F, y_F, phi, theta_1, theta_2].
PLANT_START = ("x_F_start", "y_F_start", "phi_start", "theta_1_start", "theta_2_start")

#: The trajectory outputs that give q_d, in the same order.
PLANNED_CONFIGURATION = ("x_F_d", "y_F_d", "phi_d", "theta_1_d", "theta_2_d")


def initial_offset():
    """SPEC §2's initial error of the plant on q_d(0): (0.02 m, -0.02 m, 0, +2 deg, -2 deg)."""
    return (0.02, -0.02, 0.0, math.radians(2.0), math.radians(-2.0))


def parameter_error_set(nominal, relative_errors=None):
    """The controller's estimates: each nominal parameter times ``1 + error``.

    Parameters
    ----------
    nominal : dict
        Parameter values by name (the plant's truth).
    relative_errors : dict, optional
        Relative error by name; SPEC §2's set when omitted.

    Returns
    -------
    dict
        The estimates, by name.
    """
    errors = PAPER_RELATIVE_ERRORS if relative_errors is None else relative_errors
    return {name: value * (1.0 + errors.get(name, 0.0)) for name, value in nominal.items()}
