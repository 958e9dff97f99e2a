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

use crate::geometry::statics::Load;
use crate::model::{BodyId, Model, Side};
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

/// Study included angles (degrees) to model coordinates (degrees), LEG_COORDINATES order.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct SeedPosture {
    pub hip_flexion: f64,
    pub hip_abduction: f64,
    pub knee: f64,
    pub ankle: f64,
}

impl SeedPosture {
    pub fn to_model_deg(&self) -> [f64; 6] {
        [180.0 - self.hip_flexion, 90.0 - self.hip_abduction, 0.0, -(180.0 - self.knee), 90.0 - self.ankle, 0.0]
    }
}

/// Footplate loads as the study reports them: what the subject exerts on the plate.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Pedal {
    pub force_x_n: f64,
    pub force_y_n: f64,
    pub torque_z_nm: f64,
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
