//! One FMI 3.0 instance: the version-neutral instance of `fmi2::instance`
//! (values, settability, the model, FMU states) seen through FMI 3.0's
//! value references and types.
//!
//! What this adds is only what 3.0 names differently: value references
//! unique across types (`description::xml3::value_reference`), the
//! independent variable `time` (readable, never settable), `bool` Booleans,
//! the experiment given to fmi3EnterInitializationMode. Every check of a
//! value (causality, variability, state, range, NaN) and every refusal that
//! changes nothing is the core's, shared with FMI 2.0.

use super::state::State;
use crate::description::xml3::{split_value_reference, type_name, TIME_NAME, TIME_VALUE_REFERENCE};
use crate::description::{ModelDescription, VarType};
use crate::fmi2::instance::{Component, FmuState};
use crate::fmi2::logging::Logger;
use crate::fmi2::types::{Fmi2String, Status};

/// One FMI 3.0 instance. Its calls' `Err` is, as the core's
/// (`fmi2::instance::Component`), the message the export logs with
/// fmi3Error: a message is all a master receives.
pub struct Instance {
    core: Box<dyn Component>,
    /// Per type (Real, Integer, Boolean, String), which 2.0 value
    /// references name a variable.
    exists: [Vec<bool>; 4],
    /// Scratch of translated value references (no allocation per call once
    /// grown).
    refs: Vec<u32>,
    /// Scratch of Booleans as the core stores them (ints).
    ints: Vec<i32>,
}

fn slot(t: VarType) -> usize {
    match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

/// Where one fmi3GetFloat64 value comes from.
enum Float64Ref {
    Time,
    Real(u32),
}

impl Instance {
    pub fn new(core: Box<dyn Component>, md: &'static ModelDescription) -> Self {
        let mut exists: [Vec<bool>; 4] = Default::default();
        for v in &md.variables {
            let e = &mut exists[slot(v.var_type())];
            let i = v.value_reference as usize;
            if e.len() <= i {
                e.resize(i + 1, false);
            }
            e[i] = true;
        }
        Instance {
            core,
            exists,
            refs: Vec::new(),
            ints: Vec::new(),
        }
    }

    pub fn state(&self) -> State {
        State::of(self.core.state())
    }
    pub fn logger(&mut self) -> &mut Logger {
        self.core.logger()
    }
    /// Enter Error or Fatal after a panic caught by the export.
    pub fn fail(&mut self, state: State) {
        use crate::fmi2::state::State as Core;
        self.core.fail(if state == State::Fatal {
            Core::Fatal
        } else {
            Core::Error
        });
    }
    pub fn instantiation_token(&self) -> &str {
        self.core.guid()
    }
    pub fn resource_dir(&self) -> &std::path::Path {
        self.core.resource_dir()
    }

    /// The 2.0 value reference of a 3.0 one naming a variable of type `t`.
    fn resolve(&self, t: VarType, vr: u32) -> Result<u32, String> {
        match split_value_reference(vr) {
            Some((Some(u), r)) if u == t && self.exists[slot(t)].get(r as usize) == Some(&true) => {
                Ok(r)
            }
            _ => Err(format!(
                "no {} variable has value reference {vr}",
                type_name(t)
            )),
        }
    }

    fn float64_ref(&self, vr: u32) -> Result<Float64Ref, String> {
        match split_value_reference(vr) {
            Some((None, _)) => Ok(Float64Ref::Time),
            _ => self.resolve(VarType::Real, vr).map(Float64Ref::Real),
        }
    }

    /// `self.refs` := the 2.0 references of `vr` (all of type `t`).
    fn translate(&mut self, t: VarType, vr: &[u32]) -> Result<Vec<u32>, String> {
        let mut refs = std::mem::take(&mut self.refs);
        refs.clear();
        for &r in vr {
            match self.resolve(t, r) {
                Ok(x) => refs.push(x),
                Err(e) => {
                    self.refs = refs;
                    return Err(e);
                }
            }
        }
        Ok(refs)
    }

    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, String> {
        // Both checked before anything changes: setup_experiment refuses
        // without side effects, entering cannot fail.
        self.core.setup_experiment(tolerance, start, stop)?;
        self.core.enter_initialization_mode()
    }
    pub fn exit_initialization_mode(&mut self) -> Result<Status, String> {
        self.core.exit_initialization_mode()
    }
    pub fn terminate(&mut self) -> Result<Status, String> {
        self.core.terminate()
    }
    pub fn reset(&mut self) -> Result<Status, String> {
        self.core.reset()
    }

    pub fn get_float64(&mut self, vr: &[u32], out: &mut [f64]) -> Result<Status, String> {
        if vr.len() != out.len() {
            return Err(format!(
                "{} value references but {} values",
                vr.len(),
                out.len()
            ));
        }
        if !vr.contains(&TIME_VALUE_REFERENCE) {
            let reals = self.translate(VarType::Real, vr)?;
            let s = self.core.get_real(&reals, out);
            self.refs = reals;
            return s;
        }
        // With time among them: the reals into a scratch array first, so a
        // refused read writes nothing.
        let refs: Vec<Float64Ref> = vr
            .iter()
            .map(|&r| self.float64_ref(r))
            .collect::<Result<_, _>>()?;
        let reals: Vec<u32> = refs
            .iter()
            .filter_map(|r| match r {
                Float64Ref::Real(x) => Some(*x),
                Float64Ref::Time => None,
            })
            .collect();
        let mut values = vec![0.0; reals.len()];
        let s = self.core.get_real(&reals, &mut values)?;
        let mut next = values.into_iter();
        let time = self.core.time();
        for (o, r) in out.iter_mut().zip(&refs) {
            *o = match r {
                Float64Ref::Time => time,
                Float64Ref::Real(_) => next.next().expect("one value per real"),
            };
        }
        Ok(s)
    }

    pub fn set_float64(&mut self, vr: &[u32], v: &[f64]) -> Result<Status, String> {
        if vr.contains(&TIME_VALUE_REFERENCE) {
            return Err(format!(
                "{TIME_NAME} is the independent variable: it may not be set (the master advances it with fmi3DoStep)"
            ));
        }
        let reals = self.translate(VarType::Real, vr)?;
        let s = self.core.set_real(&reals, v);
        self.refs = reals;
        s
    }

    pub fn get_int32(&mut self, vr: &[u32], out: &mut [i32]) -> Result<Status, String> {
        let refs = self.translate(VarType::Integer, vr)?;
        let s = self.core.get_integer(&refs, out);
        self.refs = refs;
        s
    }

    pub fn set_int32(&mut self, vr: &[u32], v: &[i32]) -> Result<Status, String> {
        let refs = self.translate(VarType::Integer, vr)?;
        let s = self.core.set_integer(&refs, v);
        self.refs = refs;
        s
    }

    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<Status, String> {
        let refs = self.translate(VarType::Boolean, vr)?;
        let mut ints = std::mem::take(&mut self.ints);
        ints.clear();
        ints.resize(refs.len(), 0);
        let s = self.core.get_boolean(&refs, &mut ints);
        if s.is_ok() {
            for (o, &i) in out.iter_mut().zip(&ints) {
                *o = i != 0;
            }
        }
        self.refs = refs;
        self.ints = ints;
        s
    }

    /// `v` are the bytes of the master's fmi3Boolean array: non-zero is true.
    pub fn set_boolean(&mut self, vr: &[u32], v: &[u8]) -> Result<Status, String> {
        let refs = self.translate(VarType::Boolean, vr)?;
        let mut ints = std::mem::take(&mut self.ints);
        ints.clear();
        ints.extend(v.iter().map(|&b| (b != 0) as i32));
        let s = self.core.set_boolean(&refs, &ints);
        self.refs = refs;
        self.ints = ints;
        s
    }

    /// The returned pointers stay valid until the next fmi3GetString.
    pub fn get_string(&mut self, vr: &[u32], out: &mut [Fmi2String]) -> Result<Status, String> {
        let refs = self.translate(VarType::String, vr)?;
        let s = self.core.get_string(&refs, out);
        self.refs = refs;
        s
    }

    pub fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<Status, String> {
        let refs = self.translate(VarType::String, vr)?;
        let s = self.core.set_string(&refs, v);
        self.refs = refs;
        s
    }

    pub fn get_fmu_state(&mut self) -> FmuState {
        self.core.get_fmu_state()
    }
    pub fn set_fmu_state(&mut self, s: &FmuState) -> Result<Status, String> {
        self.core.set_fmu_state(s)
    }
    pub fn serialize_fmu_state(&self, s: &FmuState) -> Result<Vec<u8>, String> {
        self.core.serialize_fmu_state(s)
    }
    pub fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<FmuState, String> {
        self.core.deserialize_fmu_state(bytes)
    }

    /// One communication step. A discarded step (the model could not go on)
    /// returns fmi3Discard and asks the master to terminate.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, String> {
        self.core.do_step(t, h)
    }
    /// terminateSimulation of fmi3DoStep.
    pub fn terminate_requested(&self) -> bool {
        self.core.terminated()
    }
    pub fn last_successful_time(&self) -> f64 {
        self.core.last_successful_time()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::xml3::value_reference;
    use crate::fmi2::instance::InstanceArgs;
    use crate::fmi2::test_model::{vr, Conformance};
    use crate::fmi2::Model;

    fn instance() -> Instance {
        let md = Conformance::description();
        let core = super::super::ModelEntry::of::<Conformance>().instantiate(InstanceArgs {
            resource_dir: Default::default(),
            logger: Logger::silent(md),
        });
        Instance::new(core, md)
    }

    const fn int(r: u32) -> u32 {
        value_reference(VarType::Integer, r)
    }

    #[test]
    fn time_is_readable_and_never_settable() {
        let mut i = instance();
        i.enter_initialization_mode(None, 0.5, Some(2.0)).unwrap();
        i.exit_initialization_mode().unwrap();
        let mut v = [0.0; 2];
        i.get_float64(&[TIME_VALUE_REFERENCE, vr::X], &mut v)
            .unwrap();
        assert_eq!(v[0], 0.5);
        i.do_step(0.5, 0.25).unwrap();
        i.get_float64(&[vr::X, TIME_VALUE_REFERENCE], &mut v)
            .unwrap();
        assert_eq!(v[1], 0.75);
        let e = i
            .set_float64(&[vr::U, TIME_VALUE_REFERENCE], &[1.0, 1.0])
            .unwrap_err();
        assert!(e.contains("independent"), "{e}");
        let mut u = [0.0];
        i.get_float64(&[vr::U], &mut u).unwrap();
        assert_eq!(u[0], 1.0, "the refused call set u");
    }

    #[test]
    fn a_reference_of_another_type_is_refused_and_changes_nothing() {
        let mut i = instance();
        // the 2.0 number of an Integer is a Float64 reference in 3.0
        let e = i.set_int32(&[vr::STEP_LIMIT], &[3]).unwrap_err();
        assert!(e.contains("no Int32 variable has value reference"), "{e}");
        assert!(i.set_int32(&[int(vr::STEP_LIMIT)], &[3]).is_ok());
        let e = i.set_float64(&[int(vr::STEP_LIMIT)], &[1.0]).unwrap_err();
        assert!(e.contains("no Float64 variable"), "{e}");
        assert!(i.set_boolean(&[vr::HOLD], &[1]).is_err());
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        let mut n = [0];
        i.get_int32(&[int(vr::STEP_LIMIT)], &mut n).unwrap();
        assert_eq!(n[0], 3);
        let mut x = [7.0];
        assert!(i.get_float64(&[vr::X, 999_999], &mut x).is_err());
        assert_eq!(x[0], 7.0, "nothing written on a refused read");
    }

    #[test]
    fn refused_experiment_changes_nothing() {
        let mut i = instance();
        assert!(i.enter_initialization_mode(None, 1.0, Some(0.5)).is_err());
        assert_eq!(i.state(), State::Instantiated);
        assert!(i.enter_initialization_mode(None, 0.0, Some(0.5)).is_ok());
        assert_eq!(i.state(), State::InitializationMode);
    }
}
