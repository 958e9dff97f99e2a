//! Subject scaling, as OpenSim's ScaleTool does it with manual, uniform
//! per-body factors: pelvis by hip-to-hip / 0.167 m, femurs by femur / 0.3958 m,
//! tibias by leg / 0.430 m; talus, calcaneus and toes unscaled.
//!
//! What scales with what (OpenSim `Model::scale`): a joint's parent offset
//! and its coordinate-dependent translation scale with the parent body (so the
//! knee translation, which defines the femur length, scales with the femur);
//! path points, fixed or moving, scale with the body they are fixed in (the
//! quadriceps' moving insertions with the tibia); conditional ranges do not
//! change; segment masses scale with body mass (mass distribution preserved).

use super::{Model, ModelError, PointKind, Segment};
use nalgebra::{Isometry3, Translation3};
use serde::{Deserialize, Serialize};

/// Hip-joint-centre to hip-joint-centre, hip to knee centre (at knee_angle 0),
/// knee to ankle centre; metres.
#[derive(Copy, Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct SegmentLengths {
    /// 0.0835 to 0.334 m.
    #[schema(example = 0.167, minimum = 0.0835, maximum = 0.334)]
    pub hip_to_hip_m: f64,
    /// 0.1979 to 0.7916 m.
    #[schema(example = 0.3958, minimum = 0.1979, maximum = 0.7916)]
    pub femur_m: f64,
    /// 0.215 to 0.86 m.
    #[schema(example = 0.43, minimum = 0.215, maximum = 0.86)]
    pub leg_m: f64,
}

/// gait2392's own dimensions, the denominators of the scale factors.
pub const BASELINE: SegmentLengths = SegmentLengths { hip_to_hip_m: 0.167, femur_m: 0.3958, leg_m: 0.430 };

/// Accepted subject dimensions: 0.5 to 2 times the baseline.
pub const SCALE_RANGE: (f64, f64) = (0.5, 2.0);

impl SegmentLengths {
    /// Checks each length is finite and within [`SCALE_RANGE`] of the baseline; the error names the field.
    pub fn validate(&self, prefix: &str) -> Result<(), ModelError> {
        for (name, v, base) in [
            ("hip_to_hip_m", self.hip_to_hip_m, BASELINE.hip_to_hip_m),
            ("femur_m", self.femur_m, BASELINE.femur_m),
            ("leg_m", self.leg_m, BASELINE.leg_m),
        ] {
            let field = format!("{prefix}{name}");
            if !v.is_finite() {
                return Err(ModelError::Invalid { field, reason: "must be a finite number".into() });
            }
            if v <= 0.0 {
                return Err(ModelError::Invalid { field, reason: format!("must be positive, got {v}") });
            }
            let (lo, hi) = (SCALE_RANGE.0 * base, SCALE_RANGE.1 * base);
            if v < lo || v > hi {
                return Err(ModelError::Invalid { field, reason: format!("{v} m is outside {lo:.4} to {hi:.4} m (0.5 to 2 times the model's {base} m)") });
            }
        }
        Ok(())
    }
}

impl Model {
    /// A new model scaled to `lengths` and, if given, to a body mass (kg).
    /// `self` is untouched; factors are relative to `self.segments`, so scaling composes.
    pub fn scaled(&self, lengths: &SegmentLengths, body_mass_kg: Option<f64>) -> Result<Model, ModelError> {
        lengths.validate("segment_lengths.")?;
        if let Some(m) = body_mass_kg {
            if !(m.is_finite() && m > 0.0) {
                return Err(ModelError::Invalid { field: "mass_kg".into(), reason: format!("must be a positive finite number, got {m}") });
            }
        }
        let factor = |s: Segment| match s {
            Segment::Pelvis => lengths.hip_to_hip_m / self.segments.hip_to_hip_m,
            Segment::Femur => lengths.femur_m / self.segments.femur_m,
            Segment::Tibia => lengths.leg_m / self.segments.leg_m,
            Segment::Unscaled => 1.0,
        };
        let mass_ratio = body_mass_kg.map(|m| m / self.body_mass_kg).unwrap_or(1.0);
        let mut out = self.clone();
        let body_factor: Vec<f64> = self.bodies.iter().map(|b| factor(b.segment)).collect();
        for (b, s) in out.bodies.iter_mut().zip(&body_factor) {
            b.mass_kg *= mass_ratio;
            b.com_m *= *s;
            b.inertia *= mass_ratio * s * s;
        }
        for j in out.joints.iter_mut() {
            let s = body_factor[j.parent.0 as usize];
            if let Some(sp) = j.spatial.as_mut() {
                // OpenSim scales a joint's parent offset and translations with the parent, its child offset with the child.
                sp.parent_offset.translation = Translation3::from(sp.parent_offset.translation.vector * s);
                for a in sp.translations.iter_mut() {
                    a.function = a.function.scaled(s);
                }
                let c = body_factor[j.child.0 as usize];
                let offset = sp.child_in_joint.inverse();
                sp.child_in_joint = Isometry3::from_parts(Translation3::from(offset.translation.vector * c), offset.rotation).inverse();
            }
            j.origin.translation = Translation3::from(j.origin.translation.vector * s);
            if let Some(c) = j.coupled.as_mut() {
                for f in c.functions.iter_mut() {
                    *f = f.scaled(s);
                }
            }
        }
        // OpenSim scales a cylinder's offset with its body, its radius with the mean
        // of the factors across its axis and its length with the factor along it: all s here.
        for w in out.wraps.iter_mut() {
            let s = body_factor[w.body.0 as usize];
            w.frame.translation = Translation3::from(w.frame.translation.vector * s);
            w.radius_m *= s;
            w.length_m *= s;
        }
        for m in out.muscles.iter_mut() {
            for e in m.elements.iter_mut() {
                for p in e.path.iter_mut() {
                    let s = body_factor[p.body.0 as usize];
                    match &mut p.kind {
                        PointKind::Fixed { location_m } | PointKind::Conditional { location_m, .. } => *location_m *= s,
                        PointKind::Moving { functions, .. } => {
                            for f in functions.iter_mut() {
                                *f = f.scaled(s);
                            }
                        }
                    }
                }
            }
        }
        out.segments = *lengths;
        if let Some(m) = body_mass_kg {
            out.body_mass_kg = m;
        }
        Ok(out)
    }

    /// Total mass of the modelled segments (pelvis and legs), kg.
    pub fn segment_mass_kg(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass_kg).sum()
    }
}

// Request structs are read from JSON objects only (see `input::ObjectsOnly`).
crate::objects_only!(SegmentLengths);
