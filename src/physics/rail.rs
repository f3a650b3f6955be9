//! Front-end rail: a multi-stage piecewise-linear force-deformation curve
//! with compression only and rigid (no-recoil) unloading.
//!
//! Why rigid unloading: the paper deactivates the springs once the body stops
//! moving forward ("no recoil of the springs"). Modelling the unloading branch
//! as infinitely stiff means no elastic energy is stored in the rail, so none
//! can be returned to the body; every joule of rail work is crush energy.
//! A rail that was unloaded picks up load again only after it is pushed past
//! its previous maximum deformation plus a small re-contact gap (see
//! `VehicleParams::rail_reload_gap`); it then re-loads elastically with its
//! first-stage stiffness until it meets the plastic curve again (a crushed
//! structure pushed back against the wall does not jump to its crush force),
//! and continues on the plastic curve. Unloading from the elastic line is
//! rigid too, so the elastic energy is never returned either.

use crate::spec::ParamError;
use serde::{Deserialize, Serialize};

/// Piecewise-linear loading curve: stage `j` has stiffness `k[j]` and runs up
/// to breakpoint `d[j]`; the last stage has no end. `k.len() == d.len() + 1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RailCurve {
    /// Stiffness of each stage [N/m].
    pub k: Vec<f64>,
    /// Deformation at the end of each stage but the last [m], strictly increasing.
    pub d: Vec<f64>,
}

impl RailCurve {
    pub fn new(k: Vec<f64>, d: Vec<f64>) -> Self {
        RailCurve { k, d }
    }

    /// Multiply every stiffness by `f` (used to split a pair curve in two).
    pub fn scaled(&self, f: f64) -> Self {
        RailCurve {
            k: self.k.iter().map(|k| k * f).collect(),
            d: self.d.clone(),
        }
    }

    pub fn validate(&self, name: &str) -> Result<(), ParamError> {
        if self.k.is_empty() {
            return Err(ParamError::Rule(format!(
                "{name}: at least one stage is needed"
            )));
        }
        if self.k.len() != self.d.len() + 1 {
            return Err(ParamError::Rule(format!(
                "{name}: {} stiffnesses need {} breakpoints, got {}",
                self.k.len(),
                self.k.len() - 1,
                self.d.len()
            )));
        }
        for (j, k) in self.k.iter().enumerate() {
            if !(k.is_finite() && *k >= 0.0) {
                return Err(ParamError::Rule(format!(
                    "{name}: stage {} stiffness {k} must be finite and >= 0",
                    j + 1
                )));
            }
        }
        let mut prev = 0.0;
        for (j, d) in self.d.iter().enumerate() {
            if !(d.is_finite() && *d > prev) {
                return Err(ParamError::Rule(format!(
                    "{name}: breakpoint {} ({d} m) must be finite and greater than the previous one ({prev} m)",
                    j + 1
                )));
            }
            prev = *d;
        }
        Ok(())
    }

    /// Stage index that contains deformation `x` (x in stage j if d[j-1] <= x < d[j]).
    pub fn stage_of(&self, x: f64) -> usize {
        self.d.iter().position(|&b| x < b).unwrap_or(self.d.len())
    }

    /// Force at deformation `x` evaluated on stage `stage` (the integrator
    /// keeps the stage fixed between located breakpoint events so that the
    /// right-hand side is smooth inside a step). Continuous across stages.
    pub fn force_on_stage(&self, x: f64, stage: usize) -> f64 {
        if x <= 0.0 && stage == 0 {
            return 0.0;
        }
        let mut f = 0.0;
        let mut start = 0.0;
        for j in 0..stage {
            f += self.k[j] * (self.d[j] - start);
            start = self.d[j];
        }
        f + self.k[stage] * (x - start)
    }

    /// Force at deformation `x` (compression only: 0 for x <= 0).
    pub fn force(&self, x: f64) -> f64 {
        if x <= 0.0 {
            0.0
        } else {
            self.force_on_stage(x, self.stage_of(x))
        }
    }

    /// Energy absorbed from 0 to `x` (area under the curve).
    pub fn energy(&self, x: f64) -> f64 {
        if x <= 0.0 {
            return 0.0;
        }
        let mut e = 0.0;
        let mut start = 0.0;
        let mut f0 = 0.0;
        for j in 0..self.k.len() {
            let end = if j < self.d.len() {
                self.d[j].min(x)
            } else {
                x
            };
            if end > start {
                let f1 = f0 + self.k[j] * (end - start);
                e += 0.5 * (f0 + f1) * (end - start);
                f0 = f1;
                start = end;
            }
            if end >= x {
                break;
            }
        }
        e
    }
}

/// Loading state of one rail (the discrete part of its history).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RailState {
    /// On the loading (plastic) curve.
    pub loading: bool,
    /// Stage of the curve while loading.
    pub stage: usize,
    /// Largest deformation reached so far (permanent set) [m].
    pub dmax: f64,
    /// On the elastic re-loading line that starts at `reload_from`.
    pub elastic: bool,
    pub reload_from: f64,
}

impl Default for RailState {
    fn default() -> Self {
        RailState {
            loading: false,
            stage: 0,
            dmax: 0.0,
            elastic: false,
            reload_from: 0.0,
        }
    }
}

impl RailState {
    /// Force of the rail at deformation `x`: the curve while loading, zero
    /// while unloaded (rigid unloading: no recoil).
    pub fn force(&self, curve: &RailCurve, x: f64) -> f64 {
        if !self.loading {
            0.0
        } else if self.elastic {
            (curve.k[0] * (x - self.reload_from)).max(0.0)
        } else {
            curve.force_on_stage(x, self.stage).max(0.0)
        }
    }

    /// Deformation at which an unloaded rail takes load again.
    pub fn reload_threshold(&self, gap: f64) -> f64 {
        if self.dmax > 0.0 {
            self.dmax + gap
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve() -> RailCurve {
        RailCurve::new(vec![1000.0, 500.0, 200.0], vec![0.1, 0.3])
    }

    #[test]
    fn force_is_continuous_and_compression_only() {
        let c = curve();
        assert_eq!(c.force(-0.1), 0.0);
        assert!((c.force(0.05) - 50.0).abs() < 1e-12);
        assert!((c.force(0.1) - 100.0).abs() < 1e-12);
        // continuity across breakpoints, evaluated on either stage
        for (j, &b) in c.d.iter().enumerate() {
            let a = c.force_on_stage(b, j);
            let n = c.force_on_stage(b, j + 1);
            assert!((a - n).abs() < 1e-9, "jump at breakpoint {j}: {a} vs {n}");
        }
        assert!((c.force(0.5) - (100.0 + 100.0 + 40.0)).abs() < 1e-9);
    }

    #[test]
    fn any_number_of_stages() {
        let k: Vec<f64> = (1..=9).map(|i| 100.0 * i as f64).collect();
        let d: Vec<f64> = (1..=8).map(|i| 0.01 * i as f64).collect();
        let c = RailCurve::new(k, d);
        c.validate("nine").unwrap();
        assert_eq!(c.stage_of(0.085), 8);
        let expect: f64 = (1..=8).map(|i| 100.0 * i as f64 * 0.01).sum::<f64>() + 900.0 * 0.005;
        assert!((c.force(0.085) - expect).abs() < 1e-9);
    }

    #[test]
    fn energy_is_area_under_curve() {
        let c = curve();
        let n = 100_000;
        let x = 0.42;
        let num: f64 = (0..n)
            .map(|i| c.force((i as f64 + 0.5) * x / n as f64) * x / n as f64)
            .sum();
        assert!((c.energy(x) - num).abs() < 1e-6 * num);
    }

    #[test]
    fn validation_rejects_bad_curves() {
        assert!(RailCurve::new(vec![1.0, 2.0], vec![0.2, 0.1])
            .validate("x")
            .is_err());
        assert!(RailCurve::new(vec![1.0, 2.0, 3.0], vec![0.2, 0.2])
            .validate("x")
            .is_err());
        assert!(RailCurve::new(vec![1.0, 2.0], vec![])
            .validate("x")
            .is_err());
        assert!(RailCurve::new(vec![-1.0], vec![]).validate("x").is_err());
        assert!(RailCurve::new(vec![], vec![]).validate("x").is_err());
        assert!(curve().validate("x").is_ok());
    }

    #[test]
    fn unloaded_rail_carries_nothing() {
        let c = curve();
        let s = RailState {
            loading: false,
            stage: 1,
            dmax: 0.2,
            ..Default::default()
        };
        assert_eq!(s.force(&c, 0.2), 0.0);
        assert!((s.reload_threshold(0.001) - 0.201).abs() < 1e-15);
        assert_eq!(RailState::default().reload_threshold(0.001), 0.0);
    }
}
