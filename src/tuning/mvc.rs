//! The six MVC tests of the study (dissertation section 3.2.3, Figure 3-2,
//! Table 3-5) as load cases on the right leg.
//!
//! Posture: the subject sits on the horizontal seat with the torso on the
//! 100-degree seatback, so the pelvis has the braking conventions' tilt
//! (`conventions::pelvis_pose(SEATBACK_DEG)`, pelvis_tilt +10 deg). The
//! thigh-torso angle is 90 deg, which the seed mapping `hip_flexion = 180 - hip`
//! turns into hip_flexion 90 deg; with the pelvis tilted back by 10 deg the
//! thigh then points about 10 deg above the horizontal (the study says the
//! seat is horizontal and does not give the thigh's own angle; we keep the
//! torso-thigh angle, which the study does give). Knee 90 deg (knee_angle
//! -90), no thigh splay (hip_adduction 0), hip_rotation 0. The study does not
//! give the ankle angle in the MVC tests: we take it neutral (ankle_angle 0,
//! foot at 90 deg to the shank), subtalar 0.
//!
//! Loads: the peak force of Table 3-5 acts through the belt on the segment,
//! opposing what the subject does (the belt is anchored to the rig), at a
//! point on the segment's joint-to-joint line, a fraction of the segment
//! length from the proximal joint ([`BeltPositions`], default 0.9):
//!
//! | test | body | belt force on the leg (world) |
//! |---|---|---|
//! | knee_extension | tibia, knee->ankle | backward, -X |
//! | knee_flexion   | tibia, knee->ankle | forward, +X |
//! | hip_extension  | femur, hip->knee   | up, +Y |
//! | hip_flexion    | femur, hip->knee   | down, -Y |
//! | hip_adduction  | femur, hip->knee   | outward (right leg), +Z |
//! | hip_abduction  | femur, hip->knee   | inward (right leg), -Z |
//!
//! The rig and the instructions ("without abducting/adducting or
//! extending/flexing the hip", ...) hold what a test does not measure; those
//! coordinates are free supports: knee tests hip_flexion, hip_adduction,
//! hip_rotation; hip flexion/extension hip_adduction, hip_rotation; hip
//! ab/adduction hip_flexion, hip_rotation. Knee, ankle and subtalar are always
//! the muscles'. Gravity is on (the leg's own weight).
//!
//! The seat (the same rigid seat as the braking tests): the push-only contact under
//! the thigh of the braking tasks ([`seat`]) acts in the hip extension test, where
//! the subject presses the thigh down towards it. In the hip flexion test the thigh
//! lifts against the belt, off the seat; a seat force there would be the belt's own
//! reaction, not the subject's effort, and min/max would let it carry the whole belt
//! load (`tests/tuning.rs` shows the activation falling to zero), so it is left out.
//! In the knee and ab/adduction tests hip_flexion is already a free support, so a
//! seat would add nothing.

use crate::geometry::statics::{generalized_forces, Load};
use crate::geometry::{forward_kinematics, LegPosture, Workspace};
use crate::model::{BodyId, Model, Side, N_COORD};
use crate::recruit::Criterion;
use crate::subjects::MvcTest;
use crate::tasks::conventions::{pelvis_pose, SEATBACK_DEG};
use crate::tasks::{LegCase, LoadCase};
use nalgebra::{Point3, Vector3};

/// MVC posture in model coordinates, degrees (LEG_COORDINATES order).
pub const MVC_POSTURE_DEG: [f64; N_COORD] = [90.0, 0.0, 0.0, -90.0, 0.0, 0.0];

/// Default belt position, fraction of the segment length from the proximal joint.
/// "Above the ankle" and "near the knee": 0.9 of the way down the segment.
pub const DEFAULT_BELT_FRACTION: f64 = 0.9;

/// Accepted range of a belt fraction.
pub const BELT_FRACTION_RANGE: (f64, f64) = (0.3, 1.0);

/// Where the belts sit, as fractions of the segment's joint-to-joint line from the proximal joint.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct BeltPositions {
    /// Knee tests: along the tibia from the knee centre (0) to the ankle centre (1).
    pub tibia: f64,
    /// Hip tests: along the femur from the hip centre (0) to the knee centre (1).
    pub femur: f64,
}

impl Default for BeltPositions {
    fn default() -> Self {
        BeltPositions { tibia: DEFAULT_BELT_FRACTION, femur: DEFAULT_BELT_FRACTION }
    }
}

/// The belt of one test on the right leg: body, point in the body frame, unit force direction (world).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Belt {
    pub body: BodyId,
    pub point_m: Vector3<f64>,
    pub direction: Vector3<f64>,
}

pub fn posture() -> LegPosture {
    LegPosture::from_degrees(MVC_POSTURE_DEG)
}

/// Coordinates the rig holds in a test (indices into LEG_COORDINATES).
pub fn supports(test: MvcTest) -> Vec<usize> {
    match test {
        MvcTest::KneeExtension | MvcTest::KneeFlexion => vec![0, 1, 2],
        MvcTest::HipExtension | MvcTest::HipFlexion => vec![1, 2],
        MvcTest::HipAbduction | MvcTest::HipAdduction => vec![0, 2],
    }
}

/// Direction of the belt force on the right leg, world frame.
pub fn direction(test: MvcTest) -> Vector3<f64> {
    match test {
        MvcTest::KneeExtension => -Vector3::x(),
        MvcTest::KneeFlexion => Vector3::x(),
        MvcTest::HipExtension => Vector3::y(),
        MvcTest::HipFlexion => -Vector3::y(),
        MvcTest::HipAdduction => Vector3::z(),
        MvcTest::HipAbduction => -Vector3::z(),
    }
}

/// The belt of `test` on the right leg of `model` (scaled to the subject), in the MVC posture.
pub fn belt(model: &Model, ws: &mut Workspace, test: MvcTest, at: &BeltPositions) -> Belt {
    let side = Side::Right;
    forward_kinematics(model, ws, side, &posture(), &pelvis_pose(SEATBACK_DEG));
    let (hip, knee, ankle) = (ws.centres[0], ws.centres[3], ws.centres[4]);
    let (name, p) = match test {
        MvcTest::KneeExtension | MvcTest::KneeFlexion => ("tibia", knee + (ankle - knee) * at.tibia),
        _ => ("femur", hip + (knee - hip) * at.femur),
    };
    let body = model.body_id(&format!("{name}{}", side.suffix())).expect("the model has femur and tibia");
    let local: Point3<f64> = ws.frames[body.0 as usize].inverse_transform_point(&p);
    Belt { body, point_m: local.coords, direction: direction(test) }
}

/// The seat contact of a test (see the module notes): the tasks' default seat in hip extension.
pub fn seat(test: MvcTest) -> Option<crate::tasks::loadcase::SeatContact> {
    match test {
        MvcTest::HipExtension => Some(crate::tasks::loadcase::SeatContact { femur_fraction: crate::tasks::request::DEFAULT_SEAT_POINT_FRACTION, friction: 0.0 }),
        _ => None,
    }
}

/// The load case of one MVC test: the subject's Table 3-5 force `force_n` through the belt,
/// baseline or given strengths (Table A1 order), min/max recruitment, gravity on.
pub fn load_case(model: &Model, ws: &mut Workspace, test: MvcTest, force_n: f64, strengths: Vec<f64>, at: &BeltPositions) -> LoadCase {
    let b = belt(model, ws, test, at);
    let load = Load { body: b.body, point_m: b.point_m, force_n: b.direction * force_n, moment_nm: Vector3::zeros() };
    LoadCase {
        pelvis: pelvis_pose(SEATBACK_DEG),
        gravity: true,
        criterion: Criterion::MinMax,
        legs: vec![LegCase { side: Side::Right, posture: posture(), loads: vec![load], supports: supports(test), plate: None, seat: seat(test), strengths, lower: None, upper: None, emg: None }],
    }
}

/// The generalized forces the muscles and supports must produce, d = -Q (N m per coordinate), of one leg of a case.
pub fn demand(model: &Model, ws: &mut Workspace, case: &LoadCase, leg: usize) -> [f64; N_COORD] {
    let l = &case.legs[leg];
    forward_kinematics(model, ws, l.side, &l.posture, &case.pelvis);
    generalized_forces(model, ws, l.side, &l.loads, case.gravity).map(|q| -q)
}
