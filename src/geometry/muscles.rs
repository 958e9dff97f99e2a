//! Muscle path lengths and moment arms.
//!
//! The moment arm of a muscle about coordinate q is r = -dL/dq (OpenSim's
//! sign: positive when the muscle's tension drives q positive), computed
//! analytically with the active point set held fixed, as OpenSim's
//! MomentArmSolver does: each path point's world velocity per unit dq,
//! through the joint rotations, the knee's coupled translation and the
//! moving insertion points' own functions.

use super::kinematics::{forward_kinematics, point_rates, LegPosture};
use super::Workspace;
use crate::model::{Element, Model, PointKind, Side, N_COORD};
use nalgebra::{DMatrix, Isometry3, Point3, Vector3};

/// Lengths (m) and moment arms (m, n_muscles x 6) of one leg's muscles,
/// borrowed from the workspace.
pub struct MuscleGeometry<'w> {
    pub lengths: &'w [f64],
    pub moment_arms: &'w DMatrix<f64>,
}

/// Lengths and moment arms of the 35 muscles of `side` at posture `q`.
/// A muscle of several elements gets the strength-weighted mean of its
/// elements (the moment per newton of muscle force).
pub fn muscle_geometry<'w>(model: &Model, ws: &'w mut Workspace, side: Side, q: &LegPosture) -> MuscleGeometry<'w> {
    forward_kinematics(model, ws, side, q, &Isometry3::identity());
    muscle_geometry_at_current_pose(model, ws, side, q)
}

/// As [`muscle_geometry`], reusing the kinematics already in `ws` for `side`
/// (any pelvis pose: lengths and moment arms do not depend on it).
pub fn muscle_geometry_at_current_pose<'w>(model: &Model, ws: &'w mut Workspace, side: Side, q: &LegPosture) -> MuscleGeometry<'w> {
    debug_assert_eq!(ws.side, Some(side));
    let leg = model.leg(side);
    for (row, &mi) in leg.muscles.iter().enumerate() {
        let mut length = 0.0;
        let mut rate = [0.0; N_COORD];
        for e in &model.muscles[mi].elements {
            let (l, dl) = element_length(model, ws, e, q);
            length += e.share * l;
            for k in 0..N_COORD {
                rate[k] += e.share * dl[k];
            }
        }
        ws.lengths[row] = length;
        for k in 0..N_COORD {
            ws.moment_arms[(row, k)] = -rate[k];
        }
    }
    MuscleGeometry { lengths: &ws.lengths, moment_arms: &ws.moment_arms }
}

/// OpenSim's ConditionalPathPoint::isActive tolerance, rad.
pub const CONDITION_TOLERANCE_RAD: f64 = 1e-5;

/// Is a path point part of the path at posture q? (OpenSim: min - 1e-5 <= q <= max + 1e-5.)
pub fn is_active(kind: &PointKind, q: &LegPosture) -> bool {
    match kind {
        PointKind::Conditional { coordinate, range_rad, .. } => {
            let v = q.0[coordinate.index];
            v >= range_rad.0 - CONDITION_TOLERANCE_RAD && v <= range_rad.1 + CONDITION_TOLERANCE_RAD
        }
        _ => true,
    }
}

/// Length of one element and dL/dq for the six coordinates.
///
/// Where both ends of a path segment ride on bodies that coordinate k moves
/// alike (the same rigid motion), it cannot change the segment's length: that term is exactly
/// zero rather than the ~1e-17 m a cross product would leave, so a muscle
/// has an exact zero moment arm about every joint it does not cross.
fn element_length(model: &Model, ws: &mut Workspace, e: &Element, q: &LegPosture) -> (f64, [f64; N_COORD]) {
    ws.points.clear();
    ws.point_rates.clear();
    ws.local_rates.clear();
    ws.point_bodies.clear();
    for p in e.path.iter().filter(|p| is_active(&p.kind, q)) {
        let frame = ws.frames[p.body.0 as usize];
        let mut local_rate = [Vector3::zeros(); N_COORD];
        let local = match &p.kind {
            PointKind::Fixed { location_m } | PointKind::Conditional { location_m, .. } => *location_m,
            PointKind::Moving { coordinates, functions } => {
                // OpenSim places a moving point at its coordinate clamped to the
                // coordinate's range, but differentiates at the unclamped value.
                for axis in 0..3 {
                    let c = coordinates[axis];
                    let mut d = Vector3::zeros();
                    d[axis] = functions[axis].derivative(q.0[c.index]);
                    local_rate[c.index] += frame.rotation * d;
                }
                moving_location(model, &p.kind, q)
            }
        };
        let world = frame * Point3::from(local);
        ws.point_rates.push(point_rates(model, ws, p.body, &world));
        ws.local_rates.push(local_rate);
        ws.point_bodies.push(p.body);
        ws.points.push(world);
    }
    let mut length = 0.0;
    let mut dl = [0.0; N_COORD];
    for i in 1..ws.points.len() {
        let seg = ws.points[i] - ws.points[i - 1];
        let l = seg.norm();
        length += l;
        if l == 0.0 {
            continue;
        }
        let u = seg / l;
        let (a, b) = (ws.point_bodies[i - 1].0 as usize, ws.point_bodies[i].0 as usize);
        let (ma, mb) = (model.coordinate_mask[a], model.coordinate_mask[b]);
        for k in 0..N_COORD {
            let mut rel = ws.local_rates[i][k] - ws.local_rates[i - 1][k];
            if ma & mb & (1 << k) == 0 || ws.rates[a][k] != ws.rates[b][k] {
                rel += ws.point_rates[i][k] - ws.point_rates[i - 1][k];
            }
            dl[k] += u.dot(&rel);
        }
    }
    (length, dl)
}

/// Location of a moving point in its body frame at q (coordinate clamped to its range, as OpenSim).
pub fn moving_location(model: &Model, kind: &PointKind, q: &LegPosture) -> Vector3<f64> {
    match kind {
        PointKind::Moving { coordinates, functions } => Vector3::from_fn(|axis, _| {
            let (lo, hi) = model.coordinate_range_rad(coordinates[axis]);
            functions[axis].value(q.0[coordinates[axis].index].clamp(lo, hi))
        }),
        PointKind::Fixed { location_m } | PointKind::Conditional { location_m, .. } => *location_m,
    }
}

