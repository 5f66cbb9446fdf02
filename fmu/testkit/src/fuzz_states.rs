//! What the two fuzzers do alike with FMU states: a pool of slots, each an FMU state and what
//! the reference knew when it was taken, and the four operations on it (take, restore, free,
//! give back serialized and perhaps altered). An edition supplies its C calls, each judged
//! against its own reference ([`States::call`]).

use crate::fmi3::Instance3;
use crate::Instance;
use mobman_fmi2::sys::fmi2Status;
use mobman_fmi3::sys::fmi3Status;
use proptest::prelude::*;
use std::ffi::c_void;
use std::ptr::null_mut;

/// An FMU state of either edition (both are `void*`).
pub type Ptr = *mut c_void;

/// How many FMU states a sequence juggles.
pub const SLOTS: usize = 3;

/// One operation on the pool (`slot` in `0..SLOTS`).
#[derive(Debug, Clone)]
pub enum StateOp {
    Get {
        slot: usize,
    },
    Set {
        slot: usize,
    },
    Free {
        slot: usize,
    },
    /// Serialize the slot's state, apply `mutation`, deserialize it into the slot.
    Roundtrip {
        slot: usize,
        mutation: Mutation,
    },
}

/// The pool's operations, restoring a state the most often (it is a way out of Error).
pub fn state_op() -> impl Strategy<Value = StateOp> {
    prop_oneof![
        2 => (0..SLOTS).prop_map(|slot| StateOp::Get { slot }),
        3 => (0..SLOTS).prop_map(|slot| StateOp::Set { slot }),
        1 => (0..SLOTS).prop_map(|slot| StateOp::Free { slot }),
        2 => (0..SLOTS, mutation()).prop_map(|(slot, mutation)| StateOp::Roundtrip { slot, mutation }),
    ]
}

/// A taken FMU state and the reference's snapshot at that time.
pub struct Slot<S> {
    pub state: Ptr,
    pub snapshot: S,
}

/// An empty pool.
pub fn pool<S>() -> Vec<Option<Slot<S>>> {
    (0..SLOTS).map(|_| None).collect()
}

/// One FMU-state call of the edition's C API.
pub enum StateCall<'a> {
    Get(&'a mut Ptr),
    Set(Ptr),
    Free(&'a mut Ptr),
    Size(Ptr, &'a mut usize),
    Serialize(Ptr, &'a mut [u8]),
    Deserialize(&'a [u8], &'a mut Ptr),
}

/// The call `$call` through the instance `$i` of either edition (their function tables name
/// the six functions alike), with the edition's names of them in the enum's order.
macro_rules! state_call {
    ($call:expr, $i:expr; $($name:literal)*) => {{
        let (a, c, n) = (&$i.fmu.api, $i.c, [$($name),*]);
        match $call {
            StateCall::Get(s) => (n[0], unsafe { (a.get_fmu_state)(c, s) }),
            StateCall::Set(s) => (n[1], unsafe { (a.set_fmu_state)(c, s) }),
            StateCall::Free(s) => (n[2], unsafe { (a.free_fmu_state)(c, s) }),
            StateCall::Size(s, k) => (n[3], unsafe { (a.serialized_fmu_state_size)(c, s, k) }),
            StateCall::Serialize(s, b) => (n[4], unsafe {
                (a.serialize_fmu_state)(c, s, b.as_mut_ptr().cast(), b.len())
            }),
            StateCall::Deserialize(b, out) => (n[5], unsafe {
                (a.deserialize_fmu_state)(c, b.as_ptr().cast(), b.len(), out)
            }),
        }
    }};
}

impl StateCall<'_> {
    /// Makes the call through an FMI 2.0 instance: the function's name and its status.
    pub fn fmi2(self, i: &Instance<'_>) -> (&'static str, fmi2Status) {
        state_call!(self, i; "fmi2GetFMUstate" "fmi2SetFMUstate" "fmi2FreeFMUstate"
            "fmi2SerializedFMUstateSize" "fmi2SerializeFMUstate" "fmi2DeSerializeFMUstate")
    }

    /// Makes the call through an FMI 3.0 instance: the function's name and its status.
    pub fn fmi3(self, i: &Instance3<'_>) -> (&'static str, fmi3Status) {
        state_call!(self, i; "fmi3GetFMUState" "fmi3SetFMUState" "fmi3FreeFMUState"
            "fmi3SerializedFMUStateSize" "fmi3SerializeFMUState" "fmi3DeserializeFMUState")
    }
}

/// A fuzz run of one edition, as the pool sees it.
pub trait States {
    /// What the reference knows of the instance (its state, its time).
    type Snapshot: Copy;
    fn slots(&mut self) -> &mut Vec<Option<Slot<Self::Snapshot>>>;
    fn snapshot(&mut self) -> Self::Snapshot;
    fn restore(&mut self, snapshot: Self::Snapshot);
    /// Counts a serialized state given back: accepted or refused.
    fn deserialized(&mut self, accepted: bool);
    /// Makes the call, judges its status and messages against the reference (`Err`: a
    /// violation) and says whether the FMU answered OK to it.
    fn call(&mut self, call: StateCall<'_>) -> Result<bool, String>;
    /// Frees a state outside the sequence (unjudged): a replaced slot's, the pool at the end.
    fn release(&mut self, state: &mut Ptr);
}

/// Applies `op` to the run's pool.
pub fn apply<R: States>(run: &mut R, op: &StateOp) -> Result<(), String> {
    match op {
        StateOp::Get { slot } => {
            let mut s = run.slots()[*slot].as_ref().map_or(null_mut(), |s| s.state);
            if run.call(StateCall::Get(&mut s))? {
                let snapshot = run.snapshot();
                run.slots()[*slot] = Some(Slot { state: s, snapshot });
            }
        }
        StateOp::Set { slot } => {
            let Some((state, snapshot)) =
                run.slots()[*slot].as_ref().map(|s| (s.state, s.snapshot))
            else {
                return Ok(());
            };
            if run.call(StateCall::Set(state))? {
                run.restore(snapshot);
            }
        }
        StateOp::Free { slot } => {
            let Some(mut s) = run.slots()[*slot].take() else {
                return Ok(());
            };
            if !run.call(StateCall::Free(&mut s.state))? {
                run.slots()[*slot] = Some(s);
            }
        }
        StateOp::Roundtrip { slot, mutation } => return roundtrip(run, *slot, mutation),
    }
    Ok(())
}

/// Serializes a saved state, alters it, and gives it back: an altered state must be refused.
fn roundtrip<R: States>(run: &mut R, slot: usize, mutation: &Mutation) -> Result<(), String> {
    let Some((state, snapshot)) = run.slots()[slot].as_ref().map(|s| (s.state, s.snapshot)) else {
        return Ok(());
    };
    let mut n = 0usize;
    if !run.call(StateCall::Size(state, &mut n))? {
        return Ok(());
    }
    let mut bytes = vec![0u8; n];
    if !run.call(StateCall::Serialize(state, &mut bytes))? {
        return Ok(());
    }
    let altered = mutation.apply(bytes.clone());
    let mut out: Ptr = null_mut();
    let accepted = run.call(StateCall::Deserialize(&altered, &mut out))?;
    run.deserialized(accepted);
    if accepted {
        if altered != bytes {
            return Err(format!("an altered state ({mutation:?}) was accepted"));
        }
        // The deserialized state replaces the slot's (freed first).
        let mut old = run.slots()[slot].take().expect("checked").state;
        run.release(&mut old);
        run.slots()[slot] = Some(Slot {
            state: out,
            snapshot,
        });
    }
    Ok(())
}

/// Frees every state left in the pool.
pub fn release_all<R: States>(run: &mut R) {
    let left: Vec<Slot<R::Snapshot>> = run.slots().iter_mut().filter_map(Option::take).collect();
    for mut s in left {
        run.release(&mut s.state);
    }
}

/// How a serialized state is altered before it is given back.
#[derive(Debug, Clone)]
pub enum Mutation {
    None,
    FlipBit(usize),
    Truncate(usize),
    Append(u8),
    Random(usize),
}

/// How a serialized state is altered, mostly not at all.
pub(crate) fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => Just(Mutation::None),
        2 => (0usize..20_000).prop_map(Mutation::FlipBit),
        1 => (0usize..2_000).prop_map(Mutation::Truncate),
        1 => any::<u8>().prop_map(Mutation::Append),
        1 => (0usize..2_000).prop_map(Mutation::Random),
    ]
}

impl Mutation {
    /// The altered bytes.
    pub(crate) fn apply(&self, mut bytes: Vec<u8>) -> Vec<u8> {
        let n = bytes.len().max(1);
        match self {
            Mutation::None => {}
            Mutation::FlipBit(k) if !bytes.is_empty() => bytes[k / 8 % n] ^= 1 << (k % 8),
            Mutation::FlipBit(_) => {}
            Mutation::Truncate(k) => bytes.truncate(k % n),
            Mutation::Append(b) => bytes.push(*b),
            Mutation::Random(k) => {
                let mut noise = crate::conformance::Noise(*k as u64 + 1);
                bytes = noise.bytes(k % (2 * n));
            }
        }
        bytes
    }
}
