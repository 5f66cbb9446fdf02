//! `fmu-cycle <model identifier>`: one instantiate / initialize / 1000 steps / FMU state round
//! trip / terminate / free cycle through the C ABI, for running under valgrind (`make valgrind`).

use mobman_fmi2::sys::fmi2Status::fmi2OK;
use mobman_testkit::Fmu;

fn main() {
    let id = std::env::args()
        .nth(1)
        .expect("usage: fmu-cycle <model identifier>");
    let fmu = Fmu::load(&id);
    let inputs = fmu.names("input");
    let names: Vec<&str> = inputs.iter().map(|s| s.as_str()).collect();
    {
        let i = fmu.initialized("valgrind");
        for k in 0..1000 {
            if !names.is_empty() {
                // Small, finite inputs; for the controller keep the elbow off the singularity.
                let v: Vec<f64> = names
                    .iter()
                    .map(|n| {
                        if *n == "theta_2" {
                            -0.5
                        } else {
                            0.01 * (k % 7) as f64
                        }
                    })
                    .collect();
                assert_eq!(i.set_reals(&names, &v), fmi2OK);
            }
            assert_eq!(
                i.do_step(k as f64 * 1e-3, 1e-3),
                fmi2OK,
                "{:?}",
                i.take_messages()
            );
            if k == 500 {
                let bytes = i.serialized();
                assert_eq!(i.restore(&bytes), fmi2OK);
            }
        }
        // A refused call logs through the callback and leaves the Error state; the FMU state
        // taken before brings the instance back.
        let before = i.serialized();
        assert_ne!(i.do_step(0.0, -1.0), fmi2OK);
        assert_eq!(i.restore(&before), fmi2OK, "{:?}", i.take_messages());
        assert_eq!(unsafe { (fmu.api.terminate)(i.c) }, fmi2OK);
        println!(
            "{id}: {} values after 1000 steps, {} messages",
            i.all_reals().len(),
            i.take_messages().len()
        );
    }
}
