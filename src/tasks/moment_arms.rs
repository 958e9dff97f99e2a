//! Muscle lengths and moment arms at postures: the request and response of
//! `legforce moment-arms`. Lengths in m; moment arms in m, r = -dL/dq (OpenSim's
//! `computeMomentArm`), per coordinate with OpenSim's signs.

use super::conventions::SeedPosture;
use super::request::{leg_postures, ModelConvention, ModelPosture, ModelPostures, Posture};
use crate::subjects::Segments;
use super::response::CoordinateValues;
use crate::geometry::{muscle_geometry, LegPosture, Workspace};
use crate::input::{nested, nested_message, FieldError};
use crate::model::{Model, SegmentLengths, Side, LEG_COORDINATES};
use indexmap::IndexMap;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

/// Segment lengths in metres (`hip_to_hip_m`, `femur_m`, `leg_m`) or in
/// centimetres (`hip_to_hip_cm`, `femur_cm`, `leg_cm`, as a subject gives them).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, ToSchema)]
#[serde(untagged)]
pub enum SegmentLengthsInput {
    Metres(SegmentLengths),
    Centimetres(Segments),
}

impl<'de> Deserialize<'de> for SegmentLengthsInput {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Value::deserialize(d)?;
        let Some(o) = v.as_object() else { return Err(D::Error::custom("must be an object of three segment lengths")) };
        let cm = o.keys().any(|k| k.ends_with("_cm"));
        let m = o.keys().any(|k| k.ends_with("_m"));
        match (m, cm) {
            (true, true) => Err(D::Error::custom("give the three lengths all in metres (_m) or all in centimetres (_cm)")),
            (false, true) => nested(v).map(SegmentLengthsInput::Centimetres),
            _ => nested(v).map(SegmentLengthsInput::Metres),
        }
    }
}

/// A posture of the leg: the model's coordinates (no `convention`), or the
/// study's angles with `"convention":"seed"`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, ToSchema)]
#[serde(untagged)]
pub enum PostureItem {
    Model(ModelPosture),
    Seed(SeedPosture),
}

impl<'de> Deserialize<'de> for PostureItem {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Value::deserialize(d)?;
        match v.get("convention") {
            None => nested(v).map(PostureItem::Model),
            Some(c) if c == "seed" => nested(v).map(PostureItem::Seed),
            Some(_) => Err(D::Error::custom(nested_message("convention", "must be \"seed\", or left out for the model's coordinates"))),
        }
    }
}

/// Muscle lengths and moment arms of one leg at one or more postures,
/// optionally on the model scaled to the segment lengths.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct MomentArmRequest {
    pub side: Side,
    /// Absent: the unscaled model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub segment_lengths: Option<SegmentLengthsInput>,
    #[schema(min_items = 1)]
    pub postures: Vec<PostureItem>,
}

/// One posture's geometry, muscles in Table A1 order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct MomentArmResult {
    /// Per muscle: the muscle-tendon path length, m.
    pub length_m: IndexMap<String, f64>,
    /// Per muscle, per coordinate: the moment arm, m.
    pub moment_arm_m: IndexMap<String, CoordinateValues>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct MomentArmResponse {
    /// The 35 Table A1 muscles, in order.
    pub muscles: Vec<String>,
    /// The six coordinates, in order.
    pub coordinates: Vec<String>,
    /// One per posture, in the request's order.
    pub results: Vec<MomentArmResult>,
}

impl MomentArmRequest {
    /// The ranges: segment lengths, and each posture within the model's coordinate ranges.
    fn checked(&self, model: &Model) -> Result<(Option<SegmentLengths>, Vec<LegPosture>), FieldError> {
        let segments = match &self.segment_lengths {
            None => None,
            Some(SegmentLengthsInput::Metres(m)) => {
                m.validate("segment_lengths.")?;
                Some(*m)
            }
            Some(SegmentLengthsInput::Centimetres(c)) => {
                c.validate("segment_lengths")?;
                Some(c.metres())
            }
        };
        if self.postures.is_empty() {
            return Err(FieldError::new("postures", "must list at least one posture"));
        }
        let mut postures = Vec::with_capacity(self.postures.len());
        for (i, p) in self.postures.iter().enumerate() {
            let field = format!("postures[{i}]");
            let posture = match p {
                PostureItem::Model(m) => Posture::Model(ModelPostures { convention: ModelConvention::Model, right: Some(*m), left: Some(*m) }),
                PostureItem::Seed(s) => {
                    s.validate(&field)?;
                    Posture::Seed(*s)
                }
            };
            // A model posture's fields are named without the side (`postures[0].knee_angle`).
            let q = leg_postures(&posture, model, &[self.side], &field).map_err(|mut e| {
                e.field = e.field.replace(&format!("{field}.right."), &format!("{field}.")).replace(&format!("{field}.left."), &format!("{field}."));
                e
            })?;
            postures.push(q[0]);
        }
        Ok((segments, postures))
    }

    /// The postures as the model's coordinates of `side`, degrees (OpenSim's signs), checked as [`Self::compute`] checks them.
    pub fn model_postures_deg(&self, model: &Model) -> Result<Vec<[f64; 6]>, FieldError> {
        Ok(self.checked(model)?.1.iter().map(|q| q.0.map(f64::to_degrees)).collect())
    }

    pub fn compute(&self, model: &Model) -> Result<MomentArmResponse, FieldError> {
        let (segments, postures) = self.checked(model)?;
        let scaled;
        let m = match &segments {
            Some(s) => {
                scaled = model.scaled(s, None)?;
                &scaled
            }
            None => model,
        };
        let mut ws = Workspace::new(m);
        let results = postures
            .iter()
            .map(|q| {
                let g = muscle_geometry(m, &mut ws, self.side, q);
                let length_m = m.muscle_names.iter().enumerate().map(|(i, n)| (n.clone(), g.lengths[i])).collect();
                let moment_arm_m = m
                    .muscle_names
                    .iter()
                    .enumerate()
                    .map(|(i, n)| {
                        let row: Vec<f64> = (0..LEG_COORDINATES.len()).map(|k| g.moment_arms[(i, k)]).collect();
                        (n.clone(), CoordinateValues::from(&row))
                    })
                    .collect();
                MomentArmResult { length_m, moment_arm_m }
            })
            .collect();
        Ok(MomentArmResponse { muscles: m.muscle_names.clone(), coordinates: LEG_COORDINATES.map(String::from).to_vec(), results })
    }
}

// Request structs are read from JSON objects only (see `input::ObjectsOnly`).
crate::objects_only!(MomentArmRequest);
