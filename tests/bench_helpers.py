"""Helpers for the test-bench tests: a plant FMU alone (differential drive or car), driven with
given torques."""

import numpy as np

from mobman import FmuInstance, find_fmus

TORQUES = ("tau_l", "tau_r", "tau_1", "tau_2")
STATE = (
    "x_E",
    "y_E",
    "x_F",
    "y_F",
    "phi",
    "theta_1",
    "theta_2",
    "theta_l_dot",
    "theta_r_dot",
    "theta_1_dot",
    "theta_2_dot",
)


#: The car plant's torques and its state as outputs (spec §8): q, then v.
CAR_TORQUES = ("tau_w", "tau_g", "tau_1", "tau_2")
CAR_STATE = (
    "x_F",
    "y_F",
    "phi",
    "gamma",
    "theta_1",
    "theta_2",
    "omega",
    "gamma_dot",
    "theta_1_dot",
    "theta_2_dot",
)


class Plant:
    """A plant FMU on its own: set torques, step, read outputs."""

    def __init__(self, name="plant", platform="diff"):
        self.torques = CAR_TORQUES if platform == "car" else TORQUES
        self.fmu = FmuInstance(find_fmus(platform=platform)["plant"], name)
        self.fmu.enter_initialization(0.0, None)
        self.fmu.exit_initialization(0.0)
        self.t = 0.0

    def step(self, tau, h):
        self.fmu.set_parameters(dict(zip(self.torques, tau, strict=True)), self.t)
        self.fmu.step(self.t, h)
        self.t += h

    def read(self, names):
        return np.array(self.fmu.get_reals(list(names), self.t))

    def free(self):
        self.fmu.free()
