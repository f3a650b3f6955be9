// A pitch-plane test body for the active suspension, included (include!)
// by the unit tests of src/control/active_suspension.rs and by
// examples/as_scan_ranges.rs; the includer brings PitchController,
// AsInputs and AsParams into scope. Not a module of the library.

/// m a h of 0.96 g ABS braking of the 1200 kg car, N m.
const DIVE: f64 = 1200.0 * 0.96 * 9.81 * 0.452;

/// A pitch-plane body on the passive suspension (Table 1 stiffness and
/// damping, two corners per axle) under a constant braking dive moment
/// from t = 0. Returns the (min, max) pitch over the last 0.5 s of
/// `seconds`, rad.
fn pitch_plane(params: AsParams, seconds: f64) -> (f64, f64) {
    let (lf, lr, iyy) = (1.185, 1.58, 1490.0);
    let (kf, kr, cf, cr) = (18250.0, 13750.0, 500.0, 425.0);
    let mut c = PitchController::new(params).unwrap();
    let (mut th, mut om) = (0.0, 0.0);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let h = 1e-3;
    let steps = (seconds / h) as usize;
    for i in 0..steps {
        let (df, dr) = (lf * th, -lr * th);
        let inputs = AsInputs {
            pitch: th,
            pitch_rate: om,
            susp_defl: [df, df, dr, dr],
            enable: true,
        };
        c.step(i as f64 * h, h, &inputs);
        let f = c.forces();
        let n = 100;
        for _ in 0..n {
            let susp = -2.0 * (kf * lf * th + cf * lf * lf * om)
                - 2.0 * (kr * lr * th + cr * lr * lr * om);
            let act = -(f[0] + f[1]) * lf + (f[2] + f[3]) * lr;
            om += h / n as f64 * (DIVE + susp + act) / iyy;
            th += h / n as f64 * om;
        }
        if i as f64 * h >= seconds - 0.5 {
            lo = lo.min(th);
            hi = hi.max(th);
        }
    }
    (lo, hi)
}
