//! A per-call time limit for tests: [`bounded`] runs one FMU call and, should it not return
//! within [`LIMIT`], a monitor thread prints which call hung and aborts the process, so that a
//! hang fails the run loudly instead of holding it (issue 14: no call takes the importer
//! hostage).

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

/// The longest one call may take. The FMUs' own bound is far below it (at most 100 000
/// integrator substeps, about 0.1 s); the margin is for a loaded 2-core machine.
pub const LIMIT: Duration = Duration::from_secs(10);

static NEXT: AtomicU64 = AtomicU64::new(0);

fn calls() -> &'static Mutex<HashMap<u64, (Instant, String)>> {
    static CALLS: OnceLock<Mutex<HashMap<u64, (Instant, String)>>> = OnceLock::new();
    CALLS.get_or_init(|| {
        std::thread::spawn(|| loop {
            std::thread::sleep(Duration::from_millis(100));
            let open = calls().lock().unwrap_or_else(|p| p.into_inner());
            if let Some((start, what)) = open.values().find(|(s, _)| s.elapsed() > LIMIT) {
                eprintln!(
                    "watchdog: {what} has not returned after {:.1} s (limit {LIMIT:?}): aborting",
                    start.elapsed().as_secs_f64()
                );
                std::process::abort();
            }
        });
        Mutex::new(HashMap::new())
    })
}

/// Runs `f` (one FMU call, described by `what`) under the time limit.
pub fn bounded<T>(what: impl FnOnce() -> String, f: impl FnOnce() -> T) -> T {
    let id = NEXT.fetch_add(1, Ordering::Relaxed);
    calls()
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .insert(id, (Instant::now(), what()));
    let out = f();
    calls()
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .remove(&id);
    out
}
