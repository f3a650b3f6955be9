//! Where the wheels, the rails and the barrier edge sit on the body, and
//! what each tyre carries at rest: the one derivation of the body's layout
//! from the parameters, shared by the plant (`Vehicle::new`) and by every
//! drawing of it (the study's animation), so that a picture cannot show a
//! car other than the one that ran.

use super::params::{VehicleParams, G};

/// The body's layout in body axes (x forward from the CG, y left, z up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    /// Static tyre load per corner fR, fL, rR, rL [N].
    pub w_static: [f64; 4],
    pub wheel_x: [f64; 4],
    pub wheel_y: [f64; 4],
    /// Lateral and vertical positions of the rails uR, uL, lR, lL [m].
    pub rail_y: [f64; 4],
    pub rail_z: [f64; 4],
    /// Lateral position of the offset barrier's edge (the impact point),
    /// `offset_side` times the distance from the centre line [m]; the full
    /// frontal barrier has no edge and its plant pivots at 0.
    pub edge_y: f64,
    /// Height of the barrier edge's lateral hold relative to the CG [m]
    /// (midway between the upper and lower rails).
    pub z_pivot: f64,
    /// Suspension extension from static equilibrium at which the spring is
    /// free and a massless wheel leaves the ground, per corner [m].
    pub free_extension: [f64; 4],
}

/// The layout of a car with parameters `p`: the static loads from the
/// moment balance about each axle, the rails at `rail_half()` either side,
/// the upper ones `e1` above the CG and the lower ones `e2` below.
pub fn layout(p: &VehicleParams) -> Layout {
    let l = p.l();
    let wf = p.m * G * p.lr / (2.0 * l);
    let wr = p.m * G * p.lf / (2.0 * l);
    let half = p.rail_half();
    Layout {
        w_static: [wf, wf, wr, wr],
        wheel_x: [p.lf, p.lf, -p.lr, -p.lr],
        wheel_y: [-p.bo, p.bi, -p.bo, p.bi],
        rail_y: [-half, half, -half, half],
        rail_z: [p.e1, p.e1, -p.e2, -p.e2],
        edge_y: p.offset_side as f64 * (half - p.ai),
        z_pivot: 0.5 * (p.e1 - p.e2),
        free_extension: [wf / p.ks_f, wf / p.ks_f, wr / p.ks_r, wr / p.ks_r],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn static_loads_carry_the_weight_and_balance_about_the_cg() {
        let p = VehicleParams::default();
        let g = layout(&p);
        let total: f64 = g.w_static.iter().sum();
        assert!((total - p.m * G).abs() < 1e-9 * p.m * G);
        let moment: f64 = (0..4).map(|k| g.w_static[k] * g.wheel_x[k]).sum();
        assert!(moment.abs() < 1e-9 * p.m * G * p.l());
    }

    #[test]
    fn the_edge_mirrors_with_the_impacted_side() {
        let mut p = VehicleParams::default();
        let left = layout(&p).edge_y;
        p.offset_side = -1;
        assert_eq!(layout(&p).edge_y, -left);
        assert!((left - (p.rail_half() - p.ai)).abs() < 1e-15);
    }
}
