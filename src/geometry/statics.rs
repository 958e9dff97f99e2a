//! Statics of one leg with the pelvis fixed: the generalized forces of
//! external loads and gravity (Jacobian transpose), and the joint reaction
//! forces once the muscle forces are known (Newton's law on each distal
//! subtree).
//!
//! World frame: OpenSim's ground, X forward, Y up, Z right; gravity along -Y.

use super::kinematics::point_rates;
use super::Workspace;
use crate::model::{BodyId, Model, Side, N_COORD};
use nalgebra::{Point3, Vector3};

/// Standard gravity, m/s^2, along world -Y.
pub const GRAVITY_M_S2: f64 = 9.80665;

pub fn gravity() -> Vector3<f64> {
    Vector3::new(0.0, -GRAVITY_M_S2, 0.0)
}

/// A force and a moment applied at a point fixed in a body.
#[derive(Clone, Debug, PartialEq)]
pub struct Load {
    pub body: BodyId,
    /// Application point in the body frame, m.
    pub point_m: Vector3<f64>,
    /// Force on the body, world frame, N.
    pub force_n: Vector3<f64>,
    /// Free moment on the body, world frame, N m.
    pub moment_nm: Vector3<f64>,
}

/// Generalized forces Q (N m per coordinate, OpenSim signs) that the loads and
/// the leg segments' weight exert on the six coordinates of `side`.
/// The muscles must produce d = -Q. Requires `forward_kinematics` for `side`.
pub fn generalized_forces(model: &Model, ws: &Workspace, side: Side, loads: &[Load], with_gravity: bool) -> [f64; N_COORD] {
    debug_assert_eq!(ws.side, Some(side));
    let mut q = [0.0; N_COORD];
    let mut add = |body: BodyId, p_world: Point3<f64>, f: &Vector3<f64>, m: &Vector3<f64>| {
        let mask = model.coordinate_mask[body.0 as usize];
        let rates = point_rates(model, ws, body, &p_world);
        for k in 0..N_COORD {
            if mask & (1 << k) != 0 {
                q[k] += rates[k].dot(f) + ws.rates[body.0 as usize][k].omega.dot(m);
            }
        }
    };
    for l in loads {
        let p = ws.frames[l.body.0 as usize] * Point3::from(l.point_m);
        add(l.body, p, &l.force_n, &l.moment_nm);
    }
    if with_gravity {
        for &b in &model.leg(side).bodies {
            let body = model.body(b);
            if body.mass_kg > 0.0 {
                let p = ws.frames[b.0 as usize] * Point3::from(body.com_m);
                add(b, p, &(gravity() * body.mass_kg), &Vector3::zeros());
            }
        }
    }
    q
}

/// Resultant joint forces, world frame, N: what the proximal segment exerts on the distal one.
#[derive(Clone, Debug, PartialEq)]
pub struct JointReactions {
    pub hip: Vector3<f64>,
    pub knee: Vector3<f64>,
    pub ankle: Vector3<f64>,
}

/// The distal subtree of each joint is the set of bodies its coordinate moves.
const HIP: usize = 0; // hip_flexion: the femur and everything below
const KNEE: usize = 3; // knee_angle
const ANKLE: usize = 4; // ankle_angle: talus, calcaneus, toes

/// Joint reactions from Newton's law on each distal subtree:
/// F_joint + external loads + weight + muscle pulls across the joint = 0.
/// Returns (all forces, muscle tension alone). `forces_n` are the muscle
/// forces of `side` in Table A1 order. Requires `forward_kinematics` for `side`.
pub fn joint_reactions(model: &Model, ws: &Workspace, side: Side, q: &super::LegPosture, loads: &[Load], with_gravity: bool, forces_n: &[f64]) -> (JointReactions, JointReactions) {
    let inside = |b: BodyId, k: usize| model.distal_mask[b.0 as usize] & (1 << k) != 0;
    let mut external = [Vector3::zeros(); 3];
    let mut muscular = [Vector3::zeros(); 3];
    for (j, k) in [HIP, KNEE, ANKLE].into_iter().enumerate() {
        for l in loads.iter().filter(|l| inside(l.body, k)) {
            external[j] += l.force_n;
        }
        if with_gravity {
            for &b in model.leg(side).bodies.iter().filter(|&&b| inside(b, k)) {
                external[j] += gravity() * model.body(b).mass_kg;
            }
        }
    }
    for (row, &mi) in model.leg(side).muscles.iter().enumerate() {
        let f = forces_n[row];
        if f == 0.0 {
            continue;
        }
        for e in &model.muscles[mi].elements {
            let pts = active_points(model, ws, e, q);
            for w in pts.windows(2) {
                let ((ba, pa), (bb, pb)) = (w[0], w[1]);
                for (j, k) in [HIP, KNEE, ANKLE].into_iter().enumerate() {
                    // The muscle pulls its inside attachment towards the outside one.
                    let pull = match (inside(ba, k), inside(bb, k)) {
                        (false, true) => (pa - pb).normalize(),
                        (true, false) => (pb - pa).normalize(),
                        _ => continue,
                    };
                    muscular[j] += pull * (f * e.share);
                }
            }
        }
    }
    let total = |j: usize| -(external[j] + muscular[j]);
    let muscle = |j: usize| -muscular[j];
    (
        JointReactions { hip: total(0), knee: total(1), ankle: total(2) },
        JointReactions { hip: muscle(0), knee: muscle(1), ankle: muscle(2) },
    )
}

/// World positions of an element's current path (active points and wrap
/// tangent points), with their bodies.
pub fn active_points(model: &Model, ws: &Workspace, e: &crate::model::Element, q: &super::LegPosture) -> Vec<(BodyId, Point3<f64>)> {
    let mut path = Vec::with_capacity(e.path.len() + 2 * e.wraps.len());
    super::muscles::current_path(model, &ws.frames, e, q, &mut path);
    path.iter().map(|p| (p.body, p.world)).collect()
}
