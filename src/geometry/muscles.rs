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
use crate::model::{BodyId, Element, Model, PointKind, Side, N_COORD};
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

/// A point of an element's current path (OpenSim's currentPath): an active
/// path point or a wrap surface's tangent point.
#[derive(Copy, Clone, Debug)]
pub struct CurrentPoint {
    pub body: BodyId,
    pub world: Point3<f64>,
    /// Where a tangent point is now; `world` is where OpenSim's lengths see it (see `wrap::apply`).
    pub fresh: Point3<f64>,
    /// World velocity of the point within its body per coordinate rate (a moving point's own functions).
    pub local_rate: [Vector3<f64>; N_COORD],
    /// Index into the element's path; `usize::MAX` for a tangent point.
    pub source: usize,
    /// Index into the element's wraps, for a tangent point.
    pub wrap: Option<usize>,
    /// For a wrap's second tangent point: the length over the surface from the first, m.
    pub arc_m: f64,
}

/// The current path of `e` at posture q into `out`: the active points, then the
/// wrap surfaces' tangent points. Requires `forward_kinematics` for the element's side.
pub fn current_path(model: &Model, frames: &[Isometry3<f64>], e: &Element, q: &LegPosture, out: &mut Vec<CurrentPoint>) {
    out.clear();
    for (source, p) in e.path.iter().enumerate().filter(|(_, p)| is_active(&p.kind, q)) {
        let frame = frames[p.body.0 as usize];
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
        out.push(CurrentPoint { body: p.body, world, fresh: world, local_rate, source, wrap: None, arc_m: 0.0 });
    }
    if !e.wraps.is_empty() {
        super::wrap::apply(model, frames, e, out);
    }
}

/// Length of one element and dL/dq for the six coordinates.
///
/// Where both ends of a path segment ride on bodies that coordinate k moves
/// alike (the same rigid motion), it cannot change the segment's length: that term is exactly
/// zero rather than the ~1e-17 m a cross product would leave, so a muscle
/// has an exact zero moment arm about every joint it does not cross. The arc
/// over a wrap surface rides on the surface's body, as OpenSim's tangent points do.
fn element_length(model: &Model, ws: &mut Workspace, e: &Element, q: &LegPosture) -> (f64, [f64; N_COORD]) {
    let mut path = std::mem::take(&mut ws.path);
    current_path(model, &ws.frames, e, q, &mut path);
    ws.point_rates.clear();
    // OpenSim applies the tension at a tangent point's current location but takes
    // the segments' directions from the ground positions it cached (`world`); the
    // two differ only on paths over several wrap surfaces (see `wrap::apply`).
    for p in &path {
        let r = point_rates(model, ws, p.body, &p.fresh);
        ws.point_rates.push(r);
    }
    let mut length = 0.0;
    let mut dl = [0.0; N_COORD];
    for i in 1..path.len() {
        let (pa, pb) = (&path[i - 1], &path[i]);
        if pa.wrap.is_some() && pa.wrap == pb.wrap {
            length += pb.arc_m;
            continue;
        }
        let seg = pb.world - pa.world;
        let l = seg.norm();
        length += l;
        if l == 0.0 {
            continue;
        }
        let cached = pa.fresh != pa.world || pb.fresh != pb.world;
        // OpenSim applies no tension to a segment whose ends share a body; with a
        // cached tangent point such a segment would otherwise do work.
        if cached && pa.body == pb.body {
            continue;
        }
        let u = seg / l;
        let (a, b) = (pa.body.0 as usize, pb.body.0 as usize);
        let (ma, mb) = (model.coordinate_mask[a], model.coordinate_mask[b]);
        for k in 0..N_COORD {
            let mut rel = pb.local_rate[k] - pa.local_rate[k];
            // Not with a cached tangent point: its segment's direction is not that of
            // the points the tension is applied at, so a rigid motion of both ends does
            // work (OpenSim's small hip moment arms of the gastrocnemii).
            if ma & mb & (1 << k) == 0 || ws.rates[a][k] != ws.rates[b][k] || cached {
                rel += ws.point_rates[i][k] - ws.point_rates[i - 1][k];
            }
            dl[k] += u.dot(&rel);
        }
    }
    ws.path = path;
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

