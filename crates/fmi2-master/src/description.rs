//! The parts of a modelDescription.xml a co-simulation master needs.
//!
//! Parsed with quick-xml's event reader rather than serde structs so that
//! third-party descriptions with vendor annotations, extra elements or
//! unusual attribute order load without a schema of our own.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::HashMap;

/// Type of a scalar variable as the master sees it (Enumeration is
/// exchanged as Integer, as the standard prescribes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarKind {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub kind: VarKind,
    /// FMI 2.0 causality; "local" when absent.
    pub causality: String,
    /// FMI 2.0 variability; "continuous" when absent.
    pub variability: String,
    pub start: Option<String>,
    pub unit: Option<String>,
    pub description: Option<String>,
    /// The type element's `min` and `max` (inline), when given.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl ScalarVariable {
    /// Whether `x` is a value this variable can take, as its type and its
    /// `min`/`max` say: finite; Integers (and Enumerations) whole numbers in
    /// the 32-bit range; Booleans 0 or 1; none for Strings. The reason, as
    /// one phrase, when not.
    pub fn check_value(&self, x: f64) -> Result<(), String> {
        if !x.is_finite() {
            return Err(format!("{x} is not a finite number"));
        }
        match self.kind {
            VarKind::String => return Err("is a String, not a number".into()),
            VarKind::Boolean if x != 0.0 && x != 1.0 => {
                return Err(format!("{x} is not a Boolean (0 or 1)"))
            }
            VarKind::Integer
                if x.fract() != 0.0 || x < f64::from(i32::MIN) || x > f64::from(i32::MAX) =>
            {
                return Err(format!("{x} is not an Integer"))
            }
            _ => {}
        }
        if let Some(min) = self.min.filter(|m| x < *m) {
            return Err(format!("{x} is below its min {min}"));
        }
        if let Some(max) = self.max.filter(|m| x > *m) {
            return Err(format!("{x} is above its max {max}"));
        }
        Ok(())
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    /// Of the CoSimulation element; also the library's file stem.
    pub model_identifier: String,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_handle_variable_step: bool,
    /// canGetAndSetFMUstate: fmi2GetFMUstate / fmi2SetFMUstate work.
    pub can_get_and_set_fmu_state: bool,
    pub default_start: Option<f64>,
    pub default_stop: Option<f64>,
    pub default_step: Option<f64>,
    pub variables: Vec<ScalarVariable>,
    /// Names of the LogCategories the FMU declares.
    pub log_categories: Vec<String>,
    by_name: HashMap<String, usize>,
}

type Attrs = HashMap<String, String>;

fn flag(attrs: &Attrs, key: &str) -> bool {
    attrs.get(key).map(|s| s == "true").unwrap_or(false)
}

fn number(attrs: &Attrs, key: &str) -> Option<f64> {
    attrs.get(key).and_then(|s| s.parse().ok())
}

/// The reader's state between events: variables are only those inside
/// ModelVariables, so a vendor annotation's `<Real>` is not taken for one.
struct Parser {
    info: ModelInfo,
    current: Option<ScalarVariable>,
    in_model_variables: bool,
}

impl Parser {
    fn new() -> Parser {
        Parser {
            info: ModelInfo {
                fmi_version: String::new(),
                model_name: String::new(),
                guid: String::new(),
                model_identifier: String::new(),
                can_be_instantiated_only_once_per_process: false,
                can_handle_variable_step: false,
                can_get_and_set_fmu_state: false,
                default_start: None,
                default_stop: None,
                default_step: None,
                variables: Vec::new(),
                log_categories: Vec::new(),
                by_name: HashMap::new(),
            },
            current: None,
            in_model_variables: false,
        }
    }

    fn start(&mut self, e: &BytesStart, empty: bool) -> Result<(), String> {
        let attrs = attributes(e)?;
        match e.name().as_ref() {
            b"fmiModelDescription" => self.root(&attrs),
            b"Category" => {
                if let Some(n) = attrs.get("name") {
                    self.info.log_categories.push(n.clone());
                }
            }
            b"CoSimulation" => self.co_simulation(&attrs),
            b"DefaultExperiment" => self.default_experiment(&attrs),
            b"ModelVariables" => self.in_model_variables = !empty,
            b"ScalarVariable" if self.in_model_variables => {
                self.current = Some(scalar_variable(&attrs)?);
                if empty {
                    return Err("ScalarVariable without a type element".into());
                }
            }
            tag @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                self.type_element(tag, &attrs)
            }
            _ => {}
        }
        Ok(())
    }

    fn end(&mut self, name: &[u8]) {
        match name {
            b"ScalarVariable" => {
                if let Some(v) = self.current.take() {
                    self.info.variables.push(v);
                }
            }
            b"ModelVariables" => self.in_model_variables = false,
            _ => {}
        }
    }

    fn root(&mut self, attrs: &Attrs) {
        let info = &mut self.info;
        info.fmi_version = attrs.get("fmiVersion").cloned().unwrap_or_default();
        info.model_name = attrs.get("modelName").cloned().unwrap_or_default();
        info.guid = attrs.get("guid").cloned().unwrap_or_default();
    }

    fn co_simulation(&mut self, attrs: &Attrs) {
        let info = &mut self.info;
        info.model_identifier = attrs.get("modelIdentifier").cloned().unwrap_or_default();
        info.can_be_instantiated_only_once_per_process =
            flag(attrs, "canBeInstantiatedOnlyOncePerProcess");
        info.can_handle_variable_step = flag(attrs, "canHandleVariableCommunicationStepSize");
        info.can_get_and_set_fmu_state = flag(attrs, "canGetAndSetFMUstate");
    }

    fn default_experiment(&mut self, attrs: &Attrs) {
        let info = &mut self.info;
        info.default_start = number(attrs, "startTime");
        info.default_stop = number(attrs, "stopTime");
        info.default_step = number(attrs, "stepSize");
    }

    /// The type element inside a ScalarVariable: its kind, start and unit.
    fn type_element(&mut self, tag: &[u8], attrs: &Attrs) {
        if let Some(v) = self.current.as_mut() {
            v.kind = match tag {
                b"Real" => VarKind::Real,
                b"Boolean" => VarKind::Boolean,
                b"String" => VarKind::String,
                _ => VarKind::Integer,
            };
            v.start = attrs.get("start").cloned();
            v.unit = attrs.get("unit").cloned();
            v.min = number(attrs, "min");
            v.max = number(attrs, "max");
        }
    }

    /// The checks that need the whole file, and the index by name.
    fn finish(self) -> Result<ModelInfo, String> {
        let mut info = self.info;
        if info.fmi_version != "2.0" {
            return Err(format!(
                "fmiVersion is {:?}, this master loads FMI 2.0 only",
                info.fmi_version
            ));
        }
        if info.model_identifier.is_empty() {
            return Err("no CoSimulation element: not an FMI 2.0 co-simulation FMU".into());
        }
        for (i, v) in info.variables.iter().enumerate() {
            info.by_name.insert(v.name.clone(), i);
        }
        Ok(info)
    }
}

/// A ScalarVariable's own attributes; kind, start and unit come from its
/// type element.
fn scalar_variable(attrs: &Attrs) -> Result<ScalarVariable, String> {
    let name = attrs
        .get("name")
        .cloned()
        .ok_or("ScalarVariable without name")?;
    let vr = attrs
        .get("valueReference")
        .ok_or_else(|| format!("{name}: no valueReference"))?
        .parse::<u32>()
        .map_err(|e| format!("{name}: valueReference: {e}"))?;
    Ok(ScalarVariable {
        name,
        value_reference: vr,
        kind: VarKind::Real,
        causality: attrs
            .get("causality")
            .cloned()
            .unwrap_or_else(|| "local".into()),
        variability: attrs
            .get("variability")
            .cloned()
            .unwrap_or_else(|| "continuous".into()),
        start: None,
        unit: None,
        description: attrs.get("description").cloned(),
        min: None,
        max: None,
    })
}

impl ModelInfo {
    pub fn parse(xml: &str) -> Result<ModelInfo, String> {
        let mut reader = Reader::from_str(xml);
        let mut p = Parser::new();
        loop {
            let event = reader
                .read_event()
                .map_err(|e| format!("modelDescription.xml: {e}"))?;
            match event {
                Event::Start(ref e) => p.start(e, false)?,
                Event::Empty(ref e) => p.start(e, true)?,
                Event::End(ref e) => p.end(e.name().as_ref()),
                Event::Eof => break,
                _ => {}
            }
        }
        p.finish()
    }

    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }
}

fn attributes(e: &BytesStart) -> Result<Attrs, String> {
    let mut map = HashMap::new();
    for a in e.attributes() {
        let a = a.map_err(|e| format!("modelDescription.xml attribute: {e}"))?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a
            .unescape_value()
            .map_err(|e| format!("modelDescription.xml attribute {key}: {e}"))?;
        map.insert(key, value.into_owned());
    }
    Ok(map)
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{abc}" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Mid" canBeInstantiatedOnlyOncePerProcess="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit></UnitDefinitions>
  <VendorAnnotations><Tool name="x"><Real name="not a variable"/></Tool></VendorAnnotations>
  <DefaultExperiment startTime="0" stopTime="2.5" stepSize="1e-3"/>
  <ModelVariables>
    <ScalarVariable name="x &amp; y" valueReference="3" causality="output">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed">
      <Enumeration declaredType="E" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="on" valueReference="0"><Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_variables_and_defaults() {
        let m = ModelInfo::parse(XML).unwrap();
        assert_eq!(m.guid, "{abc}");
        assert_eq!(m.model_identifier, "Mid");
        assert!(m.can_be_instantiated_only_once_per_process);
        assert_eq!(m.default_stop, Some(2.5));
        assert_eq!(m.default_step, Some(1e-3));
        assert_eq!(m.variables.len(), 3, "vendor annotations are not variables");
        let x = m.variable("x & y").unwrap();
        assert_eq!(
            (x.value_reference, x.kind, x.causality.as_str()),
            (3, VarKind::Real, "output")
        );
        assert_eq!(x.unit.as_deref(), Some("m"));
        let mode = m.variable("mode").unwrap();
        assert_eq!(
            (mode.kind, mode.start.as_deref()),
            (VarKind::Integer, Some("2"))
        );
        let on = m.variable("on").unwrap();
        assert_eq!(
            (on.kind, on.causality.as_str(), on.variability.as_str()),
            (VarKind::Boolean, "local", "continuous")
        );
    }

    #[test]
    fn rejects_fmi1_and_model_exchange_only() {
        assert!(
            ModelInfo::parse(&XML.replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"")).is_err()
        );
        let me = XML.replace(
            "<CoSimulation modelIdentifier=\"Mid\" canBeInstantiatedOnlyOncePerProcess=\"true\"/>",
            "<ModelExchange modelIdentifier=\"Mid\"/>",
        );
        assert!(ModelInfo::parse(&me).unwrap_err().contains("co-simulation"));
    }
}
