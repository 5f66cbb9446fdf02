//! The source role: an FMU whose outputs are a pure function of its parameters and time (the
//! trajectory). The table reads what the plan is made of at initialization; the plan itself is
//! rebuilt from that when needed, so an FMU state holds only the inputs, and every output is
//! the plan at the FMU's time (after `DoStep(t, h)`, at `t + h`).
//!
//! Since the outputs are a pure function, the instance keeps what it computed (the plan, and
//! the outputs by time) across resets: a study's runs reset and initialize the same plan again
//! and again, and then read the bits computed the first time instead of sampling the plan again.
//! Instances of one process with the same inputs share one plan ([`Plans`]): a thousand live
//! trajectories, or a study's workers on threads, make it once.

use mobman_fmi::{Causality, Error, Logger, Model, ModelInfo, Result, Values, Variable};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::fmt::Debug;
use std::sync::{Arc, Mutex, Weak};

/// What a source FMU states: its table, what a plan is made of and how outputs come from it.
pub trait SourceTable: Debug + Clone + Default + 'static {
    /// What the plan is made of, read from the parameters (kept in FMU states).
    type Inputs: Debug + Clone + Serialize + DeserializeOwned;
    /// The plan (rebuilt from the inputs, never serialized).
    type Plan: Debug + Clone + Send + Sync + 'static;
    const INFO: &'static ModelInfo;
    const VARIABLES: &'static [Variable];

    /// The process's plans of this table by inputs (a `static` of the table's own: Rust has no
    /// generic statics).
    fn plans() -> &'static Plans<Self::Plan>;

    /// The inputs from the parameters, or why they are refused.
    fn read(v: &Values) -> Result<Self::Inputs>;
    /// The plan, or why it cannot be made.
    fn plan(inputs: &Self::Inputs) -> Result<Self::Plan>;
    /// The outputs at time `t`.
    fn write(plan: &Self::Plan, v: &mut Values, t: f64);
}

/// The plans the live instances of a process use, by their inputs' serialized bytes: a plan is
/// a pure function of them, so instances with the same inputs share one, and it goes when the
/// last of them does (its entry too: an unloaded library leaves nothing allocated).
#[derive(Debug)]
pub struct Plans<P: 'static>(Mutex<Entries<P>>);

/// Each plan's inputs and the plan, held weakly: the instances hold it.
type Entries<P> = Vec<(Vec<u8>, Weak<Shared<P>>)>;

/// A plan of [`Plans`], shared by the instances with its inputs.
#[derive(Debug)]
pub struct Shared<P: 'static> {
    plan: P,
    plans: &'static Plans<P>,
}

impl<P> std::ops::Deref for Shared<P> {
    type Target = P;
    fn deref(&self) -> &P {
        &self.plan
    }
}

impl<P> Drop for Shared<P> {
    fn drop(&mut self) {
        // Its entry, found by address (a dead plan's `Weak` still points at it; the inputs are
        // kept in the entry alone).
        let mut plans = self.plans.lock();
        plans.retain(|(_, plan)| !std::ptr::eq(plan.as_ptr(), self));
        if plans.is_empty() {
            *plans = Vec::new();
        }
    }
}

impl<P> Plans<P> {
    pub const fn new() -> Self {
        Plans(Mutex::new(Vec::new()))
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Entries<P>> {
        self.0.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The plan of the inputs `key`: a live instance's, or made by `make` (the lock held, so two
    /// threads asking at once make it once).
    pub fn get(
        &'static self,
        key: &[u8],
        make: impl FnOnce() -> Result<P>,
    ) -> Result<Arc<Shared<P>>> {
        let mut plans = self.lock();
        if let Some(plan) = plans
            .iter()
            .find(|(k, _)| k == key)
            .and_then(|(_, p)| p.upgrade())
        {
            return Ok(plan);
        }
        let plan = Arc::new(Shared {
            plan: make()?,
            plans: self,
        });
        plans.push((key.to_vec(), Arc::downgrade(&plan)));
        Ok(plan)
    }

    /// How many plans live instances hold.
    pub fn live(&self) -> usize {
        self.lock()
            .iter()
            .filter(|(_, p)| p.strong_count() > 0)
            .count()
    }
}

impl<P> Default for Plans<P> {
    fn default() -> Self {
        Self::new()
    }
}

/// How many points of outputs a memo keeps (16 s at 1 ms steps; about 3.5 MB for the
/// trajectory's 27 outputs); later points are computed each time.
const MEMO_POINTS: usize = 16384;

/// What an instance computed for the inputs `key` (their serialized bytes): the plan, and the
/// outputs at each time met (by the time's bits), `outputs.len()` numbers a point.
#[derive(Debug)]
struct Memo<P: 'static> {
    key: Vec<u8>,
    plan: Option<Arc<Shared<P>>>,
    outputs: Vec<u32>,
    at: HashMap<u64, usize>,
    rows: Vec<f64>,
    /// The times of the rows, in the order met, and the row after the last one read: a run
    /// meets the times in the order it met them before, so the next row is found without a
    /// probe of `at` (a cache miss at every step of a 3.5 MB memo).
    times: Vec<u64>,
    next: usize,
}

impl<P: 'static> Default for Memo<P> {
    fn default() -> Self {
        Memo {
            key: Vec::new(),
            plan: None,
            outputs: Vec::new(),
            at: HashMap::new(),
            rows: Vec::new(),
            times: Vec::new(),
            next: 0,
        }
    }
}

impl<P: 'static> Memo<P> {
    /// Forgets everything unless it is for `key`.
    fn keep_only(&mut self, key: &[u8], table: &[Variable]) {
        if self.key != key {
            *self = Memo {
                key: key.to_vec(),
                outputs: table
                    .iter()
                    .filter(|v| v.causality == Causality::Output && v.is_real())
                    .map(|v| v.vr)
                    .collect(),
                ..Memo::default()
            };
        }
    }

    /// The outputs at `t` into `v`, if they were computed.
    fn read(&mut self, v: &mut Values, t: f64) -> bool {
        let bits = t.to_bits();
        let row = match self.times.get(self.next) {
            Some(&next) if next == bits => self.next,
            _ => match self.at.get(&bits) {
                Some(&row) => row,
                None => return false,
            },
        };
        self.next = row + 1;
        let n = self.outputs.len();
        for (&vr, &x) in self.outputs.iter().zip(&self.rows[row * n..(row + 1) * n]) {
            v.set_real(vr, x);
        }
        true
    }

    /// Keeps the outputs at `t` from `v` (while there is room).
    fn keep(&mut self, v: &Values, t: f64) {
        if self.at.len() < MEMO_POINTS {
            self.at.insert(t.to_bits(), self.at.len());
            self.times.push(t.to_bits());
            self.rows.extend(self.outputs.iter().map(|&vr| v.real(vr)));
        }
    }
}

/// A source FMU: `T`'s table over its plan.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct SourceFmu<T: SourceTable> {
    inputs: Option<T::Inputs>,
    /// The inputs' serialized bytes (empty: not yet known), the memo's key.
    #[serde(skip)]
    key: Vec<u8>,
    /// Shared by the instance and its FMU states (each point computed from the inputs `key`).
    #[serde(skip)]
    memo: Arc<Mutex<Memo<T::Plan>>>,
}

impl<T: SourceTable> Default for SourceFmu<T> {
    fn default() -> Self {
        SourceFmu {
            inputs: None,
            key: Vec::new(),
            memo: Arc::default(),
        }
    }
}

impl<T: SourceTable> SourceFmu<T> {
    fn write_outputs(&mut self, v: &mut Values, t: f64) -> Result {
        let inputs = self
            .inputs
            .as_ref()
            .ok_or_else(|| Error::failed("the plan is not initialized"))?;
        if self.key.is_empty() {
            self.key = postcard::to_allocvec(inputs)
                .map_err(|e| Error::failed(format!("the plan's inputs: {e}")))?;
        }
        let mut memo = self.memo.lock().unwrap_or_else(|p| p.into_inner());
        memo.keep_only(&self.key, T::VARIABLES);
        if memo.read(v, t) {
            return Ok(());
        }
        if memo.plan.is_none() {
            memo.plan = Some(T::plans().get(&self.key, || T::plan(inputs))?);
        }
        T::write(memo.plan.as_deref().expect("made above"), v, t);
        memo.keep(v, t);
        Ok(())
    }
}

impl<T: SourceTable> Model for SourceFmu<T> {
    const INFO: &'static ModelInfo = T::INFO;

    fn variables() -> &'static [Variable] {
        T::VARIABLES
    }

    fn after_reset(&self) -> Self {
        SourceFmu {
            memo: self.memo.clone(),
            ..SourceFmu::default()
        }
    }

    fn initialize(&mut self, v: &mut Values, t: f64, _: &mut Logger) -> Result {
        self.inputs = Some(T::read(v)?);
        self.key.clear();
        self.write_outputs(v, t)
    }

    fn update_outputs(&mut self, v: &mut Values, t: f64, _: &mut Logger) -> Result {
        self.write_outputs(v, t)
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, _: &mut Logger) -> Result {
        self.write_outputs(v, t + h)
    }
}
