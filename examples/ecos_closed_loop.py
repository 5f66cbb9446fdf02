"""The paper's closed loop in ecos, from the SSP package `make ssp` writes: 8 s at 1 ms, then
the tracking errors at the end (metres; they decay to nanometres with exact estimates)."""

from ecospy import EcosSimulation

sim = EcosSimulation(ssp_path="dist/mobman_closed_loop.ssp", step_size=1e-3)
sim.init(parameter_set="paper")  # the SSD's parameter set: the paper's case
sim.step(8000)
errors = {name: sim.get_real(f"controller::{name}") for name in ("e_x_E", "e_y_E", "e_x_F", "e_y_F")}
print(errors)
assert max(abs(e) for e in errors.values()) < 1e-6, errors
sim.terminate()
