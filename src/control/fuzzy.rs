//! A small Mamdani fuzzy inference engine with two inputs and one output.
//!
//! Written once and shared by every fuzzy controller of the crate (the active
//! suspension's anti-pitch and under-pitch modes): triangular or trapezoidal
//! membership functions, a complete rule table (one output set for every pair
//! of input sets), AND = min, implication = min (clipping), aggregation = max,
//! and centroid defuzzification.
//!
//! The centroid is exact: the aggregated membership is piecewise linear, with
//! kinks only at the corners of the clipped output sets and where two of
//! their edges cross, so it is integrated piece by piece in closed form (an
//! earlier version summed it on an 801-point grid: 10 times the cost, and
//! off by up to 1e-4 of the output range).

use crate::spec::ParamError;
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
}

impl Mamdani {
    pub fn new(
        input1: Universe,
        input2: Universe,
        output: Universe,
        rules: Vec<Vec<usize>>,
    ) -> Result<Self, ParamError> {
        let m = Mamdani {
            input1,
            input2,
            output,
            rules,
        };
        m.validate().map_err(ParamError::Rule)?;
        Ok(m)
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
        // Exact centroid of the aggregate (module doc): the corners of the
        // clipped sets and the crossings of their edges cut it into straight
        // pieces, each integrated in closed form.
        let mut segs: Vec<(f64, f64, f64, f64)> = Vec::with_capacity(15);
        let mut xs: Vec<f64> = Vec::with_capacity(64);
        for (set, &w) in self.output.sets.iter().zip(&strengths) {
            if w <= 0.0 {
                continue;
            }
            let (a, b, c, d) = match *set {
                Membership::Triangle { a, b, c } => (a, b, b, c),
                Membership::Trapezoid { a, b, c, d } => (a, b, c, d),
            };
            let w = w.min(1.0);
            let b1 = a + w * (b - a);
            let c1 = d - w * (d - c);
            xs.extend([a, b1, c1, d]);
            segs.push((a, 0.0, b1, w));
            segs.push((b1, w, c1, w));
            segs.push((c1, w, d, 0.0));
        }
        for i in 0..segs.len() {
            for j in i + 1..segs.len() {
                let (x1, y1, x2, y2) = segs[i];
                let (x3, y3, x4, y4) = segs[j];
                let (l, r) = (x1.max(x3), x2.min(x4));
                if r <= l || x2 <= x1 || x4 <= x3 {
                    continue;
                }
                let s1 = (y2 - y1) / (x2 - x1);
                let s2 = (y4 - y3) / (x4 - x3);
                if (s1 - s2).abs() < 1e-15 {
                    continue;
                }
                let x = (y3 - y1 + s1 * x1 - s2 * x3) / (s1 - s2);
                if x > l && x < r {
                    xs.push(x);
                }
            }
        }
        // every corner and crossing lies within the fired sets' supports
        xs.sort_by(f64::total_cmp);
        xs.dedup();
        let (mut area, mut moment) = (0.0, 0.0);
        let mut prev: Option<(f64, f64)> = None;
        for &x in &xs {
            let m = self.aggregate(&strengths, x);
            if let Some((xa, ma)) = prev {
                let dx = x - xa;
                area += 0.5 * (ma + m) * dx;
                moment += dx * (ma * (2.0 * xa + x) + m * (xa + 2.0 * x)) / 6.0;
            }
            prev = Some((x, m));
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
        // exact: closed-form integration of the straight pieces
        assert!((y - 0.25).abs() < 1e-12, "{y}");
    }

    /// The closed-form centroid against a brute-force one (trapezoidal rule
    /// on 200001 points) over inputs that fire one to four rules with
    /// unequal strengths, trapezoidal output sets included.
    #[test]
    fn exact_centroid_matches_a_fine_grid() {
        let out = Universe {
            min: -1.0,
            max: 1.0,
            sets: vec![
                Membership::Trapezoid {
                    a: -1.5,
                    b: -1.2,
                    c: -0.9,
                    d: -0.4,
                },
                Membership::Triangle {
                    a: -0.8,
                    b: -0.3,
                    c: 0.1,
                },
                Membership::Triangle {
                    a: -0.2,
                    b: 0.0,
                    c: 0.35,
                },
                Membership::Trapezoid {
                    a: 0.1,
                    b: 0.4,
                    c: 0.6,
                    d: 0.9,
                },
                Membership::Triangle {
                    a: 0.5,
                    b: 1.0,
                    c: 1.5,
                },
            ],
        };
        let m = Mamdani::new(
            Universe::uniform(-1.0, 1.0, 5),
            Universe::uniform(-1.0, 1.0, 5),
            out,
            pd_table(),
        )
        .unwrap();
        let mut k = 0;
        for i in 0..=20 {
            for j in 0..=20 {
                let (x1, x2) = (-1.0 + 0.1 * i as f64 + 0.013, -1.0 + 0.1 * j as f64 - 0.007);
                let s = m.output_strengths(x1, x2);
                let (lo, hi) = (-1.5, 1.5);
                let n = 200_001;
                let dy = (hi - lo) / (n - 1) as f64;
                let (mut area, mut moment) = (0.0, 0.0);
                for q in 0..n {
                    let y = lo + dy * q as f64;
                    let w = if q == 0 || q == n - 1 { 0.5 } else { 1.0 };
                    let mu = m.aggregate(&s, y);
                    area += w * mu;
                    moment += w * mu * y;
                }
                let brute = moment / area;
                let exact = m.evaluate(x1, x2);
                assert!(
                    (exact - brute).abs() < 1e-7,
                    "inputs ({x1}, {x2}): exact {exact}, grid {brute}"
                );
                k += 1;
            }
        }
        assert_eq!(k, 441);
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
        assert!((y - 11.0 / 76.0).abs() < 1e-12, "{y} vs {}", 11.0 / 76.0);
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
