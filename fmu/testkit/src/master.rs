//! The paper's closed loop (spec §2) through the three FMUs' C ABI, with a master written in
//! Rust: the same calls per communication point as the test-bench's Python master (read plant
//! and trajectory, give both to the controller, read its torques, give them to the plant, step
//! all three), without Python. Used to check the FMUs against the in-Rust loop and, by
//! `fmu-loop`, to time the FMUs' own share of a co-simulation.

use crate::Fmu;
use mobman_fmi2::sys::fmi2Status::fmi2OK;

/// What a run gives at each communication point `t_k = k h`.
pub struct Point {
    pub e: [f64; 4],
    pub tau: [f64; 4],
}

const TORQUES: [&str; 4] = ["tau_l", "tau_r", "tau_1", "tau_2"];
const ERRORS: [&str; 4] = ["e_x_E", "e_y_E", "e_x_F", "e_y_F"];

/// The three FMUs, loaded once.
pub struct Loop {
    pub trajectory: Fmu,
    pub controller: Fmu,
    pub plant: Fmu,
}

impl Default for Loop {
    fn default() -> Self {
        Loop {
            trajectory: Fmu::load("mobman_trajectory"),
            controller: Fmu::load("mobman_controller"),
            plant: Fmu::load("mobman_plant"),
        }
    }
}

fn vrs<S: AsRef<str>>(fmu: &Fmu, names: &[S]) -> Vec<u32> {
    names.iter().map(|n| fmu.vr(n.as_ref())).collect()
}

impl Loop {
    /// Runs `steps` steps of `h` from the FMUs' defaults (spec §2); `on_point` sees every
    /// communication point, both ends included. Panics on any non-OK status.
    pub fn run(&self, h: f64, steps: usize, mut on_point: impl FnMut(Point)) {
        let (t, c, p) = (
            self.trajectory.instantiate("trajectory"),
            self.controller.instantiate("controller"),
            self.plant.instantiate("plant"),
        );
        for i in [&t, &c, &p] {
            i.initialize(&[]);
        }
        // Wiring by shared names (spec §3).
        let c_in = self.controller.names("input");
        let wired = |fmu: &Fmu| -> Vec<String> {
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
        let (pa, ta, ca) = (&self.plant.api, &self.trajectory.api, &self.controller.api);
        let ok = |s| assert_eq!(s, fmi2OK);
        for k in 0..=steps {
            let time = k as f64 * h;
            // SAFETY: live instances; every array has the length passed with it.
            unsafe {
                ok((pa.get_real)(
                    p.c,
                    p_out.as_ptr(),
                    p_out.len(),
                    meas.as_mut_ptr(),
                ));
                ok((ta.get_real)(
                    t.c,
                    t_out.as_ptr(),
                    t_out.len(),
                    reference.as_mut_ptr(),
                ));
                ok((ca.set_real)(
                    c.c,
                    c_meas.as_ptr(),
                    c_meas.len(),
                    meas.as_ptr(),
                ));
                ok((ca.set_real)(
                    c.c,
                    c_ref.as_ptr(),
                    c_ref.len(),
                    reference.as_ptr(),
                ));
                ok((ca.get_real)(c.c, c_tau.as_ptr(), 4, tau.as_mut_ptr()));
                ok((ca.get_real)(c.c, c_e.as_ptr(), 4, e.as_mut_ptr()));
                ok((pa.set_real)(p.c, p_tau.as_ptr(), 4, tau.as_ptr()));
            }
            on_point(Point { e, tau });
            if k == steps {
                break;
            }
            for i in [&t, &c, &p] {
                assert_eq!(i.do_step(time, h), fmi2OK, "{:?}", i.take_messages());
            }
        }
    }
}
