//! A small Mamdani fuzzy inference engine with two inputs and one output.
//!
//! Written once and shared by every fuzzy controller of the crate (the active
//! suspension's anti-pitch and under-pitch modes): triangular or trapezoidal
//! membership functions, a complete rule table (one output set for every pair
//! of input sets), AND = min, implication = min (clipping), aggregation = max,
//! and centroid defuzzification.
//!
//! The centroid is integrated numerically (trapezoidal rule on a uniform grid
//! over the union of the output sets' supports); the aggregated membership is
//! piecewise linear, so the error falls with the square of the grid spacing
//! and is below 1e-4 of the output range at the default resolution.

use serde::{Deserialize, Serialize};

/// A membership function on one universe.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Membership {
    /// Zero outside `[a, c]`, one at `b`, linear in between. `a == b` or
    /// `b == c` gives a vertical edge.
    Triangle { a: f64, b: f64, c: f64 },
    /// Zero outside `[a, d]`, one on `[b, c]`, linear in between.
    Trapezoid { a: f64, b: f64, c: f64, d: f64 },
}

impl Membership {
    /// Degree of membership of `x`, in [0, 1].
    pub fn grade(&self, x: f64) -> f64 {
        match *self {
            Membership::Triangle { a, b, c } => trapezoid(x, a, b, b, c),
            Membership::Trapezoid { a, b, c, d } => trapezoid(x, a, b, c, d),
        }
    }

    /// The interval outside which the grade is zero.
    pub fn support(&self) -> (f64, f64) {
        match *self {
            Membership::Triangle { a, c, .. } => (a, c),
            Membership::Trapezoid { a, d, .. } => (a, d),
        }
    }

    fn is_ordered(&self) -> bool {
        let ok = |v: &[f64]| v.iter().all(|x| x.is_finite()) && v.windows(2).all(|w| w[0] <= w[1]);
        match *self {
            Membership::Triangle { a, b, c } => ok(&[a, b, c]) && a < c,
            Membership::Trapezoid { a, b, c, d } => ok(&[a, b, c, d]) && a < d,
        }
    }
}

fn trapezoid(x: f64, a: f64, b: f64, c: f64, d: f64) -> f64 {
    if x < a || x > d {
        0.0
    } else if x < b {
        (x - a) / (b - a)
    } else if x <= c {
        1.0
    } else {
        (d - x) / (d - c)
    }
}

/// `n` triangles with peaks evenly spaced from `min` to `max`, each reaching
/// zero at its neighbours' peaks (a Ruspini partition: grades sum to one
/// inside the range). The outer triangles extend one spacing beyond the
/// range, so an output set's centroid is its peak and an input clamped to the
/// range fully belongs to the outer set at the edge.
pub fn uniform_partition(min: f64, max: f64, n: usize) -> Vec<Membership> {
    let step = (max - min) / (n.max(2) - 1) as f64;
    (0..n)
        .map(|i| {
            let b = min + step * i as f64;
            Membership::Triangle {
                a: b - step,
                b,
                c: b + step,
            }
        })
        .collect()
}

/// An input or output universe: a range and its fuzzy sets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Universe {
    /// Inputs are clamped to `[min, max]` before fuzzification.
    pub min: f64,
    pub max: f64,
    pub sets: Vec<Membership>,
}

impl Universe {
    pub fn new(min: f64, max: f64, sets: Vec<Membership>) -> Self {
        Universe { min, max, sets }
    }

    /// The standard `n`-set partition of `[min, max]`.
    pub fn uniform(min: f64, max: f64, n: usize) -> Self {
        Universe {
            min,
            max,
            sets: uniform_partition(min, max, n),
        }
    }

    fn validate(&self, what: &str) -> Result<(), String> {
        if !(self.min.is_finite() && self.max.is_finite() && self.min < self.max) {
            return Err(format!(
                "{what}: range must be finite with min < max (got {} .. {})",
                self.min, self.max
            ));
        }
        if self.sets.is_empty() {
            return Err(format!("{what}: no fuzzy sets"));
        }
        if let Some(i) = self.sets.iter().position(|s| !s.is_ordered()) {
            return Err(format!(
                "{what}: set {i} has unordered or non-finite corners"
            ));
        }
        Ok(())
    }

    /// Membership grades of `x` (clamped to the range) in every set.
    pub fn fuzzify(&self, x: f64) -> Vec<f64> {
        let x = if x.is_nan() {
            0.5 * (self.min + self.max)
        } else {
            x.clamp(self.min, self.max)
        };
        self.sets.iter().map(|s| s.grade(x)).collect()
    }
}

/// A two-input, one-output Mamdani controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mamdani {
    pub input1: Universe,
    pub input2: Universe,
    pub output: Universe,
    /// `rules[i][j]` is the output set fired by input-1 set `i` AND input-2
    /// set `j`.
    pub rules: Vec<Vec<usize>>,
    /// Number of grid points of the centroid integration.
    pub resolution: usize,
}

/// Default number of centroid grid points.
pub const DEFAULT_RESOLUTION: usize = 801;

impl Mamdani {
    pub fn new(
        input1: Universe,
        input2: Universe,
        output: Universe,
        rules: Vec<Vec<usize>>,
    ) -> Result<Self, String> {
        let m = Mamdani {
            input1,
            input2,
            output,
            rules,
            resolution: DEFAULT_RESOLUTION,
        };
        m.validate()?;
        Ok(m)
    }

    pub fn with_resolution(mut self, resolution: usize) -> Self {
        self.resolution = resolution.max(3);
        self
    }

    fn validate(&self) -> Result<(), String> {
        self.input1.validate("input 1")?;
        self.input2.validate("input 2")?;
        self.output.validate("output")?;
        if self.rules.len() != self.input1.sets.len()
            || self.rules.iter().any(|r| r.len() != self.input2.sets.len())
        {
            return Err(format!(
                "rule table must be {} x {}",
                self.input1.sets.len(),
                self.input2.sets.len()
            ));
        }
        let n_out = self.output.sets.len();
        if self.rules.iter().flatten().any(|&o| o >= n_out) {
            return Err(format!("rule table names an output set >= {n_out}"));
        }
        Ok(())
    }

    /// Firing strength of every output set: the max over the rules that
    /// conclude it of min(grade 1, grade 2).
    pub fn output_strengths(&self, x1: f64, x2: f64) -> Vec<f64> {
        let g1 = self.input1.fuzzify(x1);
        let g2 = self.input2.fuzzify(x2);
        let mut s = vec![0.0; self.output.sets.len()];
        for (i, row) in self.rules.iter().enumerate() {
            for (j, &o) in row.iter().enumerate() {
                let w = g1[i].min(g2[j]);
                if w > s[o] {
                    s[o] = w;
                }
            }
        }
        s
    }

    /// Aggregated output membership at `y` for given set strengths.
    pub fn aggregate(&self, strengths: &[f64], y: f64) -> f64 {
        self.output
            .sets
            .iter()
            .zip(strengths)
            .map(|(set, &w)| set.grade(y).min(w))
            .fold(0.0, f64::max)
    }

    /// Crisp output: the centroid of the aggregated output membership. If no
    /// rule fires (impossible with a covering partition) the output is the
    /// middle of the output range.
    pub fn evaluate(&self, x1: f64, x2: f64) -> f64 {
        let strengths = self.output_strengths(x1, x2);
        let (lo, hi) = self
            .output
            .sets
            .iter()
            .zip(&strengths)
            .filter(|(_, &w)| w > 0.0)
            .map(|(s, _)| s.support())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (c, d)| {
                (a.min(c), b.max(d))
            });
        if lo >= hi {
            return 0.5 * (self.output.min + self.output.max);
        }
        let n = self.resolution.max(3);
        let dy = (hi - lo) / (n - 1) as f64;
        // Aggregated membership on the grid. Only the sets that fire take
        // part, each only over the grid points of its support (a set adds
        // min(grade, w) = 0 to the max elsewhere), so every point gets the
        // same value as the max over all sets, and the sums below are the
        // same to the last bit, at a fraction of the cost (this runs at
        // every communication step).
        let mut mu = vec![0.0; n];
        for (set, &w) in self.output.sets.iter().zip(&strengths) {
            if w <= 0.0 {
                continue;
            }
            let (a, b) = set.support();
            // one point of margin on each side: the grade is 0 there anyway
            let k0 = (((a - lo) / dy).floor() - 1.0).max(0.0) as usize;
            let k1 = ((((b - lo) / dy).ceil() + 1.0).max(0.0) as usize).min(n - 1);
            for (k, m) in mu.iter_mut().enumerate().take(k1 + 1).skip(k0) {
                let g = set.grade(lo + dy * k as f64).min(w);
                if g > *m {
                    *m = g;
                }
            }
        }
        let (mut area, mut moment) = (0.0, 0.0);
        for (k, &m) in mu.iter().enumerate() {
            let y = lo + dy * k as f64;
            let w = if k == 0 || k == n - 1 { 0.5 } else { 1.0 };
            area += w * m;
            moment += w * m * y;
        }
        if area <= 0.0 {
            0.5 * (self.output.min + self.output.max)
        } else {
            moment / area
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The classic 5 x 5 PD-like table on NB NS ZE PS PB (indices 0..4):
    /// output index = clamp(i + j - 2).
    fn pd_table() -> Vec<Vec<usize>> {
        (0..5usize)
            .map(|i| {
                (0..5usize)
                    .map(|j| (i + j).saturating_sub(2).min(4))
                    .collect()
            })
            .collect()
    }

    fn engine() -> Mamdani {
        Mamdani::new(
            Universe::uniform(-1.0, 1.0, 5),
            Universe::uniform(-1.0, 1.0, 5),
            Universe::uniform(-1.0, 1.0, 5),
            pd_table(),
        )
        .unwrap()
        .with_resolution(4001)
    }

    #[test]
    fn membership_shapes() {
        let t = Membership::Triangle {
            a: 0.0,
            b: 1.0,
            c: 3.0,
        };
        assert_eq!(t.grade(-0.1), 0.0);
        assert_eq!(t.grade(0.5), 0.5);
        assert_eq!(t.grade(1.0), 1.0);
        assert_eq!(t.grade(2.5), 0.25);
        assert_eq!(t.grade(3.1), 0.0);
        let z = Membership::Trapezoid {
            a: 0.0,
            b: 1.0,
            c: 2.0,
            d: 4.0,
        };
        assert_eq!(z.grade(1.5), 1.0);
        assert_eq!(z.grade(3.0), 0.5);
        // Vertical edge (shoulder).
        let s = Membership::Triangle {
            a: 0.0,
            b: 0.0,
            c: 1.0,
        };
        assert_eq!(s.grade(0.0), 1.0);
        assert_eq!(s.grade(0.25), 0.75);
    }

    #[test]
    fn rule_firing_by_hand() {
        let m = engine();
        // x1 = 0: fully ZE. x2 = 0.125: ZE 0.75, PS 0.25 (peaks 0 and 0.5).
        // Rules (ZE,ZE) -> ZE at min(1, 0.75), (ZE,PS) -> PS at 0.25.
        let s = m.output_strengths(0.0, 0.125);
        assert_eq!(s, vec![0.0, 0.0, 0.75, 0.25, 0.0]);
        // x1 = 0.75 (PS 0.5, PB 0.5), x2 = -0.25 (NS 0.5, ZE 0.5):
        // (PS,NS)->ZE 0.5, (PS,ZE)->PS 0.5, (PB,NS)->PS 0.5, (PB,ZE)->PB 0.5.
        let s = m.output_strengths(0.75, -0.25);
        assert_eq!(s, vec![0.0, 0.0, 0.5, 0.5, 0.5]);
    }

    #[test]
    fn centroid_by_hand_symmetric() {
        // ZE and PS both clipped at 0.5 form a trapezoid symmetric about
        // 0.25: rising -0.5 .. -0.25, flat to 0.75, falling to 1.0.
        let m = engine();
        let y = m.evaluate(0.0, 0.25);
        assert!((y - 0.25).abs() < 1e-6, "{y}");
    }

    #[test]
    fn centroid_by_hand_asymmetric() {
        // ZE clipped at 0.75 and PS at 0.25 (the first case of
        // rule_firing_by_hand). Pieces of the union (area, centroid):
        //   -0.5 .. -0.125 rising 0 -> 0.75:   0.140625 at -0.25
        //   -0.125 .. 0.125 flat 0.75:         0.1875   at  0
        //   0.125 .. 0.375 ZE falling 0.75 -> 0.25: 0.0625 at 0.25 (rectangle)
        //                                 + 0.0625 at 0.125 + 0.25/3 (triangle)
        //   0.375 .. 0.875 flat 0.25:          0.125    at 0.625
        //   0.875 .. 1.0 falling 0.25 -> 0:    0.015625 at 0.875 + 0.125/3
        // area 19/32, moment 11/128, centroid 11/76.
        let m = engine();
        let y = m.evaluate(0.0, 0.125);
        assert!((y - 11.0 / 76.0).abs() < 1e-5, "{y} vs {}", 11.0 / 76.0);
    }

    #[test]
    fn extremes_reach_the_output_peaks_and_table_is_odd() {
        let m = engine();
        assert!((m.evaluate(1.0, 1.0) - 1.0).abs() < 1e-9);
        assert!(
            (m.evaluate(-5.0, -5.0) + 1.0).abs() < 1e-9,
            "inputs are clamped"
        );
        assert!(m.evaluate(0.0, 0.0).abs() < 1e-9);
        for &(a, b) in &[(0.3, 0.1), (0.8, -0.2), (-0.45, 0.7)] {
            assert!((m.evaluate(a, b) + m.evaluate(-a, -b)).abs() < 1e-6);
        }
        // Monotone along the diagonal.
        let mut last = -2.0;
        for k in 0..=40 {
            let x = -1.0 + 0.05 * k as f64;
            let y = m.evaluate(x, x);
            assert!(y >= last - 1e-9);
            last = y;
        }
    }

    #[test]
    fn rejects_bad_tables() {
        let u = || Universe::uniform(-1.0, 1.0, 5);
        assert!(Mamdani::new(u(), u(), u(), vec![vec![0; 5]; 4]).is_err());
        assert!(Mamdani::new(u(), u(), u(), vec![vec![5; 5]; 5]).is_err());
        assert!(Mamdani::new(Universe::uniform(1.0, -1.0, 5), u(), u(), pd_table()).is_err());
        let bad = Universe::new(
            -1.0,
            1.0,
            vec![Membership::Triangle {
                a: 0.5,
                b: 0.0,
                c: 1.0,
            }],
        );
        assert!(Mamdani::new(bad, u(), u(), vec![vec![0; 5]]).is_err());
    }
}
