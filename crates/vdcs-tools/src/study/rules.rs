//! The study's fixed rules: when the impact happens and how closely the
//! solve must meet the impact speed and the contact time. Constants only,
//! so that the runs (run.rs), the solve and the errors that quote them
//! depend on this module and not on one another.

/// Nominal impact time after the VDCS trigger (t = 0).
pub const T_IMPACT: f64 = 1.5;
/// Tolerance of the initial-speed solve on the speed at T_IMPACT; the
/// requirement is 1e-3 m/s. Not tighter: with the ABS, v(T_IMPACT) jitters
/// by about 1e-3 m/s between neighbouring initial speeds (see solve.rs).
pub const SPEED_TOLERANCE: f64 = 5e-4;
/// The requirement on the impact speed [m/s]: accepted when the ABS
/// staircase allows nothing closer to the target than this.
pub const SPEED_REQUIRED: f64 = 1e-3;
/// Last resort: a run whose staircase has no initial speed within
/// SPEED_REQUIRED (seen in speed sweeps with the suspension: the teeth of
/// v(1.5 s; v0) reach 3e-2 m/s there) is kept if its impact speed is within
/// this [m/s] (0.18 km/h, 0.2-0.7 % of the study's impact speeds), and the
/// report lists it with its error instead of dropping the run.
pub const SPEED_USABLE: f64 = 0.05;
/// Tolerance on the time of first contact [s] when placing the barrier.
pub const CONTACT_TIME_TOLERANCE: f64 = 1e-7;
/// Iterations allowed for placing the barrier.
pub const CONTACT_ITERATIONS: usize = 10;
/// Barrier distance of the pre-impact runs: far enough never to be reached.
pub const FAR_AWAY: f64 = 1000.0;
