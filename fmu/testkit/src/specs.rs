//! What the generic conformance checks need to know of each FMU of this repository (the
//! inputs to drive it with, a parameter it must refuse, how to make it fail), in one place so
//! that the FMU crates' tests and the Windows run under Wine check the same things.

use crate::conformance::Spec;

/// The differential-drive plant's start parameters, in the order of its configuration `q`.
pub const PLANT_START: [&str; 5] = [
    "x_F_start",
    "y_F_start",
    "phi_start",
    "theta_1_start",
    "theta_2_start",
];

/// The car plant's start parameters, in the order of its configuration `q` (the steering
/// angle after the heading).
pub const CAR_PLANT_START: [&str; 6] = [
    PLANT_START[0],
    PLANT_START[1],
    PLANT_START[2],
    "gamma_start",
    PLANT_START[3],
    PLANT_START[4],
];

/// Smooth torques (N m) for step `k` of instance `which`.
pub fn plant_torques(k: usize, which: usize) -> [f64; 4] {
    let t = k as f64 * 1e-3;
    let s = 1.0 + which as f64;
    [
        s * (3.0 * t).sin(),
        -s * (2.0 * t).cos(),
        0.5 * s,
        -0.2 * s * t,
    ]
}

/// [`plant_torques`] by input name.
pub fn plant_inputs(k: usize, which: usize) -> Vec<(&'static str, f64)> {
    let u = plant_torques(k, which);
    vec![
        ("tau_l", u[0]),
        ("tau_r", u[1]),
        ("tau_1", u[2]),
        ("tau_2", u[3]),
    ]
}

pub const PLANT: Spec = Spec {
    id: "mobman_plant",
    inputs: plant_inputs,
    bad_parameter: ("l_G", 0.0, "l_G"),
    // Torques of 1e300 N m make the integration overflow: the step fails, the instance is in
    // the Error state (FMI 2.0 section 4.2.4, FMI 3.0 section 4.2).
    failing_inputs: &[
        ("tau_l", 1e300),
        ("tau_r", 1e300),
        ("tau_1", 1e300),
        ("tau_2", 1e300),
    ],
};

/// What both controllers measure first: the end effector's and the base's positions and
/// velocities, the heading (the plants' first outputs).
const BASE_MEASUREMENT: [&str; 9] = [
    "x_E", "y_E", "x_F", "y_F", "x_E_dot", "y_E_dot", "x_F_dot", "y_F_dot", "phi",
];

/// The reference both controllers read after the measurement (the trajectory's outputs).
const REFERENCE: [&str; 12] = [
    "x_E_d",
    "y_E_d",
    "x_F_d",
    "y_F_d",
    "x_E_dot_d",
    "y_E_dot_d",
    "x_F_dot_d",
    "y_F_dot_d",
    "x_E_ddot_d",
    "y_E_ddot_d",
    "x_F_ddot_d",
    "y_F_ddot_d",
];

/// `n` inputs that change with step `k` of instance `which`; entry `elbow` (`theta_2`) stays
/// off the arm's singularity.
fn moving_values(k: usize, which: usize, n: usize, elbow: usize) -> Vec<f64> {
    let t = k as f64 * 1e-3 + which as f64;
    (0..n)
        .map(|i| {
            if i == elbow {
                -0.6 + 0.1 * t.sin()
            } else {
                0.3 * (t + i as f64).sin()
            }
        })
        .collect()
}

/// The controller's inputs, in the order of [`controller_values`]: the measurement (the
/// plant's outputs but E's, F's and the heading's rates), then the reference.
pub fn controller_input_names() -> Vec<&'static str> {
    let arm = [
        "theta_1",
        "theta_2",
        "theta_l_dot",
        "theta_r_dot",
        "theta_1_dot",
        "theta_2_dot",
    ];
    [&BASE_MEASUREMENT[..], &arm, &REFERENCE].concat()
}

/// The car controller's inputs, in the order of [`car_controller_values`]: the car plant's
/// outputs (but the energy and the residual), the reference, then `beta_d` and its rates.
pub fn car_controller_input_names() -> Vec<&'static str> {
    let pose = [
        "gamma",
        "theta_1",
        "theta_2",
        "phi_dot",
        "omega",
        "gamma_dot",
    ];
    let beta = ["beta_d", "beta_dot_d", "beta_ddot_d"];
    let rates = ["theta_1_dot", "theta_2_dot"];
    [&BASE_MEASUREMENT[..], &pose, &rates, &REFERENCE, &beta].concat()
}

/// A measurement and a reference that change with `k` (the theta_2 entry stays off the
/// singularity).
pub fn controller_values(k: usize, which: usize) -> Vec<f64> {
    moving_values(k, which, 27, 10)
}

pub fn controller_inputs(k: usize, which: usize) -> Vec<(&'static str, f64)> {
    controller_input_names()
        .into_iter()
        .zip(controller_values(k, which))
        .collect()
}

pub const CONTROLLER: Spec = Spec {
    id: "mobman_controller",
    inputs: controller_inputs,
    bad_parameter: ("l_G", 0.0, "l_G"),
    // Its steps cannot fail: it never reaches the Error state.
    failing_inputs: &[],
};

fn no_inputs(_: usize, _: usize) -> Vec<(&'static str, f64)> {
    Vec::new()
}

pub const TRAJECTORY: Spec = Spec {
    id: "mobman_trajectory",
    inputs: no_inputs,
    // spec §4: the refusal names the time.
    bad_parameter: ("crack_amplitude", 0.08, "at t = 0.3"),
    // Its steps cannot fail: it never reaches the Error state.
    failing_inputs: &[],
};

/// [`plant_torques`] by the car plant's input names.
pub fn car_plant_inputs(k: usize, which: usize) -> Vec<(&'static str, f64)> {
    let u = plant_torques(k, which);
    vec![
        ("tau_w", u[0]),
        ("tau_g", 0.1 * u[1]),
        ("tau_1", u[2]),
        ("tau_2", u[3]),
    ]
}

pub const CAR_PLANT: Spec = Spec {
    id: "mobman_car_plant",
    inputs: car_plant_inputs,
    // spec §8: with J_s = 0 the reduced inertia is singular.
    bad_parameter: ("J_s", 0.0, "J_s"),
    failing_inputs: &[
        ("tau_w", 1e300),
        ("tau_g", 1e300),
        ("tau_1", 1e300),
        ("tau_2", 1e300),
    ],
};

/// A measurement and a reference that change with `k` (`theta_2`, entry 11, off the singularity).
pub fn car_controller_values(k: usize, which: usize) -> Vec<f64> {
    moving_values(k, which, 32, 11)
}

pub fn car_controller_inputs(k: usize, which: usize) -> Vec<(&'static str, f64)> {
    car_controller_input_names()
        .into_iter()
        .zip(car_controller_values(k, which))
        .collect()
}

pub const CAR_CONTROLLER: Spec = Spec {
    id: "mobman_car_controller",
    inputs: car_controller_inputs,
    // spec §8: P must be ahead of the wheel.
    bad_parameter: ("d_look", 0.0, "d_look"),
    // Memoryless, its steps cannot fail.
    failing_inputs: &[],
};

/// Every FMU, in the order of [`crate::FMU_IDS`].
pub const ALL: [Spec; 5] = [PLANT, CONTROLLER, TRAJECTORY, CAR_PLANT, CAR_CONTROLLER];
