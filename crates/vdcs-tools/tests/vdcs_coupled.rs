//! The crash plant coupled with the controllers in pure Rust (no FMI), the
//! way a co-simulation master couples the FMUs: Jacobi, 1 ms communication
//! step, the controllers' outputs held over each step.
//!
//! Checks the qualitative orderings of docs/paper-checks.md section 2 with the
//! controllers' default parameters. The print-only exploration (the Table 2
//! rows reached, against the paper; a time history of one run) is the
//! example `cargo run --release -p vdcs-tools --example coupled_table`.

use vdcs_crash::physics::Scenario;
use vdcs_tools::coupled::*;

/// docs/paper-checks.md section 2: max pitch ABS > free rolling > anti-pitch >
/// under-pitch at every speed and in both scenarios; max (nose-down) pitch
/// acceleration highest with ABS and lowest with under-pitch. Heavy:
/// release builds only.
#[test]
#[cfg_attr(debug_assertions, ignore)]
fn orderings_of_section_7() {
    for (scenario, kmh) in [Scenario::Full, Scenario::Offset]
        .into_iter()
        .flat_map(|s| SPEEDS.map(|v| (s, v)))
    {
        let r: Vec<Row> = CASES.iter().map(|&c| crash(scenario, c, kmh)).collect();
        let (fr, abs, ap, up) = (r[0], r[1], r[2], r[3]);
        assert!(
            abs.pitch > fr.pitch && fr.pitch > ap.pitch && ap.pitch > up.pitch,
            "{scenario:?} {kmh} km/h max pitch: ABS {} FR {} AP {} UP {}",
            abs.pitch,
            fr.pitch,
            ap.pitch,
            up.pitch
        );
        let accs = [fr.pitch_acc, abs.pitch_acc, ap.pitch_acc, up.pitch_acc];
        let hi = accs.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let lo = accs.iter().cloned().fold(f64::INFINITY, f64::min);
        assert!(
            abs.pitch_acc == hi && up.pitch_acc == lo,
            "{scenario:?} {kmh} km/h max pitch acc: FR {} ABS {} AP {} UP {}",
            fr.pitch_acc,
            abs.pitch_acc,
            ap.pitch_acc,
            up.pitch_acc
        );
        // The controlled cases crush less than free rolling up to 55 km/h
        // (section 7: braking adds about 1 g while the front wheels brake).
        if scenario == Scenario::Full && kmh <= 55.0 {
            assert!(
                abs.crush < fr.crush,
                "{kmh} km/h crush ABS {} FR {}",
                abs.crush,
                fr.crush
            );
        }
    }
}
