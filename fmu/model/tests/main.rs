//! The model crate's tests, one harness: each file a module, so that the crate's generic code
//! is compiled and linked once for all of them, not once per file (a change to the model
//! recompiled twelve test binaries: 96 s of CPU time; issue 32).

mod common;

mod car_derivatives;
mod car_dynamics;
mod closed_loop;
mod controller;
mod derivatives;
mod dynamics;
mod identification;
mod integrator;
mod kinematics;
mod params;
mod planner;
mod spd;
