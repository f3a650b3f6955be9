//! Not a check: the closed-loop pitch of the active suspension on a
//! pitch-plane body under braking, for a grid of the fuzzy universes' ranges
//! (pitch error x pitch rate), in anti-pitch and under-pitch mode; for
//! retuning the defaults (docs/controllers.md, section 5). Was the ignored
//! test `control::active_suspension::tests::scan_ranges`.
//!
//!   cargo run --release --example as_scan_ranges

use vdcs_crash::control::active_suspension::{AsInputs, AsParams, Mode, PitchController};

include!("../src/control/active_suspension_pitch_plane.rs");

fn main() {
    scan_ranges();
}

fn scan_ranges() {
    for er in [0.25, 0.5, 0.75, 1.0] {
        for rr in [5.0, 10.0, 15.0, 20.0, 30.0] {
            let base = AsParams {
                pitch_error_range: f64::to_radians(er),
                pitch_rate_range: f64::to_radians(rr),
                ..AsParams::default()
            };
            let (alo, ahi) = pitch_plane(base, 2.0);
            let up = AsParams {
                mode: Mode::UnderPitch,
                ..base
            };
            let (ulo, uhi) = pitch_plane(up, 2.0);
            eprintln!(
                "err {er} rate {rr}: AP {:.3} .. {:.3}  UP {:.3} .. {:.3} (target {:.3}) deg",
                alo.to_degrees(),
                ahi.to_degrees(),
                ulo.to_degrees(),
                uhi.to_degrees(),
                up.target().to_degrees()
            );
        }
    }
}
