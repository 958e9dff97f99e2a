//! The study's conventions for braking and bracing (dissertation sections
//! 3.2 and 4.4, Table 4-3, Appendix C), mapped onto the model.
//!
//! Posture ("seed" convention): the study measures included angles. The
//! pelvis is fixed with the torso on a seatback 100 degrees from the
//! horizontal seat, i.e. the torso line leans back 10 degrees from vertical;
//! the pelvis +Y axis is taken along that line (pelvis_tilt +10 deg, lumbar 0).
//! Then, in OpenSim's coordinates:
//!   hip_flexion   = 180 - hip        (hip: thigh against the torso line)
//!   hip_adduction =  90 - hip_abduction
//!   knee_angle    = -(180 - knee)    (knee: included angle, 180 = straight)
//!   ankle_angle   =  90 - ankle      (ankle: included shank-foot angle)
//!   hip_rotation = subtalar_angle = 0.
//!
//! Pedal ("seed" loads): the study's X, Y and Z torque are what the subject
//! exerts on the footplate in a plate frame with X forward, Y down and Z to
//! the left (torques already moved to the foot centre, equation 4-4). The
//! load on the right foot is the reaction: force (-Fx, +Fy, 0) in the world
//! frame (X forward, Y up, Z right) and moment +Mz about world +Z (toes up),
//! at the geometric centre of the foot, calcn (0.12, -0.01, 0) m. The left
//! foot is the mirror image (same X, Y, Mz; the mirror flips only Z terms).

use super::request::{SeedConvention, PEDAL_FORCE_N, PEDAL_TORQUE_NM};
use crate::geometry::statics::Load;
use crate::input::{check_range, join, FieldError};
use crate::model::{BodyId, Model, Side};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;
use nalgebra::{Isometry3, UnitQuaternion, Vector3};

/// Seatback angle from the horizontal seat, degrees (study section 3.2.1).
pub const SEATBACK_DEG: f64 = 100.0;

/// Geometric centre of the foot in the calcaneus frame, m: midway from heel to toe tip at sole level.
pub const FOOT_CENTRE_CALCN_M: [f64; 3] = [0.12, -0.01, 0.0];

/// pelvis_tilt (rotation about world +Z) that puts the pelvis +Y axis along the torso line, degrees.
pub fn pelvis_tilt_deg(seatback_deg: f64) -> f64 {
    seatback_deg - 90.0
}

pub fn pelvis_pose(seatback_deg: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Vector3::zeros().into(), UnitQuaternion::from_axis_angle(&Vector3::z_axis(), pelvis_tilt_deg(seatback_deg).to_radians()))
}

/// A posture in the study's ("seed") convention, degrees as the study prints
/// them (Appendix C, Table 4-3): the hip angle between thigh and torso line,
/// the hip abduction angle, the included knee angle (180 = straight) and the
/// included ankle angle. Ranges are the model's coordinate ranges mapped
/// through the relations above (GET /v1/model).
#[derive(Copy, Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct SeedPosture {
    pub convention: SeedConvention,
    /// Thigh to torso line, degrees (60 to 300).
    #[schema(example = 121.5, minimum = 60.0, maximum = 300.0)]
    pub hip_flexion: f64,
    /// Hip abduction angle, degrees (-30 to 210; 90 = thigh straight ahead).
    #[schema(example = 94.6, minimum = -30.0, maximum = 210.0)]
    pub hip_abduction: f64,
    /// Included knee angle, degrees (60 to 190; 180 = straight).
    #[schema(example = 144.3, minimum = 60.0, maximum = 190.0)]
    pub knee: f64,
    /// Included shank-foot angle, degrees (0 to 180; 90 = foot square to the shank).
    #[schema(example = 88.7, minimum = 0.0, maximum = 180.0)]
    pub ankle: f64,
}

/// Seed angle ranges, degrees: the embedded model's coordinate ranges mapped
/// through [`SeedPosture::to_model_deg`] (`tests/contract_ranges.rs` checks it).
pub const SEED_RANGES_DEG: [(&str, (f64, f64)); 4] =
    [("hip_flexion", (60.0, 300.0)), ("hip_abduction", (-30.0, 210.0)), ("knee", (60.0, 190.0)), ("ankle", (0.0, 180.0))];

impl SeedPosture {
    pub fn new(hip_flexion: f64, hip_abduction: f64, knee: f64, ankle: f64) -> SeedPosture {
        SeedPosture { convention: SeedConvention::Seed, hip_flexion, hip_abduction, knee, ankle }
    }

    /// Study included angles (degrees) to model coordinates (degrees), LEG_COORDINATES order.
    pub fn to_model_deg(&self) -> [f64; 6] {
        [180.0 - self.hip_flexion, 90.0 - self.hip_abduction, 0.0, -(180.0 - self.knee), 90.0 - self.ankle, 0.0]
    }

    /// The seed ranges; the model's own ranges are checked when the posture is mapped.
    pub fn validate(&self, prefix: &str) -> Result<(), FieldError> {
        for ((name, range), x) in SEED_RANGES_DEG.iter().zip([self.hip_flexion, self.hip_abduction, self.knee, self.ankle]) {
            check_range(&join(prefix, name), x, *range, "deg")?;
        }
        Ok(())
    }
}

/// Footplate loads as the study reports them (Appendix C): what the subject
/// exerts on the plate, X forward and Y down, N, and the torque about the
/// plate's Z axis at the foot centre, N m. Both forces are non-negative in this
/// convention (a subject pushes the plate; the study measured no pull), the
/// torque may have either sign. Two-foot bracing values are the plate totals.
#[derive(Copy, Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct Pedal {
    /// Fore-aft force on the plate, N (0 to 10000).
    #[serde(rename = "force_x_N")]
    #[schema(example = 603.1, minimum = 0.0, maximum = 10000.0)]
    pub force_x_n: f64,
    /// Downward force on the plate, N (0 to 10000).
    #[serde(rename = "force_y_N")]
    #[schema(example = 347.6, minimum = 0.0, maximum = 10000.0)]
    pub force_y_n: f64,
    /// Torque about the plate's Z axis at the foot centre, N m (-2000 to 2000).
    #[serde(rename = "torque_z_Nm")]
    #[schema(example = 33.6, minimum = -2000.0, maximum = 2000.0)]
    pub torque_z_nm: f64,
}

impl Pedal {
    /// The one pedal rule, for predictions, sessions and tuning alike.
    pub fn validate(&self, prefix: &str) -> Result<(), FieldError> {
        check_range(&join(prefix, "force_x_N"), self.force_x_n, PEDAL_FORCE_N, "N")?;
        check_range(&join(prefix, "force_y_N"), self.force_y_n, PEDAL_FORCE_N, "N")?;
        check_range(&join(prefix, "torque_z_Nm"), self.torque_z_nm, PEDAL_TORQUE_NM, "N m")
    }
}

/// The load on one foot when the foot carries `share` of the pedal totals.
pub fn foot_load(model: &Model, side: Side, pedal: &Pedal, share: f64) -> Load {
    Load {
        body: calcaneus(model, side),
        point_m: Vector3::from(FOOT_CENTRE_CALCN_M),
        force_n: Vector3::new(-pedal.force_x_n, pedal.force_y_n, 0.0) * share,
        moment_nm: Vector3::new(0.0, 0.0, pedal.torque_z_nm) * share,
    }
}

pub fn calcaneus(model: &Model, side: Side) -> BodyId {
    model.body_id(&format!("calcn{}", side.suffix())).expect("the model has both calcanei")
}

// Request structs are read from JSON objects only (see `input::ObjectsOnly`).
crate::objects_only!(SeedPosture, Pedal);
