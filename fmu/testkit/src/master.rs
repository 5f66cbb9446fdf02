//! The paper's closed loop (spec §2) through the three FMUs' C ABI, with a master written in
//! Rust: the same calls per communication point as the test-bench's Python master (read plant
//! and trajectory, give both to the controller, read its torques, give them to the plant, step
//! all three), without Python, in either edition. Used to check the FMUs against the in-Rust
//! loop, to run the loop on other platforms (Wine, qemu) and, by `fmu-loop`, to time the FMUs'
//! own share of a co-simulation.

use crate::fmi3::{Fmu3, Instance3};
use crate::{Fmu, Instance};
use mobman_fmi2::sys::fmi2Status::fmi2OK;
use mobman_fmi3::sys::fmi3Status::fmi3OK;

/// What a run gives at each communication point `t_k = k h`.
pub struct Point {
    pub e: [f64; 4],
    pub tau: [f64; 4],
}

const TORQUES: [&str; 4] = ["tau_l", "tau_r", "tau_1", "tau_2"];
const ERRORS: [&str; 4] = ["e_x_E", "e_y_E", "e_x_F", "e_y_F"];

/// What the loop needs of one edition's importer: its FMUs by name, and three C calls on an
/// instance (the only difference between the editions here is the calls' signatures).
pub trait Importer: Sized {
    type Instance<'a>
    where
        Self: 'a;
    fn load(id: &str) -> Self;
    fn names(&self, causality: &str) -> Vec<String>;
    fn vr(&self, name: &str) -> u32;
    /// An instance through initialization from its defaults.
    fn start(&self, name: &str) -> Self::Instance<'_> {
        self.initialized_with(name, &[])
    }
    /// An instance through initialization with `reals` set in initialization mode.
    fn initialized_with(&self, name: &str, reals: &[(&str, f64)]) -> Self::Instance<'_>;
    /// The instance reset and initialized from its defaults again (a study's next run).
    fn restart(i: &Self::Instance<'_>);
    /// Reads `out.len()` reals of `vrs`; whether the status was OK.
    fn get(i: &Self::Instance<'_>, vrs: &[u32], out: &mut [f64]) -> bool;
    fn set(i: &Self::Instance<'_>, vrs: &[u32], values: &[f64]) -> bool;
    /// One step from `t`; a refused step's messages.
    fn step(i: &Self::Instance<'_>, t: f64, h: f64) -> Result<(), String>;
}

impl Importer for Fmu {
    type Instance<'a> = Instance<'a>;
    fn load(id: &str) -> Self {
        Fmu::load(id)
    }
    fn names(&self, causality: &str) -> Vec<String> {
        Fmu::names(self, causality)
    }
    fn vr(&self, name: &str) -> u32 {
        Fmu::vr(self, name)
    }
    fn initialized_with(&self, name: &str, reals: &[(&str, f64)]) -> Instance<'_> {
        let i = self.instantiate(name);
        i.initialize(reals);
        i
    }
    fn restart(i: &Instance<'_>) {
        // SAFETY: a live instance.
        assert_eq!(unsafe { (i.fmu.api.reset)(i.c) }, fmi2OK, "fmi2Reset");
        i.initialize(&[]);
    }
    fn get(i: &Instance<'_>, vrs: &[u32], out: &mut [f64]) -> bool {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: a live instance; both arrays have the length passed.
        unsafe { (i.fmu.api.get_real)(i.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) == fmi2OK }
    }
    fn set(i: &Instance<'_>, vrs: &[u32], values: &[f64]) -> bool {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: as in `get`.
        unsafe { (i.fmu.api.set_real)(i.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) == fmi2OK }
    }
    fn step(i: &Instance<'_>, t: f64, h: f64) -> Result<(), String> {
        if i.do_step(t, h) == fmi2OK {
            Ok(())
        } else {
            Err(format!("{:?}", i.take_messages()))
        }
    }
}

impl Importer for Fmu3 {
    type Instance<'a> = Instance3<'a>;
    fn load(id: &str) -> Self {
        Fmu3::load(id)
    }
    fn names(&self, causality: &str) -> Vec<String> {
        Fmu3::names(self, causality)
    }
    fn vr(&self, name: &str) -> u32 {
        Fmu3::vr(self, name)
    }
    fn initialized_with(&self, name: &str, reals: &[(&str, f64)]) -> Instance3<'_> {
        let i = self.instantiate(name);
        i.initialize(reals);
        i
    }
    fn restart(i: &Instance3<'_>) {
        // SAFETY: a live instance.
        assert_eq!(unsafe { (i.fmu.api.reset)(i.c) }, fmi3OK, "fmi3Reset");
        i.initialize(&[]);
    }
    fn get(i: &Instance3<'_>, vrs: &[u32], out: &mut [f64]) -> bool {
        let (n, m) = (vrs.len(), out.len());
        // SAFETY: a live instance; both arrays have the lengths passed.
        unsafe { (i.fmu.api.get_float64)(i.c, vrs.as_ptr(), n, out.as_mut_ptr(), m) == fmi3OK }
    }
    fn set(i: &Instance3<'_>, vrs: &[u32], values: &[f64]) -> bool {
        let (n, m) = (vrs.len(), values.len());
        // SAFETY: as in `get`.
        unsafe { (i.fmu.api.set_float64)(i.c, vrs.as_ptr(), n, values.as_ptr(), m) == fmi3OK }
    }
    fn step(i: &Instance3<'_>, t: f64, h: f64) -> Result<(), String> {
        match i.do_step(t, h).0 {
            fmi3OK => Ok(()),
            _ => Err(i.log_text()),
        }
    }
}

/// The three FMUs of one edition (FMI 2.0 by default), loaded once.
pub struct Loop<F: Importer = Fmu> {
    pub trajectory: F,
    pub controller: F,
    pub plant: F,
}

impl<F: Importer> Default for Loop<F> {
    fn default() -> Self {
        Loop {
            trajectory: F::load("mobman_trajectory"),
            controller: F::load("mobman_controller"),
            plant: F::load("mobman_plant"),
        }
    }
}

fn vrs<F: Importer, S: AsRef<str>>(fmu: &F, names: &[S]) -> Vec<u32> {
    names.iter().map(|n| fmu.vr(n.as_ref())).collect()
}

impl<F: Importer> Loop<F> {
    /// Runs `steps` steps of `h` from the FMUs' defaults (spec §2); `on_point` sees every
    /// communication point, both ends included. Panics on any non-OK status.
    pub fn run(&self, h: f64, steps: usize, on_point: impl FnMut(Point)) {
        self.run_on(&self.start(), h, steps, on_point);
    }

    /// The trajectory, controller and plant instances, initialized from their defaults.
    pub fn start(&self) -> [F::Instance<'_>; 3] {
        [
            self.trajectory.start("trajectory"),
            self.controller.start("controller"),
            self.plant.start("plant"),
        ]
    }

    /// [`Loop::run`] on instances of [`Loop::start`] (reset and initialized again for another
    /// run with [`Importer::restart`], as a study's runs are).
    pub fn run_on(
        &self,
        [t, c, p]: &[F::Instance<'_>; 3],
        h: f64,
        steps: usize,
        mut on_point: impl FnMut(Point),
    ) {
        // Wiring by shared names (spec §3).
        let c_in = self.controller.names("input");
        let wired = |fmu: &F| -> Vec<String> {
            let out = fmu.names("output");
            c_in.iter().filter(|n| out.contains(n)).cloned().collect()
        };
        let (from_plant, from_traj) = (wired(&self.plant), wired(&self.trajectory));
        assert_eq!(
            from_plant.len() + from_traj.len(),
            c_in.len(),
            "every input wired"
        );
        // Value references and buffers once: the loop allocates nothing, so its time is the
        // FMUs' (what `fmu-loop` reports).
        let (p_out, t_out) = (
            vrs(&self.plant, &from_plant),
            vrs(&self.trajectory, &from_traj),
        );
        let c_meas = vrs(&self.controller, &from_plant);
        let c_ref = vrs(&self.controller, &from_traj);
        let (c_tau, c_e) = (
            vrs(&self.controller, &TORQUES),
            vrs(&self.controller, &ERRORS),
        );
        let p_tau = vrs(&self.plant, &TORQUES);
        let mut meas = vec![0.0; p_out.len()];
        let mut reference = vec![0.0; t_out.len()];
        let (mut tau, mut e) = ([0.0; 4], [0.0; 4]);
        for k in 0..=steps {
            let time = k as f64 * h;
            let ok = F::get(p, &p_out, &mut meas)
                && F::get(t, &t_out, &mut reference)
                && F::set(c, &c_meas, &meas)
                && F::set(c, &c_ref, &reference)
                && F::get(c, &c_tau, &mut tau)
                && F::get(c, &c_e, &mut e)
                && F::set(p, &p_tau, &tau);
            assert!(ok, "a value call at t = {time} was refused");
            on_point(Point { e, tau });
            if k == steps {
                break;
            }
            for i in [t, c, p] {
                F::step(i, time, h).unwrap_or_else(|m| panic!("step at t = {time}: {m}"));
            }
        }
    }
}
