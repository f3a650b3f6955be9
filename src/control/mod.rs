//! Pure-Rust vehicle dynamics control systems (VDCS): the ABS slip
//! controller, a Mamdani fuzzy engine, and the fuzzy active suspension that
//! uses it for anti-pitch and under-pitch control.
//!
//! Nothing here knows about FMI: `src/models/` maps these controllers to FMU
//! variables. All controllers are sampled systems with a clock of their own
//! (`sampling`): `step(time, h, inputs)` holds the inputs over `[time, time +
//! h)`, as a co-simulation master does, runs the samples that fall inside it
//! and the actuators between them.

pub mod abs;
pub mod active_suspension;
pub mod fuzzy;
pub mod sampling;

/// Advance a first-order lag `tau y' = target - y` over `h` with the target
/// held constant: the exact (exponential) solution, so the actuator response
/// does not depend on the communication step size. `tau <= 0` means an ideal
/// actuator.
pub fn lag_step(y: f64, target: f64, tau: f64, h: f64) -> f64 {
    if tau <= 0.0 {
        target
    } else {
        target + (y - target) * (-h / tau).exp()
    }
}

/// Corner names in the order used by every array in this module (the order
/// of docs/interfaces.md).
pub const CORNERS: [&str; 4] = ["fR", "fL", "rR", "rL"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lag_is_step_size_robust() {
        // One 10 ms step and ten 1 ms steps must land on the same value.
        let big = lag_step(0.0, 1.0, 0.01, 0.01);
        let mut small = 0.0;
        for _ in 0..10 {
            small = lag_step(small, 1.0, 0.01, 0.001);
        }
        assert!((big - small).abs() < 1e-12);
        assert!((big - (1.0 - (-1.0f64).exp())).abs() < 1e-12);
    }

    #[test]
    fn zero_time_constant_is_ideal() {
        assert_eq!(lag_step(3.0, -2.0, 0.0, 1e-3), -2.0);
    }
}
