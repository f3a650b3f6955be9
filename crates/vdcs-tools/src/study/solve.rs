//! Solving for the initial speed that gives the nominal impact speed.
//!
//! v(1.5 s; v0) comes from a co-simulation of the case's FMUs, so the
//! solver sees only a black box. It is nearly v0 minus the speed lost to
//! braking, i.e. slope about 1, so the first correction uses slope 1 and
//! later ones the secant; a slope far from 1 (the car stopped before
//! 1.5 s, or bang-bang ABS makes v jumpy) falls back to slope 1, and once
//! the root is bracketed a step leaving the bracket becomes a bisection.
//!
//! With the ABS the response is not smooth: the bang-bang controller
//! switches at communication points, so v(1.5 s) jitters by about 1e-3 m/s
//! around the linear trend and jumps between neighbouring v0. Bisection
//! then closes in on a jump instead of a root; when the bracket has shrunk
//! to nothing, the solver scans outward from there in steps of SCAN_STEP
//! for a v0 on a continuous piece within the tolerance. Worse, the ABS
//! regulates v(1.5 s) into a staircase: over a few mm/s of v0 it may stay
//! flat about 1e-3 m/s off the target and then jump by 3e-3 m/s. So the
//! solver aims at `tolerance` and, failing that, takes the best point of
//! the scan if it is within `acceptable` (the study's requirement). The
//! teeth of the sawtooth can be 1e-2 m/s high, hence a scan as wide as
//! +-1e-2 m/s; its step, 1e-4 m/s, is below the width of the pieces
//! between the sawtooth's micro-steps (a few 1e-4 m/s of v0).
//!
//! python/vdcs_crash/fmpy_master.py repeats this algorithm operation by operation so
//! both masters find the same v0 to the last bit.

/// Result of the pre-impact phase for one trial initial speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreImpact {
    /// Speed at the nominal impact time.
    pub speed: f64,
    /// Distance travelled until then.
    pub travelled: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution {
    pub v0: f64,
    /// Initial distance to the barrier = travelled distance.
    pub d0: f64,
    /// Speed reached at the nominal impact time (pre-impact run).
    pub speed: f64,
    /// Pre-impact simulations used.
    pub evaluations: usize,
}

/// Evaluations of the secant / bisection phase.
pub const MAX_EVALUATIONS: usize = 40;
/// Bracket width [m/s] below which the bisection has found a jump.
pub const BRACKET_COLLAPSED: f64 = 1e-9;
/// Step [m/s] and number of points each side of the scan.
pub const SCAN_STEP: f64 = 1e-4;
pub const SCAN_POINTS: usize = 100;

/// Find v0 with |v(1.5 s) - v_nominal| < `tolerance`; if even the scan finds
/// none, accept the best point seen when it is within `acceptable` (the
/// requirement), else fail.
pub fn solve_initial_speed<E>(
    v_nominal: f64,
    tolerance: f64,
    acceptable: f64,
    mut pre_impact: impl FnMut(f64) -> Result<PreImpact, E>,
) -> Result<Solution, SolveError<E>> {
    let mut x = v_nominal;
    let mut p = pre_impact(x).map_err(SolveError::Simulation)?;
    let mut r = p.speed - v_nominal;
    let mut evaluations = 1;
    // Bracket: (x, r) with r < 0 and with r > 0.
    let mut lo: Option<(f64, f64)> = None;
    let mut hi: Option<(f64, f64)> = None;
    let mut prev: Option<(f64, f64)> = None;
    loop {
        if r.abs() < tolerance {
            return Ok(Solution {
                v0: x,
                d0: p.travelled,
                speed: p.speed,
                evaluations,
            });
        }
        if r < 0.0 {
            lo = Some((x, r));
        } else {
            hi = Some((x, r));
        }
        let collapsed =
            matches!((lo, hi), (Some((a, _)), Some((b, _))) if (b - a).abs() < BRACKET_COLLAPSED);
        if collapsed || evaluations >= MAX_EVALUATIONS {
            let centre = Solution {
                v0: x,
                d0: p.travelled,
                speed: p.speed,
                evaluations,
            };
            return scan(v_nominal, tolerance, acceptable, centre, &mut pre_impact);
        }
        let mut slope = 1.0;
        if let Some((xp, rp)) = prev {
            let s = (r - rp) / (x - xp);
            if s.is_finite() && (0.2..=5.0).contains(&s) {
                slope = s;
            }
        }
        let mut next = x - r / slope;
        if let (Some((xl, _)), Some((xh, _))) = (lo, hi) {
            let (a, b) = if xl < xh { (xl, xh) } else { (xh, xl) };
            if !(next > a && next < b) {
                next = 0.5 * (xl + xh);
            }
        }
        prev = Some((x, r));
        x = next;
        p = pre_impact(x).map_err(SolveError::Simulation)?;
        r = p.speed - v_nominal;
        evaluations += 1;
    }
}

/// The last resort: v0 = centre +- k * SCAN_STEP, k = 1, 2, ...
fn scan<E>(
    v_nominal: f64,
    tolerance: f64,
    acceptable: f64,
    centre: Solution,
    pre_impact: &mut impl FnMut(f64) -> Result<PreImpact, E>,
) -> Result<Solution, SolveError<E>> {
    let mut best = centre;
    let mut evaluations = centre.evaluations;
    for k in 1..=SCAN_POINTS {
        for sign in [1.0, -1.0] {
            let x = centre.v0 + sign * (k as f64) * SCAN_STEP;
            let p = pre_impact(x).map_err(SolveError::Simulation)?;
            evaluations += 1;
            let r = p.speed - v_nominal;
            if r.abs() < (best.speed - v_nominal).abs() {
                best = Solution {
                    v0: x,
                    d0: p.travelled,
                    speed: p.speed,
                    evaluations,
                };
            }
            if r.abs() < tolerance {
                return Ok(best);
            }
        }
    }
    best.evaluations = evaluations;
    if (best.speed - v_nominal).abs() < acceptable {
        return Ok(best);
    }
    Err(SolveError::NoConvergence {
        v0: best.v0,
        residual: best.speed - v_nominal,
    })
}

/// Why no initial speed was found: a pre-impact co-simulation failed, or
/// none came within the acceptable error (the closest is reported).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError<E> {
    #[error("pre-impact simulation: {0}")]
    Simulation(E),
    #[error("initial speed not found (closest: v0 = {v0} m/s, speed error {residual} m/s)")]
    NoConvergence { v0: f64, residual: f64 },
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solve(v_nom: f64, f: impl Fn(f64) -> f64) -> Solution {
        solve_initial_speed::<()>(v_nom, 1e-4, 1e-4, |v0| {
            Ok(PreImpact {
                speed: f(v0),
                travelled: 2.0 * v0,
            })
        })
        .unwrap()
    }

    #[test]
    fn constant_speed_needs_one_evaluation() {
        let s = solve(19.4, |v0| v0);
        assert_eq!((s.v0, s.evaluations), (19.4, 1));
        assert_eq!(s.d0, 38.8);
    }

    #[test]
    fn uniform_braking_is_found_in_two_evaluations() {
        // 0.96 g for 1.5 s.
        let dv = 0.96 * 9.81 * 1.5;
        let s = solve(6.944, |v0| v0 - dv);
        assert!((s.speed - 6.944).abs() < 1e-4);
        assert!((s.v0 - (6.944 + dv)).abs() < 1e-4);
        assert_eq!(s.evaluations, 2);
    }

    #[test]
    fn a_car_that_stops_before_the_barrier_is_recovered() {
        // Residual flat (speed 0) for small v0: the secant slope is 0 there.
        let dv = 14.1;
        let s = solve(6.944, |v0| (v0 - dv).max(0.0));
        assert!((s.speed - 6.944).abs() < 1e-4, "{s:?}");
    }

    #[test]
    fn nonlinear_response_converges_to_the_tolerance() {
        let s = solve(23.6, |v0| {
            v0 - 3.0 - 0.002 * v0 * v0 + 0.3 * (v0 * 0.7).sin()
        });
        let f = |v0: f64| v0 - 3.0 - 0.002 * v0 * v0 + 0.3 * (v0 * 0.7).sin();
        assert!((f(s.v0) - 23.6).abs() < 1e-4, "{s:?}");
    }

    #[test]
    fn a_jittery_response_is_solved_by_the_scan() {
        // Trend slope 1 plus a sawtooth of 2e-3 m/s that jumps every
        // 1.3e-3 m/s of v0: the root of the trend sits on a jump.
        let f = |v0: f64| {
            let phase = ((v0 - 30.0) / 1.3e-3).rem_euclid(1.0);
            v0 - 10.0 + 2e-3 * (phase - 0.5)
        };
        let s = solve(20.0, f);
        assert!((f(s.v0) - 20.0).abs() < 1e-4, "{s:?}");
        assert!((s.speed - 20.0).abs() < 1e-4);
    }

    #[test]
    fn a_staircase_gives_the_best_point_within_the_acceptable_error() {
        // Flat 6e-4 below the target, then 2e-3 above: nothing within 1e-4,
        // the best point within 1e-3 is taken.
        let r = solve_initial_speed::<()>(10.0, 1e-4, 1e-3, |v0| {
            let speed = if v0 < 10.0 + 5e-3 {
                10.0 - 6e-4
            } else {
                10.0 + 2e-3
            };
            Ok(PreImpact {
                speed,
                travelled: v0,
            })
        })
        .unwrap();
        assert!((r.speed - (10.0 - 6e-4)).abs() < 1e-12, "{r:?}");
        assert!(
            r.evaluations > 2 * SCAN_POINTS,
            "the scan ran to its end: {r:?}"
        );
    }

    #[test]
    fn a_jump_across_the_target_is_reported_not_hidden() {
        // No v0 gives a speed within tolerance: the solver must say so.
        let r = solve_initial_speed::<()>(10.0, 1e-4, 1e-3, |v0| {
            Ok(PreImpact {
                speed: if v0 < 12.0 { 9.0 } else { 11.0 },
                travelled: 0.0,
            })
        });
        assert!(matches!(r, Err(SolveError::NoConvergence { .. })), "{r:?}");
    }

    #[test]
    fn simulation_errors_propagate() {
        let r = solve_initial_speed(10.0, 1e-4, 1e-3, |_| Err::<PreImpact, _>("boom"));
        assert_eq!(r, Err(SolveError::Simulation("boom")));
    }
}
