//! A source's plans are shared by the live instances with the same inputs, made once, and gone
//! with the last of them (nothing left allocated when a library is unloaded: valgrind).

use mobman_fmi::Error;
use mobman_fmu_common::source::Plans;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

#[test]
fn instances_with_the_same_inputs_share_one_plan_while_one_lives() {
    static PLANS: Plans<Vec<f64>> = Plans::new();
    let made = std::cell::Cell::new(0);
    let make = |x: f64| {
        made.set(made.get() + 1);
        Ok(vec![x; 3])
    };
    let a = PLANS.get(b"one", || make(1.0)).unwrap();
    let b = PLANS.get(b"one", || make(9.0)).unwrap();
    assert!(
        Arc::ptr_eq(&a, &b),
        "the second instance made a plan of its own"
    );
    let c = PLANS.get(b"two", || make(2.0)).unwrap();
    assert_eq!(
        (made.get(), c[0], PLANS.live()),
        (2, 2.0, 2),
        "other inputs, another plan"
    );
    drop((a, b));
    assert_eq!(PLANS.live(), 1);
    // The last instance gone, the plan goes too: the next one makes it again.
    let d = PLANS.get(b"one", || make(3.0)).unwrap();
    assert_eq!((made.get(), d[0]), (3, 3.0));
    drop((c, d));
    assert_eq!(PLANS.live(), 0, "every entry goes with its last instance");
}

#[test]
fn a_refused_plan_is_not_kept() {
    static PLANS: Plans<u8> = Plans::new();
    let refused = PLANS.get(b"k", || Err(Error::refused("infeasible plan")));
    assert!(refused.is_err());
    assert_eq!(**PLANS.get(b"k", || Ok(7)).unwrap(), 7);
}

#[test]
fn threads_asking_at_once_get_one_plan() {
    static PLANS: Plans<u64> = Plans::new();
    static MADE: AtomicUsize = AtomicUsize::new(0);
    let got: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|_| {
                s.spawn(|| {
                    PLANS
                        .get(b"same", || {
                            MADE.fetch_add(1, Ordering::SeqCst);
                            Ok(42)
                        })
                        .unwrap()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(MADE.load(Ordering::SeqCst), 1);
    assert!(got.iter().all(|p| Arc::ptr_eq(p, &got[0])));
}
