//! A system of co-simulation slaves coupled by connections, stepped with a
//! fixed communication step in a Jacobi scheme.
//!
//! Jacobi (all outputs read, then all inputs set, then every slave steps
//! from t to t + h) rather than Gauss-Seidel because its result does not
//! depend on the order of the slaves, so another master (fmpy, an SSP
//! runner) that steps them in a different order reproduces it exactly.

use super::description::{Causality, ScalarVariable, VarKind};
use super::fmu::{Slave, SlaveState};
use super::Error;

/// One end of a connection: `component.variable`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Port {
    pub component: String,
    pub variable: String,
}

impl Port {
    pub fn new(component: &str, variable: &str) -> Port {
        Port {
            component: component.to_string(),
            variable: variable.to_string(),
        }
    }

    /// Parse `component.variable` (the variable may itself contain dots).
    pub fn parse(s: &str) -> Result<Port, Error> {
        let s = s.trim();
        match s.split_once('.') {
            Some((c, v)) if !c.is_empty() && !v.is_empty() => Ok(Port::new(c, v)),
            _ => Err(Error::BadPort {
                text: s.to_string(),
            }),
        }
    }
}

impl std::fmt::Display for Port {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.component, self.variable)
    }
}

#[derive(Debug, Clone)]
struct Resolved {
    from: usize,
    from_var: ScalarVariable,
    to: usize,
    to_var: ScalarVariable,
}

/// What the inputs hold during the first communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FirstInputs {
    /// The connected outputs after initialization (the physical choice).
    Outputs,
    /// 0, as fmpy's SSP runner starts every connector; only for comparing
    /// with it.
    Zero,
}

pub struct System {
    slaves: Vec<Slave>,
    connections: Vec<(Port, Port)>,
    resolved: Vec<Resolved>,
    buffer: Vec<f64>,
    /// The Real connections grouped by slave, built on the first exchange
    /// after a change of the connections.
    plan: Option<Plan>,
    first_inputs: FirstInputs,
    steps_done: u64,
}

/// The exchange grouped by slave: one fmi2GetReal per source and one
/// fmi2SetReal per destination for all Real connections (the 3-FMU study
/// makes 6 calls per step instead of 40); Integer and Boolean connections
/// go one by one. The same values reach the same inputs either way: every
/// read comes before every write.
struct Plan {
    /// (slave, value references, buffer slot of each).
    gets: Vec<(usize, Vec<u32>, Vec<usize>)>,
    sets: Vec<(usize, Vec<u32>, Vec<usize>)>,
    /// Connections that are not Real: indices into `resolved`.
    others: Vec<usize>,
    scratch: Vec<f64>,
}

impl Plan {
    fn of(resolved: &[Resolved]) -> Plan {
        let mut gets: Vec<(usize, Vec<u32>, Vec<usize>)> = Vec::new();
        let mut sets: Vec<(usize, Vec<u32>, Vec<usize>)> = Vec::new();
        let mut others = Vec::new();
        let group = |groups: &mut Vec<(usize, Vec<u32>, Vec<usize>)>, slave, vr, k| match groups
            .iter_mut()
            .find(|g| g.0 == slave)
        {
            Some(g) => {
                g.1.push(vr);
                g.2.push(k);
            }
            None => groups.push((slave, vec![vr], vec![k])),
        };
        for (k, c) in resolved.iter().enumerate() {
            if c.from_var.kind == VarKind::Real {
                group(&mut gets, c.from, c.from_var.value_reference, k);
                group(&mut sets, c.to, c.to_var.value_reference, k);
            } else {
                others.push(k);
            }
        }
        let widest = gets
            .iter()
            .chain(&sets)
            .map(|g| g.1.len())
            .max()
            .unwrap_or(0);
        Plan {
            gets,
            sets,
            others,
            scratch: vec![0.0; widest],
        }
    }
}

impl System {
    pub fn new(slaves: Vec<Slave>) -> Result<System, Error> {
        for (i, s) in slaves.iter().enumerate() {
            if slaves[..i].iter().any(|o| o.name() == s.name()) {
                return Err(Error::DuplicateComponent {
                    name: s.name().to_string(),
                });
            }
        }
        Ok(System {
            slaves,
            connections: Vec::new(),
            resolved: Vec::new(),
            buffer: Vec::new(),
            plan: None,
            first_inputs: FirstInputs::Outputs,
            steps_done: 0,
        })
    }

    pub fn set_first_inputs(&mut self, f: FirstInputs) {
        self.first_inputs = f;
    }

    fn index(&self, component: &str) -> Result<usize, Error> {
        self.slaves
            .iter()
            .position(|s| s.name() == component)
            .ok_or_else(|| Error::UnknownComponent {
                name: component.to_string(),
            })
    }

    pub fn slave(&self, component: &str) -> Result<&Slave, Error> {
        Ok(&self.slaves[self.index(component)?])
    }

    pub fn slave_mut(&mut self, component: &str) -> Result<&mut Slave, Error> {
        let i = self.index(component)?;
        Ok(&mut self.slaves[i])
    }

    pub fn connections(&self) -> &[(Port, Port)] {
        &self.connections
    }

    /// Connect an output to an input. Types must match (Real to Real etc.);
    /// an input can have only one source.
    pub fn connect(&mut self, from: &Port, to: &Port) -> Result<(), Error> {
        let fi = self.index(&from.component)?;
        let ti = self.index(&to.component)?;
        let fv = self.slaves[fi].fmu().variable(&from.variable)?.clone();
        let tv = self.slaves[ti].fmu().variable(&to.variable)?.clone();
        if fv.causality != Causality::Output {
            return Err(Error::NotAnOutput {
                port: from.to_string(),
                causality: fv.causality,
            });
        }
        if tv.causality != Causality::Input {
            return Err(Error::NotAnInput {
                port: to.to_string(),
                causality: tv.causality,
            });
        }
        if fv.kind != tv.kind || fv.kind == VarKind::String {
            return Err(Error::TypeMismatch {
                from: from.to_string(),
                from_kind: fv.kind,
                to: to.to_string(),
                to_kind: tv.kind,
            });
        }
        if let Some((f, _)) = self.connections.iter().find(|(_, t)| t == to) {
            return Err(Error::AlreadyConnected {
                to: to.to_string(),
                from: f.to_string(),
            });
        }
        self.connections.push((from.clone(), to.clone()));
        self.resolved.push(Resolved {
            from: fi,
            from_var: fv,
            to: ti,
            to_var: tv,
        });
        self.buffer.push(0.0);
        self.plan = None;
        Ok(())
    }

    /// Connect every input to the output of the same name of another
    /// component, skipping inputs already connected. Returns how many
    /// connections were made. An input whose name is an output of two other
    /// components is ambiguous and an error.
    pub fn connect_by_name(&mut self) -> Result<usize, Error> {
        let mut made = 0;
        for ti in 0..self.slaves.len() {
            let inputs: Vec<String> = self.slaves[ti]
                .fmu()
                .info
                .variables
                .iter()
                .filter(|v| v.causality == Causality::Input)
                .map(|v| v.name.clone())
                .collect();
            for name in inputs {
                let to = Port::new(self.slaves[ti].name(), &name);
                if self.connections.iter().any(|(_, t)| *t == to) {
                    continue;
                }
                let sources: Vec<usize> = (0..self.slaves.len())
                    .filter(|&fi| {
                        fi != ti
                            && self.slaves[fi]
                                .fmu()
                                .info
                                .variable(&name)
                                .map(|v| v.causality == Causality::Output)
                                .unwrap_or(false)
                    })
                    .collect();
                match sources.as_slice() {
                    [] => {}
                    [fi] => {
                        let from = Port::new(self.slaves[*fi].name(), &name);
                        self.connect(&from, &to)?;
                        made += 1;
                    }
                    _ => {
                        return Err(Error::AmbiguousSource {
                            to: to.to_string(),
                            components: sources
                                .iter()
                                .map(|&i| self.slaves[i].name().to_string())
                                .collect(),
                            name,
                        });
                    }
                }
            }
        }
        Ok(made)
    }

    /// Inputs of `component` that no connection feeds (they keep their start
    /// values); useful to warn about a mapping that forgot one.
    pub fn unconnected_inputs(&self, component: &str) -> Result<Vec<String>, Error> {
        let i = self.index(component)?;
        Ok(self.slaves[i]
            .fmu()
            .info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .filter(|v| {
                !self
                    .connections
                    .iter()
                    .any(|(_, t)| t.component == component && t.variable == v.name)
            })
            .map(|v| v.name.clone())
            .collect())
    }

    /// setupExperiment, enter and exit initialization mode on every slave.
    /// Parameters must have been set before (they are fixed).
    pub fn initialize(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        for s in &mut self.slaves {
            s.setup_experiment(start, stop)?;
        }
        for s in &mut self.slaves {
            s.enter_initialization_mode()?;
        }
        for s in &mut self.slaves {
            s.exit_initialization_mode()?;
        }
        Ok(())
    }

    /// Copy all connected outputs to their inputs (all reads before any
    /// write).
    pub fn exchange(&mut self) -> Result<(), Error> {
        let zero = self.steps_done == 0 && self.first_inputs == FirstInputs::Zero;
        let plan = self.plan.get_or_insert_with(|| Plan::of(&self.resolved));
        if zero {
            self.buffer.fill(0.0);
        } else {
            for (slave, vrs, slots) in &plan.gets {
                let out = &mut plan.scratch[..vrs.len()];
                self.slaves[*slave].get_real(vrs, out)?;
                for (x, &k) in out.iter().zip(slots) {
                    self.buffer[k] = *x;
                }
            }
            for &k in &plan.others {
                let c = &self.resolved[k];
                self.buffer[k] = self.slaves[c.from].get_as_f64(&c.from_var)?;
            }
        }
        for (slave, vrs, slots) in &plan.sets {
            let values = &mut plan.scratch[..vrs.len()];
            for (x, &k) in values.iter_mut().zip(slots) {
                *x = self.buffer[k];
            }
            self.slaves[*slave].set_real(vrs, values)?;
        }
        for &k in &plan.others {
            let c = &self.resolved[k];
            self.slaves[c.to].set_from_f64(&c.to_var, self.buffer[k])?;
        }
        Ok(())
    }

    /// One communication step from `t` to `t + h`: exchange, then every
    /// slave steps.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        self.exchange()?;
        for s in &mut self.slaves {
            s.do_step(t, h)?;
        }
        self.steps_done += 1;
        Ok(())
    }

    /// Whether every slave can save and restore its state
    /// (canGetAndSetFMUstate in its modelDescription).
    pub fn can_get_and_set_state(&self) -> bool {
        self.slaves
            .iter()
            .all(|s| s.fmu().info.can_get_and_set_fmu_state)
    }

    /// The states of every slave at this communication point, to continue
    /// from with `set_states` (the Jacobi loop keeps nothing else between
    /// steps but the count of steps done, saved with them).
    pub fn get_states(&mut self) -> Result<SystemState, Error> {
        let mut states = Vec::with_capacity(self.slaves.len());
        for s in &mut self.slaves {
            states.push(s.get_state()?);
        }
        Ok(SystemState {
            states,
            steps_done: self.steps_done,
        })
    }

    /// Go back to the communication point of `get_states`.
    pub fn set_states(&mut self, saved: &SystemState) -> Result<(), Error> {
        for (s, st) in self.slaves.iter_mut().zip(&saved.states) {
            s.set_state(st)?;
        }
        self.steps_done = saved.steps_done;
        Ok(())
    }

    /// Free states `get_states` saved (else freed with the slaves).
    pub fn free_states(&mut self, saved: SystemState) -> Result<(), Error> {
        for (s, st) in self.slaves.iter_mut().zip(saved.states) {
            s.free_state(st)?;
        }
        Ok(())
    }

    /// `step`, adding the wall time [ns] of the exchange to `exchange_ns`
    /// and of each slave's fmi2DoStep to `slave_ns` (in slave order): where
    /// a communication step's time goes, for benchmarks.
    pub fn step_timed(
        &mut self,
        t: f64,
        h: f64,
        exchange_ns: &mut u64,
        slave_ns: &mut [u64],
    ) -> Result<(), Error> {
        let t0 = std::time::Instant::now();
        self.exchange()?;
        *exchange_ns += t0.elapsed().as_nanos() as u64;
        for (s, ns) in self.slaves.iter_mut().zip(slave_ns.iter_mut()) {
            let t1 = std::time::Instant::now();
            s.do_step(t, h)?;
            *ns += t1.elapsed().as_nanos() as u64;
        }
        self.steps_done += 1;
        Ok(())
    }

    /// The component names, in slave order.
    pub fn slave_names(&self) -> Vec<&str> {
        self.slaves.iter().map(|s| s.name()).collect()
    }

    pub fn terminate(&mut self) -> Result<(), Error> {
        for s in &mut self.slaves {
            s.terminate()?;
        }
        Ok(())
    }
}

/// The saved states of a system's slaves (`System::get_states`); only that
/// system can set them.
#[derive(Debug)]
pub struct SystemState {
    states: Vec<SlaveState>,
    steps_done: u64,
}

/// A user's coupling file: one connection per line, `from.var -> to.var`,
/// and parameter settings `set component.var = value`; `#` starts a
/// comment. Connections listed here replace the equal-name default for the
/// inputs they feed.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mapping {
    pub connections: Vec<(Port, Port)>,
    pub parameters: Vec<(Port, f64)>,
}

impl Mapping {
    pub fn parse(text: &str) -> Result<Mapping, Error> {
        let mut m = Mapping::default();
        for (n, raw) in text.lines().enumerate() {
            let line = raw.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let at = |e: Error| Error::MappingLine {
                line: n + 1,
                error: Box::new(e),
            };
            let syntax = |expected| {
                at(Error::Syntax {
                    text: line.to_string(),
                    expected,
                })
            };
            if let Some(rest) = line.strip_prefix("set ") {
                let (lhs, rhs) = rest
                    .split_once('=')
                    .ok_or_else(|| syntax("set component.var = value"))?;
                let value = match rhs.trim() {
                    "true" => 1.0,
                    "false" => 0.0,
                    v => v.parse::<f64>().map_err(|e| {
                        at(Error::BadNumber {
                            text: v.to_string(),
                            reason: e.to_string(),
                        })
                    })?,
                };
                m.parameters.push((Port::parse(lhs).map_err(at)?, value));
            } else if let Some((lhs, rhs)) = line.split_once("->") {
                m.connections
                    .push((Port::parse(lhs).map_err(at)?, Port::parse(rhs).map_err(at)?));
            } else {
                return Err(syntax("a.x -> b.y or set a.x = value"));
            }
        }
        Ok(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mapping_parses_connections_parameters_and_comments() {
        let m = Mapping::parse(
            "# my controller\nplant.vehicle_speed -> ctrl.v   # speed\n\n set ctrl.gain = 2.5\nset ctrl.on = true\nctrl.T.front -> plant.brake_torque_fR\n",
        )
        .unwrap();
        assert_eq!(
            m.connections,
            vec![
                (Port::new("plant", "vehicle_speed"), Port::new("ctrl", "v")),
                (
                    Port::new("ctrl", "T.front"),
                    Port::new("plant", "brake_torque_fR")
                ),
            ]
        );
        assert_eq!(
            m.parameters,
            vec![
                (Port::new("ctrl", "gain"), 2.5),
                (Port::new("ctrl", "on"), 1.0)
            ]
        );
    }

    #[test]
    fn mapping_rejects_malformed_lines_with_line_number() {
        let e = Mapping::parse("a.b -> c.d\nnonsense\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2"), "{e}");
        let e = Mapping::parse("a -> c.d").unwrap_err();
        assert_eq!(
            e,
            Error::MappingLine {
                line: 1,
                error: Box::new(Error::BadPort { text: "a".into() })
            }
        );
        let e = Mapping::parse("\nset a.b = x").unwrap_err();
        assert!(
            matches!(&e, Error::MappingLine { line: 2, error } if matches!(**error, Error::BadNumber { .. })),
            "{e:?}"
        );
        assert_eq!(
            Mapping::parse("set a.b").unwrap_err().to_string(),
            "mapping line 1: \"set a.b\": expected set component.var = value"
        );
    }
}
