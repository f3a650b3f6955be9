//! One declarative table per model: a row per variable, bound to a field of
//! the model's parameter, input or output struct.
//!
//! Everything a model used to write by hand is generated from the rows: the
//! value references, the variables of the `ModelDescription` (hence the XML
//! and the GUID), the parameter struct built from `Values`, the input struct
//! read from `Values`, and the outputs written back. A new variable is one
//! row, so a variable cannot be exposed without being used, or used under a
//! hand-typed value reference that points at another one. (A model may
//! add one plain writer for its outputs, `Table::with_writer`, for speed;
//! `Table::check_writer` holds it to the rows.)
//!
//! Value references are the position of a row among the rows of its type
//! (Real, Integer, Boolean, String), counted from 0: the table is in
//! value-reference order and only ever grows at the end of a type, so that
//! an FMU built from a newer table still answers to the references of an
//! older one (SSP files and scripts store them). The golden files in
//! modelDescription/ guard the rule. The XML lists the variables by type,
//! then in the table's `XmlOrder`, with rows that name an anchor
//! (`Row::xml_after`) moved right after it, which is how a variable
//! appended later is shown beside the ones it belongs with.

use super::slots::Runs;
use super::{BoxError, ModelError, Values};
use crate::description::{Causality, Value, VarType, Variable};

/// Writes a parameter read from `Values` into the parameter struct; `Err`
/// is the model's reason for refusing the value (`Table::params` adds the
/// row's name).
type SetParam<P> = Box<dyn Fn(&mut P, &Values, u32) -> Result<(), BoxError> + Send + Sync>;
type ReadInput<I> = Box<dyn Fn(&mut I, &Values, u32) + Send + Sync>;
type WriteOutput<O> = Box<dyn Fn(&O, &mut Values, u32) + Send + Sync>;

/// A model's outputs written in one plain function, in table order
/// (`Table::with_writer`).
pub type Writer<O> = fn(&O, &mut OutputWriter);

/// What a row is bound to.
enum Bind<P, I, O> {
    Param(SetParam<P>),
    Input(ReadInput<I>),
    Output(WriteOutput<O>),
}

/// One variable of a model: its FMI attributes and its place in the
/// model's parameter (`P`), input (`I`) or output (`O`) struct.
pub struct Row<P, I, O> {
    var: Variable,
    bind: Bind<P, I, O>,
    xml_after: Option<String>,
}

/// The start value of a parameter: the field's value in `P::default()`, so
/// that the XML and the Rust defaults cannot disagree.
fn default_of<P: Default, T: Copy>(get: impl Fn(&mut P) -> &mut T) -> T {
    *get(&mut P::default())
}

impl<P: Default + 'static, I: 'static, O: 'static> Row<P, I, O> {
    fn new(mut var: Variable, bind: Bind<P, I, O>) -> Self {
        if matches!(bind, Bind::Output(_)) {
            // An output row's value is `get(&O)`, the model's output struct
            // and nothing else: no input reaches it without a step
            // (fmi2DoStep or initialization builds a new `O`). Declared as
            // `dependencies=""` in the ModelStructure.
            var.dependencies = Some(Vec::new());
        }
        Row {
            var,
            bind,
            xml_after: None,
        }
    }

    /// A Real parameter stored in one field of `P`.
    pub fn param<F>(
        name: impl Into<String>,
        unit: &str,
        description: impl Into<String>,
        field: F,
    ) -> Self
    where
        F: Fn(&mut P) -> &mut f64 + Send + Sync + 'static,
    {
        let start = default_of(&field);
        let var = Variable::parameter(&name.into(), 0, start, unit, &description.into());
        Row::new(
            var,
            Bind::Param(Box::new(move |p, v, vr| {
                *field(p) = v.real(vr);
                Ok(())
            })),
        )
    }

    /// A Real parameter that is not one field (e.g. one stage of a curve):
    /// `get` gives the start value from `P::default()`, `set` stores it.
    pub fn param_via<G, S>(
        name: impl Into<String>,
        unit: &str,
        description: impl Into<String>,
        get: G,
        set: S,
    ) -> Self
    where
        G: Fn(&P) -> f64,
        S: Fn(&mut P, f64) + Send + Sync + 'static,
    {
        let start = get(&P::default());
        let var = Variable::parameter(&name.into(), 0, start, unit, &description.into());
        Row::new(
            var,
            Bind::Param(Box::new(move |p, v, vr| {
                set(p, v.real(vr));
                Ok(())
            })),
        )
    }

    /// An Integer parameter stored in one field of `P`.
    pub fn integer_param<F>(
        name: impl Into<String>,
        description: impl Into<String>,
        field: F,
    ) -> Self
    where
        F: Fn(&mut P) -> &mut i32 + Send + Sync + 'static,
    {
        let start = default_of(&field);
        let var = Variable::integer_parameter(&name.into(), 0, start, &description.into());
        Row::new(
            var,
            Bind::Param(Box::new(move |p, v, vr| {
                *field(p) = v.integer(vr);
                Ok(())
            })),
        )
    }

    /// An Integer parameter that is decoded (an enum, a count that shapes
    /// other fields): `set` may refuse the value with the model's own error
    /// (or a message: a `String` is one).
    pub fn integer_param_via<G, S, E>(
        name: impl Into<String>,
        description: impl Into<String>,
        get: G,
        set: S,
    ) -> Self
    where
        G: Fn(&P) -> i32,
        S: Fn(&mut P, i32) -> Result<(), E> + Send + Sync + 'static,
        E: Into<BoxError>,
    {
        let start = get(&P::default());
        let var = Variable::integer_parameter(&name.into(), 0, start, &description.into());
        Row::new(
            var,
            Bind::Param(Box::new(move |p, v, vr| {
                set(p, v.integer(vr)).map_err(Into::into)
            })),
        )
    }

    /// A Real continuous input (start 0) stored in one field of `I`.
    pub fn input<F>(
        name: impl Into<String>,
        unit: &str,
        description: impl Into<String>,
        field: F,
    ) -> Self
    where
        F: Fn(&mut I) -> &mut f64 + Send + Sync + 'static,
    {
        let var = Variable::input(&name.into(), 0, 0.0, unit, &description.into());
        Row::new(
            var,
            Bind::Input(Box::new(move |u, v, vr| *field(u) = v.real(vr))),
        )
    }

    /// A Boolean discrete input stored in one field of `I`.
    pub fn boolean_input<F>(
        name: impl Into<String>,
        start: bool,
        description: impl Into<String>,
        field: F,
    ) -> Self
    where
        F: Fn(&mut I) -> &mut bool + Send + Sync + 'static,
    {
        let var = Variable::boolean_input(&name.into(), 0, start, &description.into());
        Row::new(
            var,
            Bind::Input(Box::new(move |u, v, vr| *field(u) = v.boolean(vr))),
        )
    }

    /// A Real continuous output computed from `O`.
    pub fn output<F>(
        name: impl Into<String>,
        unit: &str,
        description: impl Into<String>,
        get: F,
    ) -> Self
    where
        F: Fn(&O) -> f64 + Send + Sync + 'static,
    {
        let var = Variable::output(&name.into(), 0, unit, &description.into());
        Row::new(
            var,
            Bind::Output(Box::new(move |o, v, vr| v.set_real(vr, get(o)))),
        )
    }

    /// An Integer discrete output computed from `O`.
    pub fn integer_output<F>(
        name: impl Into<String>,
        description: impl Into<String>,
        get: F,
    ) -> Self
    where
        F: Fn(&O) -> i32 + Send + Sync + 'static,
    {
        let var = Variable::integer_output(&name.into(), 0, &description.into());
        Row::new(
            var,
            Bind::Output(Box::new(move |o, v, vr| v.set_integer(vr, get(o)))),
        )
    }

    /// A Boolean discrete output computed from `O`.
    pub fn boolean_output<F>(
        name: impl Into<String>,
        description: impl Into<String>,
        get: F,
    ) -> Self
    where
        F: Fn(&O) -> bool + Send + Sync + 'static,
    {
        let var = Variable::boolean_output(&name.into(), 0, &description.into());
        Row::new(
            var,
            Bind::Output(Box::new(move |o, v, vr| v.set_boolean(vr, get(o)))),
        )
    }
}

impl<P, I, O> Row<P, I, O> {
    /// Legal range, refused by fmi2Set* before the model sees the value.
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.var = self.var.range(min, max);
        self
    }
    pub fn min(mut self, min: f64) -> Self {
        self.var = self.var.min(min);
        self
    }
    pub fn max(mut self, max: f64) -> Self {
        self.var = self.var.max(max);
        self
    }
    pub fn display_unit(mut self, unit: &str) -> Self {
        self.var = self.var.display_unit(unit);
        self
    }
    /// A parameter the master may set again between steps (FMI
    /// variability `tunable`); the model reads it from `Values` at its
    /// next step.
    pub fn tunable(mut self) -> Self {
        self.var = self.var.tunable();
        self
    }
    /// A start value other than the struct's default (Real rows).
    pub fn start(mut self, x: f64) -> Self {
        self.var.start = Value::Real(x);
        self
    }
    /// Show the variable right after `name` in the XML (a variable
    /// appended later, listed with the ones it belongs with); its value
    /// reference still comes from its position in the table.
    pub fn xml_after(mut self, name: &str) -> Self {
        self.xml_after = Some(name.to_string());
        self
    }
    pub fn name(&self) -> &str {
        &self.var.name
    }
}

/// One row per name of a family (the corners fR, fL, rR, rL, the rails
/// ...), in the family's order: `row(k, name)` builds the k-th.
pub fn family<P, I, O>(
    names: &[&'static str],
    row: impl Fn(usize, &'static str) -> Row<P, I, O>,
) -> Vec<Row<P, I, O>> {
    names.iter().enumerate().map(|(k, n)| row(k, n)).collect()
}

/// How the XML lists the variables of one type (before the anchors of
/// `Row::xml_after` are applied).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum XmlOrder {
    /// Parameters, calculated parameters, inputs, outputs, locals; each
    /// group by value reference.
    ByCausality,
    /// By value reference, i.e. in the order of the table.
    ByReference,
}

/// A variable of the table and the one it is shown after in the XML.
struct Placed {
    var: Variable,
    xml_after: Option<String>,
}

/// The output slots of each type: Real, Integer, Boolean.
#[derive(Debug, Default)]
struct OutputSlots {
    reals: Runs,
    integers: Runs,
    booleans: Runs,
}

/// The slots of one type an `OutputWriter` has still to fill: the rest of
/// the current run, the values after it and the runs after it.
struct Cursor<'a, T> {
    run: std::slice::IterMut<'a, T>,
    rest: &'a mut [T],
    /// The value reference of `rest[0]`.
    rest_at: usize,
    runs: std::slice::Iter<'a, (usize, usize)>,
    written: usize,
}

impl<'a, T> Cursor<'a, T> {
    fn new(values: &'a mut [T], runs: &'a Runs) -> Self {
        Cursor {
            run: [].iter_mut(),
            rest: values,
            rest_at: 0,
            runs: runs.0.iter(),
            written: 0,
        }
    }

    /// The next slot gets `x`.
    #[inline]
    fn put(&mut self, x: T) {
        self.written += 1;
        match self.run.next() {
            Some(slot) => *slot = x,
            None => self.put_in_next_run(x),
        }
    }

    /// The next `N` slots get `xs`: in one copy of known length when the
    /// current run holds them all, else one by one.
    #[inline]
    fn put_all<const N: usize>(&mut self, xs: &[T; N])
    where
        T: Copy,
    {
        let run = std::mem::take(&mut self.run).into_slice();
        if run.len() < N {
            self.run = run.iter_mut();
            for &x in xs {
                self.put(x);
            }
        } else if let Some((now, later)) = run.split_first_chunk_mut::<N>() {
            *now = *xs;
            self.run = later.iter_mut();
            self.written += N;
        }
    }

    /// The first slot of the next run gets `x`; past the last run (or past
    /// the end of the values, which are then not this table's) it is
    /// dropped, and `written` tells.
    #[cold]
    fn put_in_next_run(&mut self, x: T) {
        for &(first, n) in self.runs.by_ref() {
            let rest = std::mem::take(&mut self.rest);
            let Some((_, from)) = first
                .checked_sub(self.rest_at)
                .and_then(|skip| rest.split_at_mut_checked(skip))
            else {
                return;
            };
            let Some((run, after)) = from.split_at_mut_checked(n) else {
                return;
            };
            self.rest = after;
            self.rest_at = first + n;
            self.run = run.iter_mut();
            if let Some(slot) = self.run.next() {
                *slot = x;
                return;
            }
        }
    }
}

/// Where a model's `Writer` puts its outputs: each call fills the next
/// output slot of its type in table order (the k-th `real` is the k-th
/// Real output row), so the writer names no value reference and no
/// variable. `Table::check_writer` compares it with the rows' own closures.
///
/// The slots are walked as runs of consecutive value references, so that
/// `reals(&[...])` is one copy of known length (no call per value or per
/// family). A value past the last slot of its type is dropped and
/// counted (`check_writer` reports it): a writer never panics inside an
/// FMI call.
pub struct OutputWriter<'a> {
    reals: Cursor<'a, f64>,
    integers: Cursor<'a, i32>,
    booleans: Cursor<'a, bool>,
}

impl<'a> OutputWriter<'a> {
    fn new(values: &'a mut Values, slots: &'a OutputSlots) -> Self {
        OutputWriter {
            reals: Cursor::new(&mut values.reals, &slots.reals),
            integers: Cursor::new(&mut values.integers, &slots.integers),
            booleans: Cursor::new(&mut values.booleans, &slots.booleans),
        }
    }

    /// The next Real output.
    #[inline]
    pub fn real(&mut self, x: f64) {
        self.reals.put(x);
    }

    /// The next `N` Real outputs (a family: the four corners), in one copy
    /// where their slots are consecutive.
    #[inline]
    pub fn reals<const N: usize>(&mut self, xs: &[f64; N]) {
        self.reals.put_all(xs);
    }

    /// The next Integer output.
    #[inline]
    pub fn integer(&mut self, x: i32) {
        self.integers.put(x);
    }

    /// The next Boolean output.
    #[inline]
    pub fn boolean(&mut self, x: bool) {
        self.booleans.put(x);
    }

    /// Values written of each type: Real, Integer, Boolean.
    fn written(&self) -> [usize; 3] {
        [
            self.reals.written,
            self.integers.written,
            self.booleans.written,
        ]
    }
}

/// The rows of one model with their value references.
///
/// The bindings are kept apart from the variables, one compact list per
/// kind: `write_outputs` runs after every step and `inputs` before it, and
/// walking the whole table of Variables there cost the plant 20 % more per
/// step through the C ABI (`bench layer`). A model with many outputs may
/// also give one plain `Writer` for them (`with_writer`): one boxed closure
/// per output row cost the plant's 65 outputs 0.16 us of a 3 us step.
pub struct Table<P, I, O> {
    /// The variables in table order, each with its `xml_after` anchor.
    rows: Vec<Placed>,
    order: XmlOrder,
    /// (index in `rows`, value reference, setter).
    params: Vec<(usize, u32, SetParam<P>)>,
    inputs: Vec<(u32, ReadInput<I>)>,
    outputs: Vec<(u32, WriteOutput<O>)>,
    slots: OutputSlots,
    writer: Option<Writer<O>>,
}

fn type_rank(t: VarType) -> u8 {
    match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

fn causality_rank(c: Causality) -> u8 {
    match c {
        Causality::Parameter => 0,
        Causality::CalculatedParameter => 1,
        Causality::Input => 2,
        Causality::Output => 3,
        Causality::Local => 4,
        Causality::Independent => 5,
    }
}

impl<P, I, O> Table<P, I, O> {
    /// The table of `rows`, numbering each type's rows 0, 1, ... in order.
    pub fn new(order: XmlOrder, rows: impl IntoIterator<Item = Row<P, I, O>>) -> Self {
        let mut table = Table {
            rows: Vec::new(),
            order,
            params: Vec::new(),
            inputs: Vec::new(),
            outputs: Vec::new(),
            slots: OutputSlots::default(),
            writer: None,
        };
        let mut next = [0u32; 4];
        for mut r in rows {
            let n = &mut next[type_rank(r.var.var_type()) as usize];
            r.var.value_reference = *n;
            *n += 1;
            let vr = r.var.value_reference;
            match r.bind {
                Bind::Param(f) => table.params.push((table.rows.len(), vr, f)),
                Bind::Input(f) => table.inputs.push((vr, f)),
                Bind::Output(f) => {
                    match r.var.var_type() {
                        VarType::Real => table.slots.reals.push(vr),
                        VarType::Integer => table.slots.integers.push(vr),
                        VarType::Boolean => table.slots.booleans.push(vr),
                        // No row constructor makes a String output.
                        VarType::String => {}
                    }
                    table.outputs.push((vr, f))
                }
            }
            table.rows.push(Placed {
                var: r.var,
                xml_after: r.xml_after,
            });
        }
        table
    }

    /// The variables in XML order (see the module documentation).
    pub fn variables(&self) -> Vec<Variable> {
        self.xml_order()
            .into_iter()
            .map(|i| self.rows[i].var.clone())
            .collect()
    }

    /// Row indices in XML order. An anchor that names no row of the same
    /// type (a mistake `problems` reports) leaves its row where the order
    /// puts it, so no variable is ever lost from the XML.
    fn xml_order(&self) -> Vec<usize> {
        let anchor = |i: usize| -> Option<usize> {
            let r = &self.rows[i];
            let a = r.xml_after.as_deref()?;
            self.rows
                .iter()
                .position(|x| x.var.name == a && x.var.var_type() == r.var.var_type())
                .filter(|&j| j != i)
        };
        let key = |i: usize| {
            let v = &self.rows[i].var;
            let group = match self.order {
                XmlOrder::ByCausality => causality_rank(v.causality),
                XmlOrder::ByReference => 0,
            };
            (type_rank(v.var_type()), group, v.value_reference)
        };
        let mut roots: Vec<usize> = (0..self.rows.len())
            .filter(|&i| anchor(i).is_none())
            .collect();
        roots.sort_by_key(|&i| key(i));
        let mut out = Vec::with_capacity(self.rows.len());
        let mut placed = vec![false; self.rows.len()];
        for r in roots {
            self.emit(r, &anchor, &mut out, &mut placed);
        }
        // Rows on an anchor cycle are reachable from no root.
        let left: Vec<usize> = (0..self.rows.len()).filter(|&i| !placed[i]).collect();
        out.extend(left);
        out
    }

    /// Row `i`, then the rows anchored after it (in table order), each
    /// followed by its own.
    fn emit(
        &self,
        i: usize,
        anchor: &dyn Fn(usize) -> Option<usize>,
        out: &mut Vec<usize>,
        placed: &mut [bool],
    ) {
        if placed[i] {
            return;
        }
        placed[i] = true;
        out.push(i);
        for j in 0..self.rows.len() {
            if anchor(j) == Some(i) {
                self.emit(j, anchor, out, placed);
            }
        }
    }

    /// Mistakes in the table itself: duplicate names, anchors that name no
    /// variable of the row's type. Empty when the table is fine; each
    /// model's tests assert it.
    pub fn problems(&self) -> Vec<String> {
        let mut p = Vec::new();
        let mut seen = std::collections::HashSet::new();
        for r in &self.rows {
            if !seen.insert(r.var.name.as_str()) {
                p.push(format!("{}: duplicate name", r.var.name));
            }
            if let Some(a) = &r.xml_after {
                let ok = self.rows.iter().any(|x| {
                    &x.var.name == a
                        && x.var.var_type() == r.var.var_type()
                        && x.var.name != r.var.name
                });
                if !ok {
                    p.push(format!(
                        "{}: xml_after names no other {:?} variable {a}",
                        r.var.name,
                        r.var.var_type()
                    ));
                }
            }
        }
        p
    }

    /// The value reference of a variable (for tests and tools; the model
    /// itself never looks a variable up by name).
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.rows
            .iter()
            .find(|r| r.var.name == name)
            .map(|r| r.var.value_reference)
    }

    /// The parameters in `values` written over `base`, row by row in table
    /// order (a row may build on fields set by the rows before it); the
    /// first refused value fails the whole, as `ModelError::Parameter`
    /// with the row's name.
    pub fn params(&self, values: &Values, mut base: P) -> Result<P, ModelError> {
        for (row, vr, set) in &self.params {
            set(&mut base, values, *vr)
                .map_err(|e| ModelError::parameter(self.rows[*row].var.name.clone(), e))?;
        }
        Ok(base)
    }

    /// The inputs in `values` written over `base`.
    pub fn inputs(&self, values: &Values, mut base: I) -> I {
        for (vr, read) in &self.inputs {
            read(&mut base, values, *vr);
        }
        base
    }

    /// The table with `writer` writing the outputs in place of the rows'
    /// closures: every output in table order, one call per value (see
    /// `OutputWriter`). The rows stay the declaration (name, unit,
    /// description and the value each is bound to); the model's tests must
    /// assert that `check_writer` finds nothing.
    pub fn with_writer(mut self, writer: Writer<O>) -> Self {
        self.writer = Some(writer);
        self
    }

    /// Every output computed from `o`, written to `values`: by the writer
    /// if the table has one, else row by row.
    pub fn write_outputs(&self, o: &O, values: &mut Values) {
        match self.writer {
            Some(write) => {
                let mut w = OutputWriter::new(values, &self.slots);
                write(o, &mut w);
                debug_assert!(
                    self.writer_complete(&w),
                    "{}",
                    self.writer_count_problem(&w)
                );
            }
            None => self.write_rows(o, values),
        }
    }

    fn write_rows(&self, o: &O, values: &mut Values) {
        for (vr, write) in &self.outputs {
            write(o, values, *vr);
        }
    }

    /// Output rows of each type: Real, Integer, Boolean.
    fn slot_counts(&self) -> [usize; 3] {
        let s = &self.slots;
        [s.reals.len(), s.integers.len(), s.booleans.len()]
    }

    /// The writer filled every output slot once.
    fn writer_complete(&self, w: &OutputWriter) -> bool {
        w.written() == self.slot_counts()
    }

    fn writer_count_problem(&self, w: &OutputWriter) -> String {
        format!(
            "the writer wrote {:?} Real, Integer, Boolean outputs; the table has {:?}",
            w.written(),
            self.slot_counts()
        )
    }

    /// Where the table's writer and its rows disagree about the outputs of
    /// `o`: a count of values of a type other than the table's output rows
    /// of that type, or an output whose value the writer gives other than
    /// its row's closure (compared bit for bit). Empty when they agree, or
    /// when there is no writer. An `o` whose outputs have distinct values
    /// is what tells a swapped pair apart.
    pub fn check_writer(&self, o: &O) -> Vec<String> {
        let Some(write) = self.writer else {
            return Vec::new();
        };
        let mut by_rows = self.blank_values();
        self.write_rows(o, &mut by_rows);
        let mut by_writer = self.blank_values();
        let mut w = OutputWriter::new(&mut by_writer, &self.slots);
        write(o, &mut w);
        let mut p = Vec::new();
        if !self.writer_complete(&w) {
            p.push(self.writer_count_problem(&w));
        }
        for r in &self.rows {
            let (v, vr) = (&r.var, r.var.value_reference as usize);
            if v.causality != Causality::Output {
                continue;
            }
            let (rows, writer) = match v.var_type() {
                VarType::Real => (
                    Value::Real(by_rows.reals[vr]),
                    Value::Real(by_writer.reals[vr]),
                ),
                VarType::Integer => (
                    Value::Integer(by_rows.integers[vr]),
                    Value::Integer(by_writer.integers[vr]),
                ),
                VarType::Boolean => (
                    Value::Boolean(by_rows.booleans[vr]),
                    Value::Boolean(by_writer.booleans[vr]),
                ),
                VarType::String => continue,
            };
            let same = match (&rows, &writer) {
                (Value::Real(a), Value::Real(b)) => a.to_bits() == b.to_bits(),
                _ => rows == writer,
            };
            if !same {
                p.push(format!(
                    "{}: the writer gives {writer:?}, the row {rows:?}",
                    v.name
                ));
            }
        }
        p
    }

    /// Values with a slot for every row: NaN, i32::MIN and false, which
    /// an output that is never written keeps.
    fn blank_values(&self) -> Values {
        let count = |t: VarType| self.rows.iter().filter(|r| r.var.var_type() == t).count();
        Values {
            reals: vec![f64::NAN; count(VarType::Real)],
            integers: vec![i32::MIN; count(VarType::Integer)],
            booleans: vec![false; count(VarType::Boolean)],
            strings: vec![String::new(); count(VarType::String)],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::{ModelDescription, Value};

    #[derive(Debug, Default, Clone, PartialEq)]
    struct P {
        gain: f64,
        lag: f64,
        count: i32,
        curve: Vec<f64>,
    }
    #[derive(Debug, Default, Clone, PartialEq)]
    struct I {
        u: [f64; 4],
        on: bool,
    }
    struct O {
        y: [f64; 4],
        n: i32,
        on: bool,
    }
    type R = Row<P, I, O>;
    const CORNERS: [&str; 4] = ["fR", "fL", "rR", "rL"];

    fn rows() -> Vec<R> {
        let mut v = vec![
            R::param("gain", "1", "a gain", |p| &mut p.gain).range(0.0, 10.0),
            R::integer_param_via(
                "count",
                "a count",
                |p| p.count,
                |p, n| {
                    if n < 1 {
                        return Err(format!("count = {n}: must be >= 1"));
                    }
                    p.count = n;
                    p.curve = vec![0.5; n as usize];
                    Ok(())
                },
            ),
        ];
        v.extend(family(&CORNERS, |k, c| {
            R::input(format!("u_{c}"), "m", format!("input {c}"), move |u| {
                &mut u.u[k]
            })
        }));
        v.push(R::boolean_input("on", true, "switch", |u| &mut u.on));
        v.extend(family(&CORNERS, |k, c| {
            R::output(format!("y_{c}"), "m", format!("output {c}"), move |o| {
                o.y[k]
            })
        }));
        v.push(R::integer_output("n", "a count out", |o| o.n));
        v.push(R::boolean_output("on_out", "switch out", |o| o.on));
        // Appended after the outputs, shown with the parameters.
        v.push(R::param("lag", "s", "a lag", |p| &mut p.lag).xml_after("gain"));
        v
    }

    /// The outputs of `rows()` in table order.
    fn writer(o: &O, w: &mut OutputWriter) {
        w.reals(&o.y);
        w.integer(o.n);
        w.boolean(o.on);
    }

    fn sample() -> O {
        O {
            y: [4.0, 3.0, 2.0, 1.0],
            n: 7,
            on: true,
        }
    }

    #[test]
    fn a_writer_fills_the_output_rows_slots_as_the_rows_do() {
        let plain = Table::new(XmlOrder::ByCausality, rows());
        let t = Table::new(XmlOrder::ByCausality, rows()).with_writer(writer);
        assert_eq!(t.check_writer(&sample()), Vec::<String>::new());
        assert_eq!(plain.check_writer(&sample()), Vec::<String>::new());
        let md = description(&t);
        let (mut a, mut b) = (Values::from_start(&md), Values::from_start(&md));
        plain.write_outputs(&sample(), &mut a);
        t.write_outputs(&sample(), &mut b);
        assert_eq!(a, b);
        assert_ne!(a, Values::from_start(&md));
    }

    /// Outputs in two runs of value references (one appended after the
    /// parameter `lag`): one `reals` call fills both.
    #[test]
    fn a_writer_call_may_span_runs_of_references() {
        let mut v = rows();
        v.push(R::output("z", "m", "appended", |o| 10.0 * o.y[0]));
        let t = Table::new(XmlOrder::ByCausality, v).with_writer(|o, w| {
            w.reals(&[o.y[0], o.y[1], o.y[2], o.y[3], 10.0 * o.y[0]]);
            w.integer(o.n);
            w.boolean(o.on);
        });
        assert_eq!(t.vr("z"), Some(10));
        assert_eq!(t.check_writer(&sample()), Vec::<String>::new());
        let mut values = Values::from_start(&description(&t));
        t.write_outputs(&sample(), &mut values);
        assert_eq!(values.reals[5..11], [4.0, 3.0, 2.0, 1.0, 0.0, 40.0]);
    }

    #[test]
    fn check_writer_names_a_swapped_missing_or_extra_output() {
        let swapped = Table::new(XmlOrder::ByCausality, rows()).with_writer(|o, w| {
            w.reals(&[o.y[0], o.y[2], o.y[1], o.y[3]]);
            w.integer(o.n);
            w.boolean(o.on);
        });
        assert_eq!(
            swapped.check_writer(&sample()),
            vec![
                "y_fL: the writer gives Real(2.0), the row Real(3.0)",
                "y_rR: the writer gives Real(3.0), the row Real(2.0)",
            ]
        );
        let short = Table::new(XmlOrder::ByCausality, rows()).with_writer(|o, w| {
            w.reals(&[o.y[0], o.y[1], o.y[2]]);
            w.integer(o.n);
            w.boolean(o.on);
            w.boolean(o.on);
        });
        let p = short.check_writer(&sample());
        assert_eq!(
            p[0],
            "the writer wrote [3, 1, 2] Real, Integer, Boolean outputs; the table has [4, 1, 1]"
        );
        assert_eq!(p[1], "y_rL: the writer gives Real(NaN), the row Real(1.0)");
        assert_eq!(p.len(), 2);
    }

    fn names(t: &Table<P, I, O>) -> Vec<String> {
        t.variables().into_iter().map(|v| v.name).collect()
    }

    #[test]
    fn value_references_are_positions_within_each_type() {
        let t = Table::new(XmlOrder::ByCausality, rows());
        let vr = |n: &str| t.vr(n).unwrap();
        assert_eq!(vr("gain"), 0);
        assert_eq!((vr("u_fR"), vr("u_rL")), (1, 4));
        assert_eq!((vr("y_fR"), vr("y_rL")), (5, 8));
        assert_eq!(vr("lag"), 9, "appended: after every Real before it");
        assert_eq!((vr("count"), vr("n")), (0, 1));
        assert_eq!((vr("on"), vr("on_out")), (0, 1));
        assert_eq!(t.problems(), Vec::<String>::new());
    }

    #[test]
    fn xml_order_is_type_then_order_then_anchors() {
        let t = Table::new(XmlOrder::ByCausality, rows());
        let reals = [
            "gain", "lag", "u_fR", "u_fL", "u_rR", "u_rL", "y_fR", "y_fL", "y_rR", "y_rL",
        ];
        let mut expected: Vec<&str> = reals.to_vec();
        expected.extend(["count", "n", "on", "on_out"]);
        assert_eq!(names(&t), expected);
        // By reference, only the anchor moves `lag`.
        let t = Table::new(XmlOrder::ByReference, rows());
        assert_eq!(names(&t), expected);
        let no_anchor: Vec<R> = rows()
            .into_iter()
            .map(|mut r| {
                r.xml_after = None;
                r
            })
            .collect();
        let t = Table::new(XmlOrder::ByReference, no_anchor);
        assert_eq!(names(&t)[..10].last(), Some(&"lag".to_string()));
    }

    #[test]
    fn a_bad_anchor_is_reported_and_keeps_the_variable() {
        let mut v = rows();
        v.push(R::param("x", "1", "x", |p| &mut p.gain).xml_after("nowhere"));
        v.push(R::param("c1", "1", "c1", |p| &mut p.gain).xml_after("c2"));
        v.push(R::param("c2", "1", "c2", |p| &mut p.gain).xml_after("c1"));
        v.push(R::param("gain", "1", "again", |p| &mut p.gain));
        let t = Table::new(XmlOrder::ByCausality, v);
        let p = t.problems();
        assert!(
            p.iter().any(|m| m.contains("x: xml_after names no other")),
            "{p:?}"
        );
        assert!(p.iter().any(|m| m == "gain: duplicate name"), "{p:?}");
        let n = names(&t);
        assert_eq!(n.len(), rows().len() + 4);
        assert!(n.contains(&"c1".to_string()) && n.contains(&"c2".to_string()));
    }

    fn description(t: &Table<P, I, O>) -> ModelDescription {
        ModelDescription {
            model_name: "T".into(),
            model_identifier: "T".into(),
            description: String::new(),
            author: String::new(),
            version: String::new(),
            generation_tool: String::new(),
            variables: t.variables(),
            units: Vec::new(),
            default_experiment: crate::description::DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 1e-3,
            },
            log_categories: Vec::new(),
            documentation_html: String::new(),
        }
    }

    #[test]
    fn params_inputs_and_outputs_round_trip_through_values() {
        let t = Table::new(XmlOrder::ByCausality, rows());
        let md = description(&t);
        let mut values = Values::from_start(&md);
        // Start values are the struct's defaults, or the row's.
        assert_eq!(md.variable("on").unwrap().start, Value::Boolean(true));
        let e = t.params(&values, P::default()).unwrap_err();
        assert_eq!(e.to_string(), "count = 0: must be >= 1");
        assert_eq!(e.parameter_name(), Some("count"));
        values.set_real(t.vr("gain").unwrap(), 2.5);
        values.set_real(t.vr("lag").unwrap(), 0.125);
        values.set_integer(t.vr("count").unwrap(), 3);
        let p = t.params(&values, P::default()).unwrap();
        assert_eq!(
            p,
            P {
                gain: 2.5,
                lag: 0.125,
                count: 3,
                curve: vec![0.5; 3]
            }
        );
        for (k, c) in CORNERS.iter().enumerate() {
            values.set_real(t.vr(&format!("u_{c}")).unwrap(), k as f64 + 0.5);
        }
        let u = t.inputs(&values, I::default());
        assert_eq!(
            u,
            I {
                u: [0.5, 1.5, 2.5, 3.5],
                on: true
            }
        );
        let o = O {
            y: [4.0, 3.0, 2.0, 1.0],
            n: 7,
            on: true,
        };
        t.write_outputs(&o, &mut values);
        for (k, c) in CORNERS.iter().enumerate() {
            assert_eq!(values.real(t.vr(&format!("y_{c}")).unwrap()), o.y[k]);
        }
        assert_eq!(values.integer(t.vr("n").unwrap()), 7);
        assert!(values.boolean(t.vr("on_out").unwrap()));
        // Outputs never touch parameters or inputs.
        assert_eq!(values.real(t.vr("gain").unwrap()), 2.5);
        assert_eq!(values.real(t.vr("u_rL").unwrap()), 3.5);
    }
}
