//! Builds .fmu archives from the shared library and the models' tables.
//!
//! An FMU is a zip (deflate, forward slashes) holding modelDescription.xml,
//! the one library of the crate, copied under each model's name, and
//! documentation/index.html. FMI 2.0 puts the library at
//! binaries/linux64/<modelIdentifier>.so, FMI 3.0 at
//! binaries/x86_64-linux/<modelIdentifier>.so (its platform tuple); the
//! library is the same file, exporting both versions' functions.

use crate::description::{fmt_real, xml3, ModelDescription, Value, Variable};
use crate::fmi2::ModelEntry;
use crate::fmi3::ModelEntry as ModelEntry3;
use std::io::Write;
use std::path::{Path, PathBuf};

mod error;
pub use error::PackError;

/// Where cargo writes the release build of the example library `name`.
pub fn example_library(project_root: &Path, name: &str) -> PathBuf {
    target_dir(project_root)
        .join("release")
        .join("examples")
        .join(format!("lib{name}.so"))
}

/// The target folder of the workspace at `project_root` ($CARGO_TARGET_DIR
/// when set).
pub fn target_dir(project_root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| project_root.join("target"))
}

/// Where cargo writes the release build of the library `file`
/// (e.g. `libmy_model.so`).
pub fn release_library(project_root: &Path, file: &str) -> PathBuf {
    target_dir(project_root).join("release").join(file)
}

/// The release library `file`, or `NotBuilt` saying how to get it.
pub fn find_release_library(project_root: &Path, file: &str) -> Result<PathBuf, PackError> {
    let lib = release_library(project_root, file);
    if lib.is_file() {
        Ok(lib)
    } else {
        Err(PackError::NotBuilt {
            library: lib,
            build: "cargo build --release".into(),
        })
    }
}

/// Write one FMU (FMI 2.0).
pub fn write_fmu(entry: &ModelEntry, library: &Path, out: &Path) -> Result<(), PackError> {
    let doc = documentation_html(entry);
    let lib = format!("binaries/linux64/{}.so", entry.identifier);
    write_archive(&entry.xml, &lib, &doc, library, out)
}

/// Write one FMI 3.0 FMU of the same library.
pub fn write_fmu3(entry: &ModelEntry3, library: &Path, out: &Path) -> Result<(), PackError> {
    let doc = documentation_html3(entry);
    let lib = format!("binaries/x86_64-linux/{}.so", entry.identifier);
    write_archive(&entry.xml, &lib, &doc, library, out)
}

fn write_archive(
    xml: &str,
    library_name: &str,
    doc: &str,
    library: &Path,
    out: &Path,
) -> Result<(), PackError> {
    let so = std::fs::read(library).map_err(|source| PackError::Read {
        path: library.to_path_buf(),
        source,
    })?;
    let create = |path: &Path| {
        let path = path.to_path_buf();
        move |source| PackError::Create { path, source }
    };
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(create(dir))?;
    }
    let file = std::fs::File::create(out).map_err(create(out))?;
    let zip_error = |source| PackError::Zip {
        path: out.to_path_buf(),
        source,
    };
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let files: [(&str, &[u8]); 3] = [
        ("modelDescription.xml", xml.as_bytes()),
        (library_name, &so),
        ("documentation/index.html", doc.as_bytes()),
    ];
    for (name, data) in files {
        zip.start_file(name, opts).map_err(zip_error)?;
        zip.write_all(data).map_err(|source| PackError::Write {
            path: out.to_path_buf(),
            source,
        })?;
    }
    zip.finish().map_err(zip_error)?;
    Ok(())
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn value_text(v: &Value) -> String {
    match v {
        Value::Real(x) => fmt_real(*x),
        Value::Integer(x) => x.to_string(),
        Value::Boolean(x) => x.to_string(),
        Value::String(x) => format!("\"{x}\""),
    }
}

/// documentation/index.html: what the model is and every variable with its
/// unit and meaning.
pub fn documentation_html(entry: &ModelEntry) -> String {
    documentation(
        entry.description,
        &format!("FMI 2.0 Co-Simulation, model identifier <code>{{id}}</code>, version {{version}}, GUID <code>{}</code>.", entry.guid),
        |v| v.value_reference,
    )
}

/// The FMI 3.0 FMU's documentation: the same page with the 3.0 value
/// references and the instantiation token.
pub fn documentation_html3(entry: &ModelEntry3) -> String {
    documentation(
        entry.description,
        &format!("FMI 3.0 Co-Simulation, model identifier <code>{{id}}</code>, version {{version}}, instantiation token <code>{}</code> (the independent variable <code>{}</code> has value reference {}).",
            entry.instantiation_token, xml3::TIME_NAME, xml3::TIME_VALUE_REFERENCE),
        |v| xml3::value_reference(v.var_type(), v.value_reference),
    )
}

fn documentation(
    md: &ModelDescription,
    version_line: &str,
    vr: impl Fn(&Variable) -> u32,
) -> String {
    let mut rows = String::new();
    for v in &md.variables {
        let start = if v.has_start() {
            value_text(&v.start)
        } else {
            "(calculated)".to_string()
        };
        let range = match (v.min, v.max) {
            (None, None) => String::new(),
            (min, max) => format!(
                "[{}, {}]",
                min.map(fmt_real).unwrap_or_else(|| "-INF".into()),
                max.map(fmt_real).unwrap_or_else(|| "INF".into())
            ),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{:?}</td><td>{}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            v.var_type(),
            vr(v),
            v.causality,
            v.variability,
            escape(&start),
            escape(v.unit.as_deref().unwrap_or("")),
            escape(&range),
            escape(&v.description),
        ));
    }
    let de = &md.default_experiment;
    let version_line = version_line
        .replace("{id}", &escape(&md.model_identifier))
        .replace("{version}", &escape(&md.version));
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title>\n\
         <style>body{{font-family:sans-serif}}table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:2px 6px}}</style>\n\
         </head><body>\n<h1>{name}</h1>\n<p>{desc}</p>\n{extra}\n\
         <p>{version_line}</p>\n\
         <p>Default experiment: {start} s to {stop} s, communication step {step} s.</p>\n\
         <h2>Variables</h2>\n<table>\n<tr><th>name</th><th>type</th><th>value reference</th><th>causality</th>\
         <th>variability</th><th>start</th><th>unit</th><th>range</th><th>meaning</th></tr>\n{rows}</table>\n\
         <p>Generated by {tool} from the same variable table as modelDescription.xml.</p>\n</body></html>\n",
        id = escape(&md.model_identifier),
        name = escape(&md.model_name),
        desc = escape(&md.description),
        extra = md.documentation_html,
        start = fmt_real(de.start_time),
        stop = fmt_real(de.stop_time),
        step = fmt_real(de.step_size),
        tool = escape(&md.generation_tool),
    )
}

/// Compare the XML in `dir` (modelDescription/<modelIdentifier>.xml) with
/// what the code generates for `registry`; each difference is one message.
pub fn check_descriptions(dir: &Path, registry: &[&ModelEntry]) -> Vec<String> {
    let pairs: Vec<(&str, &str)> = registry
        .iter()
        .map(|e| (e.identifier, e.xml.as_str()))
        .collect();
    check_xml_files(dir, &pairs)
}

/// The same for the FMI 3.0 descriptions (modelDescription/fmi3/).
pub fn check_descriptions3(dir: &Path, registry: &[&ModelEntry3]) -> Vec<String> {
    let pairs: Vec<(&str, &str)> = registry
        .iter()
        .map(|e| (e.identifier, e.xml.as_str()))
        .collect();
    check_xml_files(dir, &pairs)
}

/// Rewrite modelDescription/*.xml of `registry` from the code (and remove
/// stale ones).
pub fn write_descriptions(dir: &Path, registry: &[&ModelEntry]) -> Result<(), PackError> {
    let pairs: Vec<(&str, &str)> = registry
        .iter()
        .map(|e| (e.identifier, e.xml.as_str()))
        .collect();
    write_xml_files(dir, &pairs)
}

/// The same for the FMI 3.0 descriptions.
pub fn write_descriptions3(dir: &Path, registry: &[&ModelEntry3]) -> Result<(), PackError> {
    let pairs: Vec<(&str, &str)> = registry
        .iter()
        .map(|e| (e.identifier, e.xml.as_str()))
        .collect();
    write_xml_files(dir, &pairs)
}

/// `dir`/<identifier>.xml against (identifier, xml) pairs.
fn check_xml_files(dir: &Path, models: &[(&str, &str)]) -> Vec<String> {
    let mut problems = Vec::new();
    for (id, xml) in models {
        let path = dir.join(format!("{id}.xml"));
        match std::fs::read_to_string(&path) {
            Ok(s) if s == *xml => {}
            Ok(_) => problems.push(format!(
                "{} differs from the generated description",
                path.display()
            )),
            Err(_) => problems.push(format!("{} is missing", path.display())),
        }
    }
    if let Ok(rd) = std::fs::read_dir(dir) {
        for f in rd.flatten() {
            let name = f.file_name().to_string_lossy().into_owned();
            if let Some(id) = name.strip_suffix(".xml") {
                if !models.iter().any(|(m, _)| *m == id) {
                    problems.push(format!("{} is no exported model", f.path().display()));
                }
            }
        }
    }
    problems
}

fn write_xml_files(dir: &Path, models: &[(&str, &str)]) -> Result<(), PackError> {
    let failed = |path: &Path| {
        let path = path.to_path_buf();
        move |source| PackError::Write { path, source }
    };
    std::fs::create_dir_all(dir).map_err(failed(dir))?;
    for f in std::fs::read_dir(dir).map_err(failed(dir))?.flatten() {
        let name = f.file_name().to_string_lossy().into_owned();
        if let Some(id) = name.strip_suffix(".xml") {
            if !models.iter().any(|(m, _)| *m == id) {
                std::fs::remove_file(f.path()).map_err(failed(&f.path()))?;
            }
        }
    }
    for (id, xml) in models {
        let path = dir.join(format!("{id}.xml"));
        std::fs::write(&path, xml).map_err(failed(&path))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    #[test]
    fn fmu_layout_and_compression() {
        let dir = std::env::temp_dir().join(format!("vdcs-pack-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fake_lib = dir.join("lib.so");
        std::fs::write(&fake_lib, vec![7u8; 5000]).unwrap();
        let out = dir.join("X.fmu");
        let e = crate::fmi2::test_model::entry();
        write_fmu(e, &fake_lib, &out).unwrap();
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
        let names: Vec<String> = zip.file_names().map(|s| s.to_string()).collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/linux64/Fmi2Conformance.so",
                "documentation/index.html"
            ]
        );
        let mut md = String::new();
        let mut f = zip.by_name("modelDescription.xml").unwrap();
        assert_eq!(f.compression(), zip::CompressionMethod::Deflated);
        f.read_to_string(&mut md).unwrap();
        assert_eq!(md, e.xml);
        drop(f);
        let so = zip.by_name("binaries/linux64/Fmi2Conformance.so").unwrap();
        assert!(so.compressed_size() < so.size());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn fmi3_layout_puts_the_library_under_its_platform_tuple() {
        let dir = std::env::temp_dir().join(format!("vdcs-pack3-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fake_lib = dir.join("lib.so");
        std::fs::write(&fake_lib, vec![7u8; 100]).unwrap();
        let out = dir.join("fmi3").join("X.fmu");
        let e = crate::fmi2::test_model::entry3();
        write_fmu3(e, &fake_lib, &out).unwrap();
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
        let names: Vec<String> = zip.file_names().map(|s| s.to_string()).collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/x86_64-linux/Fmi2Conformance.so",
                "documentation/index.html"
            ]
        );
        let mut md = String::new();
        zip.by_name("modelDescription.xml")
            .unwrap()
            .read_to_string(&mut md)
            .unwrap();
        assert_eq!(md, e.xml);
        assert!(md.contains("fmiVersion=\"3.0\""));
        let mut doc = String::new();
        zip.by_name("documentation/index.html")
            .unwrap()
            .read_to_string(&mut doc)
            .unwrap();
        assert!(doc.contains(&e.instantiation_token) && doc.contains("FMI 3.0"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn documentation_lists_every_variable_with_unit() {
        let e = crate::fmi2::test_model::entry();
        let html = documentation_html(e);
        for v in &e.description.variables {
            assert!(
                html.contains(&format!("<code>{}</code>", v.name)),
                "{}",
                v.name
            );
        }
        assert!(html.contains("<td>1/s</td>"));
    }
}
