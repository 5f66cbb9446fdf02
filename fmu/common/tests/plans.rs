//! A source's plans are shared by the live instances with the same inputs, and made once.

use mobman_fmi::Error;
use mobman_fmu_common::source::Plans;
use std::sync::Arc;

#[test]
fn instances_with_the_same_inputs_share_one_plan_while_one_lives() {
    let plans: Plans<Vec<f64>> = Plans::new();
    let made = std::cell::Cell::new(0);
    let make = |x: f64| {
        made.set(made.get() + 1);
        Ok(vec![x; 3])
    };
    let a = plans.get(b"one", || make(1.0)).unwrap();
    let b = plans.get(b"one", || make(9.0)).unwrap();
    assert!(
        Arc::ptr_eq(&a, &b),
        "the second instance made a plan of its own"
    );
    let c = plans.get(b"two", || make(2.0)).unwrap();
    assert_eq!((made.get(), c[0]), (2, 2.0), "other inputs, another plan");
    drop((a, b));
    // The last instance gone, the plan goes too: the next one makes it again.
    let d = plans.get(b"one", || make(3.0)).unwrap();
    assert_eq!((made.get(), d[0]), (3, 3.0));
}

#[test]
fn a_refused_plan_is_not_kept() {
    let plans: Plans<u8> = Plans::new();
    let refused = plans.get(b"k", || Err(Error::refused("infeasible plan")));
    assert!(refused.is_err());
    assert_eq!(*plans.get(b"k", || Ok(7)).unwrap(), 7);
}

#[test]
fn threads_asking_at_once_get_one_plan() {
    let plans: Arc<Plans<u64>> = Arc::new(Plans::new());
    let made = Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let got: Vec<Arc<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|_| {
                let (plans, made) = (plans.clone(), made.clone());
                s.spawn(move || {
                    plans
                        .get(b"same", || {
                            made.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                            Ok(42)
                        })
                        .unwrap()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(made.load(std::sync::atomic::Ordering::SeqCst), 1);
    assert!(got.iter().all(|p| Arc::ptr_eq(p, &got[0])));
}
