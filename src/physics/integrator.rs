//! Adaptive Dormand-Prince 5(4) integrator with event location.
//!
//! Why: the crash is stiff and switching (rail stages, rail release, wheel
//! lift-off ...), while the approach and the post-crash phase are smooth.
//! Adaptive steps follow the dynamics; inside a step the right-hand side is
//! kept smooth by freezing the discrete mode, and a sign change of any
//! switching function within an accepted step is located by bisection on
//! the step length (each trial is a fresh 5th-order step from the step's
//! start), so no switching is ever stepped over and the step ends just past
//! the switching instant. The system then changes its mode and the
//! integration restarts there.

/// A hybrid system: smooth dynamics in each mode plus switching functions.
pub trait Hybrid<const N: usize, const M: usize> {
    fn deriv(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]);
    /// Event when g[i] crosses from < 0 to >= 0.
    fn switching(&self, t: f64, y: &[f64; N], g: &mut [f64; M]);
    /// Change the mode for the functions that fired (may modify `y`).
    fn apply_events(&mut self, t: f64, y: &mut [f64; N], fired: &[bool; M]);
    /// Error weight of component i: atol_i (0 excludes it from the error norm).
    fn atol(&self, i: usize) -> f64;
    /// Called after every accepted step with both end points (y, f at each).
    fn observe_step(
        &mut self,
        t0: f64,
        y0: &[f64; N],
        f0: &[f64; N],
        t1: f64,
        y1: &[f64; N],
        f1: &[f64; N],
    );
    /// Called at a located event twice: with the derivative of the old mode
    /// and, after the switch, of the new one.
    fn observe_point(&mut self, t: f64, y: &[f64; N], f: &[f64; N]);
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    pub rtol: f64,
    pub h_min: f64,
    pub h_max: f64,
    /// Time resolution of event location [s].
    pub event_tol: f64,
    /// Safety limit on steps within one call.
    pub max_steps: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            rtol: 1e-6,
            h_min: 1e-12,
            h_max: 5e-3,
            event_tol: 1e-10,
            max_steps: 2_000_000,
        }
    }
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Stats {
    pub steps: usize,
    pub rejected: usize,
    pub events: usize,
    pub evals: usize,
}

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// One Dormand-Prince step; returns (y1, f1, error norm).
fn dp_step<S: Hybrid<N, M>, const N: usize, const M: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    h: f64,
    rtol: f64,
    stats: &mut Stats,
) -> ([f64; N], [f64; N], f64) {
    let mut k = [[0.0; N]; 7];
    k[0] = *f0;
    let mut yt = [0.0; N];
    for s in 1..7 {
        for i in 0..N {
            let mut acc = 0.0;
            for j in 0..s {
                acc += A[s][j] * k[j][i];
            }
            yt[i] = y[i] + h * acc;
        }
        let mut kt = [0.0; N];
        sys.deriv(t + C[s] * h, &yt, &mut kt);
        k[s] = kt;
    }
    stats.evals += 6;
    // yt is the 5th-order solution (stage 7 is evaluated at it: FSAL)
    let mut err = 0.0;
    let mut n = 0usize;
    for i in 0..N {
        let at = sys.atol(i);
        if at <= 0.0 {
            continue;
        }
        let mut e = 0.0;
        for s in 0..7 {
            e += E[s] * k[s][i];
        }
        let sc = at + rtol * y[i].abs().max(yt[i].abs());
        err += (h * e / sc).powi(2);
        n += 1;
    }
    let err = (err / n.max(1) as f64).sqrt();
    let finite = yt.iter().all(|v| v.is_finite()) && k[6].iter().all(|v| v.is_finite());
    (yt, k[6], if finite { err } else { f64::INFINITY })
}

fn crossed<const M: usize>(g0: &[f64; M], g1: &[f64; M]) -> [bool; M] {
    std::array::from_fn(|i| g0[i] < 0.0 && g1[i] >= 0.0)
}

/// Where `integrate` is: the time, and the derivative and switching
/// functions of the state there (the state itself is the caller's `y`).
struct Point<const N: usize, const M: usize> {
    t: f64,
    f: [f64; N],
    g: [f64; M],
}

/// A trial step's end: state, derivative and switching functions at
/// `t + dt`.
type StepEnd<const N: usize, const M: usize> = ([f64; N], [f64; N], [f64; M]);

/// Integrate from `t0` to `t1`. `h` is the step-size guess (updated).
/// On failure returns the time reached (state valid there) and a reason.
pub fn integrate<S: Hybrid<N, M>, const N: usize, const M: usize>(
    sys: &mut S,
    t0: f64,
    y: &mut [f64; N],
    t1: f64,
    h: &mut f64,
    opt: &Options,
    stats: &mut Stats,
) -> Result<(), (f64, String)> {
    let mut at = start_point(sys, t0, y, stats);
    let mut steps = 0usize;
    let t_eps = 1e-12 * t1.abs().max(1.0);
    while t1 - at.t > t_eps {
        let t = at.t;
        steps += 1;
        if steps > opt.max_steps {
            return Err((
                t,
                format!(
                    "more than {} internal steps in one communication step",
                    opt.max_steps
                ),
            ));
        }
        let mut hh = h.min(opt.h_max).max(opt.h_min);
        if t + hh >= t1 - t_eps || t1 - (t + hh) < 0.01 * hh {
            hh = t1 - t;
        }
        let (y1, f1, err) = dp_step(sys, t, y, &at.f, hh, opt.rtol, stats);
        if err > 1.0 || !err.is_finite() {
            rejected_step(t, hh, err, h, opt, stats)?;
            continue;
        }
        let mut g1 = [0.0; M];
        sys.switching(t + hh, &y1, &mut g1);
        if crossed(&at.g, &g1).iter().any(|&b| b) {
            let (hi, end) = locate_event(sys, &at, y, hh, (y1, f1, g1), opt, stats)?;
            at = cross_event(sys, &at, y, hi, end, stats);
            // restart with a modest step: the dynamics just changed
            *h = (*h).min(hh).max(opt.h_min * 10.0);
            continue;
        }
        sys.observe_step(t, y, &at.f, t + hh, &y1, &f1);
        at = Point {
            t: t + hh,
            f: f1,
            g: g1,
        };
        *y = y1;
        stats.steps += 1;
        let fac = if err > 0.0 {
            (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
        } else {
            5.0
        };
        // a last step shortened to land on t1 says nothing about the step
        // size the dynamics allow: keep the previous guess then
        let truncated = hh < *h * 0.999 && (t1 - at.t).abs() <= t_eps;
        if !truncated {
            *h = hh * fac;
        }
    }
    Ok(())
}

/// Derivative and switching functions at the start of a communication
/// step. An input that jumped at the communication point (e.g. an active
/// suspension force) can leave a switching function already > 0: the mode
/// no longer matches the state (a grounded wheel pulling on the ground, an
/// airborne one inside it) and no crossing would ever be seen. Those modes
/// are switched here.
fn start_point<S: Hybrid<N, M>, const N: usize, const M: usize>(
    sys: &mut S,
    t: f64,
    y: &mut [f64; N],
    stats: &mut Stats,
) -> Point<N, M> {
    let mut f0 = [0.0; N];
    sys.deriv(t, y, &mut f0);
    stats.evals += 1;
    let mut g0 = [0.0; M];
    sys.switching(t, y, &mut g0);
    let pending: [bool; M] = std::array::from_fn(|i| g0[i] > 0.0);
    if pending.iter().any(|&b| b) {
        sys.apply_events(t, y, &pending);
        stats.events += 1;
        sys.deriv(t, y, &mut f0);
        stats.evals += 1;
        sys.observe_point(t, y, &f0);
        sys.switching(t, y, &mut g0);
    }
    Point { t, f: f0, g: g0 }
}

/// After a step of `hh` from `t` failed the error test (error norm
/// `err`): the step size to retry with in `h`, or why integration cannot
/// go on.
fn rejected_step(
    t: f64,
    hh: f64,
    err: f64,
    h: &mut f64,
    opt: &Options,
    stats: &mut Stats,
) -> Result<(), (f64, String)> {
    stats.rejected += 1;
    let fac = if err.is_finite() {
        (0.9 * err.powf(-0.2)).max(0.1)
    } else {
        0.1
    };
    *h = hh * fac;
    if *h < opt.h_min {
        return Err((
            t,
            format!(
                "step size fell below {} s at t = {t} s (error norm {err})",
                opt.h_min
            ),
        ));
    }
    Ok(())
}

/// Bisection on the step length for the earliest crossing of a step of
/// `hh` from `at` whose end `end` has one: the step length just after the
/// crossing (to `event_tol`) and the step's end there.
fn locate_event<S: Hybrid<N, M>, const N: usize, const M: usize>(
    sys: &S,
    at: &Point<N, M>,
    y: &[f64; N],
    hh: f64,
    end: StepEnd<N, M>,
    opt: &Options,
    stats: &mut Stats,
) -> Result<(f64, StepEnd<N, M>), (f64, String)> {
    let t = at.t;
    let (mut lo, mut hi) = (0.0, hh);
    let (mut yhi, mut fhi, mut ghi) = end;
    while hi - lo > opt.event_tol {
        let mid = 0.5 * (lo + hi);
        let (ym, fm, em) = dp_step(sys, t, y, &at.f, mid, opt.rtol, stats);
        if !em.is_finite() {
            return Err((
                t,
                format!("non-finite state while locating an event at t = {t} s"),
            ));
        }
        let mut gm = [0.0; M];
        sys.switching(t + mid, &ym, &mut gm);
        if crossed(&at.g, &gm).iter().any(|&b| b) {
            hi = mid;
            yhi = ym;
            fhi = fm;
            ghi = gm;
        } else {
            lo = mid;
        }
    }
    Ok((hi, (yhi, fhi, ghi)))
}

/// Step to the located event at `at.t + hi`, switch the modes of the
/// functions that crossed there and start again from the new mode.
fn cross_event<S: Hybrid<N, M>, const N: usize, const M: usize>(
    sys: &mut S,
    at: &Point<N, M>,
    y: &mut [f64; N],
    hi: f64,
    (yhi, fhi, ghi): StepEnd<N, M>,
    stats: &mut Stats,
) -> Point<N, M> {
    let t = at.t;
    let fired = crossed(&at.g, &ghi);
    let te = t + hi;
    sys.observe_step(t, y, &at.f, te, &yhi, &fhi);
    *y = yhi;
    sys.observe_point(te, y, &fhi);
    sys.apply_events(te, y, &fired);
    stats.events += 1;
    let (mut f0, mut g0) = (at.f, at.g);
    sys.deriv(te, y, &mut f0);
    stats.evals += 1;
    sys.observe_point(te, y, &f0);
    sys.switching(te, y, &mut g0);
    stats.steps += 1;
    Point {
        t: te,
        f: f0,
        g: g0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bouncing ball with a restitution: checks event location accuracy.
    struct Ball {
        bounces: usize,
        max_h: f64,
    }
    impl Hybrid<2, 1> for Ball {
        fn deriv(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
            dy[0] = y[1];
            dy[1] = -9.81;
        }
        fn switching(&self, _t: f64, y: &[f64; 2], g: &mut [f64; 1]) {
            g[0] = -y[0];
        }
        fn apply_events(&mut self, _t: f64, y: &mut [f64; 2], _f: &[bool; 1]) {
            y[1] *= -0.5;
            self.bounces += 1;
        }
        fn atol(&self, _i: usize) -> f64 {
            1e-9
        }
        fn observe_step(
            &mut self,
            _: f64,
            _: &[f64; 2],
            _: &[f64; 2],
            _: f64,
            y1: &[f64; 2],
            _: &[f64; 2],
        ) {
            self.max_h = self.max_h.max(y1[0]);
        }
        fn observe_point(&mut self, _t: f64, _y: &[f64; 2], _f: &[f64; 2]) {}
    }

    #[test]
    fn locates_bounces() {
        let mut b = Ball {
            bounces: 0,
            max_h: 0.0,
        };
        let mut y = [1.0, 0.0];
        let mut h = 1e-3;
        let mut st = Stats::default();
        let t_fall = (2.0f64 / 9.81).sqrt();
        // first bounce at t_fall, second at t_fall + 2 * 0.5 v / g
        let v = 9.81 * t_fall;
        let t2 = t_fall + 2.0 * 0.5 * v / 9.81;
        integrate(
            &mut b,
            0.0,
            &mut y,
            t2 - 1e-3,
            &mut h,
            &Options::default(),
            &mut st,
        )
        .unwrap();
        assert_eq!(b.bounces, 1);
        // height just before the second bounce, analytic
        let tau = t2 - 1e-3 - t_fall;
        let expect = 0.5 * v * tau - 0.5 * 9.81 * tau * tau;
        assert!((y[0] - expect).abs() < 1e-7, "{} vs {}", y[0], expect);
        integrate(
            &mut b,
            t2 - 1e-3,
            &mut y,
            t2 + 1e-3,
            &mut h,
            &Options::default(),
            &mut st,
        )
        .unwrap();
        assert_eq!(b.bounces, 2);
    }
}
