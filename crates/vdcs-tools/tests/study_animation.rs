//! The study's animations through the packed FMUs: drawn at the geometry
//! the plant ran with, consistent with the plant's own crush, valid SVG,
//! and written alone by `study --animate`.

// The helpers shared with the FMU library's tests (crates/test-fmus).
use vdcs_test_fmus as common;

use quick_xml::events::Event;
use vdcs_tools::study::animation::{self, Geometry};
use vdcs_tools::study::{run, Case, FmuSet, Job, RunSpec, Scenario, Settings};

/// Every element and attribute parses; returns the `values` lists of the
/// interpolated animations.
fn parse(svg: &str) -> Vec<usize> {
    let mut reader = quick_xml::Reader::from_str(svg);
    let mut counts = Vec::new();
    loop {
        match reader.read_event().expect("well-formed SVG") {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let name = e.name().as_ref().to_vec();
                let mut discrete = false;
                let mut values = None;
                for a in e.attributes() {
                    let a = a.expect("attribute");
                    let v = a.unescape_value().expect("value").to_string();
                    match a.key.as_ref() {
                        b"calcMode" => discrete = v == "discrete",
                        b"values" => values = Some(v.split(';').count()),
                        _ => {}
                    }
                }
                if (name == b"animate" || name == b"animateTransform") && !discrete {
                    counts.push(values.expect("an animation has values"));
                }
            }
            _ => {}
        }
    }
    counts
}

#[test]
fn the_offset_animation_is_drawn_where_the_plant_crushed_the_rails() {
    let fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let r = run::run(&RunSpec::new(
        &fmus,
        Job::new(Scenario::Offset, Case::FreeRolling, 40.0),
        &Settings::default(),
    ))
    .unwrap();
    let g = Geometry::of_run(&fmus, &r).unwrap();
    assert!(g.offset && g.side == 1.0);
    let poses = animation::poses(&r.history, &g).unwrap();
    // while the impacted (left) rails are being crushed their drawn fronts
    // lie on the barrier plane: the CG position, the angles and the
    // geometry reproduce the plant's crush kinematics
    let crushing: Vec<_> = r
        .history
        .column("rail_crush_uL_m")
        .unwrap()
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[1].1 > w[0].1 + 1e-6)
        .map(|(k, _)| k + 1)
        .collect();
    assert!(
        crushing.len() > 20,
        "{} points with the rail crushing",
        crushing.len()
    );
    for &k in &crushing {
        for i in [1, 3] {
            let x = animation::rail_front(&poses[k], &g, i);
            assert!(
                x.abs() < 2e-3,
                "t = {}: rail {i} front at {x} m",
                poses[k].t
            );
        }
    }
    let svg = animation::svg(&r, &g, r.case.label()).unwrap();
    let counts = parse(&svg);
    assert!(counts.len() > 20, "{} animations", counts.len());
    assert!(counts.iter().all(|&n| n == counts[0]), "{counts:?}");
    assert!(svg.contains("top view"));
    assert!(svg.contains("lf 1.185, lr 1.58,"));
}

#[test]
fn a_parameter_override_changes_the_drawing() {
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    fmus.set_overrides(vec![
        ("plant.lf".to_string(), 1.4),
        ("plant.la".to_string(), 1.0),
    ])
    .unwrap();
    let settings = Settings {
        end: vdcs_tools::study::End::At(1.6),
        ..Settings::default()
    };
    let r = run::run(&RunSpec::new(
        &fmus,
        Job::new(Scenario::Full, Case::FreeRolling, 25.0),
        &settings,
    ))
    .unwrap();
    let g = Geometry::of_run(&fmus, &r).unwrap();
    assert_eq!((g.lf, g.la, g.lr), (1.4, 1.0, 1.58));
    let svg = animation::svg(&r, &g, r.case.label()).unwrap();
    assert!(
        svg.contains("lf 1.4, lr 1.58, lb 0.85, la 1,"),
        "{}",
        &svg[svg.len() - 400..]
    );
    // the side outline starts at the bumper face, lf + lb = 2.25 m ahead of
    // the CG (100 px/m)
    assert!(
        svg.contains("<path d=\"M225,"),
        "the outline does not start at 2.25 m"
    );
    assert!(!svg.contains("top view"));
    parse(&svg);
}

#[test]
fn study_animate_writes_that_animation_alone() {
    let out = std::env::temp_dir().join(format!("vdcs_animate_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let study = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_study"))
            .arg("--fmus")
            .arg(common::project_fmus())
            .arg("--out")
            .arg(&out)
            .args(["--threads", "1"])
            .args(args)
            .output()
            .unwrap()
    };
    let o = study(&["--animate", "full,abs,25"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut written: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    written.sort();
    // the animation, and the manifest that lets a later study replace it
    assert_eq!(written, ["animations", "study-manifest.txt"]);
    let svg = std::fs::read_to_string(out.join("animations/full_abs_25kmh.svg")).unwrap();
    parse(&svg);
    let o = study(&["--animate", "full,abs"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("SCENARIO,CASE,SPEED"));
    let _ = std::fs::remove_dir_all(&out);
}
