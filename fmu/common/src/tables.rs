//! The rows both platforms' tables share, written once. The two plants carry the same arm on
//! their platform base F, and the two controllers read the same measurements of it and the same
//! reference: a table states only its platform's rows, in slots of the frame, and the frame
//! keeps the order (and so the value references and the model descriptions) of every row.
//!
//! Rows in a slot are `name = constructor(arguments),` as in `mobman_fmi::variables!`, each
//! followed by a comma; a slot may be empty.

/// A plant FMU of an arm on a platform, from its table: the platform's start values, torques,
/// base descriptions, extra pose and rate outputs, monitors' descriptions and derivatives go in
/// the slots, the arm's rows and the platform base's rows come from the frame, which then makes
/// the table `TABLE` (the parameter rows before it from `table`), `INFO`, `README` and the FMU
/// (`plant_fmu!`) with both editions' exports:
///
/// ```ignore
/// arm_plant! {
///     Plant over DiffDrive, lengths [pvr::l_1, pvr::l_2], table N_PARAMS => table,
///     info "mobman_plant", "name", "description", readme include_str!("../README.md");
///     start {} inputs { tau_l = input(...), tau_r = input(...), } base { "x", "y" } ...
/// }
/// ```
///
/// `lengths` are the value references of the arm's `l_1` and `l_2`: with the start pose they
/// are what E's initial position depends on. The frame's other dependencies name constants of
/// the calling crate: `E_X`, `E_Y` (the end effector's position on the states), `E_RATE`, `F_RATE` (the velocities of E and F), `PHI_RATE` (the heading's rate), `ENERGY`
/// (the kinetic energy) and `ACCELERATION` (every acceleration), and its function `own(vr)` (a
/// state's output on the state).
#[macro_export]
macro_rules! arm_plant {
    ($fmu:ident over $dynamics:ty, lengths [$l_1:expr, $l_2:expr], table $offset:expr => $rows:path,
     info $id:literal, $name:literal, $description:literal, readme $readme:expr;
     start { $($start:tt)* }
     inputs { $i0:ident = $($inputs:tt)* }
     base { $x_f:literal, $y_f:literal $(,)? }
     pose { $($pose:tt)* }
     rates { $($rates:tt)* }
     monitors { $energy:literal, $residual:literal $(,)? }
     derivatives { $($derivatives:tt)* }
     accelerations { $($accelerations:tt)* }) => {
        /// What E's initial position depends on: the arm's lengths and the start pose.
        const E_START: &[u32] = &[
            $l_1,
            $l_2,
            Vr::x_F_start as u32,
            Vr::y_F_start as u32,
            Vr::phi_start as u32,
            Vr::theta_1_start as u32,
            Vr::theta_2_start as u32,
        ];

        mobman_fmi::variables! {
            pub enum Vr = $offset, pub const ROWS {
                x_F_start = parameter(0.40029294983601593, "m", "Start of x_F (at rest)"),
                y_F_start = parameter(-0.14889241727506783, "m", "Start of y_F (at rest)"),
                phi_start = parameter(2.0943951023931953, "rad", "Start heading (at rest)"),
                $($start)*
                theta_1_start = parameter(-0.4886921905584099, "rad", "Start shoulder angle (at rest)"),
                theta_2_start = parameter(-0.3839724354387566, "rad", "Start elbow angle (at rest)"),
                max_step = bounded_parameter(mobman_model::integrator::DEFAULT_MAX_STEP, mobman_model::integrator::MIN_MAX_STEP, f64::INFINITY, "s", "Largest internal integration substep (order-6 Runge-Kutta); a step may take at most 100000 substeps"),
                $i0 = $($inputs)*
                tau_1 = input(0.0, "N.m", "Shoulder torque, held over the step"),
                tau_2 = input(0.0, "N.m", "Elbow torque, held over the step"),
                x_E = output("m", "End effector x", mobman_fmi::Deps::On(E_X), mobman_fmi::Deps::On(E_START)),
                y_E = output("m", "End effector y", mobman_fmi::Deps::On(E_Y), mobman_fmi::Deps::On(E_START)),
                x_F = output("m", $x_f, own(Vr::x_F), mobman_fmi::Deps::On(&[Vr::x_F_start as u32])),
                y_F = output("m", $y_f, own(Vr::y_F), mobman_fmi::Deps::On(&[Vr::y_F_start as u32])),
                x_E_dot = output("m/s", "End effector x velocity", mobman_fmi::Deps::On(E_RATE), mobman_fmi::Deps::None),
                y_E_dot = output("m/s", "End effector y velocity", mobman_fmi::Deps::On(E_RATE), mobman_fmi::Deps::None),
                x_F_dot = output("m/s", "Arm base x velocity", mobman_fmi::Deps::On(F_RATE), mobman_fmi::Deps::None),
                y_F_dot = output("m/s", "Arm base y velocity", mobman_fmi::Deps::On(F_RATE), mobman_fmi::Deps::None),
                phi = output("rad", "Platform heading (a continuous state)", own(Vr::phi), mobman_fmi::Deps::On(&[Vr::phi_start as u32])),
                $($pose)*
                theta_1 = output("rad", "Shoulder angle, from the heading (a continuous state)", own(Vr::theta_1), mobman_fmi::Deps::On(&[Vr::theta_1_start as u32])),
                theta_2 = output("rad", "Elbow angle (a continuous state)", own(Vr::theta_2), mobman_fmi::Deps::On(&[Vr::theta_2_start as u32])),
                $($rates)*
                theta_1_dot = output("rad/s", "Shoulder rate (a continuous state)", own(Vr::theta_1_dot), mobman_fmi::Deps::None),
                theta_2_dot = output("rad/s", "Elbow rate (a continuous state)", own(Vr::theta_2_dot), mobman_fmi::Deps::None),
                kinetic_energy = output("J", $energy, mobman_fmi::Deps::On(ENERGY), mobman_fmi::Deps::None),
                // The constraint's rows vanish identically (q_dot = S v): the residual depends on
                // nothing, what it shows is rounding.
                constraint_residual = output("m/s", $residual, mobman_fmi::Deps::None, mobman_fmi::Deps::None),
                // Model Exchange (spec §3.2): the states' derivatives, in the state vector's order.
                der_x_F = derivative("der(x_F)", Vr::x_F as u32, "m/s", "Time derivative of x_F", mobman_fmi::Deps::On(F_RATE)),
                der_y_F = derivative("der(y_F)", Vr::y_F as u32, "m/s", "Time derivative of y_F", mobman_fmi::Deps::On(F_RATE)),
                der_phi = derivative("der(phi)", Vr::phi as u32, "rad/s", "Time derivative of phi", mobman_fmi::Deps::On(PHI_RATE)),
                $($derivatives)*
                der_theta_1 = derivative("der(theta_1)", Vr::theta_1 as u32, "rad/s", "Time derivative of theta_1", mobman_fmi::Deps::On(&[Vr::theta_1_dot as u32])),
                der_theta_2 = derivative("der(theta_2)", Vr::theta_2 as u32, "rad/s", "Time derivative of theta_2", mobman_fmi::Deps::On(&[Vr::theta_2_dot as u32])),
                $($accelerations)*
                der_theta_1_dot = derivative("der(theta_1_dot)", Vr::theta_1_dot as u32, "rad/s2", "Shoulder acceleration", mobman_fmi::Deps::On(ACCELERATION)),
                der_theta_2_dot = derivative("der(theta_2_dot)", Vr::theta_2_dot as u32, "rad/s2", "Elbow acceleration", mobman_fmi::Deps::On(ACCELERATION)),
            }
        }

        const TABLE: [mobman_fmi::Variable; $offset as usize + ROWS.len()] = $rows(ROWS);

        $crate::fmu_info! { $id, $name, $description, $readme }

        $crate::plant_fmu! {
            $fmu over $dynamics, info INFO, table TABLE, states STATES,
            start x_F_start, max_step max_step, inputs $i0..=tau_2,
            derivatives der_x_F..=der_theta_2_dot, outputs x_E..=constraint_residual
        }
    };
}

/// A controller FMU of an arm on a platform, from its table: the gains (`k_p`, `k_v`), the arm's
/// and the base's measurements and the reference (the trajectory's twelve rows) come from the
/// frame; the platform's own parameters, base descriptions, measured pose and rates, reference
/// rows, torques (before the arm's) and further outputs go in the slots. The frame then makes
/// `TABLE`, `INFO`, `README` and the FMU (`controller_fmu!`: inputs from `x_E` to the first
/// torque, outputs from there to the end). `Law { fields }` names the law (its `new` takes the
/// estimates, the table's parameter rows) and the fields it takes, besides the gains, from the
/// parameter rows of the same names.
///
/// The torques' dependencies name the calling crate's constants `ALL_INPUTS` and `ALL_KNOWNS`.
#[macro_export]
macro_rules! arm_controller {
    ($fmu:ident over $law:ident { $($field:ident),* }, table $offset:expr => $rows:path,
     info $id:literal, $name:literal, $description:literal, readme $readme:expr;
     parameters { $($parameters:tt)* }
     base { $x_f:literal, $y_f:literal $(,)? }
     pose { $($pose:tt)* }
     rates { $($rates:tt)* }
     reference { $($reference:tt)* }
     torques { $($t:ident = $tc:ident ( $($ta:tt)* ),)+ }
     outputs { $($outputs:tt)* }) => {
        mobman_fmi::variables! {
            pub enum Vr = $offset, pub const ROWS {
                k_p = bounded_parameter(36.0, mobman_model::controller::GAIN_RANGE.0, mobman_model::controller::GAIN_RANGE.1, "1/s2", "Position gain, K_p = k_p I"),
                k_v = bounded_parameter(12.0, mobman_model::controller::GAIN_RANGE.0, mobman_model::controller::GAIN_RANGE.1, "1/s", "Velocity gain, K_v = k_v I"),
                $($parameters)*
                x_E = input(0.0, "m", "Measured end effector x"),
                y_E = input(0.0, "m", "Measured end effector y"),
                x_F = input(0.0, "m", $x_f),
                y_F = input(0.0, "m", $y_f),
                x_E_dot = input(0.0, "m/s", "Measured end effector x velocity"),
                y_E_dot = input(0.0, "m/s", "Measured end effector y velocity"),
                x_F_dot = input(0.0, "m/s", "Measured arm base x velocity"),
                y_F_dot = input(0.0, "m/s", "Measured arm base y velocity"),
                phi = input(0.0, "rad", "Measured platform heading"),
                $($pose)*
                theta_1 = input(0.0, "rad", "Measured shoulder angle"),
                theta_2 = input(-0.5, "rad", "Measured elbow angle"),
                $($rates)*
                theta_1_dot = input(0.0, "rad/s", "Measured shoulder rate"),
                theta_2_dot = input(0.0, "rad/s", "Measured elbow rate"),
                x_E_d = input(0.0, "m", "Desired end effector x"),
                y_E_d = input(0.0, "m", "Desired end effector y"),
                x_F_d = input(0.0, "m", "Desired arm base x"),
                y_F_d = input(0.0, "m", "Desired arm base y"),
                x_E_dot_d = input(0.0, "m/s", "Desired end effector x velocity"),
                y_E_dot_d = input(0.0, "m/s", "Desired end effector y velocity"),
                x_F_dot_d = input(0.0, "m/s", "Desired arm base x velocity"),
                y_F_dot_d = input(0.0, "m/s", "Desired arm base y velocity"),
                x_E_ddot_d = input(0.0, "m/s2", "Desired end effector x acceleration"),
                y_E_ddot_d = input(0.0, "m/s2", "Desired end effector y acceleration"),
                x_F_ddot_d = input(0.0, "m/s2", "Desired arm base x acceleration"),
                y_F_ddot_d = input(0.0, "m/s2", "Desired arm base y acceleration"),
                $($reference)*
                $($t = $tc($($ta)*),)+
                tau_1 = output("N.m", "Shoulder torque", mobman_fmi::Deps::On(ALL_INPUTS), mobman_fmi::Deps::On(ALL_KNOWNS)),
                tau_2 = output("N.m", "Elbow torque", mobman_fmi::Deps::On(ALL_INPUTS), mobman_fmi::Deps::On(ALL_KNOWNS)),
                $($outputs)*
            }
        }

        const TABLE: [mobman_fmi::Variable; $offset as usize + ROWS.len()] = $rows(ROWS);

        $crate::fmu_info! { $id, $name, $description, $readme }

        /// The law of the table's estimates, gains and own parameters.
        fn law(v: &mobman_fmi::Values) -> mobman_fmi::Result<$law> {
            let p = $crate::TableParams::read(v).map_err(|e| e.context("estimate"))?;
            Ok($law {
                k_p: v.real(Vr::k_p),
                k_v: v.real(Vr::k_v),
                $($field: v.real(Vr::$field),)*
                ..$law::new(p)
            })
        }

        $crate::controller_fmu! {
            $fmu over $law, info INFO, table TABLE, torques [$($t),+, tau_1, tau_2], law law
        }
    };
}
