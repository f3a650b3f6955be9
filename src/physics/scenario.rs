//! Whole runs without any FMI machinery (tests, calibration, quick studies).

use super::params::{Scenario, VehicleParams};
use super::plant::{Maxima, Plant, StepError};
use super::vehicle::Inputs;
use crate::spec::ParamError;

/// Why a whole run failed: parameters the plant refuses before it starts,
/// or a step it could not complete (at the time it reached).
#[derive(Debug, Clone, PartialEq)]
pub enum RunError {
    Params(ParamError),
    Step(StepError),
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Params(e) => e.fmt(f),
            RunError::Step(e) => write!(f, "t = {}: {}", e.reached_time, e.reason),
        }
    }
}

impl std::error::Error for RunError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RunError::Params(e) => Some(e),
            RunError::Step(_) => None,
        }
    }
}

/// Time between the VDCS trigger (t = 0) and the impact in free rolling [s].
pub const PRE_IMPACT: f64 = 1.5;
/// Simulated time after the impact: the maximum pitch comes 0.2-0.3 s after
/// it, the offset yaw decays within about 1.5 s.
pub const POST_IMPACT: f64 = 2.0;

/// Run a plant with inputs from `control(t, outputs)` to `t_end` at the given
/// communication step. Returns the plant at the end.
pub fn run<F>(
    p: VehicleParams,
    comm_step: f64,
    t_end: f64,
    mut control: F,
) -> Result<Plant, RunError>
where
    F: FnMut(f64, &super::plant::Outputs) -> Inputs,
{
    let mut plant = Plant::new(p, 0.0).map_err(RunError::Params)?;
    let n = (t_end / comm_step).round() as usize;
    for i in 0..n {
        let t = i as f64 * comm_step;
        let u = control(t, &plant.outputs());
        plant.step(u, comm_step).map_err(RunError::Step)?;
    }
    Ok(plant)
}

/// Free rolling (no braking, no active suspension) at an impact speed in
/// km/h: no rolling resistance is modelled, so the speed is constant before
/// the impact and the run starts `PRE_IMPACT` s earlier at d0 = 1.5 v.
pub fn run_free_rolling(
    p: &VehicleParams,
    impact_speed_kmh: f64,
    comm_step: f64,
) -> Result<Maxima, RunError> {
    let v = impact_speed_kmh / 3.6;
    let p = VehicleParams {
        v0: v,
        d0: PRE_IMPACT * v,
        ..p.clone()
    };
    let plant = run(p, comm_step, PRE_IMPACT + POST_IMPACT, |_, _| {
        Inputs::default()
    })?;
    Ok(*plant.maxima())
}

/// Offset free-rolling run (side +1 left, -1 right).
pub fn run_offset_free_rolling(
    p: &VehicleParams,
    impact_speed_kmh: f64,
    side: i32,
    comm_step: f64,
) -> Result<Maxima, RunError> {
    let p = VehicleParams {
        scenario: Scenario::Offset,
        offset_side: side,
        ..p.clone()
    };
    run_free_rolling(&p, impact_speed_kmh, comm_step)
}

/// The paper's Table 2 free-rolling row: (speed km/h, crush m, decel g, pitch deg, pitch acc deg/s^2).
pub const TABLE2_FREE_ROLLING: [(f64, f64, f64, f64, f64); 5] = [
    (25.0, 0.2422, 16.5988, 3.562, 842.193),
    (40.0, 0.4388, 25.5868, 6.5493, 1645.342),
    (55.0, 0.6309, 31.8283, 9.6528, 1907.999),
    (70.0, 0.8491, 36.0064, 12.8438, 2166.181),
    (85.0, 1.0895, 39.7748, 16.3658, 2505.821),
];

/// The paper's Table 3 free-rolling offset row (left side impacted), as in
/// docs/paper-checks.md section 1: (speed km/h, impacted-side crush m, decel g,
/// pitch deg, pitch acc deg/s^2, yaw deg, yaw acc deg/s^2).
pub const TABLE3_OFFSET_FREE_ROLLING: [(f64, f64, f64, f64, f64, f64, f64); 5] = [
    (25.0, 0.2920, 14.0494, 3.4484, 639.98, 2.5547, 320.77),
    (40.0, 0.5264, 20.8693, 6.3885, 1156.75, 16.2817, 949.03),
    (55.0, 0.7780, 24.0283, 8.9448, 1293.90, 46.2297, 1590.85),
    (70.0, 1.0588, 25.9726, 12.2006, 1412.79, 106.3904, 2514.02),
    (85.0, 1.3846, 26.8992, 15.7990, 1403.89, 258.4531, 3909.89),
];
