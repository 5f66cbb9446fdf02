//! A new platform costs a table and a model (issue 21): a third, tiny platform, a cart on a
//! line pushed by a force, becomes a plant FMU (Co-Simulation and Model Exchange, exact
//! directional derivatives) and a controller FMU from the role adapters: its physics
//! (`PlantDynamics`, `ControlMap`) and its tables, nothing else; both give the XML of both
//! editions and behave as their physics says.

use mobman_fmi::{variables, Deps, Error, Logger, Model, ModelInfo, Result, Values, Variable};
use mobman_fmu_common::controller::{self, ControllerFmu, ControllerTable};
use mobman_fmu_common::plant::{Layout, PlantFmu, PlantTable};
use mobman_fmu_common::plant_map::PlantMap;
use mobman_fmu_common::TableParams;
use mobman_model::controller::ControlMap;
use mobman_model::dynamics::DynamicsError;
use mobman_model::math::Real;
use mobman_model::plant::PlantDynamics;
use serde::{Deserialize, Serialize};

type StepResult<T> = std::result::Result<T, DynamicsError>;

// ---- the cart's plant: m x'' = F ----------------------------------------------------------

variables! {
    pub enum Vr = 0, pub const ROWS {
        m = bounded_parameter(2.0, 1e-6, 1e5, "kg", "Mass"),
        x_start = parameter(0.5, "m", "Start position (at rest)"),
        max_step = bounded_parameter(1e-3, 1e-6, f64::INFINITY, "s", "Largest substep"),
        force = input(0.0, "N", "Push, held over the step"),
        x = output("m", "Position", Deps::On(&[Vr::x as u32]), Deps::On(&[Vr::x_start as u32])),
        v = output("m/s", "Velocity", Deps::On(&[Vr::v as u32]), Deps::None),
        der_x = derivative("der(x)", Vr::x as u32, "m/s", "Velocity", Deps::On(&[Vr::v as u32])),
        der_v = derivative("der(v)", Vr::v as u32, "m/s2", "Acceleration", Deps::On(&[Vr::m as u32, Vr::force as u32])),
    }
}

const INFO: ModelInfo = ModelInfo {
    model_identifier: "cart_plant",
    model_name: "a cart on a line",
    description: "m x'' = F",
    default_experiment: (0.0, 1.0, 0.01),
};

const LAYOUT: Layout = Layout {
    start: Vr::x_start as u32,
    max_step: Vr::max_step as u32,
    map: PlantMap {
        states: &[Vr::x as u32, Vr::v as u32],
        inputs: Vr::force as u32..Vr::force as u32 + 1,
        derivatives: Vr::der_x as u32..Vr::der_v as u32 + 1,
        outputs: Vr::x as u32..Vr::v as u32 + 1,
    },
};

/// The cart's one parameter, read from the table's first row.
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
struct Mass(f64);

impl TableParams for Mass {
    fn read(v: &Values) -> Result<Mass> {
        Ok(Mass(v.real(Vr::m)))
    }
}

/// The cart's physics.
#[derive(Debug, Clone, Copy, Default)]
struct Cart;

impl PlantDynamics for Cart {
    type Params = Mass;
    type State = [f64; 2];
    const WHAT: &'static str = "cart";
    const N_STATES: usize = 2;
    const N_Q: usize = 1;
    const N_OUTPUTS: usize = 2;

    fn at_rest(q: &[f64]) -> [f64; 2] {
        [q[0], 0.0]
    }
    fn to_states(s: &[f64; 2], x: &mut [f64]) {
        x.copy_from_slice(s);
    }
    fn from_states(x: &[f64]) -> [f64; 2] {
        [x[0], x[1]]
    }
    fn advance_held(
        s: &[f64; 2],
        h: f64,
        _max_step: f64,
        f: &[f64],
        m: &Mass,
    ) -> StepResult<[f64; 2]> {
        let a = f[0] / m.0;
        Ok([s[0] + s[1] * h + 0.5 * a * h * h, s[1] + a * h])
    }
    fn outputs(s: &[f64; 2], _m: &Mass, out: &mut [f64]) {
        out.copy_from_slice(s);
    }
    fn evaluate<T: Real>(
        x: &[T],
        f: &[T],
        m: &Mass,
        der: &mut [T],
        out: &mut [T],
    ) -> StepResult<()> {
        der[0] = x[1];
        der[1] = f[0] / T::from(m.0);
        out.copy_from_slice(x);
        Ok(())
    }
}

/// The cart plant FMU's own part: its table.
#[derive(Debug, Clone, Copy, Default)]
struct CartTable;

impl PlantTable for CartTable {
    type Dynamics = Cart;
    const INFO: &'static ModelInfo = &INFO;
    const VARIABLES: &'static [Variable] = ROWS;
    const LAYOUT: &'static Layout = &LAYOUT;
}

// ---- its controller: F = k (x_d - x) - c v --------------------------------------------------

mod law {
    use super::*;

    variables! {
        pub enum Vr = 0, pub const ROWS {
            k = bounded_parameter(4.0, 0.0, 1e6, "N/m", "Stiffness"),
            c = bounded_parameter(1.0, 0.0, 1e6, "N.s/m", "Damping"),
            x = input(0.0, "m", "Measured position"),
            v = input(0.0, "m/s", "Measured velocity"),
            x_d = input(0.0, "m", "Desired position"),
            force = output("N", "Push", Deps::On(&[Vr::x as u32, Vr::v as u32, Vr::x_d as u32]), Deps::All),
        }
    }

    pub const INFO: ModelInfo = ModelInfo {
        model_identifier: "cart_controller",
        model_name: "a PD controller of the cart",
        description: "F = k (x_d - x) - c v",
        default_experiment: (0.0, 1.0, 0.01),
    };

    pub const LAYOUT: controller::Layout = controller::Layout {
        inputs: Vr::x as u32..Vr::x_d as u32 + 1,
        outputs: Vr::force as u32..Vr::force as u32 + 1,
        torques: 1,
    };
}

/// The PD law: stiffness and damping.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
struct Pd {
    k: f64,
    c: f64,
}

impl ControlMap for Pd {
    const WHAT: &'static str = "PD controller";
    const N_INPUTS: usize = 3;
    const N_OUTPUTS: usize = 1;

    fn outputs<T: Real>(&self, u: &[T], out: &mut [T]) -> std::result::Result<bool, String> {
        out[0] = T::from(self.k) * (u[2] - u[0]) - T::from(self.c) * u[1];
        Ok(false)
    }
    fn warning(&self, _u: &[f64], _out: &[f64], _t: f64) -> String {
        unreachable!("the PD law has no singularity")
    }
}

/// The cart controller FMU's own part: its table and how its law is made.
#[derive(Debug, Clone, Copy, Default)]
struct PdTable;

impl ControllerTable for PdTable {
    type Law = Pd;
    const INFO: &'static ModelInfo = &law::INFO;
    const VARIABLES: &'static [Variable] = law::ROWS;
    const LAYOUT: &'static controller::Layout = &law::LAYOUT;

    fn law(v: &Values) -> Result<Pd> {
        let (k, c) = (v.real(law::Vr::k), v.real(law::Vr::c));
        if k == 0.0 && c == 0.0 {
            return Err(Error::refused("k and c are both 0: no control"));
        }
        Ok(Pd { k, c })
    }
}

type CartPlant = PlantFmu<CartTable>;
type CartController = ControllerFmu<PdTable>;

fn logger() -> Logger {
    Logger::new(
        None,
        <mobman_fmi2::state::Call as mobman_fmi::Edition>::CATEGORIES,
        false,
    )
}

#[test]
fn the_cart_plant_steps_as_its_physics_says() {
    let mut v = Values::start(CartPlant::variables());
    let mut plant = CartPlant::default();
    plant.initialize(&mut v, 0.0, &mut logger()).unwrap();
    assert_eq!(v.real(Vr::x), 0.5);
    v.set_real(Vr::force, 3.0);
    for k in 0..10 {
        plant
            .do_step(&mut v, k as f64 * 0.1, 0.1, &mut logger())
            .unwrap();
    }
    // x = x0 + F t^2 / (2 m), v = F t / m at t = 1 s.
    assert!((v.real(Vr::x) - (0.5 + 3.0 / 4.0)).abs() < 1e-12);
    assert!((v.real(Vr::v) - 1.5).abs() < 1e-12);
    let mut x = [0.0; 2];
    plant.states(&mut x);
    let mut dx = [0.0; 2];
    plant.derivatives(&v, &mut dx).unwrap();
    assert_eq!(dx, [x[1], 1.5]);
    // d(der(v))/d(force) = 1/m, d(der(x))/d(v) = 1, exactly.
    let mut j = [0.0; 2];
    let (dv, dxv) = (Vr::der_v as u32, Vr::der_x as u32);
    plant
        .directional_derivative(&v, &[dv, dxv], &[Vr::force as u32], &[1.0], &mut j)
        .unwrap();
    assert_eq!(j, [0.5, 0.0]);
    plant
        .directional_derivative(&v, &[dv, dxv], &[Vr::v as u32], &[1.0], &mut j)
        .unwrap();
    assert_eq!(j, [0.0, 1.0]);
}

#[test]
fn the_cart_controller_answers_its_inputs_with_exact_gains() {
    let mut v = Values::start(CartController::variables());
    let mut c = CartController::default();
    c.initialize(&mut v, 0.0, &mut logger()).unwrap();
    v.set_reals(law::Vr::x, &[0.25, 0.5, 1.0]);
    c.update_outputs(&mut v, 0.0, &mut logger()).unwrap();
    assert_eq!(v.real(law::Vr::force), 4.0 * 0.75 - 0.5);
    let mut g = [0.0];
    let force = [law::Vr::force as u32];
    c.directional_derivative(&v, &force, &[law::Vr::x as u32], &[1.0], &mut g)
        .unwrap();
    assert_eq!(g, [-4.0]);
    c.directional_derivative(&v, &force, &[law::Vr::v as u32], &[1.0], &mut g)
        .unwrap();
    assert_eq!(g, [-1.0]);
    // A law that refuses its parameters refuses initialization, with its reason.
    v.set_reals(law::Vr::k, &[0.0, 0.0]);
    let e = CartController::default()
        .initialize(&mut v, 0.0, &mut logger())
        .unwrap_err();
    assert!(format!("{e:?}").contains("no control"), "{e:?}");
}

#[test]
fn both_editions_describe_the_cart_from_its_one_table() {
    let two = mobman_fmi2::model_description::<CartPlant>();
    assert!(
        two.contains(r#"name="der(v)""#)
            && two.contains("<ModelExchange")
            && two.contains("<CoSimulation")
    );
    assert!(two.contains(r#"providesDirectionalDerivative="true""#));
    let three = mobman_fmi3::model_description::<CartPlant>();
    assert!(
        three.contains(r#"<Float64 name="force""#) && three.contains("<ContinuousStateDerivative")
    );
    let controller = mobman_fmi2::model_description::<CartController>();
    assert!(controller.contains(r#"name="force""#) && !controller.contains("<ModelExchange"));
}
