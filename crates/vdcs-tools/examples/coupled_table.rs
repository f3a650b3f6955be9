//! The print-only exploration of the pure-Rust coupling (plant and
//! controllers without FMI, `vdcs_tools::coupled`): what used to be
//! two `#[ignore]` tests of tests/vdcs_coupled.rs.
//!
//!   cargo run --release -p vdcs-tools --example coupled_table            # the Table 2 rows reached
//!   cargo run --release -p vdcs-tools --example coupled_table -- AntiPitch:40   # one run, traced
//!
//! Table: VDCS_CASES picks cases (e.g. `Abs,UnderPitch`), VDCS_SPEEDS="60,62,..."
//! other impact speeds (printed without the paper's value). One run: the
//! case and speed as `Case:kmh`; VDCS_TRACE=1 prints its time history from
//! VDCS_TRACE_FROM (s). VDCS_OFFSET set: the offset impact. VDCS_AS,
//! VDCS_ABS, VDCS_AS_OFF_AFTER: the exploration overrides of the
//! controllers (src/coupled.rs).

use vdcs_tools::coupled::*;

fn main() {
    match std::env::args().nth(1) {
        Some(spec) => trace_one(&spec),
        None => table(),
    }
}

/// One case at one speed (`AntiPitch:40`): its row, and its time history
/// when VDCS_TRACE is set.
fn trace_one(spec: &str) {
    let (name, kmh) = spec
        .split_once(':')
        .unwrap_or_else(|| panic!("{spec}: expected Case:kmh, e.g. AntiPitch:40"));
    let case = *CASES
        .iter()
        .find(|c| format!("{c:?}") == name)
        .unwrap_or_else(|| panic!("{name}: one of {CASES:?}"));
    let r = crash(env_scenario(), case, kmh.parse().expect("a speed in km/h"));
    println!("{r:?}");
}

/// The Table 2 rows reached, against the paper.
fn table() {
    let only = std::env::var("VDCS_CASES").unwrap_or_default();
    for case in CASES {
        if !only.is_empty() && !only.split(',').any(|c| c == format!("{case:?}")) {
            continue;
        }
        let ref_rows = paper(case);
        println!("{case:?}");
        println!(
            "  km/h  v0      crush (paper, err)        decel g (paper, err)       pitch deg (paper, err)     pitch acc deg/s2 (paper, err)  at impact: pitch, rate, AS force"
        );
        let speeds: Vec<f64> = std::env::var("VDCS_SPEEDS").map_or(SPEEDS.to_vec(), |s| {
            s.split(',').map(|x| x.parse().unwrap()).collect()
        });
        for kmh in &speeds {
            let k = SPEEDS.iter().position(|v| v == kmh);
            let r = crash(env_scenario(), case, *kmh);
            let (c, d, p, a) = k.map_or((f64::NAN, f64::NAN, f64::NAN, f64::NAN), |k| ref_rows[k]);
            let e = |x: f64, y: f64| 100.0 * (x - y) / y;
            println!(
                "  {kmh:4}  {:6.1}  {:.4} ({c:.4}, {:+5.1}%)  {:6.2} ({d:6.2}, {:+5.1}%)  {:6.2} ({p:6.2}, {:+5.1}%)  {:7.0} ({a:7.0}, {:+5.1}%)  {:+.2} {:+6.2} {:5.0}  t {:4.0} {:4.0} ms",
                r.v0_kmh,
                r.crush,
                e(r.crush, c),
                r.decel_g,
                e(r.decel_g, d),
                r.pitch,
                e(r.pitch, p),
                r.pitch_acc,
                e(r.pitch_acc, a),
                r.pitch_at_impact,
                r.rate_at_impact,
                r.force_at_impact,
                r.t_pitch_ms,
                r.t_acc_ms
            );
        }
    }
}
