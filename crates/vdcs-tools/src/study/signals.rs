//! Every variable name the study uses, in one place: the FMUs' interface
//! as the study sees it. Adapting to a renamed FMU variable is one edit
//! here.

/// Component names in a coupled system (and in mapping files and SSPs).
pub const PLANT: &str = "plant";
pub const ABS: &str = "abs";
pub const SUSPENSION: &str = "suspension";

/// File names of our FMUs in the fmus/ folder.
pub const PLANT_FMU: &str = "CrashPlant.fmu";
pub const ABS_FMU: &str = "AbsController.fmu";
pub const SUSPENSION_FMU: &str = "ActiveSuspension.fmu";

/// Plant parameters the study sets.
pub const P_SCENARIO: &str = "scenario";
pub const P_V0: &str = "v0";
pub const P_D0: &str = "d0";

/// ActiveSuspension parameter selecting the strategy, and its values.
pub const AS_MODE: &str = "mode";
pub const AS_MODE_ANTI_PITCH: i32 = 1;
pub const AS_MODE_UNDER_PITCH: i32 = 2;
/// ActiveSuspension parameter: the coming impact's speed [m/s], known to the
/// driver-assistance system that triggers the VDCS; the under-pitch target
/// is scheduled on it. Set to the nominal impact speed when the FMU has it.
pub const AS_IMPACT_SPEED: &str = "impact_speed";

/// Plant outputs read by the study's logic.
pub const SPEED: &str = "vehicle_speed";
pub const DISTANCE: &str = "distance_to_barrier";
pub const CONTACT: &str = "contact";
pub const PITCH_RATE: &str = "pitch_rate";
pub const YAW_RATE: &str = "yaw_rate";
pub const DECEL_G: &str = "decel_g";
pub const IMPACT_TIME: &str = "impact_time";
pub const IMPACT_SPEED: &str = "impact_speed";

/// Running maxima of magnitudes kept by the plant at every internal step
/// (so the metrics do not depend on the communication step).
pub const MAX_CRUSH: &str = "max_crush";
pub const MAX_DECEL_G: &str = "max_decel_g";
pub const MAX_PITCH: &str = "max_pitch";
pub const MAX_PITCH_ACC: &str = "max_pitch_acc";
pub const MAX_YAW: &str = "max_yaw";
pub const MAX_YAW_RATE: &str = "max_yaw_rate";
pub const MAX_YAW_ACC: &str = "max_yaw_acc";
/// Largest |energy residual| over the run, a fraction of the initial
/// kinetic energy (our plant's audit; optional for a third-party plant).
pub const MAX_ENERGY_RESIDUAL: &str = "max_energy_residual";

/// Time-history columns: (CSV header, plant output, factor from the
/// plant's SI unit to the header's unit). Columns whose variable the
/// plant lacks are left out of the file.
///
/// `crush_m` is the body's travel since the first contact (it falls when
/// the car rebounds and can rise after the crash while the body pitches
/// over its crushed nose); `deformation_m` is the front end's deformation,
/// the running maximum of that travel while a rail is crushed: the rails
/// do not recoil, so it never decreases, and its end value is the table's
/// maximum deformation.
pub const HISTORY: &[(&str, &str, f64)] = &[
    ("crush_m", "front_crush", 1.0),
    ("deformation_m", MAX_CRUSH, 1.0),
    ("decel_g", DECEL_G, 1.0),
    ("pitch_deg", "pitch", DEG),
    ("pitch_rate_deg_s", PITCH_RATE, DEG),
    ("pitch_acc_deg_s2", "pitch_acc", DEG),
    ("yaw_deg", "yaw", DEG),
    ("yaw_rate_deg_s", YAW_RATE, DEG),
    ("yaw_acc_deg_s2", "yaw_acc", DEG),
    ("vehicle_speed_m_s", SPEED, 1.0),
    ("distance_to_barrier_m", DISTANCE, 1.0),
    ("contact", CONTACT, 1.0),
];

/// Columns recorded for the animation (src/study/animation.rs) after the
/// `HISTORY` ones and kept in memory only: writing them would triple the
/// histories' size (33 -> 87 MB) and add 1.1 s to the study.
pub const DRAWN: &[(&str, &str, f64)] = &[
    ("cg_x_m", CG_X, 1.0),
    ("cg_lateral_speed_m_s", CG_LATERAL_SPEED, 1.0),
    ("vertical_displacement_m", "vertical_displacement", 1.0),
    ("bumper_rotation_deg", "bumper_rotation", DEG),
    ("rail_crush_uR_m", "rail_crush_uR", 1.0),
    ("rail_crush_uL_m", "rail_crush_uL", 1.0),
    ("rail_crush_lR_m", "rail_crush_lR", 1.0),
    ("rail_crush_lL_m", "rail_crush_lL", 1.0),
    ("susp_defl_fR_m", "susp_defl_fR", 1.0),
    ("susp_defl_fL_m", "susp_defl_fL", 1.0),
    ("susp_defl_rR_m", "susp_defl_rR", 1.0),
    ("susp_defl_rL_m", "susp_defl_rL", 1.0),
    ("tyre_load_fR_N", "tyre_load_fR", 1.0),
    ("tyre_load_fL_N", "tyre_load_fL", 1.0),
    ("tyre_load_rR_N", "tyre_load_rR", 1.0),
    ("tyre_load_rL_N", "tyre_load_rL", 1.0),
];

/// Plant outputs that place the body in the animation's world frame.
pub const CG_X: &str = "cg_x";
pub const CG_LATERAL_SPEED: &str = "cg_lateral_speed";

pub const DEG: f64 = 180.0 / std::f64::consts::PI;
