//! An animated SVG of one run: the side view (body pitching, the four
//! rails crushing, the wheels, the barrier) and, for the offset runs, the
//! top view (the car yawing about the barrier corner, the rotating bumper
//! part), drawn at the plant's geometry from the run's history, with the
//! time and the current values as a caption.
//!
//! SVG with SMIL animations: no dependency, scales, plays in an `<img>`.
//! Frames are equally spaced in playback time, so the animations need no
//! keyTimes (a third of the file); the crash itself plays in slow motion.

use super::cases::Scenario;
use super::run::{FmuSet, History, RunResult};
use super::signals::{self as sig, DEG};
use std::fmt::Write;
use std::path::{Path, PathBuf};
use vdcs_crash::physics::geometry::{self, Layout};
use vdcs_crash::physics::params::{self, VehicleParams};

/// The plant's dimensions the drawing uses [m, kg, N/m]; read from the
/// parameter values of the run, so a user's `--set plant.lf=...` shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    pub lf: f64,
    pub lr: f64,
    pub lb: f64,
    pub la: f64,
    pub h: f64,
    pub e1: f64,
    pub e2: f64,
    pub rail_x: f64,
    pub rw: f64,
    pub bi: f64,
    pub bo: f64,
    pub ai: f64,
    pub ao: f64,
    pub lo: f64,
    /// +1 left side impacted, -1 right (offset).
    pub side: f64,
    pub offset: bool,
    /// The plant's own layout of wheels, rails and barrier edge.
    pub layout: Layout,
}

/// Rear overhang behind the rear axle and roof height above the ground:
/// not model parameters, only the outline's proportions [m].
const REAR_OVERHANG: f64 = 0.75;
const ROOF: f64 = 1.45;

impl Geometry {
    /// From a lookup of the plant's parameter values by FMU variable name:
    /// every parameter the plant declares is taken from it where it has
    /// one, so the layout is the plant's own (`physics::geometry`). The
    /// reason a run cannot be drawn is a message (the study prints it).
    pub fn from_lookup(
        get: &dyn Fn(&str) -> Option<f64>,
        offset: bool,
    ) -> Result<Geometry, String> {
        let mut p = VehicleParams::default();
        for spec in params::SPECS {
            match get(spec.name) {
                Some(x) if x.is_finite() => spec.store(&mut p, x)?,
                Some(x) => {
                    return Err(format!("plant parameter {} = {x} is not finite", spec.name))
                }
                None => {
                    return Err(format!(
                        "the plant has no parameter {:?} to draw the run with",
                        spec.name
                    ))
                }
            }
        }
        for (n, x) in [
            ("lf", p.lf),
            ("lr", p.lr),
            ("la", p.la),
            ("h", p.h),
            ("rw", p.rw),
        ] {
            if x <= 0.0 {
                return Err(format!(
                    "plant parameter {n} = {x} must be > 0 to draw the run"
                ));
            }
        }
        Ok(Geometry {
            lf: p.lf,
            lr: p.lr,
            lb: p.lb,
            la: p.la,
            h: p.h,
            e1: p.e1,
            e2: p.e2,
            rail_x: p.rail_x,
            rw: p.rw,
            bi: p.bi,
            bo: p.bo,
            ai: p.ai,
            ao: p.ao,
            lo: p.lo,
            side: if p.offset_side < 0 { -1.0 } else { 1.0 },
            offset,
            layout: geometry::layout(&p),
        })
    }

    /// The values a run's plant had: the FMU's start values, then what the
    /// study set (scenario, v0, d0, a mapping's and the user's overrides).
    pub fn of_run(fmus: &FmuSet, r: &RunResult) -> Result<Geometry, String> {
        let set = fmus.parameters(
            r.scenario,
            r.case,
            r.speed_kmh,
            r.solution.v0,
            r.solution.d0,
        );
        let get = |name: &str| -> Option<f64> {
            let full = format!("{}.{name}", sig::PLANT);
            if let Some((_, x)) = set.iter().rev().find(|(n, _)| *n == full) {
                return Some(*x);
            }
            fmus.plant
                .info
                .variable(name)?
                .start
                .as_ref()?
                .trim()
                .parse()
                .ok()
        };
        Geometry::from_lookup(&get, r.scenario == Scenario::Offset)
    }

    /// CG to the bumper face.
    fn l_front(&self) -> f64 {
        self.lf + self.lb
    }

    /// Lateral position of the barrier edge (the impact point) at t = 0.
    fn y_pivot(&self) -> f64 {
        self.layout.edge_y
    }

    /// Body lateral positions of the rails uR, uL, lR, lL.
    fn rail_y(&self) -> [f64; 4] {
        self.layout.rail_y
    }

    fn rail_z(&self) -> [f64; 4] {
        self.layout.rail_z
    }

    /// Suspension extension from static equilibrium at which the spring is
    /// free and a massless wheel leaves the ground [m], per corner.
    fn free_extension(&self) -> [f64; 4] {
        self.layout.free_extension
    }
}

/// The body and rails at one communication point, in the world frame
/// (x towards the barrier, its face at 0; y left; z up from the ground).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    pub t: f64,
    pub x: f64,
    /// Lateral CG position: the integral of the plant's lateral speed.
    pub y: f64,
    pub z: f64,
    pub pitch: f64,
    pub yaw: f64,
    pub bumper: f64,
    /// Permanent deformation of each rail (uR, uL, lR, lL): the running
    /// maximum of its crush, since the rails do not recoil.
    pub rail: [f64; 4],
    /// Height of each wheel (fR, fL, rR, rL) above the ground.
    pub lift: [f64; 4],
    pub speed: f64,
    pub deformation: f64,
    pub decel_g: f64,
}

fn col(h: &History, name: &str) -> Result<Vec<f64>, String> {
    let i = h
        .columns
        .iter()
        .position(|c| c == name)
        .ok_or_else(|| format!("the run's history has no column {name} to draw"))?;
    Ok(h.rows.iter().map(|r| r[i]).collect())
}

/// Every communication point's pose.
pub fn poses(h: &History, g: &Geometry) -> Result<Vec<Pose>, String> {
    let t = col(h, "time_s")?;
    let c = |n: &str| col(h, n);
    let (x, vy, z) = (
        c("cg_x_m")?,
        c("cg_lateral_speed_m_s")?,
        c("vertical_displacement_m")?,
    );
    let (pitch, yaw, bumper) = (c("pitch_deg")?, c("yaw_deg")?, c("bumper_rotation_deg")?);
    let (speed, deformation, decel) = (c("vehicle_speed_m_s")?, c("deformation_m")?, c("decel_g")?);
    let rails = ["uR", "uL", "lR", "lL"].map(|r| c(&format!("rail_crush_{r}_m")));
    let defl = ["fR", "fL", "rR", "rL"].map(|k| c(&format!("susp_defl_{k}_m")));
    let load = ["fR", "fL", "rR", "rL"].map(|k| c(&format!("tyre_load_{k}_N")));
    let rails: Vec<Vec<f64>> = rails.into_iter().collect::<Result<_, _>>()?;
    let defl: Vec<Vec<f64>> = defl.into_iter().collect::<Result<_, _>>()?;
    let load: Vec<Vec<f64>> = load.into_iter().collect::<Result<_, _>>()?;
    let free = g.free_extension();
    let mut out: Vec<Pose> = Vec::with_capacity(t.len());
    for i in 0..t.len() {
        let prev = out.last().copied();
        let y = match prev {
            Some(p) => p.y + 0.5 * (vy[i] + vy[i - 1]) * (t[i] - p.t),
            None => 0.0,
        };
        let mut rail = [0.0; 4];
        let mut lift = [0.0; 4];
        for k in 0..4 {
            rail[k] = rails[k][i].max(prev.map(|p| p.rail[k]).unwrap_or(0.0));
            // a wheel without load hangs at the free length of its spring
            lift[k] = if load[k][i] > 0.0 {
                0.0
            } else {
                (-defl[k][i] - free[k]).max(0.0)
            };
        }
        out.push(Pose {
            t: t[i],
            x: x[i],
            y,
            z: z[i],
            pitch: pitch[i] / DEG,
            yaw: yaw[i] / DEG,
            bumper: bumper[i] / DEG,
            rail,
            lift,
            speed: speed[i],
            deformation: deformation[i],
            decel_g: decel[i],
        });
    }
    if out.is_empty() {
        return Err("the run's history is empty".into());
    }
    Ok(out)
}

/// Playback interval between frames [s]; SMIL interpolates between them.
pub const FRAME: f64 = 0.06;
/// Slow-motion factor of the crash window.
pub const SLOW_MOTION: f64 = 20.0;
/// The crash window: from just before the impact to after the maximum
/// pitch (200-300 ms after the impact) [s relative to the impact].
const SLOW_FROM: f64 = -0.02;
const SLOW_TO: f64 = 0.30;
/// The last frame is held this long before the animation starts over [s].
const HOLD: f64 = 1.2;

/// Stretches of simulated time (from, to, slow-down factor) in playback order.
fn segments(impact: f64, end: f64) -> Vec<(f64, f64, f64)> {
    if impact < 0.0 || impact + SLOW_FROM >= end {
        return vec![(0.0, end, 1.0)];
    }
    let a = (impact + SLOW_FROM).max(0.0);
    let b = (impact + SLOW_TO).min(end);
    let mut s = Vec::new();
    if a > 0.0 {
        s.push((0.0, a, 1.0));
    }
    s.push((a, b, SLOW_MOTION));
    if b < end {
        s.push((b, end, 1.0));
    }
    s
}

/// Simulated time of every frame (equally spaced in playback time), the
/// last one at `end`, then the hold.
pub fn frame_times(impact: f64, end: f64) -> Vec<f64> {
    let segs = segments(impact, end);
    let total: f64 = segs.iter().map(|(a, b, k)| (b - a) * k).sum();
    let n = (total / FRAME).floor() as usize;
    let mut out = Vec::with_capacity(n + 2);
    for i in 0..=n {
        let mut p = i as f64 * FRAME;
        let mut t = end;
        for &(a, b, k) in &segs {
            if p <= (b - a) * k {
                t = a + p / k;
                break;
            }
            p -= (b - a) * k;
        }
        out.push(t);
    }
    if out.last().is_some_and(|&t| t < end) {
        out.push(end);
    }
    let last = *out.last().unwrap_or(&end);
    out.extend(std::iter::repeat_n(last, (HOLD / FRAME).round() as usize));
    out
}

/// The pose at the communication point nearest to `t`.
fn at(poses: &[Pose], t: f64) -> &Pose {
    let i = poses.partition_point(|p| p.t < t);
    if i == 0 {
        return &poses[0];
    }
    if i >= poses.len() {
        return &poses[poses.len() - 1];
    }
    if t - poses[i - 1].t <= poses[i].t - t {
        &poses[i - 1]
    } else {
        &poses[i]
    }
}

const WIDTH: f64 = 960.0;
/// Pixels per metre, both views.
const S: f64 = 100.0;
const SIDE_H: f64 = 250.0;
const GROUND: f64 = 215.0;
const TOP_H: f64 = 360.0;
const CAPTION_H: f64 = 56.0;
/// Screen x of the camera's centre, and the camera's stop: it follows the
/// CG until the CG is this close to the barrier plane, so the crash is
/// seen from a fixed point.
const X0: f64 = 560.0;
const CAMERA_STOP: f64 = -2.5;
/// Lateral dead zone of the top view's camera [m].
const CAMERA_Y_FREE: f64 = 1.2;

fn f1(x: f64) -> String {
    let s = format!("{x:.1}");
    if s == "-0.0" {
        "0".into()
    } else {
        s.trim_end_matches(".0").to_string()
    }
}

/// One decimal, without a sign on what rounds to zero.
fn d1(x: f64) -> String {
    let s = format!("{x:.1}");
    if s == "-0.0" {
        "0.0".into()
    } else {
        s
    }
}

/// A SMIL animation of one attribute over the frames, looping.
fn animate(attr: &str, values: &[String], dur: f64) -> String {
    format!(
        "<animate attributeName=\"{attr}\" dur=\"{dur:.2}s\" repeatCount=\"indefinite\" values=\"{}\"/>",
        values.join(";")
    )
}

fn animate_transform(kind: &str, values: &[String], dur: f64, additive: bool) -> String {
    format!(
        "<animateTransform attributeName=\"transform\" type=\"{kind}\" dur=\"{dur:.2}s\" repeatCount=\"indefinite\"{} values=\"{}\"/>",
        if additive { " additive=\"sum\"" } else { "" },
        values.join(";")
    )
}

/// Body outline in body axes (x forward, z up from the CG) [m].
fn side_outline(g: &Geometry) -> Vec<(f64, f64)> {
    let xf = g.l_front();
    let xr = -(g.lr + REAR_OVERHANG);
    let bottom = -(g.h - 0.14).max(g.e2 + 0.04);
    let top = ROOF - g.h;
    let belt = g.e1 + 0.25;
    vec![
        (xf, -g.e2 - 0.06),
        (xf, g.e1 + 0.08),
        (xf - 0.2, belt - 0.03),
        (g.lf - 0.45, belt),
        (-0.25, top),
        (-1.45, top),
        (xr + 0.55, belt),
        (xr, belt - 0.05),
        (xr, bottom + 0.1),
        (xr + 0.15, bottom),
        (xf - 0.1, bottom),
    ]
}

/// How far the body's outline reaches below the road at `p` [m] (0 when
/// it stays above). The model, like the paper's, has no contact between
/// body and ground: at a large nose-down pitch the drawn front end passes
/// through the road, and the animation shows it as such.
pub fn ground_penetration(g: &Geometry, p: &Pose) -> f64 {
    let (s, c) = p.pitch.sin_cos();
    side_outline(g)
        .iter()
        .map(|&(x, z)| g.h + p.z - x * s + z * c)
        .fold(f64::INFINITY, f64::min)
        .min(0.0)
        .abs()
}

/// The legend of the region below the road (side view and docs/model.md).
pub const NO_GROUND_CONTACT: &str =
    "hatched: below the road. The model (like the paper's) has no body-ground contact: what is drawn there passes through the ground";

fn path(points: &[(f64, f64)], flip: f64) -> String {
    let mut d = String::new();
    for (i, (x, z)) in points.iter().enumerate() {
        let _ = write!(
            d,
            "{}{},{} ",
            if i == 0 { 'M' } else { 'L' },
            f1(x * S),
            f1(-flip * z * S)
        );
    }
    d.push('Z');
    d
}

/// World position (x, z) of a body point (bx forward, by left, bz up).
fn world_side(p: &Pose, g: &Geometry, bx: f64, by: f64, bz: f64) -> (f64, f64) {
    let (st, ct) = p.pitch.sin_cos();
    let (sp, cp) = p.yaw.sin_cos();
    let a = bx * ct + bz * st;
    (p.x + a * cp - by * sp, g.h + p.z - bx * st + bz * ct)
}

struct Frames<'a> {
    poses: Vec<&'a Pose>,
    dur: f64,
}

impl Frames<'_> {
    fn values(&self, f: impl Fn(&Pose) -> String) -> Vec<String> {
        self.poses.iter().map(|p| f(p)).collect()
    }
}

/// World x of the front end of rail `i` (uR, uL, lR, lL) as drawn: on
/// the barrier plane (or, for a rail loaded through the bumper part, at
/// that part's end) while the rail is being crushed.
pub fn rail_front(p: &Pose, g: &Geometry, i: usize) -> f64 {
    let (xr, _) = world_side(p, g, g.rail_x, g.rail_y()[i], g.rail_z()[i]);
    xr + (g.l_front() - g.rail_x) - p.rail[i]
}

/// Rails: horizontal (the springs stay horizontal, as in the paper) from
/// their back end, fixed in the body la behind the face, to the front,
/// which lies on the barrier while the rail is crushed.
fn side_rail(out: &mut String, fr: &Frames, g: &Geometry, i: usize, near: bool) {
    let (ry, rz) = (g.rail_y()[i], g.rail_z()[i]);
    let ends = |p: &Pose| {
        let (_, zr) = world_side(p, g, g.rail_x, ry, rz);
        let front = rail_front(p, g, i);
        let len = (g.la - p.rail[i]).max(0.02);
        (front - len, len, zr)
    };
    let color = if i < 2 { "#d62728" } else { "#1f77b4" };
    let (opacity, dash, lift) = if near {
        ("1", "", 0.0)
    } else {
        ("0.55", " stroke-dasharray=\"4 3\"", 4.0)
    };
    let _ = write!(
        out,
        "<rect height=\"6\" fill=\"{color}\" fill-opacity=\"{opacity}\" stroke=\"#222\" stroke-width=\"0.6\"{dash}>{}{}{}</rect>",
        animate("x", &fr.values(|p| f1(ends(p).0 * S)), fr.dur),
        animate("width", &fr.values(|p| f1(ends(p).1 * S)), fr.dur),
        animate("y", &fr.values(|p| f1(GROUND - ends(p).2 * S - 3.0 - lift)), fr.dur),
    );
}

fn side_wheel(out: &mut String, fr: &Frames, g: &Geometry, k: usize, near: bool) {
    let bx = if k < 2 { g.lf } else { -g.lr };
    let by = if k.is_multiple_of(2) { -g.bo } else { g.bi };
    let centre = |p: &Pose| {
        let (x, _) = world_side(p, g, bx, by, g.rw - g.h);
        format!("{},{}", f1(x * S), f1(GROUND - (g.rw + p.lift[k]) * S))
    };
    let (fill, opacity) = if near { ("#333", "1") } else { ("#777", "0.5") };
    let _ = write!(
        out,
        "<g opacity=\"{opacity}\">{}<circle r=\"{}\" fill=\"{fill}\"/><circle r=\"{}\" fill=\"#bbb\"/></g>",
        animate_transform("translate", &fr.values(centre), fr.dur, false),
        f1(g.rw * S),
        f1(0.55 * g.rw * S),
    );
}

fn camera_x(p: &Pose) -> f64 {
    p.x.min(CAMERA_STOP)
}

fn camera_y(p: &Pose) -> f64 {
    if p.y.abs() > CAMERA_Y_FREE {
        p.y - CAMERA_Y_FREE * p.y.signum()
    } else {
        0.0
    }
}

/// Ground marks every metre over the stretch the car covers.
fn ground_marks(out: &mut String, fr: &Frames, y0: f64, y1: f64) {
    let lo = fr.poses.iter().map(|p| p.x).fold(0.0, f64::min) - 8.0;
    let mut x = lo.floor();
    while x <= 6.0 {
        let _ = write!(
            out,
            "<line x1=\"{0}\" x2=\"{0}\" y1=\"{y0}\" y2=\"{y1}\" stroke=\"#ccc\"/>",
            f1(x * S)
        );
        x += 1.0;
    }
}

fn side_view(out: &mut String, fr: &Frames, g: &Geometry) {
    let _ = write!(out, "<g><clipPath id=\"side\"><rect width=\"{WIDTH}\" height=\"{SIDE_H}\"/></clipPath><g clip-path=\"url(#side)\"><g>");
    out.push_str(&animate_transform(
        "translate",
        &fr.values(|p| format!("{},0", f1(X0 - camera_x(p) * S))),
        fr.dur,
        false,
    ));
    ground_marks(out, fr, GROUND, GROUND + 8.0);
    let barrier = format!(
        "<rect x=\"0\" y=\"{}\" width=\"120\" height=\"{}\" fill=\"#8c8c8c\" stroke=\"#333\"/>",
        GROUND - 1.6 * S,
        1.6 * S
    );
    // the barrier hides the car only where it stands between the car and
    // the viewer (offset, right side impacted); in the full case the body
    // is cut at the barrier face: its front end is crushed there
    let in_front = g.offset && g.side < 0.0;
    let _ = write!(
        out,
        "<line x1=\"-10000\" x2=\"10000\" y1=\"{GROUND}\" y2=\"{GROUND}\" stroke=\"#555\" stroke-width=\"2\"/>{}\
         <clipPath id=\"side-car\"><rect x=\"-100000\" y=\"-1000\" width=\"100000\" height=\"3000\"/></clipPath><g{}>",
        if in_front { "" } else { barrier.as_str() },
        if g.offset { "" } else { " clip-path=\"url(#side-car)\"" },
    );
    for k in [1, 3] {
        side_wheel(out, fr, g, k, false);
    }
    for i in [1, 3] {
        side_rail(out, fr, g, i, false);
    }
    let _ = write!(
        out,
        "<g>{}",
        animate_transform(
            "translate",
            &fr.values(|p| format!("{},{}", f1(p.x * S), f1(GROUND - (g.h + p.z) * S))),
            fr.dur,
            false,
        )
    );
    if g.offset {
        out.push_str(&animate_transform(
            "scale",
            &fr.values(|p| format!("{:.3},1", p.yaw.cos())),
            fr.dur,
            true,
        ));
    }
    out.push_str(&animate_transform(
        "rotate",
        &fr.values(|p| format!("{:.2}", p.pitch * DEG)),
        fr.dur,
        true,
    ));
    let _ = write!(
        out,
        "<path d=\"{}\" fill=\"#9ecae1\" fill-opacity=\"0.45\" stroke=\"#08519c\" stroke-width=\"1.5\"/>\
         <circle r=\"4\" fill=\"#08519c\"/></g>",
        path(&side_outline(g), 1.0)
    );
    for i in [0, 2] {
        side_rail(out, fr, g, i, true);
    }
    for k in [0, 2] {
        side_wheel(out, fr, g, k, true);
    }
    out.push_str("</g>");
    if in_front {
        out.push_str(&barrier);
    }
    // below the road, over the car: a body drawn there penetrates the
    // ground, which the model does not prevent
    let _ = write!(
        out,
        "<pattern id=\"below-road\" width=\"8\" height=\"8\" patternUnits=\"userSpaceOnUse\" patternTransform=\"rotate(45)\">\
         <rect width=\"8\" height=\"8\" fill=\"#d73027\" fill-opacity=\"0.12\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"8\" stroke=\"#d73027\" stroke-width=\"2\" stroke-opacity=\"0.55\"/></pattern>\
         <rect class=\"below-road\" x=\"-10000\" y=\"{}\" width=\"20000\" height=\"{}\" fill=\"url(#below-road)\"/>",
        GROUND + 1.0,
        SIDE_H - GROUND
    );
    out.push_str("</g></g>");
    let _ = write!(
        out,
        "<text x=\"8\" y=\"18\">side view from the right: upper rails red, lower blue (left ones dashed)</text>\
         <text x=\"8\" y=\"{}\" font-size=\"11\" fill=\"#a50f15\">{NO_GROUND_CONTACT}</text></g>",
        SIDE_H - 6.0
    );
}

fn top_view(out: &mut String, fr: &Frames, g: &Geometry, t_impact: f64) {
    let mid = TOP_H / 2.0;
    let _ = write!(
        out,
        "<g transform=\"translate(0,{SIDE_H})\"><rect width=\"{WIDTH}\" height=\"{TOP_H}\" fill=\"#f7f7f7\"/>\
         <clipPath id=\"top\"><rect width=\"{WIDTH}\" height=\"{TOP_H}\"/></clipPath><g clip-path=\"url(#top)\"><g>"
    );
    out.push_str(&animate_transform(
        "translate",
        &fr.values(|p| format!("{},{}", f1(X0 - camera_x(p) * S), f1(mid + camera_y(p) * S))),
        fr.dur,
        false,
    ));
    top_barrier(out, g);
    let hit = ImpactFrame::new(fr, t_impact);
    top_car(out, fr, g, &hit);
    out.push_str("</g>");
    top_hinged_bumper(out, fr, g, &hit);
    out.push_str("</g></g>");
    let _ = write!(out, "<text x=\"8\" y=\"18\">top view: yaw about the barrier corner; orange: the rotating bumper part (dot: the outer rails' bearing point, lo)</text></g>");
}

/// The barrier's band across the car's path, in the top view's pixels.
fn barrier_band(g: &Geometry) -> (f64, f64) {
    let yp = g.y_pivot();
    (-yp * S, -(yp + g.side * 30.0) * S)
}

/// The barrier, and the clip that opens the car's group.
fn top_barrier(out: &mut String, g: &Geometry) {
    let (y_a, y_b) = barrier_band(g);
    let _ = write!(
        out,
        "<rect x=\"0\" y=\"{}\" width=\"120\" height=\"{}\" fill=\"#8c8c8c\" stroke=\"#333\"/>",
        f1(y_a.min(y_b)),
        f1((y_a - y_b).abs())
    );
    // the car is cut where the barrier is: its front end is crushed there
    let _ = write!(
        out,
        "<clipPath id=\"top-car\"><path clip-rule=\"evenodd\" d=\"M-100000,-100000H100000V100000H-100000Z M0,{a}H100000V{b}H0Z\"/></clipPath><g clip-path=\"url(#top-car)\">",
        a = f1(y_a.min(y_b)),
        b = f1(y_a.max(y_b)),
    );
}

/// Length of the bumper part that turns about the barrier edge.
fn bumper_part(g: &Geometry) -> f64 {
    let half_w = 0.5 * (g.bi + g.bo) + 0.1;
    half_w + g.side * g.y_pivot()
}

/// The frame at which the bumper part leaves the car's face for its hinge.
struct ImpactFrame {
    hit: usize,
    n: usize,
    dur: f64,
}

impl ImpactFrame {
    fn new(fr: &Frames, t_impact: f64) -> ImpactFrame {
        let n = fr.poses.len().max(2) - 1;
        let hit = fr
            .poses
            .iter()
            .position(|p| t_impact >= 0.0 && p.t >= t_impact)
            .unwrap_or(n + 1);
        ImpactFrame {
            hit,
            n,
            dur: fr.dur,
        }
    }

    /// Visibility that switches at the impact frame.
    fn until(&self, visible_first: bool) -> String {
        let (hit, n) = (self.hit, self.n);
        let (a, b) = if visible_first {
            ("visible", "hidden")
        } else {
            ("hidden", "visible")
        };
        if hit > n {
            return format!("<set attributeName=\"visibility\" to=\"{a}\"/>");
        }
        if hit == 0 {
            return format!("<set attributeName=\"visibility\" to=\"{b}\"/>");
        }
        format!(
            "<animate attributeName=\"visibility\" calcMode=\"discrete\" dur=\"{:.2}s\" repeatCount=\"indefinite\" keyTimes=\"0;{:.5}\" values=\"{a};{b}\"/>",
            self.dur,
            hit as f64 / n as f64
        )
    }
}

/// The car moving and yawing: body, wheels, rails and the bumper part on
/// its face until the impact.
fn top_car(out: &mut String, fr: &Frames, g: &Geometry, hit: &ImpactFrame) {
    let xf = g.l_front();
    let xr = -(g.lr + REAR_OVERHANG);
    let outline = [
        (xf, g.bi + 0.1),
        (xf, -g.bo - 0.1),
        (xr, -g.bo - 0.1),
        (xr, g.bi + 0.1),
    ];
    let _ = write!(
        out,
        "<g>{}{}",
        animate_transform(
            "translate",
            &fr.values(|p| format!("{},{}", f1(p.x * S), f1(-p.y * S))),
            fr.dur,
            false,
        ),
        animate_transform(
            "rotate",
            &fr.values(|p| format!("{:.2}", -p.yaw * DEG)),
            fr.dur,
            true
        )
    );
    let _ = write!(out, "<path d=\"{}\" fill=\"#9ecae1\" fill-opacity=\"0.45\" stroke=\"#08519c\" stroke-width=\"1.5\"/>", path(&outline, 1.0));
    top_wheels_and_rails(out, fr, g);
    let yp = g.y_pivot();
    let _ = write!(
        out,
        "<line x1=\"{x}\" x2=\"{x}\" y1=\"{}\" y2=\"{}\" stroke=\"#e6550d\" stroke-width=\"6\">{}</line></g>",
        f1(-yp * S),
        f1(-(yp - g.side * bumper_part(g)) * S),
        hit.until(true),
        x = f1(xf * S),
    );
}

/// Wheels as rectangles, rails as lines whose front end moves back as
/// the rail crushes.
fn top_wheels_and_rails(out: &mut String, fr: &Frames, g: &Geometry) {
    let xf = g.l_front();
    for (wx, wy) in [(g.lf, -g.bo), (g.lf, g.bi), (-g.lr, -g.bo), (-g.lr, g.bi)] {
        let _ = write!(
            out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"18\" fill=\"#333\"/>",
            f1((wx - g.rw) * S),
            f1(-wy * S - 9.0),
            f1(2.0 * g.rw * S)
        );
    }
    for i in 0..4 {
        let y = g.rail_y()[i] + if i < 2 { 0.04 } else { -0.04 };
        let color = if i < 2 { "#d62728" } else { "#1f77b4" };
        let front = |p: &Pose| f1((xf - p.rail[i].min(g.la - 0.02)) * S);
        let _ = write!(
            out,
            "<line x1=\"{}\" y1=\"{y}\" y2=\"{y}\" stroke=\"{color}\" stroke-width=\"5\">{}</line>",
            f1((xf - g.la) * S),
            animate("x2", &fr.values(front), fr.dur),
            y = f1(-y * S),
        );
    }
}

/// From the impact on, the bumper part hinged at the barrier edge, turning
/// by bumper_rotation.
fn top_hinged_bumper(out: &mut String, fr: &Frames, g: &Geometry, hit: &ImpactFrame) {
    let yp = g.y_pivot();
    let part = bumper_part(g);
    let _ = write!(
        out,
        "<g transform=\"translate(0,{})\"><g>{}<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"{}\" stroke=\"#e6550d\" stroke-width=\"6\"/>\
         <circle cy=\"{}\" r=\"4\" fill=\"#a63603\"/>{}</g></g>",
        f1(-yp * S),
        animate_transform("rotate", &fr.values(|p| format!("{:.2}", -g.side * p.bumper * DEG)), fr.dur, false),
        f1(g.side * part * S),
        f1(g.side * g.lo * S),
        hit.until(false),
    );
}

/// Caption lines: one per frame, stacked, shown one at a time through a
/// clip by a discrete translation.
fn caption(out: &mut String, fr: &Frames, g: &Geometry, top: f64, t_impact: f64) {
    let (offset, la) = (g.offset, g.la);
    let line_h = 20.0;
    let _ = write!(
        out,
        "<g transform=\"translate(0,{top})\"><rect width=\"{WIDTH}\" height=\"{CAPTION_H}\" fill=\"#fff\"/>\
         <clipPath id=\"cap\"><rect y=\"6\" width=\"{WIDTH}\" height=\"{line_h}\"/></clipPath><g clip-path=\"url(#cap)\"><g>"
    );
    // frame i shows from i * FRAME to (i + 1) * FRAME: one value fewer
    // than the interpolated animations, the last frame being the hold's
    let shown = fr.poses.len().max(2) - 1;
    let moves: Vec<String> = (0..shown)
        .map(|i| format!("0,{}", f1(-(i as f64) * line_h)))
        .collect();
    let _ = write!(
        out,
        "<animateTransform attributeName=\"transform\" type=\"translate\" calcMode=\"discrete\" dur=\"{:.2}s\" repeatCount=\"indefinite\" values=\"{}\"/>",
        fr.dur,
        moves.join(";")
    );
    for (i, p) in fr.poses.iter().take(shown).enumerate() {
        let rel = if t_impact >= 0.0 {
            format!(" (impact {:+.0} ms)", (p.t - t_impact) * 1e3)
        } else {
            String::new()
        };
        let slow = t_impact >= 0.0 && p.t > t_impact + SLOW_FROM && p.t < t_impact + SLOW_TO;
        let yaw = if offset {
            format!(", yaw {:.1} deg", p.yaw * DEG)
        } else {
            String::new()
        };
        let depth = ground_penetration(g, p);
        let under = if depth > 0.005 {
            format!(", body {depth:.2} m below the road (no ground contact in the model)")
        } else {
            String::new()
        };
        let _ = write!(
            out,
            "<text x=\"8\" y=\"{}\">t = {:.3} s{rel}{}: {} km/h, deformation {:.3} m, {} g, pitch {} deg{yaw}{under}</text>",
            f1(21.0 + i as f64 * line_h),
            p.t,
            if slow { format!(", slow motion {SLOW_MOTION}x") } else { String::new() },
            d1(p.speed * 3.6),
            p.deformation,
            d1(p.decel_g),
            d1(p.pitch * DEG),
        );
    }
    out.push_str("</g></g>");
    // gauges of the four rails' deformation, full scale = the rail length
    let gw = 140.0;
    for (i, name) in ["uR", "uL", "lR", "lL"].iter().enumerate() {
        let (gx, y) = (36.0 + i as f64 * 180.0, 32.0);
        let color = if i < 2 { "#d62728" } else { "#1f77b4" };
        let _ = write!(
            out,
            "<text x=\"{}\" y=\"{}\">{name}</text><rect x=\"{gx}\" y=\"{y}\" width=\"{gw}\" height=\"12\" fill=\"none\" stroke=\"#999\"/>\
             <rect x=\"{gx}\" y=\"{y}\" height=\"12\" fill=\"{color}\">{}</rect>",
            gx - 26.0,
            y + 11.0,
            animate("width", &fr.values(|p| f1((p.rail[i] / la).min(1.0) * gw)), fr.dur)
        );
    }
    let _ = write!(
        out,
        "<text x=\"735\" y=\"43\" fill=\"#555\" font-size=\"11\">rail deformation (bar: la = {la} m)</text></g>",
    );
}

/// The animation of one run as an SVG document.
/// `label` names the case by the controller that ran it (`cases::Who`).
pub fn svg(r: &RunResult, g: &Geometry, label: &str) -> Result<String, String> {
    let all = poses(&r.history, g)?;
    let times = frame_times(r.impact_time, r.end_time.min(all[all.len() - 1].t));
    let fr = Frames {
        poses: times.iter().map(|&t| at(&all, t)).collect(),
        // frame i at i * FRAME: the linear animations' values are spread
        // over the duration end to end
        dur: (times.len().max(2) - 1) as f64 * FRAME,
    };
    let top_h = if g.offset { TOP_H } else { 0.0 };
    let height = SIDE_H + top_h + CAPTION_H + 24.0;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{height}\" viewBox=\"0 0 {WIDTH} {height}\" \
         font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"13\">\
         <title>{} impact, {}, {} km/h</title><rect width=\"{WIDTH}\" height=\"{height}\" fill=\"#fff\"/>",
        r.scenario.name(),
        super::html::escape(label),
        r.speed_kmh
    );
    side_view(&mut s, &fr, g);
    if g.offset {
        top_view(&mut s, &fr, g, r.impact_time);
    }
    caption(&mut s, &fr, g, SIDE_H + top_h, r.impact_time);
    let _ = writeln!(
        s,
        "<text x=\"8\" y=\"{}\" fill=\"#555\" font-size=\"11\">{} {} {} km/h; geometry from the plant [m]: lf {}, lr {}, lb {}, la {}, h {}, e1 {}, e2 {}, rw {}{}</text></svg>",
        height - 8.0,
        r.scenario.name(),
        r.case.name(),
        r.speed_kmh,
        g.lf,
        g.lr,
        g.lb,
        g.la,
        g.h,
        g.e1,
        g.e2,
        g.rw,
        if g.offset { format!(", ai {}, ao {}, lo {}", g.ai, g.ao, g.lo) } else { String::new() }
    );
    Ok(s)
}

/// File name of a run's animation.
pub fn file_name(r: &RunResult) -> String {
    format!(
        "{}_{}_{}kmh.svg",
        r.scenario.name(),
        r.case.name(),
        r.speed_kmh
    )
}

/// Write the animation of every run into `dir`; returns the files.
pub fn write_animations(
    dir: &Path,
    fmus: &FmuSet,
    runs: &[RunResult],
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut files = Vec::new();
    for r in runs {
        let what = || {
            format!(
                "{} {} {} km/h",
                r.scenario.name(),
                r.case.name(),
                r.speed_kmh
            )
        };
        let g = Geometry::of_run(fmus, r).map_err(|e| format!("{}: {e}", what()))?;
        let label = super::who_ran(fmus).label(r.case);
        let text = svg(r, &g, &label).map_err(|e| format!("{}: {e}", what()))?;
        let p = dir.join(file_name(r));
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
        files.push(p);
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn geometry(offset: bool) -> Geometry {
        let d = vdcs_crash::physics::params::VehicleParams::default();
        let get = |n: &str| -> Option<f64> { vdcs_crash::spec::get(params::SPECS, &d, n).ok() };
        Geometry::from_lookup(&get, offset).unwrap()
    }

    /// A history with every column `poses` reads, from a function of time.
    fn history(n: usize, h: f64, f: impl Fn(&str, f64) -> f64) -> History {
        let mut columns = vec!["time_s".to_string()];
        for (c, _, _) in sig::HISTORY.iter().chain(sig::DRAWN) {
            columns.push(c.to_string());
        }
        let rows = (0..n)
            .map(|k| {
                let t = k as f64 * h;
                let mut r = vec![t];
                r.extend(columns[1..].iter().map(|c| f(c, t)));
                r
            })
            .collect();
        History {
            columns,
            rows,
            in_memory_only: sig::DRAWN.len(),
        }
    }

    #[test]
    fn frames_are_equally_spaced_in_playback_with_the_crash_slowed_down() {
        let t = frame_times(1.5, 3.0);
        let hold = (HOLD / FRAME).round() as usize;
        let moving = &t[..t.len() - hold];
        assert_eq!(moving[0], 0.0);
        assert_eq!(*moving.last().unwrap(), 3.0);
        assert!(moving.windows(2).all(|w| w[1] > w[0]));
        // real time before and after, 20x slower in the crash window
        let dt = |at: f64| {
            let i = moving.partition_point(|&x| x < at);
            moving[i + 1] - moving[i]
        };
        assert!((dt(0.5) - FRAME).abs() < 1e-12);
        assert!((dt(1.6) - FRAME / SLOW_MOTION).abs() < 1e-12);
        assert!((dt(2.5) - FRAME).abs() < 1e-12);
        // playback: 1.48 s + 0.32 s * 20 + 1.2 s, then the hold
        let playback = 1.48 + 0.32 * SLOW_MOTION + 1.2;
        assert_eq!(moving.len(), (playback / FRAME).floor() as usize + 2);
        assert!(t[t.len() - hold..].iter().all(|&x| x == 3.0));
        // no impact: real time throughout
        let t = frame_times(-1.0, 1.0);
        assert!((t[1] - t[0] - FRAME).abs() < 1e-12);
    }

    #[test]
    fn poses_integrate_the_lateral_speed_and_keep_the_rails_deformed() {
        let g = geometry(true);
        // lateral speed 2 m/s from t = 1 s; the uR rail crushes to 0.3 m at
        // t = 1.5 s and springs back (the current crush falls to 0)
        let h = history(3001, 1e-3, |c, t| match c {
            "cg_lateral_speed_m_s" if t >= 1.0 => 2.0,
            "rail_crush_uR_m" => (0.3 - (t - 1.5).abs()).max(0.0),
            "tyre_load_rR_N" => 0.0,
            "tyre_load_fR_N" | "tyre_load_fL_N" | "tyre_load_rL_N" => 3000.0,
            "susp_defl_rR_m" => -0.5,
            _ => 0.0,
        });
        let p = poses(&h, &g).unwrap();
        let last = p.last().unwrap();
        assert!((last.y - 2.0 * 2.0).abs() < 2e-3, "{}", last.y);
        assert!((p[1500].rail[0] - 0.3).abs() < 1e-12);
        assert_eq!(last.rail[0], p[1500].rail[0]);
        assert_eq!(last.rail[1], 0.0);
        // the unloaded rear wheel hangs at the free length of its spring
        let l = g.lf + g.lr;
        let d = VehicleParams::default();
        let free = d.m * vdcs_crash::physics::G * g.lf / (2.0 * l) / d.ks_r;
        assert!((last.lift[2] - (0.5 - free)).abs() < 1e-12);
        assert_eq!(last.lift[0], 0.0);
    }

    #[test]
    fn a_missing_column_or_parameter_is_named() {
        let mut h = history(3, 1e-3, |_, _| 0.0);
        let i = h.columns.iter().position(|c| c == "cg_x_m").unwrap();
        h.columns[i] = "other".into();
        let e = poses(&h, &geometry(false)).unwrap_err();
        assert!(e.contains("no column cg_x_m"), "{e}");
        let e = Geometry::from_lookup(&|n: &str| (n != "lb").then_some(1.0), false).unwrap_err();
        assert!(e.contains("\"lb\""), "{e}");
        let e = Geometry::from_lookup(&|n: &str| Some(if n == "h" { -1.0 } else { 1.0 }), false)
            .unwrap_err();
        assert!(e.contains("h = -1"), "{e}");
    }

    #[test]
    fn the_outline_and_the_barrier_edge_follow_the_parameters() {
        let g = geometry(true);
        let o = side_outline(&g);
        let front = o.iter().map(|p| p.0).fold(f64::MIN, f64::max);
        let rear = o.iter().map(|p| p.0).fold(f64::MAX, f64::min);
        assert_eq!(front, g.lf + g.lb);
        assert_eq!(rear, -(g.lr + REAR_OVERHANG));
        // the edge lies ai inside the impacted (left) rails
        assert!((g.y_pivot() - (0.5 * (g.ai + g.ao) - g.ai)).abs() < 1e-12);
        let d = VehicleParams::default();
        let right = Geometry::from_lookup(
            &|n: &str| match n {
                "offset_side" => Some(-1.0),
                _ => vdcs_crash::spec::get(params::SPECS, &d, n).ok(),
            },
            true,
        )
        .unwrap();
        assert_eq!(right.side, -1.0);
        assert_eq!(right.y_pivot(), -g.y_pivot());
    }

    #[test]
    fn the_nose_below_the_road_is_drawn_and_said_as_such() {
        let g = geometry(false);
        let pose = |pitch_deg: f64| Pose {
            t: 2.0,
            x: 0.0,
            y: 0.0,
            z: 0.0,
            pitch: pitch_deg / DEG,
            yaw: 0.0,
            bumper: 0.0,
            rail: [0.0; 4],
            lift: [0.0; 4],
            speed: 0.0,
            deformation: 0.8,
            decel_g: 0.0,
        };
        assert_eq!(ground_penetration(&g, &pose(0.0)), 0.0);
        let deep = ground_penetration(&g, &pose(20.0));
        assert!(deep > 0.15, "{deep}");
        let (level, pitched) = (pose(0.0), pose(20.0));
        let fr = Frames {
            poses: vec![&level, &pitched, &pitched],
            dur: 2.0 * FRAME,
        };
        let mut side = String::new();
        side_view(&mut side, &fr, &g);
        assert!(side.contains("fill=\"url(#below-road)\""), "{side}");
        assert!(side.contains("has no body-ground contact"), "{side}");
        let mut cap = String::new();
        caption(&mut cap, &fr, &g, 0.0, 1.5);
        assert!(
            cap.contains(&format!(
                "body {deep:.2} m below the road (no ground contact in the model)"
            )),
            "{cap}"
        );
        assert_eq!(cap.matches("below the road").count(), 1, "{cap}");
    }
}
