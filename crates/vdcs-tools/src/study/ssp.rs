//! System Structure and Parameterization (SSP 1.0) files of the coupled
//! systems: one .ssp per VDCS case, a zip of SystemStructure.ssd plus the
//! case's FMUs under resources/.
//!
//! The .ssd lists every output of every component as a connector (so an SSP
//! runner records the plant's metrics too), every connected input, the
//! connections the master makes, and the parameters it sets, as inline
//! parameter values.

use super::cases::Case;
use super::run::{FmuSet, RunResult, Settings};
use crate::master::{Error, Fmu, Port, ScalarVariable, VarKind};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn type_element(kind: VarKind) -> &'static str {
    match kind {
        VarKind::Real => "<ssc:Real/>",
        VarKind::Integer => "<ssc:Integer/>",
        VarKind::Boolean => "<ssc:Boolean/>",
        VarKind::String => "<ssc:String/>",
    }
}

fn value_element(kind: VarKind, x: f64) -> String {
    match kind {
        VarKind::Real => format!("<ssv:Real value=\"{x:?}\"/>"),
        VarKind::Integer => format!("<ssv:Integer value=\"{}\"/>", x as i64),
        VarKind::Boolean => format!("<ssv:Boolean value=\"{}\"/>", x != 0.0),
        VarKind::String => String::new(),
    }
}

/// The SystemStructure.ssd of a run's case, with that run's parameters
/// (scenario, v0, d0, ...) and duration as its defaults.
pub fn ssd(fmus: &FmuSet, run: &RunResult, settings: &Settings) -> Result<String, Error> {
    let (scenario, case, speed_kmh) = (run.scenario, run.case, run.speed_kmh);
    let (v0, d0, stop_time) = (run.solution.v0, run.solution.d0, run.end_time);
    let components = fmus.components(case);
    let sys = fmus.build(scenario, case, speed_kmh, v0, d0)?;
    let params = fmus.parameters(scenario, case, speed_kmh, v0, d0);
    let mut s = String::new();
    header(&mut s, case, settings);
    s.push_str("    <ssd:Elements>\n");
    for (name, fmu) in &components {
        component(&mut s, name, fmu, &params, sys.connections())?;
    }
    s.push_str("    </ssd:Elements>\n");
    connections(&mut s, sys.connections());
    openmodelica_annotation(&mut s, settings);
    s.push_str("  </ssd:System>\n");
    s.push_str(&format!(
        "  <ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"{stop_time:?}\"/>\n"
    ));
    s.push_str("</ssd:SystemStructureDescription>\n");
    Ok(s)
}

/// The namespace of OpenModelica's vendor annotations, as OMSimulator
/// writes it into its own SSD files.
const OMS_NAMESPACE: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

/// The vendor annotation OMSimulator needs on the root System (the System's
/// last child, `ssd:Annotations`, as the SSP 1.0 schema places it): from
/// SSP 1.0 on it reads the system's kind from `oms:SimulationInformation`
/// in an `ssc:Annotation type="org.openmodelica"`, and without it cannot
/// make the system at all. `oms:FixedStepMaster` makes it a co-simulation
/// system (OMSimulator's "weakly coupled", `oms_system_wc`) stepped by its
/// fixed-step master `oms-ma` at the study's communication step. The
/// tolerances are the values OMSimulator itself writes (a fixed-step
/// master does not use them). Other tools ignore the annotation; the
/// schema accepts any content in an `ssc:Annotation`.
fn openmodelica_annotation(s: &mut String, settings: &Settings) {
    s.push_str("    <ssd:Annotations>\n");
    s.push_str("      <ssc:Annotation type=\"org.openmodelica\">\n");
    s.push_str("        <oms:Annotations>\n");
    s.push_str("          <oms:SimulationInformation>\n");
    s.push_str(&format!(
        "            <oms:FixedStepMaster description=\"oms-ma\" stepSize=\"{:?}\" absoluteTolerance=\"0.0001\" relativeTolerance=\"0.0001\"/>\n",
        settings.step
    ));
    s.push_str("          </oms:SimulationInformation>\n");
    s.push_str("        </oms:Annotations>\n");
    s.push_str("      </ssc:Annotation>\n");
    s.push_str("    </ssd:Annotations>\n");
}

/// The XML declaration and the opening SystemStructureDescription and System.
fn header(s: &mut String, case: Case, settings: &Settings) {
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         xmlns:oms=\"{OMS_NAMESPACE}\" version=\"1.0\" name=\"vdcs_crash_{}\" \
         generationTool=\"vdcs_crash study\">\n",
        case.name()
    ));
    s.push_str(&format!(
        "  <ssd:System name=\"{}\" description=\"Vehicle crash with VDCS: {}; Jacobi coupling at {} s, as the study's master\">\n",
        case.name(),
        esc(case.label()),
        settings.step
    ));
}

/// One Component: its connectors and the parameters the master sets on it.
fn component(
    s: &mut String,
    name: &str,
    fmu: &Fmu,
    params: &[(String, f64)],
    links: &[(Port, Port)],
) -> Result<(), Error> {
    s.push_str(&format!(
        "      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}.fmu\">\n",
        esc(&fmu.info.model_identifier)
    ));
    s.push_str("        <ssd:Connectors>\n");
    let mine: Vec<(&str, f64)> = params
        .iter()
        .filter_map(|(p, v)| {
            p.split_once('.')
                .filter(|(c, _)| *c == name)
                .map(|(_, var)| (var, *v))
        })
        .collect();
    for v in &fmu.info.variables {
        let Some(kind) = connector_kind(name, v, &mine, links) else {
            continue;
        };
        if v.kind == VarKind::String {
            continue;
        }
        s.push_str(&format!(
            "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{}</ssd:Connector>\n",
            esc(&v.name),
            type_element(v.kind)
        ));
    }
    s.push_str("        </ssd:Connectors>\n");
    if !mine.is_empty() {
        parameter_bindings(s, name, fmu, &mine)?;
    }
    s.push_str("      </ssd:Component>\n");
    Ok(())
}

/// The connector kind of a variable, or None when it is not listed.
fn connector_kind(
    component: &str,
    v: &ScalarVariable,
    mine: &[(&str, f64)],
    links: &[(Port, Port)],
) -> Option<&'static str> {
    match v.causality.as_str() {
        "output" => Some("output"),
        // Only connected inputs: an SSP runner drives every input
        // connector (fmpy's with 0 when unconnected), which would
        // override an unconnected input's start value (e.g. the
        // controllers' `enable`).
        "input"
            if links
                .iter()
                .any(|(_, to)| to.component == component && to.variable == v.name) =>
        {
            Some("input")
        }
        "parameter" if mine.iter().any(|(n, _)| *n == v.name) => Some("parameter"),
        _ => None,
    }
}

/// The component's parameters as inline parameter values.
fn parameter_bindings(
    s: &mut String,
    name: &str,
    fmu: &Fmu,
    mine: &[(&str, f64)],
) -> Result<(), Error> {
    s.push_str("        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n");
    s.push_str(&format!("              <ssv:ParameterSet version=\"1.0\" name=\"{name}\">\n                <ssv:Parameters>\n"));
    for (var, value) in mine {
        let kind = fmu.variable(var)?.kind;
        s.push_str(&format!(
            "                  <ssv:Parameter name=\"{}\">{}</ssv:Parameter>\n",
            esc(var),
            value_element(kind, *value)
        ));
    }
    s.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n");
    s.push_str("            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
    Ok(())
}

/// The connections the master makes, when there are any.
fn connections(s: &mut String, links: &[(Port, Port)]) {
    if links.is_empty() {
        return;
    }
    s.push_str("    <ssd:Connections>\n");
    for (from, to) in links {
        s.push_str(&format!(
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>\n",
            esc(&from.component),
            esc(&from.variable),
            esc(&to.component),
            esc(&to.variable)
        ));
    }
    s.push_str("    </ssd:Connections>\n");
}

/// Write `<dir>/<case>.ssp`.
pub fn write_ssp(
    dir: &Path,
    case: Case,
    ssd_text: &str,
    fmus: &[Arc<Fmu>],
) -> Result<PathBuf, Error> {
    let e =
        |x: &dyn std::fmt::Display| Error::new(format!("writing the SSP of {}: {x}", case.name()));
    std::fs::create_dir_all(dir).map_err(|x| e(&x))?;
    let path = dir.join(format!("{}.ssp", case.name()));
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).map_err(|x| e(&x))?);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("SystemStructure.ssd", opts)
        .map_err(|x| e(&x))?;
    zip.write_all(ssd_text.as_bytes()).map_err(|x| e(&x))?;
    for f in fmus {
        // The FMUs are stored as they are (already compressed).
        let stored = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored);
        zip.start_file(format!("resources/{}.fmu", f.info.model_identifier), stored)
            .map_err(|x| e(&x))?;
        zip.write_all(&std::fs::read(&f.source).map_err(|x| e(&x))?)
            .map_err(|x| e(&x))?;
    }
    zip.finish().map_err(|x| e(&x))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::master::{Causality, Variability};

    fn var(name: &str, causality: Causality, kind: VarKind) -> ScalarVariable {
        ScalarVariable {
            name: name.to_string(),
            value_reference: 0,
            kind,
            causality,
            variability: Variability::Continuous,
            start: None,
            unit: None,
            description: None,
            min: None,
            max: None,
        }
    }

    #[test]
    fn text_is_escaped_for_attributes() {
        assert_eq!(esc("a<b>&\"c\""), "a&lt;b&gt;&amp;&quot;c&quot;");
        assert_eq!(esc("plain"), "plain");
    }

    #[test]
    fn values_are_written_exactly_in_their_types() {
        // Reals round-trip: every digit of the solved v0 and d0 is kept
        for x in [33.845_012_345_678_9, 0.1, 1e-7, -2.5e300] {
            let e = value_element(VarKind::Real, x);
            let inner = e
                .strip_prefix("<ssv:Real value=\"")
                .and_then(|s| s.strip_suffix("\"/>"))
                .unwrap();
            assert_eq!(inner.parse::<f64>().unwrap(), x, "{e}");
        }
        assert_eq!(
            value_element(VarKind::Integer, 2.0),
            "<ssv:Integer value=\"2\"/>"
        );
        assert_eq!(
            value_element(VarKind::Boolean, 1.0),
            "<ssv:Boolean value=\"true\"/>"
        );
        assert_eq!(
            value_element(VarKind::Boolean, 0.0),
            "<ssv:Boolean value=\"false\"/>"
        );
        assert_eq!(value_element(VarKind::String, 1.0), "");
        assert_eq!(type_element(VarKind::Integer), "<ssc:Integer/>");
    }

    #[test]
    fn connectors_are_outputs_connected_inputs_and_set_parameters() {
        let links = vec![(
            Port::new("plant", "wheel_speed_fR"),
            Port::new("abs", "wheel_speed_fR"),
        )];
        let mine = [("slip_high", 0.25)];
        let kind = |v: &ScalarVariable| connector_kind("abs", v, &mine, &links);
        assert_eq!(
            kind(&var("brake_torque_fR", Causality::Output, VarKind::Real)),
            Some("output")
        );
        assert_eq!(
            kind(&var("wheel_speed_fR", Causality::Input, VarKind::Real)),
            Some("input")
        );
        // an unconnected input would be driven with 0 by an SSP runner
        assert_eq!(
            kind(&var("enable", Causality::Input, VarKind::Boolean)),
            None
        );
        assert_eq!(
            kind(&var("slip_high", Causality::Parameter, VarKind::Real)),
            Some("parameter")
        );
        assert_eq!(
            kind(&var("slip_low", Causality::Parameter, VarKind::Real)),
            None
        );
        assert_eq!(
            kind(&var("internal", Causality::Local, VarKind::Real)),
            None
        );
        // the same input of another component is not this one's connection
        assert_eq!(
            connector_kind(
                "plant",
                &var("wheel_speed_fR", Causality::Input, VarKind::Real),
                &mine,
                &links
            ),
            None
        );
    }

    #[test]
    fn connections_list_every_link_and_nothing_without_links() {
        let mut s = String::new();
        connections(&mut s, &[]);
        assert_eq!(s, "");
        connections(
            &mut s,
            &[
                (
                    Port::new("plant", "pitch"),
                    Port::new("suspension", "pitch"),
                ),
                (
                    Port::new("abs", "brake_torque_fR"),
                    Port::new("plant", "a&b"),
                ),
            ],
        );
        assert_eq!(
            s,
            "    <ssd:Connections>\n\
             \x20     <ssd:Connection startElement=\"plant\" startConnector=\"pitch\" endElement=\"suspension\" endConnector=\"pitch\"/>\n\
             \x20     <ssd:Connection startElement=\"abs\" startConnector=\"brake_torque_fR\" endElement=\"plant\" endConnector=\"a&amp;b\"/>\n\
             \x20   </ssd:Connections>\n"
        );
    }

    #[test]
    fn the_header_names_the_case_and_the_master_step() {
        let mut s = String::new();
        let settings = Settings {
            step: 5e-4,
            ..Settings::default()
        };
        header(&mut s, Case::UnderPitch, &settings);
        assert!(s.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"));
        assert!(s.contains("version=\"1.0\" name=\"vdcs_crash_under_pitch\""));
        assert!(s.contains(
            "<ssd:System name=\"under_pitch\" description=\"Vehicle crash with VDCS: ABS + under-pitch; Jacobi coupling at 0.0005 s"
        ));
        assert!(s.contains(&format!("xmlns:oms=\"{OMS_NAMESPACE}\"")));
    }

    #[test]
    fn the_openmodelica_annotation_makes_a_fixed_step_co_simulation_system() {
        let mut s = String::new();
        let settings = Settings {
            step: 1e-3,
            ..Settings::default()
        };
        openmodelica_annotation(&mut s, &settings);
        let lines: Vec<&str> = s.lines().map(str::trim).collect();
        assert_eq!(
            lines,
            [
                "<ssd:Annotations>",
                "<ssc:Annotation type=\"org.openmodelica\">",
                "<oms:Annotations>",
                "<oms:SimulationInformation>",
                "<oms:FixedStepMaster description=\"oms-ma\" stepSize=\"0.001\" absoluteTolerance=\"0.0001\" relativeTolerance=\"0.0001\"/>",
                "</oms:SimulationInformation>",
                "</oms:Annotations>",
                "</ssc:Annotation>",
                "</ssd:Annotations>",
            ]
        );
    }
}
