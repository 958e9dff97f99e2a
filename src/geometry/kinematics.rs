//! Forward kinematics of one leg with the pelvis at a given pose.

use super::workspace::BodyRate;
use super::Workspace;
use crate::model::{Model, ModelError, Side, LEG_COORDINATES, N_COORD};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

/// The six coordinates of a leg, radians, in [`LEG_COORDINATES`] order (OpenSim signs).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct LegPosture(pub [f64; N_COORD]);

impl LegPosture {
    pub fn from_degrees(deg: [f64; N_COORD]) -> LegPosture {
        LegPosture(deg.map(f64::to_radians))
    }

    /// Checks every coordinate is finite and within its OpenSim range; the error names it.
    pub fn validate(&self, model: &Model, side: Side, prefix: &str) -> Result<(), ModelError> {
        for (k, q) in self.0.iter().enumerate() {
            let field = format!("{prefix}{}", LEG_COORDINATES[k]);
            if !q.is_finite() {
                return Err(ModelError::Invalid { field, reason: "must be a finite number".into() });
            }
            let (lo, hi) = model.coordinate_range_rad(crate::model::CoordinateId { side, index: k });
            // The .osim gives ranges to 8 digits in radians (-2.0943951 for -120 deg):
            // a 1e-6 deg margin accepts the limit as a user writes it in degrees.
            let (qd, lod, hid) = (q.to_degrees(), lo.to_degrees(), hi.to_degrees());
            if qd < lod - 1e-6 || qd > hid + 1e-6 {
                return Err(ModelError::Invalid { field, reason: format!("{qd:.3} deg is outside the model range {lod:.3} to {hid:.3} deg") });
            }
        }
        Ok(())
    }
}

/// Poses every body of `side` in the world, with the pelvis at `pelvis`,
/// and records each coordinate's world axis, centre and translation rate
/// (of the joint that owns it) and every body's motion per coordinate rate.
pub fn forward_kinematics(model: &Model, ws: &mut Workspace, side: Side, q: &LegPosture, pelvis: &Isometry3<f64>) {
    let leg = model.leg(side);
    ws.frames[model.root.0 as usize] = *pelvis;
    ws.rates[model.root.0 as usize] = [BodyRate::default(); N_COORD];
    ws.translation_rates = [Vector3::zeros(); N_COORD];
    for &ji in &leg.joints {
        let j = &model.joints[ji];
        let parent = ws.frames[j.parent.0 as usize];
        let mut rates = ws.rates[j.parent.0 as usize];
        if let Some(s) = &j.spatial {
            let offset = parent * s.parent_offset;
            let joint_frame = offset * s.motion(&q.0);
            let centre = Point3::from(joint_frame.translation.vector);
            // Angular velocity of the joint frame per coordinate: each rotation's axis
            // in the frame after the rotations before it, times the function's slope.
            let mut r = offset.rotation;
            for a in &s.rotations {
                if let Some(c) = a.coordinate.filter(|_| !a.function.is_constant()) {
                    let rate = &mut rates[c.index];
                    rate.omega += r * a.axis.into_inner() * a.function.derivative(q.0[c.index]);
                    rate.centre = centre;
                }
                r *= UnitQuaternion::from_axis_angle(&a.axis, a.function.value(a.coordinate.map_or(0.0, |c| q.0[c.index])));
            }
            for a in &s.translations {
                if let Some(c) = a.coordinate.filter(|_| !a.function.is_constant()) {
                    rates[c.index].translation += offset.rotation * a.axis.into_inner() * a.function.derivative(q.0[c.index]);
                    rates[c.index].centre = centre;
                }
            }
            for &(c, _) in &s.own {
                ws.axes[c.index] = rates[c.index].omega;
                ws.centres[c.index] = centre;
                ws.translation_rates[c.index] = rates[c.index].translation;
            }
            ws.frames[j.child.0 as usize] = joint_frame * s.child_in_joint;
            ws.rates[j.child.0 as usize] = rates;
            continue;
        }
        let mut origin = j.origin;
        if let Some(c) = &j.coupled {
            let qc = q.0[c.coordinate.index];
            let shift = c.value(qc) - c.value(0.0);
            origin.translation = Translation3::from(origin.translation.vector + origin.rotation * shift);
            ws.translation_rates[c.coordinate.index] = parent.rotation * (origin.rotation * c.derivative(qc));
            rates[c.coordinate.index].translation = ws.translation_rates[c.coordinate.index];
        }
        let joint_frame = parent * origin;
        let child = match (j.axis, j.coordinate) {
            (Some(axis), Some(c)) => {
                ws.axes[c.index] = joint_frame.rotation * axis.into_inner();
                ws.centres[c.index] = Point3::from(joint_frame.translation.vector);
                rates[c.index].omega = ws.axes[c.index];
                rates[c.index].centre = ws.centres[c.index];
                joint_frame * UnitQuaternion::from_axis_angle(&axis, q.0[c.index])
            }
            _ => joint_frame,
        };
        ws.frames[j.child.0 as usize] = child;
        ws.rates[j.child.0 as usize] = rates;
    }
    ws.side = Some(side);
}

/// World velocity of a point fixed in `body` per unit rate of each coordinate, m/rad.
/// Zero for coordinates that do not move the body. Requires `forward_kinematics` for the body's side.
pub fn point_rates(model: &Model, ws: &Workspace, body: crate::model::BodyId, p: &Point3<f64>) -> [Vector3<f64>; N_COORD] {
    let mask = model.coordinate_mask[body.0 as usize];
    let rates = &ws.rates[body.0 as usize];
    let mut out = [Vector3::zeros(); N_COORD];
    for (k, o) in out.iter_mut().enumerate() {
        if mask & (1 << k) != 0 {
            *o = rates[k].at(p);
        }
    }
    out
}
