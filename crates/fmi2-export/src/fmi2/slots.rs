//! What the instance looks up for every fmi2Set*, fmi2Get* and fmi2DoStep,
//! gathered once from the model description: the slots a model computes
//! (as runs of consecutive value references) and, per value reference, the
//! states a variable may be set in and its range.
//!
//! The rules themselves live in `instance.rs` (`settable_in`, the range
//! and finiteness checks, which also word the refusals); this is their
//! compact form for the calls a master makes at every step, where reading
//! them from the `Variable`s cost the plant about 4 % of its step through
//! the C ABI (`bench layer`).

use super::state::State;
use super::Values;
use crate::description::{Causality, ModelDescription, VarType, Variability, Variable};

/// Runs of consecutive value references, `(first, count)`, in increasing
/// order.
#[derive(Debug, Default, Clone)]
pub(crate) struct Runs(pub(crate) Vec<(usize, usize)>);

impl Runs {
    /// Appends `vr`, which must be larger than every reference before it
    /// (an output writer walks the runs in order: the table's output rows
    /// of a type have increasing references, being numbered in order).
    pub(crate) fn push(&mut self, vr: u32) {
        let vr = vr as usize;
        debug_assert!(self.0.last().is_none_or(|&(first, n)| vr >= first + n));
        match self.0.last_mut() {
            Some((first, n)) if *first + *n == vr => *n += 1,
            _ => self.0.push((vr, 1)),
        }
    }

    /// The runs of `vrs` (in any order, without duplicates).
    fn of(mut vrs: Vec<u32>) -> Self {
        vrs.sort_unstable();
        let mut r = Runs::default();
        for vr in vrs {
            r.push(vr);
        }
        r
    }

    pub(crate) fn len(&self) -> usize {
        self.0.iter().map(|r| r.1).sum()
    }

    /// The values of the runs, one after the other, appended to `out`.
    fn save<T: Clone>(&self, from: &[T], out: &mut Vec<T>) {
        out.clear();
        for &(first, n) in &self.0 {
            out.extend_from_slice(&from[first..first + n]);
        }
    }

    /// Puts back what `save` took.
    fn restore<T: Clone>(&self, saved: &[T], to: &mut [T]) {
        let mut at = 0;
        for &(first, n) in &self.0 {
            to[first..first + n].clone_from_slice(&saved[at..at + n]);
            at += n;
        }
    }
}

/// Whether the model computes a variable (writes it in `write_outputs`):
/// every variable that is neither a parameter nor an input.
pub(crate) fn computed(v: &Variable) -> bool {
    !matches!(v.causality, Causality::Input | Causality::Parameter)
}

/// The slots a model computes, per type, and their values before its last
/// write, so that a write that fails the finiteness check can be taken
/// back without copying the values that did not change.
pub(crate) struct Computed {
    reals: Runs,
    integers: Runs,
    booleans: Runs,
    strings: Runs,
    before: Values,
}

impl Computed {
    pub(crate) fn new(md: &ModelDescription) -> Self {
        let runs = |t: VarType| {
            Runs::of(
                md.variables_of(t)
                    .filter(|v| computed(v))
                    .map(|v| v.value_reference)
                    .collect(),
            )
        };
        Computed {
            reals: runs(VarType::Real),
            integers: runs(VarType::Integer),
            booleans: runs(VarType::Boolean),
            strings: runs(VarType::String),
            before: Values {
                reals: Vec::new(),
                integers: Vec::new(),
                booleans: Vec::new(),
                strings: Vec::new(),
            },
        }
    }

    /// Keep the computed values of `values` (before the model writes).
    pub(crate) fn save(&mut self, values: &Values) {
        self.reals.save(&values.reals, &mut self.before.reals);
        self.integers
            .save(&values.integers, &mut self.before.integers);
        self.booleans
            .save(&values.booleans, &mut self.before.booleans);
        self.strings.save(&values.strings, &mut self.before.strings);
    }

    /// Put back the values `save` kept.
    pub(crate) fn restore(&self, values: &mut Values) {
        let b = &self.before;
        self.reals.restore(&b.reals, &mut values.reals);
        self.integers.restore(&b.integers, &mut values.integers);
        self.booleans.restore(&b.booleans, &mut values.booleans);
        self.strings.restore(&b.strings, &mut values.strings);
    }

    /// The value reference of the first computed Real of `values` that is
    /// NaN or infinite.
    pub(crate) fn first_not_finite(&self, values: &Values) -> Option<u32> {
        self.reals.0.iter().find_map(|&(first, n)| {
            let run = &values.reals[first..first + n];
            // The whole run at once (a fold without early exit is
            // vectorized); the position only when there is one to report.
            if run.iter().fold(true, |ok, x| ok & x.is_finite()) {
                None
            } else {
                run.iter()
                    .position(|x| !x.is_finite())
                    .map(|i| (first + i) as u32)
            }
        })
    }
}

/// What fmi2Set* checks of one variable: the states it may be set in (a
/// mask of `State::bit`) and its range (infinite when it has none). A
/// value reference no variable has may be set in no state.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SetRule {
    pub(crate) states: u32,
    pub(crate) min: f64,
    pub(crate) max: f64,
    /// A tunable parameter: a set of it after initialization reaches the
    /// model through `Model::parameters_changed`.
    pub(crate) tunable: bool,
}

const NO_VARIABLE: SetRule = SetRule {
    states: 0,
    min: f64::NEG_INFINITY,
    max: f64::INFINITY,
    tunable: false,
};

/// `SetRule`s by type slot (Real, Integer, Boolean, String) and value
/// reference; `settable_in` is the standard's rule of which variable may
/// be set in which state.
pub(crate) fn set_rules(
    md: &ModelDescription,
    settable_in: impl Fn(&Variable, State) -> bool,
) -> [Vec<SetRule>; 4] {
    let mut rules: [Vec<SetRule>; 4] = Default::default();
    for (slot, t) in [
        VarType::Real,
        VarType::Integer,
        VarType::Boolean,
        VarType::String,
    ]
    .into_iter()
    .enumerate()
    {
        for v in md.variables_of(t) {
            let r = &mut rules[slot];
            let vr = v.value_reference as usize;
            if r.len() <= vr {
                r.resize(vr + 1, NO_VARIABLE);
            }
            let states = [
                State::Instantiated,
                State::InitializationMode,
                State::StepComplete,
                State::StepFailed,
                State::Terminated,
                State::Error,
                State::Fatal,
            ]
            .into_iter()
            .filter(|&s| settable_in(v, s))
            .fold(0, |m, s| m | s.bit());
            r[vr] = SetRule {
                states,
                min: v.min.unwrap_or(f64::NEG_INFINITY),
                max: v.max.unwrap_or(f64::INFINITY),
                tunable: v.causality == Causality::Parameter
                    && v.variability == Variability::Tunable,
            };
        }
    }
    rules
}

impl SetRule {
    /// `x` may be stored now without a word: settable in `state`, finite
    /// and in range (the first of the checks that `Instance::set` words
    /// when it is not).
    #[inline]
    pub(crate) fn admits_real(&self, state: State, x: f64) -> bool {
        self.states & state.bit() != 0 && x.is_finite() && self.min <= x && x <= self.max
    }

    #[inline]
    pub(crate) fn admits_integer(&self, state: State, x: i32) -> bool {
        let x = x as f64;
        self.states & state.bit() != 0 && self.min <= x && x <= self.max
    }

    #[inline]
    pub(crate) fn settable(&self, state: State) -> bool {
        self.states & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_join_consecutive_references() {
        let r = Runs::of(vec![7, 3, 4, 5, 9, 8, 12]);
        assert_eq!(r.0, vec![(3, 3), (7, 3), (12, 1)]);
        assert_eq!(r.len(), 7);
        let values: Vec<i32> = (0..13).collect();
        let mut saved = Vec::new();
        r.save(&values, &mut saved);
        assert_eq!(saved, vec![3, 4, 5, 7, 8, 9, 12]);
        let mut zeros = vec![0; 13];
        r.restore(&saved, &mut zeros);
        assert_eq!(zeros, vec![0, 0, 0, 3, 4, 5, 0, 7, 8, 9, 0, 0, 12]);
    }
}
