//! The ModelStructure's dependencies against what the packed FMUs do,
//! through the C ABI (issue #29).
//!
//! For every FMU and every input: set the input to another value without a
//! doStep and see which outputs move. An output must move for exactly the
//! inputs its `<Outputs>` entry lists (both directions: a listed input
//! that moves nothing is as wrong as an unlisted one that moves it). The
//! same in Initialization Mode for the `<InitialUnknowns>`, whose knowns
//! are the inputs and the initial="exact" variables (FMI 2.0, 2.2.8): every
//! input that moves an initial unknown is listed, every listed input moves
//! it, and every parameter that moves it is listed (the list holds every
//! exact variable, since the layer computes the initial outputs from all of
//! them; a parameter that happens to move nothing is not a contradiction).
//! The declarations are read from the modelDescription.xml inside the FMU,
//! what a master reads, not from the Rust table.

use vdcs_test_fmus as common;

use common::unpack_all;
use fmi2_export::description::{Causality, Value, VarType, Variable};
use fmi2_master::abi::*;
use quick_xml::events::Event;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The ScalarVariables in XML order (their names) and, per unknown of
/// `<Outputs>` and `<InitialUnknowns>`, the names its `dependencies` lists
/// (`None`: no attribute).
struct Declared {
    outputs: BTreeMap<String, Option<BTreeSet<String>>>,
    initial: BTreeMap<String, Option<BTreeSet<String>>>,
}

fn declared(xml: &Path) -> Declared {
    let text = std::fs::read_to_string(xml).unwrap();
    let mut r = quick_xml::Reader::from_str(&text);
    let mut names = Vec::new();
    let mut section = String::new();
    let mut raw: Vec<(String, usize, Option<String>)> = Vec::new();
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let tag = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                let attr = |k: &str| {
                    e.attributes()
                        .map(|a| a.unwrap())
                        .find(|a| a.key.as_ref() == k.as_bytes())
                        .map(|a| a.unescape_value().unwrap().into_owned())
                };
                match tag.as_str() {
                    "ScalarVariable" => names.push(attr("name").unwrap()),
                    "Outputs" | "InitialUnknowns" | "Derivatives" => section = tag,
                    "Unknown" => raw.push((
                        section.clone(),
                        attr("index").unwrap().parse().unwrap(),
                        attr("dependencies"),
                    )),
                    _ => {}
                }
            }
            _ => {}
        }
    }
    let mut d = Declared {
        outputs: BTreeMap::new(),
        initial: BTreeMap::new(),
    };
    for (section, index, deps) in raw {
        let deps = deps.map(|s| {
            s.split_whitespace()
                .map(|i| names[i.parse::<usize>().unwrap() - 1].clone())
                .collect()
        });
        let name = names[index - 1].clone();
        match section.as_str() {
            "Outputs" => d.outputs.insert(name, deps),
            "InitialUnknowns" => d.initial.insert(name, deps),
            _ => None,
        };
    }
    d
}

/// A readable value of any type, compared bit for bit.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Read {
    Real(u64),
    Int(i32),
    Bool(i32),
}

trait Access {
    fn read(&self, v: &Variable) -> Read;
    fn write(&self, v: &Variable, x: Read);
    fn enter_init(&self);
}

impl Access for Inst {
    fn read(&self, v: &Variable) -> Read {
        let vr = v.value_reference;
        unsafe {
            match v.var_type() {
                VarType::Real => {
                    let mut x = 0.0;
                    self.check("GetReal", (self.api.get_real)(self.c, &vr, 1, &mut x));
                    Read::Real(x.to_bits())
                }
                VarType::Integer => {
                    let mut x = 0;
                    self.check("GetInteger", (self.api.get_integer)(self.c, &vr, 1, &mut x));
                    Read::Int(x)
                }
                VarType::Boolean => {
                    let mut x = 0;
                    self.check("GetBoolean", (self.api.get_boolean)(self.c, &vr, 1, &mut x));
                    Read::Bool(x)
                }
                VarType::String => unreachable!("no String outputs"),
            }
        }
    }

    /// Set `v` to `x` (Real, Integer or Boolean as its type), asserting
    /// that the FMU accepts it.
    fn write(&self, v: &Variable, x: Read) {
        let vr = v.value_reference;
        let s = unsafe {
            match x {
                Read::Real(b) => (self.api.set_real)(self.c, &vr, 1, &f64::from_bits(b)),
                Read::Int(i) => (self.api.set_integer)(self.c, &vr, 1, &i),
                Read::Bool(i) => (self.api.set_boolean)(self.c, &vr, 1, &i),
            }
        };
        self.check(&format!("set {}", v.name), s);
    }

    fn enter_init(&self) {
        unsafe {
            self.check(
                "setup",
                (self.api.setup_experiment)(self.c, 0, 0.0, 0.0, 0, 0.0),
            );
            self.check("enter", (self.api.enter_initialization_mode)(self.c));
        }
    }
}

/// Another legal value of `v` than `now`: for a Real a clear change inside
/// its range, for an Integer the next legal integer, a Boolean flipped.
fn other(v: &Variable, now: Read) -> Read {
    let (lo, hi) = (v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX));
    match now {
        Read::Real(b) => {
            let x = f64::from_bits(b);
            let up = x + 1.0 + 0.5 * x.abs();
            let down = x - 1.0 - 0.5 * x.abs();
            let y = if up <= hi {
                up
            } else if down >= lo {
                down
            } else {
                0.5 * (x + if hi - x > x - lo { hi } else { lo })
            };
            assert!(
                y != x && (lo..=hi).contains(&y),
                "{}: no other value",
                v.name
            );
            Read::Real(y.to_bits())
        }
        Read::Int(i) => {
            let j = if (i as f64) < hi { i + 1 } else { i - 1 };
            assert!(
                (lo..=hi).contains(&(j as f64)),
                "{}: no other value",
                v.name
            );
            Read::Int(j)
        }
        Read::Bool(i) => Read::Bool((i == 0) as i32),
    }
}

/// Which of `unknowns` move when each of `knowns` is set to another value
/// (and then set back), with `inst` in its current state.
fn measure(
    inst: &Inst,
    knowns: &[&Variable],
    unknowns: &[&Variable],
) -> BTreeMap<String, BTreeSet<String>> {
    let mut moved: BTreeMap<String, BTreeSet<String>> = unknowns
        .iter()
        .map(|u| (u.name.clone(), BTreeSet::new()))
        .collect();
    for k in knowns {
        let before: Vec<Read> = unknowns.iter().map(|u| inst.read(u)).collect();
        let was = inst.read(k);
        inst.write(k, other(k, was));
        for (u, b) in unknowns.iter().zip(&before) {
            if inst.read(u) != *b {
                moved.get_mut(&u.name).unwrap().insert(k.name.clone());
            }
        }
        inst.write(k, was);
        let again: Vec<Read> = unknowns.iter().map(|u| inst.read(u)).collect();
        assert_eq!(again, before, "{}: set back, the outputs differ", k.name);
    }
    moved
}

fn of(fmu: &Unpacked, keep: impl Fn(&Variable) -> bool) -> Vec<&Variable> {
    fmu.entry
        .description
        .variables
        .iter()
        .filter(|v| keep(v))
        .collect()
}

/// The parameters a test can move without making initialization fail: the
/// plant's geometry and scenario parameters are checked against each other
/// by `initialize`, so a parameter whose other value is refused there is
/// left out of the measurement (and counted).
fn movable_parameters<'a>(inst: &Inst, fmu: &'a Unpacked) -> (Vec<&'a Variable>, usize) {
    let mut ok = Vec::new();
    let mut refused = 0;
    let probe = of(fmu, |v| v.causality == Causality::Output)[0];
    for p in of(fmu, |v| {
        v.causality == Causality::Parameter && !matches!(v.start, Value::String(_))
    }) {
        let was = inst.read(p);
        inst.write(p, other(p, was));
        let mut x = 0.0;
        let vr = probe.value_reference;
        let s = match probe.var_type() {
            VarType::Real => unsafe { (inst.api.get_real)(inst.c, &vr, 1, &mut x) },
            _ => {
                let mut i = 0;
                unsafe { (inst.api.get_integer)(inst.c, &vr, 1, &mut i) }
            }
        };
        inst.write(p, was);
        if s == fmi2_master::import::OK {
            ok.push(p);
        } else {
            refused += 1;
        }
    }
    (ok, refused)
}

/// The project's FMUs (the layer's conformance model is written by hand
/// and declares nothing; the Dahlquist example is not a crash FMU).
const PROJECT_FMUS: [&str; 3] = ["CrashPlant", "AbsController", "ActiveSuspension"];

#[test]
fn declared_dependencies_are_the_measured_ones() {
    let mut parameters_seen = false;
    let mut inputs_seen = false;
    let fmus: Vec<Unpacked> = unpack_all("dependencies")
        .into_iter()
        .filter(|u| PROJECT_FMUS.contains(&u.identifier))
        .collect();
    assert_eq!(fmus.len(), PROJECT_FMUS.len());
    for fmu in fmus {
        let id = fmu.identifier;
        let api = unsafe { load(&fmu.so) };
        let d = declared(&fmu.dir.join("modelDescription.xml"));
        let inputs = of(&fmu, |v| v.causality == Causality::Input);
        let outputs = of(&fmu, |v| v.causality == Causality::Output);
        assert!(!inputs.is_empty() && !outputs.is_empty(), "{id}");
        let named = |s: &Option<BTreeSet<String>>, what: &str| -> BTreeSet<String> {
            s.clone()
                .unwrap_or_else(|| panic!("{id}: {what} declares no dependencies"))
        };

        // Initialization Mode: the initial unknowns.
        let inst = Inst::new(api, &fmu, id);
        inst.enter_init();
        let initial: Vec<&Variable> = outputs
            .iter()
            .copied()
            .filter(|v| d.initial.contains_key(&v.name))
            .collect();
        assert_eq!(initial.len(), d.initial.len(), "{id}: initial unknowns");
        let by_input = measure(&inst, &inputs, &initial);
        let (params, refused) = movable_parameters(&inst, &fmu);
        let by_param = measure(&inst, &params, &initial);
        for u in &initial {
            let decl = named(&d.initial[&u.name], &u.name);
            let decl_inputs: BTreeSet<String> = decl
                .iter()
                .filter(|n| inputs.iter().any(|i| &i.name == *n))
                .cloned()
                .collect();
            assert_eq!(
                by_input[&u.name], decl_inputs,
                "{id}: initial unknown {}: inputs that move it / declared",
                u.name
            );
            let unlisted: Vec<_> = by_param[&u.name].difference(&decl).collect();
            assert!(
                unlisted.is_empty(),
                "{id}: initial unknown {} moves with {unlisted:?}, not declared",
                u.name
            );
        }
        // most parameters are measured; the controllers' initial outputs
        // (no brake pressure, no force yet) move with none of them, the
        // plant's with several (the measurement sees a parameter)
        assert!(
            refused * 4 <= params.len() + refused,
            "{id}: {refused} refused"
        );
        let moving = by_param.values().flatten().collect::<BTreeSet<_>>().len();
        eprintln!(
            "{id}: {} inputs, {} parameters measured ({refused} refused at initialization), {moving} move an initial unknown",
            inputs.len(),
            params.len()
        );
        parameters_seen |= moving > 0;

        // After initialization and a few steps: the outputs.
        unsafe { inst.check("exit", (api.exit_initialization_mode)(inst.c)) };
        let h = fmu.entry.description.default_experiment.step_size;
        for k in 0..5 {
            inst.check("step", inst.step(k as f64 * h, h));
        }
        let by_input = measure(&inst, &inputs, &outputs);
        assert_eq!(d.outputs.len(), outputs.len(), "{id}: every output listed");
        for o in &outputs {
            assert_eq!(
                by_input[&o.name],
                named(&d.outputs[&o.name], &o.name),
                "{id}: output {}: inputs that move it / declared",
                o.name
            );
        }
        // The measurement can see an input: the same step with the new
        // inputs ends elsewhere than with the old ones (from one FMU state),
        // for one FMU at least.
        let mut state: fmi2_export::fmi2::types::Fmi2FmuState = std::ptr::null_mut();
        unsafe { inst.check("get state", (api.get_fmu_state)(inst.c, &mut state)) };
        inst.check("step", inst.step(5.0 * h, h));
        let same: Vec<Read> = outputs.iter().map(|o| inst.read(o)).collect();
        unsafe { inst.check("set state", (api.set_fmu_state)(inst.c, state)) };
        for i in &inputs {
            let was = inst.read(i);
            inst.write(i, other(i, was));
        }
        inst.check("step", inst.step(5.0 * h, h));
        let new: Vec<Read> = outputs.iter().map(|o| inst.read(o)).collect();
        // (ActiveSuspension with its default mode 0 passes nothing on)
        eprintln!(
            "{id}: a step with other inputs moves the outputs: {}",
            same != new
        );
        inputs_seen |= same != new;
        unsafe { inst.check("free state", (api.free_fmu_state)(inst.c, &mut state)) };
    }
    assert!(parameters_seen, "no parameter moved any initial unknown");
    assert!(inputs_seen, "no step with other inputs moved any output");
}
