//! One FMU instance: a generic `Instance<M>` that owns the values, the state
//! machine and the model's state, seen by the exports through the
//! object-safe `Component` trait (so one library serves several models).
//!
//! A call the standard forbids (wrong state, unknown value reference, a
//! variable that may not be set now, NaN, out of range) is refused with
//! fmi2Error and a logged reason and leaves the instance unchanged; a failing
//! computation (initialization, a step, a panic) puts it in the Error state.

use super::logging::Logger;
use super::slots::{self, Computed, SetRule};
use super::state::State;
use super::types::{Fmi2Boolean, Fmi2String, Status};
use super::{Model, StepOutcome, Values};
use crate::description::{Causality, Initial, ModelDescription, VarType, Variability, Variable};
use serde::{Deserialize, Serialize};
use std::any::Any;
use std::ffi::CString;
use std::path::PathBuf;

/// Version of the serialized FMU state layout; bump it when `Saved` or the
/// framing below changes. 2: framed and checksummed (1 was bare bincode).
pub const STATE_FORMAT_VERSION: u32 = 2;

/// Leading bytes of every serialized FMU state of this layer.
pub const STATE_MAGIC: [u8; 8] = *b"VDCSFMU\0";

/// Framing of a serialized FMU state: magic (8 bytes), format version (u32
/// LE), payload length (u64 LE), SHA-256 of the payload (32 bytes), payload
/// (bincode of (GUID, snapshot)). Bytes that are not exactly what
/// fmi2SerializeFMUstate wrote (another file, a truncated or corrupted copy)
/// are refused before anything is decoded; the payload is then decoded with
/// a size limit, so that no length field can make the decoder allocate more
/// than the bytes it was given.
pub const STATE_HEADER_LEN: usize = 8 + 4 + 8 + 32;

/// Frame a payload as a serialized FMU state (see `STATE_HEADER_LEN`).
pub fn frame(payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(STATE_HEADER_LEN + payload.len());
    out.extend_from_slice(&STATE_MAGIC);
    out.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&sha256(payload));
    out.extend_from_slice(payload);
    out
}

/// The payload of bytes `frame` wrote, or why they are not: no header or
/// another magic, another format version, another length, another checksum
/// (checked in that order, before a byte of the payload is decoded).
/// The reason is a message: fmi2DeSerializeFMUstate logs it and fails.
pub fn unframe(bytes: &[u8]) -> Result<&[u8], String> {
    if bytes.len() < STATE_HEADER_LEN || bytes[..8] != STATE_MAGIC {
        return Err(format!(
            "{} bytes that are not a serialized FMU state of this FMU (no {STATE_HEADER_LEN}-byte header starting with {:?})",
            bytes.len(),
            String::from_utf8_lossy(&STATE_MAGIC[..7])
        ));
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != STATE_FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {version}, this FMU reads version {STATE_FORMAT_VERSION}"
        ));
    }
    let len = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes"));
    let payload = &bytes[STATE_HEADER_LEN..];
    if len != payload.len() as u64 {
        return Err(format!(
            "serialized FMU state is truncated or extended: {} payload bytes, the header says {len}",
            payload.len()
        ));
    }
    if sha256(payload)[..] != bytes[20..52] {
        return Err(
            "serialized FMU state is corrupted: its SHA-256 checksum does not match".to_string(),
        );
    }
    Ok(payload)
}

fn state_codec(limit: usize) -> impl bincode::Options {
    use bincode::Options;
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
        .with_limit(limit as u64)
}

fn sha256(data: &[u8]) -> [u8; 32] {
    use sha2::Digest;
    sha2::Sha256::digest(data).into()
}

/// Relative tolerance for comparing times (communication point against the
/// instance's time, end of the last step against the stop time). Relative to
/// max(|t|, 1 s) so that it also works at t = 0.
pub const TIME_REL_TOL: f64 = 1e-9;

fn times_match(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_REL_TOL * a.abs().max(b.abs()).max(1.0)
}

/// What an instance is made from (the instance name lives in the logger,
/// the only place that uses it).
pub struct InstanceArgs {
    pub resource_dir: PathBuf,
    pub logger: Logger,
}

/// An FMU state as handed to the master (behind an opaque pointer).
pub struct FmuState {
    guid: String,
    snapshot: Box<dyn Any>,
}

impl std::fmt::Debug for FmuState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FmuState({})", self.guid)
    }
}

/// The interface the exports see.
///
/// Every `Err` here is a `String` on purpose: it is the reason the export
/// logs with fmi2Error (fmi3Error) before returning that status, and a
/// master receives nothing else through the C ABI, so a message is all
/// there is. Initialization's reason comes typed from the model
/// (`ModelError`) and is logged as it displays.
pub trait Component {
    fn guid(&self) -> &str;
    fn state(&self) -> State;
    fn logger(&mut self) -> &mut Logger;
    /// Enter Error or Fatal after a panic caught by the export.
    fn fail(&mut self, state: State);
    fn resource_dir(&self) -> &std::path::Path;

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, String>;
    fn enter_initialization_mode(&mut self) -> Result<Status, String>;
    fn exit_initialization_mode(&mut self) -> Result<Status, String>;
    fn terminate(&mut self) -> Result<Status, String>;
    fn reset(&mut self) -> Result<Status, String>;

    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<Status, String>;
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<Status, String>;
    fn get_boolean(&mut self, vr: &[u32], out: &mut [Fmi2Boolean]) -> Result<Status, String>;
    /// The returned pointers stay valid until the next GetString call.
    fn get_string(&mut self, vr: &[u32], out: &mut [Fmi2String]) -> Result<Status, String>;
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<Status, String>;
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<Status, String>;
    fn set_boolean(&mut self, vr: &[u32], v: &[Fmi2Boolean]) -> Result<Status, String>;
    fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<Status, String>;

    fn get_fmu_state(&mut self) -> FmuState;
    fn set_fmu_state(&mut self, s: &FmuState) -> Result<Status, String>;
    fn serialize_fmu_state(&self, s: &FmuState) -> Result<Vec<u8>, String>;
    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<FmuState, String>;

    fn do_step(&mut self, t: f64, h: f64) -> Result<Status, String>;
    fn last_successful_time(&self) -> f64;
    fn terminated(&self) -> bool;
    /// The instance's time (the independent variable FMI 3.0 lets a master read).
    fn time(&self) -> f64;
}

/// Everything an FMU state holds.
#[derive(Clone, Serialize, Deserialize)]
struct Saved<M> {
    state: State,
    values: Values,
    model: Option<M>,
    /// Outputs in `values` are stale (a value was set since they were written).
    dirty: bool,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    last_successful_time: f64,
    terminated: bool,
}

impl<M: Model> Saved<M> {
    fn initial(md: &ModelDescription) -> Self {
        Saved {
            state: State::Instantiated,
            values: Values::from_start(md),
            model: None,
            dirty: true,
            time: md.default_experiment.start_time,
            start_time: md.default_experiment.start_time,
            stop_time: None,
            tolerance: None,
            last_successful_time: md.default_experiment.start_time,
            terminated: false,
        }
    }
}

pub struct Instance<M: Model> {
    md: &'static ModelDescription,
    guid: String,
    logger: Logger,
    resource_dir: PathBuf,
    /// Per type, value reference -> index in `md.variables`.
    index: [Vec<usize>; 4],
    /// Per type, value reference -> what fmi2Set* checks (`check_settable`
    /// and the range, gathered once).
    rules: [Vec<SetRule>; 4],
    /// The slots the model computes (not set by the master): its Reals are
    /// checked to be finite after every computation, and a computation
    /// that fails the check is taken back (`publish`), so that a failed
    /// computation leaves the last published, finite values readable
    /// (fmi2GetReal is allowed in Error).
    computed: Computed,
    s: Saved<M>,
    strings_out: Vec<CString>,
    /// A tunable parameter may have changed since the model took its
    /// parameters (`Model::parameters_changed` before the next step). Not
    /// in `Saved`, so that an FMU state's bytes stay as they were: a
    /// restored state raises it instead.
    retune: bool,
}

fn type_slot(t: VarType) -> usize {
    match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

impl<M: Model> Instance<M> {
    pub fn new(guid: String, args: InstanceArgs) -> Self {
        let md = M::description();
        let mut index: [Vec<usize>; 4] = Default::default();
        for (i, v) in md.variables.iter().enumerate() {
            let slot = &mut index[type_slot(v.var_type())];
            let vr = v.value_reference as usize;
            if slot.len() <= vr {
                slot.resize(vr + 1, usize::MAX);
            }
            slot[vr] = i;
        }
        Instance {
            md,
            guid,
            logger: args.logger,
            resource_dir: args.resource_dir,
            index,
            rules: slots::set_rules(md, settable_in),
            computed: Computed::new(md),
            s: Saved::initial(md),
            strings_out: Vec::new(),
            retune: false,
        }
    }

    /// Every value reference names a variable of type `t`.
    fn all_known(&self, t: VarType, vr: &[u32]) -> bool {
        let index = &self.index[type_slot(t)];
        vr.iter()
            .all(|&r| index.get(r as usize).is_some_and(|&i| i != usize::MAX))
    }

    fn variable(&self, t: VarType, vr: u32) -> Result<&'static Variable, String> {
        let md = self.md;
        match self.index[type_slot(t)].get(vr as usize) {
            Some(&i) if i != usize::MAX => Ok(&md.variables[i]),
            _ => Err(format!("no {t:?} variable has value reference {vr}")),
        }
    }

    fn check_lengths(vr: &[u32], n: usize) -> Result<(), String> {
        if vr.len() != n {
            return Err(format!("{} value references but {n} values", vr.len()));
        }
        Ok(())
    }

    /// `settable_in` of the current state, worded.
    fn check_settable(&self, v: &Variable) -> Result<(), String> {
        let st = self.s.state;
        if settable_in(v, st) {
            Ok(())
        } else {
            Err(format!(
                "{} ({:?}, {:?}) may not be set in state {st:?}",
                v.name, v.causality, v.variability
            ))
        }
    }

    fn check_range(v: &Variable, x: f64) -> Result<(), String> {
        if let Some(min) = v.min {
            if x < min {
                return Err(format!("{} = {x} is below its min {min}", v.name));
            }
        }
        if let Some(max) = v.max {
            if x > max {
                return Err(format!("{} = {x} is above its max {max}", v.name));
            }
        }
        Ok(())
    }

    fn check_finite(&self, values: &Values, when: &str) -> Result<(), String> {
        check_finite(self.md, &self.computed, values, when)
    }

    /// The snapshot inside an FMU state taken from an instance of this model.
    fn own_snapshot<'a>(&self, s: &'a FmuState) -> Result<&'a Saved<M>, String> {
        if s.guid != self.guid {
            return Err(format!(
                "the FMU state belongs to another model (GUID {})",
                s.guid
            ));
        }
        s.snapshot
            .downcast_ref::<Saved<M>>()
            .ok_or_else(|| "the FMU state has the wrong type".to_string())
    }

    /// The outputs `model` computes from the current values, written over
    /// them and checked: kept only when every computed Real is finite. On
    /// `Err` the instance's values are those of before the call (the
    /// computed slots are saved first and put back; the others the model
    /// does not write).
    fn publish(&mut self, model: &M, when: &str) -> Result<(), String> {
        publish(self.md, &mut self.computed, &mut self.s.values, when, |v| {
            model.write_outputs(v)
        })?;
        self.s.dirty = false;
        Ok(())
    }

    /// Bring outputs up to date after values were set.
    /// In Error the values are those published last, not recomputed: the
    /// computation that failed would fail again.
    fn refresh(&mut self) -> Result<(), String> {
        if !self.s.dirty || self.s.state == State::Error {
            return Ok(());
        }
        match (&self.s.model, self.s.state) {
            (Some(m), _) => {
                // as `publish` (a tunable parameter set since the last step
                // may make an output overflow: the read fails, nothing is
                // published)
                publish(
                    self.md,
                    &mut self.computed,
                    &mut self.s.values,
                    "outputs of the values set since the last step",
                    |v| m.write_outputs(v),
                )?;
            }
            (None, State::InitializationMode) => {
                // Tentative: what the outputs would be if initialization ended now.
                let m = M::initialize(&self.s.values, self.s.start_time, &mut self.logger)
                    .map_err(|e| {
                        format!("outputs cannot be computed with the current parameters: {e}")
                    })?;
                let mut tentative = self.s.values.clone();
                m.write_outputs(&mut tentative);
                self.check_finite(&tentative, "outputs during initialization")?;
                self.s.values = tentative;
            }
            (None, _) => {}
        }
        self.s.dirty = false;
        Ok(())
    }

    fn get<T: Copy>(
        &mut self,
        t: VarType,
        vr: &[u32],
        out: &mut [T],
        read: impl Fn(&Values, usize) -> T,
    ) -> Result<Status, String> {
        Self::check_lengths(vr, out.len())?;
        if !self.all_known(t, vr) {
            for &r in vr {
                self.variable(t, r)?;
            }
        }
        self.refresh()?;
        for (o, &r) in out.iter_mut().zip(vr) {
            *o = read(&self.s.values, r as usize);
        }
        Ok(Status::Ok)
    }

    /// Check every value first, then store them all: a refused call changes
    /// nothing. `admits` is the compact form of the checks (settable now, and
    /// `check`) that lets a value through without a word; only when it
    /// refuses one are the variables read to word the refusal.
    fn set<T: Clone>(
        &mut self,
        t: VarType,
        vr: &[u32],
        v: &[T],
        admits: impl Fn(&SetRule, State, &T) -> bool,
        check: impl Fn(&Variable, &T) -> Result<(), String>,
        store: impl Fn(&mut Values, usize, T),
    ) -> Result<Status, String> {
        Self::check_lengths(vr, v.len())?;
        let (rules, st) = (&self.rules[type_slot(t)], self.s.state);
        let mut tuned = false;
        let admitted = vr.iter().zip(v).all(|(&r, x)| {
            rules.get(r as usize).is_some_and(|rule| {
                tuned |= rule.tunable;
                admits(rule, st, x)
            })
        });
        if !admitted {
            for (&r, x) in vr.iter().zip(v) {
                let var = self.variable(t, r)?;
                self.check_settable(var)?;
                check(var, x)?;
            }
        }
        for (&r, x) in vr.iter().zip(v) {
            store(&mut self.s.values, r as usize, x.clone());
        }
        if !vr.is_empty() {
            self.s.dirty = true;
        }
        // Before initialization the model is built from the values anyway.
        self.retune |= tuned && self.s.model.is_some();
        Ok(Status::Ok)
    }

    fn step(&mut self, t: f64, h: f64) -> Result<Status, String> {
        if !t.is_finite() || !h.is_finite() || h <= 0.0 {
            return Err(format!("invalid step: currentCommunicationPoint = {t}, communicationStepSize = {h} (must be > 0)"));
        }
        if !times_match(t, self.s.time) {
            return Err(format!(
                "communication point {t} does not match the instance's time {}",
                self.s.time
            ));
        }
        let end = t + h;
        if !end.is_finite() {
            return Err(format!("step [{t}, {t} + {h}] ends at {end}"));
        }
        if let Some(stop) = self.s.stop_time {
            if end > stop && !times_match(end, stop) {
                return Err(format!("step [{t}, {end}] ends past the stop time {stop}"));
            }
        }
        self.logger.take_worst();
        // In place: moving a large model out and back costs two copies per step.
        let model = self
            .s
            .model
            .as_mut()
            .ok_or("no model state (not initialized)")?;
        if std::mem::take(&mut self.retune) {
            if let Err(e) = model.parameters_changed(&self.s.values) {
                self.s.state = State::Error;
                return Err(format!("step from t = {t} failed: {e}"));
            }
        }
        let outcome = model.do_step(&self.s.values, self.s.time, h, &mut self.logger);
        let published = publish(
            self.md,
            &mut self.computed,
            &mut self.s.values,
            "fmi2DoStep",
            |v| model.write_outputs(v),
        );
        let outcome = match published {
            Ok(()) => {
                self.s.dirty = false;
                outcome
            }
            // the outputs of before the step stay the readable values
            Err(e) => StepOutcome::Error(e),
        };
        match outcome {
            StepOutcome::Ok => {
                self.s.time = end;
                self.s.last_successful_time = end;
                Ok(self.logger.take_worst().min(Status::Warning))
            }
            StepOutcome::Discard {
                reached_time,
                reason,
            } => {
                self.s.time = reached_time;
                self.s.last_successful_time = reached_time;
                self.s.terminated = true;
                self.s.state = State::StepFailed;
                self.logger.status(
                    Status::Discard,
                    &format!("fmi2DoStep: step discarded at t = {reached_time}: {reason}"),
                );
                Ok(Status::Discard)
            }
            StepOutcome::Error(reason) => {
                self.s.state = State::Error;
                Err(format!("step from t = {t} failed: {reason}"))
            }
        }
    }
}

/// The standard's rules for what may be set in which state (FMI 2.0,
/// section 4.2.4 and the state machine of section 4.2.5).
fn settable_in(v: &Variable, st: State) -> bool {
    v.variability != Variability::Constant
        && match st {
            State::Instantiated => v.has_start(),
            State::InitializationMode => {
                v.causality == Causality::Input || v.effective_initial() == Some(Initial::Exact)
            }
            State::StepComplete => {
                v.causality == Causality::Input
                    || (v.causality == Causality::Parameter
                        && v.variability == Variability::Tunable)
            }
            _ => false,
        }
}

/// A NaN or an infinity a model computed never reaches the master as a
/// value: the computation fails with the variable's name instead.
fn check_finite(
    md: &ModelDescription,
    computed: &Computed,
    values: &Values,
    when: &str,
) -> Result<(), String> {
    match computed.first_not_finite(values) {
        None => Ok(()),
        Some(r) => Err(format!(
            "{when}: the model computed {} = {} (not a finite number)",
            md.variables_of(VarType::Real)
                .find(|v| v.value_reference == r)
                .map_or("?", |v| v.name.as_str()),
            values.real(r)
        )),
    }
}

/// The outputs `write` (a model's `write_outputs`) computes, written over
/// `values` and kept only when every computed Real is finite; else the
/// computed slots are put back as they were and the call fails. The
/// model writes only computed slots, so that is all `values` held
/// before: no copy of the parameters and inputs per step.
fn publish(
    md: &ModelDescription,
    computed: &mut Computed,
    values: &mut Values,
    when: &str,
    write: impl FnOnce(&mut Values),
) -> Result<(), String> {
    computed.save(values);
    write(values);
    check_finite(md, computed, values, when).inspect_err(|_| computed.restore(values))
}

impl<M: Model> Component for Instance<M> {
    fn guid(&self) -> &str {
        &self.guid
    }
    fn state(&self) -> State {
        self.s.state
    }
    fn logger(&mut self) -> &mut Logger {
        &mut self.logger
    }
    fn fail(&mut self, state: State) {
        self.s.state = state;
    }
    fn resource_dir(&self) -> &std::path::Path {
        &self.resource_dir
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, String> {
        if !start.is_finite() {
            return Err(format!("start time {start} is not finite"));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start {
                return Err(format!("stop time {stop} is before the start time {start}"));
            }
        }
        if let Some(tol) = tolerance {
            if tol.is_nan() || tol <= 0.0 {
                return Err(format!("tolerance {tol} must be > 0"));
            }
        }
        self.s.start_time = start;
        self.s.time = start;
        self.s.last_successful_time = start;
        self.s.stop_time = stop;
        self.s.tolerance = tolerance;
        Ok(Status::Ok)
    }

    fn enter_initialization_mode(&mut self) -> Result<Status, String> {
        self.s.state = State::InitializationMode;
        self.s.dirty = true;
        Ok(Status::Ok)
    }

    fn exit_initialization_mode(&mut self) -> Result<Status, String> {
        self.logger.take_worst();
        match M::initialize(&self.s.values, self.s.start_time, &mut self.logger) {
            Ok(m) => {
                // A non-finite output is not published: the values read in
                // Error are those set or computed before (fuzz seed 777,
                // sequence 777047069 read y = -inf here).
                if let Err(e) = self.publish(&m, "initialization") {
                    self.s.state = State::Error;
                    return Err(e);
                }
                self.s.model = Some(m);
                self.s.time = self.s.start_time;
                self.s.last_successful_time = self.s.start_time;
                self.s.state = State::StepComplete;
                Ok(self.logger.take_worst().min(Status::Warning))
            }
            Err(e) => {
                self.s.state = State::Error;
                Err(format!("initialization failed: {e}"))
            }
        }
    }

    fn terminate(&mut self) -> Result<Status, String> {
        self.s.state = State::Terminated;
        Ok(Status::Ok)
    }

    fn reset(&mut self) -> Result<Status, String> {
        self.s = Saved::initial(self.md);
        self.retune = false;
        self.strings_out.clear();
        Ok(Status::Ok)
    }

    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<Status, String> {
        self.get(VarType::Real, vr, out, |v, i| v.reals[i])
    }
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<Status, String> {
        self.get(VarType::Integer, vr, out, |v, i| v.integers[i])
    }
    fn get_boolean(&mut self, vr: &[u32], out: &mut [Fmi2Boolean]) -> Result<Status, String> {
        self.get(VarType::Boolean, vr, out, |v, i| {
            v.booleans[i] as Fmi2Boolean
        })
    }
    fn get_string(&mut self, vr: &[u32], out: &mut [Fmi2String]) -> Result<Status, String> {
        Self::check_lengths(vr, out.len())?;
        for &r in vr {
            self.variable(VarType::String, r)?;
        }
        self.refresh()?;
        self.strings_out = vr
            .iter()
            .map(|&r| super::logging::to_cstring(&self.s.values.strings[r as usize]))
            .collect();
        for (o, s) in out.iter_mut().zip(&self.strings_out) {
            *o = s.as_ptr();
        }
        Ok(Status::Ok)
    }

    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<Status, String> {
        self.set(
            VarType::Real,
            vr,
            v,
            |rule, st, &x| rule.admits_real(st, x),
            |var, &x| {
                if !x.is_finite() {
                    return Err(format!("{} = {x} refused: not a finite number", var.name));
                }
                Self::check_range(var, x)
            },
            |vals, i, x| vals.reals[i] = x,
        )
    }
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<Status, String> {
        self.set(
            VarType::Integer,
            vr,
            v,
            |rule, st, &x| rule.admits_integer(st, x),
            |var, &x| Self::check_range(var, x as f64),
            |vals, i, x| vals.integers[i] = x,
        )
    }
    fn set_boolean(&mut self, vr: &[u32], v: &[Fmi2Boolean]) -> Result<Status, String> {
        self.set(
            VarType::Boolean,
            vr,
            v,
            |rule, st, _| rule.settable(st),
            |_, _| Ok(()),
            |vals, i, x| vals.booleans[i] = x != 0,
        )
    }
    fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<Status, String> {
        self.set(
            VarType::String,
            vr,
            v,
            |rule, st, _| rule.settable(st),
            |_, _| Ok(()),
            |vals, i, x| vals.strings[i] = x,
        )
    }

    fn get_fmu_state(&mut self) -> FmuState {
        FmuState {
            guid: self.guid.clone(),
            snapshot: Box::new(self.s.clone()),
        }
    }

    fn set_fmu_state(&mut self, s: &FmuState) -> Result<Status, String> {
        let saved = self.own_snapshot(s)?;
        self.s = saved.clone();
        self.retune = self.s.model.is_some();
        Ok(Status::Ok)
    }

    fn serialize_fmu_state(&self, s: &FmuState) -> Result<Vec<u8>, String> {
        let saved = self.own_snapshot(s)?;
        use bincode::Options;
        let payload = state_codec(usize::MAX)
            .serialize(&(&self.guid, saved))
            .map_err(|e| format!("serialization failed: {e}"))?;
        Ok(frame(&payload))
    }

    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<FmuState, String> {
        use bincode::Options;
        let payload = unframe(bytes)?;
        let bad = |e: bincode::Error| format!("not a serialized FMU state of this model: {e}");
        let guid: String = state_codec(payload.len())
            .allow_trailing_bytes()
            .deserialize(payload)
            .map_err(bad)?;
        if guid != self.guid {
            return Err(format!(
                "serialized FMU state is of GUID {guid}, this instance is {}",
                self.guid
            ));
        }
        let (_, saved): (String, Saved<M>) = state_codec(payload.len())
            .reject_trailing_bytes()
            .deserialize(payload)
            .map_err(bad)?;
        let n = &self.s.values;
        let v = &saved.values;
        if (
            v.reals.len(),
            v.integers.len(),
            v.booleans.len(),
            v.strings.len(),
        ) != (
            n.reals.len(),
            n.integers.len(),
            n.booleans.len(),
            n.strings.len(),
        ) {
            return Err("serialized FMU state has the wrong number of variables".to_string());
        }
        Ok(FmuState {
            guid,
            snapshot: Box::new(saved),
        })
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<Status, String> {
        self.step(t, h)
    }
    fn last_successful_time(&self) -> f64 {
        self.s.last_successful_time
    }
    fn terminated(&self) -> bool {
        self.s.terminated
    }
    fn time(&self) -> f64 {
        self.s.time
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::test_model::{vr, Conformance};

    fn instance() -> Instance<Conformance> {
        let md = Conformance::description();
        Instance::new(
            "guid".into(),
            InstanceArgs {
                resource_dir: PathBuf::new(),
                logger: Logger::silent(md),
            },
        )
    }

    fn initialized() -> Instance<Conformance> {
        let mut i = instance();
        i.setup_experiment(None, 0.0, Some(1.0)).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    #[test]
    fn set_rules_follow_causality_and_state() {
        let mut i = instance();
        assert!(i.set_real(&[vr::K], &[3.0]).is_ok());
        assert!(i
            .set_real(&[vr::X], &[1.0])
            .unwrap_err()
            .contains("may not be set"));
        i.enter_initialization_mode().unwrap();
        assert!(i.set_real(&[vr::K], &[3.0]).is_ok());
        i.exit_initialization_mode().unwrap();
        // fixed parameter: not after initialization; tunable and input: yes
        assert!(i.set_real(&[vr::K], &[4.0]).is_err());
        assert!(i.set_real(&[vr::GAIN, vr::U], &[2.0, 0.5]).is_ok());
        assert!(i.set_integer(&[vr::STEP_LIMIT], &[3]).is_err());
        assert!(i.set_string(&[vr::LABEL], &["x".into()]).is_err());
        assert!(i.set_boolean(&[vr::HOLD], &[1]).is_ok());
    }

    #[test]
    fn nan_range_and_unknown_refs_are_refused_and_change_nothing() {
        let mut i = instance();
        assert!(i
            .set_real(&[vr::U], &[f64::NAN])
            .unwrap_err()
            .contains("finite"));
        assert!(i.set_real(&[vr::U], &[f64::INFINITY]).is_err());
        assert!(i
            .set_real(&[vr::K, vr::U], &[5.0, 2e6])
            .unwrap_err()
            .contains("max"));
        assert!(i
            .set_real(&[99], &[1.0])
            .unwrap_err()
            .contains("value reference 99"));
        assert!(i
            .set_integer(&[vr::STEP_LIMIT], &[-1])
            .unwrap_err()
            .contains("min"));
        i.enter_initialization_mode().unwrap();
        let mut k = [0.0];
        i.get_real(&[vr::K], &mut k).unwrap();
        assert_eq!(k[0], 2.0, "the refused call set k");
        assert!(i
            .get_real(&[vr::K, vr::U], &mut k)
            .unwrap_err()
            .contains("2 value references"));
    }

    #[test]
    fn outputs_are_available_during_initialization() {
        let mut i = instance();
        i.set_real(&[vr::X0], &[0.25]).unwrap();
        i.enter_initialization_mode().unwrap();
        let mut x = [0.0];
        i.get_real(&[vr::X], &mut x).unwrap();
        assert_eq!(x[0], 0.25);
    }

    #[test]
    fn communication_point_and_stop_time_are_checked() {
        let mut i = initialized();
        assert!(i.do_step(0.1, 0.1).unwrap_err().contains("does not match"));
        assert_eq!(i.do_step(0.0, 0.3).unwrap(), Status::Ok);
        assert_eq!(i.do_step(0.3, 0.3).unwrap(), Status::Ok);
        assert!(i
            .do_step(0.6, 0.5)
            .unwrap_err()
            .contains("past the stop time"));
        // variable step, and a last step overshooting by a rounding error
        assert_eq!(i.do_step(0.6, 0.1).unwrap(), Status::Ok);
        assert_eq!(i.do_step(0.7, 0.3 + 1e-12).unwrap(), Status::Ok);
        assert!(i.do_step(1.0, 0.0).is_err());
    }

    #[test]
    fn discard_sets_terminated_and_last_successful_time() {
        let mut i = instance();
        i.set_integer(&[vr::STEP_LIMIT], &[2]).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i.do_step(0.0, 0.25).unwrap();
        i.do_step(0.25, 0.25).unwrap();
        assert_eq!(i.do_step(0.5, 0.25).unwrap(), Status::Discard);
        assert_eq!(i.state(), State::StepFailed);
        assert!(i.terminated());
        assert_eq!(i.last_successful_time(), 0.5);
    }

    #[test]
    fn serialized_state_restores_bit_for_bit() {
        let mut i = initialized();
        for n in 0..10 {
            i.do_step(n as f64 * 0.01, 0.01).unwrap();
        }
        let st = i.get_fmu_state();
        let bytes = i.serialize_fmu_state(&st).unwrap();
        let run = |i: &mut Instance<Conformance>| {
            let mut xs = Vec::new();
            for n in 10..50 {
                i.set_real(&[vr::U], &[(n as f64).sin()]).unwrap();
                i.do_step(n as f64 * 0.01, 0.01).unwrap();
                let mut x = [0.0];
                i.get_real(&[vr::X], &mut x).unwrap();
                xs.push(x[0].to_bits());
            }
            xs
        };
        let first = run(&mut i);
        let restored = i.deserialize_fmu_state(&bytes).unwrap();
        i.set_fmu_state(&restored).unwrap();
        assert_eq!(run(&mut i), first);
    }

    #[test]
    fn unframe_gives_back_what_frame_wrapped() {
        for payload in [&b""[..], b"x", &[0u8; 1000]] {
            let b = frame(payload);
            assert_eq!(b.len(), STATE_HEADER_LEN + payload.len());
            assert_eq!(unframe(&b), Ok(payload));
        }
    }

    #[test]
    fn deserialize_checks_header_version_checksum_guid_and_length() {
        let mut i = initialized();
        let st = i.get_fmu_state();
        let bytes = i.serialize_fmu_state(&st).unwrap();
        assert!(i.deserialize_fmu_state(&bytes).is_ok());
        let mut wrong_version = bytes.clone();
        wrong_version[8] ^= 0x7;
        assert!(i
            .deserialize_fmu_state(&wrong_version)
            .unwrap_err()
            .contains("format version"));
        let mut not_ours = bytes.clone();
        not_ours[0] ^= 0x55;
        assert!(i
            .deserialize_fmu_state(&not_ours)
            .unwrap_err()
            .contains("not a serialized FMU state"));
        let other: Instance<Conformance> = Instance::new(
            "other".into(),
            InstanceArgs {
                resource_dir: PathBuf::new(),
                logger: Logger::silent(Conformance::description()),
            },
        );
        assert!(other
            .deserialize_fmu_state(&bytes)
            .unwrap_err()
            .contains("GUID"));
        for cut in [
            0,
            1,
            STATE_HEADER_LEN - 1,
            STATE_HEADER_LEN,
            bytes.len() - 3,
        ] {
            assert!(i.deserialize_fmu_state(&bytes[..cut]).is_err(), "cut {cut}");
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(i
            .deserialize_fmu_state(&longer)
            .unwrap_err()
            .contains("truncated or extended"));
        // every single-bit corruption of the payload is caught
        for at in (STATE_HEADER_LEN..bytes.len()).step_by(7) {
            let mut b = bytes.clone();
            b[at] ^= 0x10;
            assert!(i
                .deserialize_fmu_state(&b)
                .unwrap_err()
                .contains("checksum"));
        }
    }

    #[test]
    fn crafted_lengths_behind_a_valid_checksum_allocate_nothing() {
        // Before the framing, bincode read a string length of 2^40 from such
        // bytes and tried to allocate it: the process aborted.
        let i = initialized();
        for len in [u64::MAX, 1 << 40, 1 << 33, 1 << 20] {
            let mut payload = len.to_le_bytes().to_vec();
            payload.extend_from_slice(&[b'{'; 40]);
            let e = i.deserialize_fmu_state(&frame(&payload)).unwrap_err();
            assert!(
                e.contains("not a serialized FMU state of this model"),
                "{e}"
            );
        }
        // the right GUID followed by a snapshot claiming 2^40 reals
        use bincode::Options;
        let mut payload = state_codec(usize::MAX).serialize(&i.guid).unwrap();
        payload.extend_from_slice(&[0u8; 4]);
        payload.extend_from_slice(&(1u64 << 40).to_le_bytes());
        assert!(i.deserialize_fmu_state(&frame(&payload)).is_err());
    }

    #[test]
    fn a_step_must_end_at_a_finite_time() {
        let mut i = instance();
        i.setup_experiment(None, 1e300, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let e = i.do_step(1e300, f64::MAX).unwrap_err();
        assert!(e.contains("ends at inf"), "{e}");
        assert_eq!(i.state(), State::StepComplete, "refused, not failed");
    }

    #[test]
    fn reset_returns_to_start_values() {
        let mut i = initialized();
        i.set_real(&[vr::U], &[7.0]).unwrap();
        i.do_step(0.0, 0.5).unwrap();
        i.reset().unwrap();
        assert_eq!(i.state(), State::Instantiated);
        i.enter_initialization_mode().unwrap();
        let mut u = [0.0];
        i.get_real(&[vr::U], &mut u).unwrap();
        assert_eq!(u[0], 1.0);
    }

    /// Fuzz seed 777, sequence 777047069 (docs/robustness.md, finding 7):
    /// SetReal in initialization mode accepted values from which the model
    /// computes y = gain * x0 = -inf; fmi2ExitInitializationMode failed, but
    /// had already written the outputs, and fmi2GetReal in Error read -inf.
    #[test]
    fn a_failed_initialization_publishes_no_non_finite_output() {
        let mut i = instance();
        i.enter_initialization_mode().unwrap();
        i.set_real(&[vr::X0, vr::GAIN], &[-1e308, 1e10]).unwrap();
        let e = i.exit_initialization_mode().unwrap_err();
        assert!(e.contains("y = -inf"), "{e}");
        assert_eq!(i.state(), State::Error);
        let mut v = [f64::NAN; 6];
        i.get_real(&[0, 1, 2, 3, 4, 5], &mut v).unwrap();
        assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
        assert_eq!(v[vr::X0 as usize], -1e308, "what was set stays readable");
    }

    #[test]
    fn a_failed_step_leaves_the_outputs_of_before_it() {
        let mut i = initialized();
        i.set_real(&[vr::U], &[1e6]).unwrap();
        i.do_step(0.0, 0.1).unwrap();
        let mut before = [0.0; 2];
        i.get_real(&[vr::X, vr::Y], &mut before).unwrap();
        i.set_real(&[vr::GAIN], &[1e308]).unwrap();
        // y = gain * x overflows: refused when read, the values unchanged
        let mut y = [0.0];
        let e = i.get_real(&[vr::Y], &mut y).unwrap_err();
        assert!(e.contains("y = inf"), "{e}");
        assert_eq!(y[0], 0.0, "nothing written to the caller's array");
        assert_eq!(i.state(), State::StepComplete);
        assert!(i.do_step(0.1, 0.1).unwrap_err().contains("y = inf"));
        assert_eq!(i.state(), State::Error);
        let mut after = [0.0; 2];
        i.get_real(&[vr::X, vr::Y], &mut after).unwrap();
        assert_eq!(after, before, "the outputs of the last good step");
    }

    #[test]
    fn failing_step_enters_error_state() {
        let mut i = initialized();
        i.set_integer(&[vr::FAULT], &[1]).unwrap();
        assert!(i.do_step(0.0, 0.1).unwrap_err().contains("injected"));
        assert_eq!(i.state(), State::Error);
    }

    use crate::fmi2::{Log, ModelError};

    /// The conformance model, counting `parameters_changed` and refusing a
    /// negative gain there (as a model that cannot take a value late).
    #[derive(Clone, Serialize, Deserialize)]
    struct Counting {
        inner: Conformance,
        changed: u32,
    }

    impl Model for Counting {
        fn description() -> &'static ModelDescription {
            Conformance::description()
        }
        fn initialize(values: &Values, t: f64, log: &mut dyn Log) -> Result<Self, ModelError> {
            let inner = Conformance::initialize(values, t, log)?;
            Ok(Counting { inner, changed: 0 })
        }
        fn write_outputs(&self, values: &mut Values) {
            self.inner.write_outputs(values)
        }
        fn do_step(&mut self, v: &Values, t: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
            self.inner.do_step(v, t, h, log)
        }
        fn parameters_changed(&mut self, values: &Values) -> Result<(), String> {
            self.changed += 1;
            if values.real(vr::GAIN) < 0.0 {
                return Err("a negative gain cannot be taken now".into());
            }
            Ok(())
        }
    }

    /// The hook runs once before the step after a tunable set (not after
    /// an input's, not at a step without one, not before initialization)
    /// and after a restored FMU state; its `Err` fails that step.
    #[test]
    fn parameters_changed_runs_only_after_a_tunable_set_or_a_restore() {
        let md = Counting::description();
        let mut i = Instance::<Counting>::new(
            "guid".into(),
            InstanceArgs {
                resource_dir: PathBuf::new(),
                logger: Logger::silent(md),
            },
        );
        let changed = |i: &Instance<Counting>| i.s.model.as_ref().unwrap().changed;
        i.setup_experiment(None, 0.0, None).unwrap();
        i.set_real(&[vr::GAIN], &[2.0]).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let step = |i: &mut Instance<Counting>| {
            let t = i.time();
            i.do_step(t, 0.1)
        };
        step(&mut i).unwrap();
        i.set_real(&[vr::U], &[1.0]).unwrap();
        step(&mut i).unwrap();
        assert_eq!(changed(&i), 0);
        i.set_real(&[vr::U, vr::GAIN], &[1.0, 3.0]).unwrap();
        assert_eq!(changed(&i), 0, "taken at the step, not at the set");
        step(&mut i).unwrap();
        step(&mut i).unwrap();
        assert_eq!(changed(&i), 1);
        let saved = i.get_fmu_state();
        step(&mut i).unwrap();
        i.set_fmu_state(&saved).unwrap();
        step(&mut i).unwrap();
        assert_eq!(changed(&i), 2, "a restored state is asked again");
        i.set_real(&[vr::GAIN], &[-1.0]).unwrap();
        let e = step(&mut i).unwrap_err();
        assert!(e.contains("a negative gain cannot be taken now"), "{e}");
        assert_eq!(i.state(), State::Error);
    }
}
