//! Criterion benchmarks of the model crate: they print figures and assert nothing.
//! `cargo bench -p mobman-model --features bench` (README lists the figures measured).

use criterion::{criterion_group, criterion_main, Criterion};
use mobman_model::closed_loop::ClosedLoop;
use mobman_model::integrator::{self, DEFAULT_MAX_STEP};
use mobman_model::{
    dynamics, Controller, Params, Plan, PlantOutputs, Platform, Reference, Scenario, V4,
};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let p = Params::default();
    let plan = Plan::new(&Scenario::paper(Platform::DifferentialDrive), &p).unwrap();
    let s = plan.sample(2.5);
    let x = mobman_model::PlantState {
        q: s.q,
        v_dot: s.rates,
    };
    let tau = V4::new(4.0, -3.0, 1.2, -0.7);

    c.bench_function("M*, V* and the Cholesky solve", |b| {
        b.iter(|| {
            dynamics::forward_dynamics(black_box(&x.q), black_box(&x.v_dot), black_box(&tau), &p)
        })
    });

    c.bench_function("M*, V* only", |b| {
        b.iter(|| dynamics::m_star_v_star(black_box(&x.q), black_box(&x.v_dot), &p))
    });
    let ms = dynamics::m_star(&x.q, &p);
    c.bench_function("Cholesky solve only", |b| {
        b.iter(|| mobman_model::spd::cholesky_solve(&black_box(ms), &tau))
    });
    // nalgebra's, which gives the same bits: what the fixed-size solve saves.
    c.bench_function("Cholesky solve only, nalgebra's", |b| {
        b.iter(|| black_box(ms).cholesky().map(|c| c.solve(&tau)))
    });

    let ctl = Controller::new(p.paper_estimate());
    let m = PlantOutputs::new(&x, &p).measurement();
    let r = Reference {
        x: s.x,
        x_dot: s.x_dot,
        x_ddot: s.x_ddot,
    };
    c.bench_function("controller evaluation", |b| {
        b.iter(|| ctl.control(black_box(&m), black_box(&r)))
    });

    c.bench_function("plant step of 1 ms", |b| {
        b.iter(|| integrator::advance_held(black_box(&x), 1e-3, DEFAULT_MAX_STEP, &tau, &p))
    });

    // The car-like plant at a moving state of its paper run.
    let car = mobman_model::car_dynamics::CarParams::default();
    let car_plan = Plan::new(&Scenario::paper(Platform::CarLike), &p).unwrap();
    let cs = car_plan.sample(2.5);
    let car_x = mobman_model::car_plant::CarState {
        q: mobman_model::car_dynamics::Q6::new(
            cs.q[0], cs.q[1], cs.q[2], cs.gamma, cs.q[3], cs.q[4],
        ),
        v: cs.rates,
    };
    c.bench_function("car plant step of 1 ms", |b| {
        b.iter(|| {
            mobman_model::car_plant::advance_held(
                black_box(&car_x),
                1e-3,
                DEFAULT_MAX_STEP,
                &tau,
                &car,
            )
        })
    });

    c.bench_function("planner sample", |b| b.iter(|| plan.sample(black_box(2.5))));

    // The plant's whole Jacobian (9 derivatives and 18 outputs by 9 states and 4 torques):
    // 13 evaluations with dual numbers, as 13 fmi2GetDirectionalDerivative calls give it.
    let point: [f64; 13] = std::array::from_fn(|i| match i {
        0..5 => x.q[i],
        5..9 => x.v_dot[i - 5],
        _ => tau[i - 9],
    });
    c.bench_function("plant Jacobian, 13 directions (dual numbers)", |b| {
        b.iter(|| {
            for j in 0..13 {
                let mut v = [0.0; 13];
                v[j] = 1.0;
                let _ =
                    black_box(mobman_model::math::directional(&point, &v, |d| {
                        let (der, out) = mobman_model::plant::evaluate(
                            &std::array::from_fn(|i| d[i]),
                            &std::array::from_fn(|i| d[9 + i]),
                            &p,
                        )?;
                        Ok::<[_; 27], mobman_model::dynamics::DynamicsError>(std::array::from_fn(
                            |i| if i < 9 { der[i] } else { out[i - 9] },
                        ))
                    }));
            }
        })
    });

    let cl = ClosedLoop::paper(plan.clone(), p);
    let start = cl.paper_start();
    let mut g = c.benchmark_group("closed loop");
    g.sample_size(20);
    g.bench_function("paper scenario, 8 s at 1 ms", |b| {
        b.iter(|| {
            cl.run(black_box(start), 8.0, |r| {
                black_box(r);
            })
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
