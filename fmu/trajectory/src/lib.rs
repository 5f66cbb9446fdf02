//! `mobman_trajectory`: the end-effector / platform planner of section 3 as a Co-Simulation
//! FMU (FMI 2.0 and 3.0), for the differential-drive (`platform = 1`) or car-like (`2`)
//! platform: its variable table and its plan for the source role of
//! `mobman_fmu_common::source`. After `DoStep(t, h)` the outputs are the plan at `t + h`.

use mobman_fmi::{variables, Deps, Error, ModelInfo, Result, Values, Variable};
use mobman_fmu_common::rows;
use mobman_fmu_common::source::{Plans, SourceFmu, SourceTable};
use mobman_model::params::LENGTH_RANGE as LEN;
use mobman_model::planner::{L_RANGE, MOTION_TIME_RANGE};
use mobman_model::{Params, Plan, Platform, Scenario};

/// Every parameter (rows 0..19): each output depends on all of them initially.
const ALL_PARAMS: &[u32] = &rows::<19>(0);
const _: () = assert!(Vr::l as u32 == 18, "parameters are rows 0..19");

variables! {
    pub enum Vr = 0, pub const ROWS {
        platform = integer_parameter(1, 1, 2, "Platform: 1 differential drive, 2 car-like"),
        x_E_start = parameter(0.5, "m", "Start of the end effector, x"),
        y_E_start = parameter(0.5, "m", "Start of the end effector, y"),
        phi_start = parameter(2.0943951023931953, "rad", "Start heading"),
        theta_1_start = parameter(-0.5235987755982988, "rad", "Start shoulder angle"),
        theta_2_start = parameter(-0.3490658503988659, "rad", "Start elbow angle (its sign picks the elbow branch)"),
        x_E_end = parameter(2.0, "m", "End of the end effector, x"),
        y_E_end = parameter(-2.0, "m", "End of the end effector, y"),
        x_F_end = parameter(1.9, "m", "End of the arm base F, x"),
        y_F_end = parameter(-1.9, "m", "End of the arm base F, y"),
        motion_time = bounded_parameter(6.0, MOTION_TIME_RANGE.0, MOTION_TIME_RANGE.1, "s", "Motion time T of the rest-to-rest time law"),
        crack_amplitude = parameter(-0.06, "m", "Amplitude A of the crack A sin(2 pi k u)"),
        crack_waves = parameter(2.0, "", "Number of waves k of the crack"),
        r = bounded_parameter(0.10, LEN.0, LEN.1, "m", "Driven-wheel radius"),
        b = bounded_parameter(0.30, LEN.0, LEN.1, "m", "Wheel track (differential drive)"),
        l_G = bounded_parameter(0.25, LEN.0, LEN.1, "m", "Distance from the axle midpoint G forward to F (differential drive)"),
        l_1 = bounded_parameter(0.30, LEN.0, LEN.1, "m", "Upper-arm length"),
        l_2 = bounded_parameter(0.35, LEN.0, LEN.1, "m", "Forearm length"),
        l = bounded_parameter(0.50, L_RANGE.0, L_RANGE.1, "m", "From F back to the rear axle (car-like)"),
        x_E_d = output("m", "Desired end effector x", Deps::None, Deps::On(ALL_PARAMS)),
        y_E_d = output("m", "Desired end effector y", Deps::None, Deps::On(ALL_PARAMS)),
        x_F_d = output("m", "Desired arm base x", Deps::None, Deps::On(ALL_PARAMS)),
        y_F_d = output("m", "Desired arm base y", Deps::None, Deps::On(ALL_PARAMS)),
        x_E_dot_d = output("m/s", "Desired end effector x velocity", Deps::None, Deps::On(ALL_PARAMS)),
        y_E_dot_d = output("m/s", "Desired end effector y velocity", Deps::None, Deps::On(ALL_PARAMS)),
        x_F_dot_d = output("m/s", "Desired arm base x velocity", Deps::None, Deps::On(ALL_PARAMS)),
        y_F_dot_d = output("m/s", "Desired arm base y velocity", Deps::None, Deps::On(ALL_PARAMS)),
        x_E_ddot_d = output("m/s2", "Desired end effector x acceleration", Deps::None, Deps::On(ALL_PARAMS)),
        y_E_ddot_d = output("m/s2", "Desired end effector y acceleration", Deps::None, Deps::On(ALL_PARAMS)),
        x_F_ddot_d = output("m/s2", "Desired arm base x acceleration", Deps::None, Deps::On(ALL_PARAMS)),
        y_F_ddot_d = output("m/s2", "Desired arm base y acceleration", Deps::None, Deps::On(ALL_PARAMS)),
        phi_d = output("rad", "Planned heading (from the nonholonomic constraint)", Deps::None, Deps::On(ALL_PARAMS)),
        theta_1_d = output("rad", "Planned shoulder angle", Deps::None, Deps::On(ALL_PARAMS)),
        theta_2_d = output("rad", "Planned elbow angle", Deps::None, Deps::On(ALL_PARAMS)),
        theta_1_dot_d = output("rad/s", "Planned shoulder rate", Deps::None, Deps::On(ALL_PARAMS)),
        theta_2_dot_d = output("rad/s", "Planned elbow rate", Deps::None, Deps::On(ALL_PARAMS)),
        theta_l_dot_d = output("rad/s", "Planned left wheel rate (differential drive; 0 otherwise)", Deps::None, Deps::On(ALL_PARAMS)),
        theta_r_dot_d = output("rad/s", "Planned right wheel rate (differential drive; 0 otherwise)", Deps::None, Deps::On(ALL_PARAMS)),
        omega_d = output("rad/s", "Planned front-wheel rate, signed (car-like; 0 otherwise)", Deps::None, Deps::On(ALL_PARAMS)),
        gamma_d = output("rad", "Planned steering angle in (-90 deg, 90 deg] (car-like; 0 otherwise)", Deps::None, Deps::On(ALL_PARAMS)),
        x_F_start = output("m", "Start of F implied by the start posture, x", Deps::None, Deps::On(ALL_PARAMS)),
        y_F_start = output("m", "Start of F implied by the start posture, y", Deps::None, Deps::On(ALL_PARAMS)),
        det_J_d = output("m4", "det J_a (differential drive) or det J_b (car-like) along the plan", Deps::None, Deps::On(ALL_PARAMS)),
        beta_d = output("rad", "Direction of travel of the planned F path (car-like; 0 otherwise)", Deps::None, Deps::On(ALL_PARAMS)),
        beta_dot_d = output("rad/s", "Time derivative of beta_d (car-like; 0 otherwise)", Deps::None, Deps::On(ALL_PARAMS)),
        beta_ddot_d = output("rad/s2", "Second time derivative of beta_d (car-like; 0 otherwise)", Deps::None, Deps::On(ALL_PARAMS)),
    }
}

mobman_fmu_common::fmu_info! { "mobman_trajectory", "mobman trajectory: end-effector and platform path planner",
"Reference x_d, x_dot_d, x_ddot_d and planned actuator rates (Papadopoulos & Poulakakis, section 3)",
include_str!("../README.md") }

/// The trajectory's table over the planner (`mobman_model::planner`).
#[derive(Debug, Clone, Copy, Default)]
pub struct Table;

/// The trajectory FMU.
pub type Trajectory = SourceFmu<Table>;

fn read(v: &Values) -> Result<(Scenario, Params)> {
    let code = v.integer(Vr::platform);
    let platform = Platform::from_code(code)
        .ok_or_else(|| Error::refused(format!("parameter platform = {code} is not 1 or 2")))?;
    let g: [f64; 6] = v.reals(Vr::r);
    let scenario = Scenario {
        platform,
        x_e_start: v.real(Vr::x_E_start),
        y_e_start: v.real(Vr::y_E_start),
        phi_start: v.real(Vr::phi_start),
        theta_1_start: v.real(Vr::theta_1_start),
        theta_2_start: v.real(Vr::theta_2_start),
        x_e_end: v.real(Vr::x_E_end),
        y_e_end: v.real(Vr::y_E_end),
        x_f_end: v.real(Vr::x_F_end),
        y_f_end: v.real(Vr::y_F_end),
        motion_time: v.real(Vr::motion_time),
        crack_amplitude: v.real(Vr::crack_amplitude),
        crack_waves: v.real(Vr::crack_waves),
        l: g[5],
    };
    let geometry = Params {
        r: g[0],
        b: g[1],
        l_g: g[2],
        l_1: g[3],
        l_2: g[4],
        ..Params::default()
    };
    Ok((scenario, geometry))
}

impl SourceTable for Table {
    type Inputs = (Scenario, Params);
    type Plan = Plan;
    const INFO: &'static ModelInfo = &INFO;
    const VARIABLES: &'static [Variable] = ROWS;

    fn read(v: &Values) -> Result<(Scenario, Params)> {
        read(v)
    }

    fn plans() -> &'static Plans<Plan> {
        static PLANS: Plans<Plan> = Plans::new();
        &PLANS
    }

    fn plan((scenario, geometry): &(Scenario, Params)) -> Result<Plan> {
        Plan::new(scenario, geometry).map_err(|e| Error::refused(format!("infeasible plan: {e}")))
    }

    fn write(plan: &Plan, v: &mut Values, t: f64) {
        let s = plan.sample(t);
        let f0 = plan.f_start();
        v.set_reals(Vr::x_E_d, s.x.as_slice());
        v.set_reals(Vr::x_E_dot_d, s.x_dot.as_slice());
        v.set_reals(Vr::x_E_ddot_d, s.x_ddot.as_slice());
        let (q, rates) = (
            &s.q,
            [s.theta_1_dot, s.theta_2_dot, s.theta_l_dot, s.theta_r_dot],
        );
        let [a, b, c, d] = rates;
        let planned = [
            q[2], q[3], q[4], a, b, c, d, s.omega, s.gamma, f0.x, f0.y, s.det_j,
        ];
        v.set_reals(Vr::phi_d, &planned);
        let beta = match plan.scenario().platform {
            Platform::CarLike => plan.beta(t),
            Platform::DifferentialDrive => (0.0, 0.0, 0.0),
        };
        v.set_reals(Vr::beta_d, &[beta.0, beta.1, beta.2]);
    }
}

mobman_fmi2::export_fmu!(Trajectory);
mobman_fmi3::export_fmu!(Trajectory);
