//! Prediction requests: one Rust type per JSON shape, shared by `legforce
//! predict` and `POST /v1/predictions`. Each type parses (serde, unknown fields
//! refused), documents itself (utoipa, the source of `openapi.yaml`) and
//! validates its ranges (`validate`, the same rule wherever the quantity
//! enters). What needs the model (coordinate ranges, building the load case)
//! is [`PredictionRequest::load_case`].
//!
//! Two shapes, told apart by their keys: a task request (`task`: the study's
//! braking or bracing, with `posture` and `pedal` in its conventions) and a
//! generic load case (`loads` at named body points). Units are in the field
//! names; angles are degrees with the sign convention the posture names.

use super::conventions::{self, Pedal, SeedPosture, SEATBACK_DEG};
use super::loadcase::{LegCase, LegEmg, LoadCase, PlateSupport, SeatContact};
use crate::geometry::statics::Load;
use crate::geometry::LegPosture;
use crate::input::{check_range, join, nested, nested_message, FieldError};
use crate::model::{Group, Model, SegmentLengths, Side, N_COORD};
use crate::recruit::Criterion;
use crate::subjects::{Segments, MODEL_MUSCLES};
use nalgebra::Vector3;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize};
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use utoipa::openapi::schema::{ObjectBuilder, Schema, SchemaType, Type};
use utoipa::openapi::{RefOr, SchemaFormat, KnownFormat};
use utoipa::{PartialSchema, ToSchema};

pub use crate::study::Task;

// ---------------------------------------------------------------------------
// Ranges: what `validate` enforces. The schema attributes below repeat them as
// literals (utoipa takes no constants); `tests/contract_ranges.rs` checks both agree.
// ---------------------------------------------------------------------------

/// Body mass, kg.
pub const MASS_KG: (f64, f64) = (20.0, 300.0);
/// Stature, cm.
pub const STATURE_CM: (f64, f64) = (100.0, 250.0);
/// Segment lengths: 0.5 to 2 times the model's baseline.
pub const SEGMENT_SCALE: (f64, f64) = crate::model::scaling::SCALE_RANGE;
/// Strength factors: above 0, at most 10.
pub const FACTOR_MAX: f64 = 10.0;
/// Pedal forces, N: non-negative in the study's convention (what the subject exerts on the plate).
pub const PEDAL_FORCE_N: (f64, f64) = (0.0, 10_000.0);
/// Pedal torque about the plate's Z axis at the foot centre, N m (either sign).
pub const PEDAL_TORQUE_NM: (f64, f64) = (-2_000.0, 2_000.0);
/// Seatback angle from the horizontal seat, degrees.
pub const SEATBACK_RANGE_DEG: (f64, f64) = (60.0, 150.0);
/// Pelvis tilt of a load case, degrees.
pub const PELVIS_TILT_DEG: (f64, f64) = (-90.0, 90.0);
/// Foot centre: within this distance of the calcaneus origin, m.
pub const FOOT_CENTRE_MAX_M: f64 = 0.3;
/// A load's point: within this distance of its body's origin, m.
pub const LOAD_POINT_MAX_M: f64 = 1.0;
/// A load's force and moment magnitudes, N and N m.
pub const LOAD_FORCE_MAX_N: f64 = 20_000.0;
pub const LOAD_MOMENT_MAX_NM: f64 = 5_000.0;
/// Accepted seat friction coefficients (dimensionless).
pub const SEAT_FRICTION: (f64, f64) = (0.0, 2.0);
/// Accepted seat contact points, fraction of the hip-to-knee line.
pub const SEAT_POINT_FRACTION: (f64, f64) = (0.1, 1.0);
/// Default seat contact point: mid-thigh.
pub const DEFAULT_SEAT_POINT_FRACTION: f64 = 0.5;
/// The seat's friction coefficient when `seat_friction` is not given: frictionless.
pub const DEFAULT_SEAT_FRICTION: f64 = 0.0;

// ---------------------------------------------------------------------------
// Subject and strength
// ---------------------------------------------------------------------------

/// A subject's anthropometry, as the model scales to it: body mass, stature and
/// the three distances between joint centres (the study's Table 3-4), cm. The
/// segments must lie within 0.5 to 2 times the model's baseline (16.7, 39.58 and 43.0 cm).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct Anthropometry {
    /// Body mass, kg (20 to 300).
    #[schema(example = 74.4, minimum = 20.0, maximum = 300.0)]
    pub mass_kg: f64,
    /// Standing height, cm (100 to 250).
    #[schema(example = 178.4, minimum = 100.0, maximum = 250.0)]
    pub stature_cm: f64,
    /// Hip joint centre to hip joint centre (inter H-point distance), cm (8.35 to 33.4).
    #[schema(example = 16.7, minimum = 8.35, maximum = 33.4)]
    pub hip_to_hip_cm: f64,
    /// Hip joint centre to knee joint centre, cm (19.79 to 79.16).
    #[schema(example = 42.8, minimum = 19.79, maximum = 79.16)]
    pub femur_cm: f64,
    /// Knee joint centre to ankle joint centre, cm (21.5 to 86).
    #[schema(example = 41.2, minimum = 21.5, maximum = 86.0)]
    pub leg_cm: f64,
}

impl Anthropometry {
    /// The one rule for a subject, wherever it enters (predictions, subjects, tuning).
    pub fn validate(&self, prefix: &str) -> Result<(), FieldError> {
        check_range(&join(prefix, "mass_kg"), self.mass_kg, MASS_KG, "kg")?;
        check_range(&join(prefix, "stature_cm"), self.stature_cm, STATURE_CM, "cm")?;
        Segments { hip_to_hip_cm: self.hip_to_hip_cm, femur_cm: self.femur_cm, leg_cm: self.leg_cm }.validate(prefix)
    }

    /// The segment lengths in metres.
    pub fn segments(&self) -> SegmentLengths {
        Segments { hip_to_hip_cm: self.hip_to_hip_cm, femur_cm: self.femur_cm, leg_cm: self.leg_cm }.metres()
    }
}

/// Strength factors per Table 4-1 group; each multiplies the Table A1 strengths of
/// its group's muscles. An absent group keeps factor 1. Above 0, at most 10.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct GroupFactors {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(example = 0.6225, exclusive_minimum = 0.0, maximum = 10.0)]
    pub knee_flexors: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(example = 0.561, exclusive_minimum = 0.0, maximum = 10.0)]
    pub knee_extensors: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(example = 0.554, exclusive_minimum = 0.0, maximum = 10.0)]
    pub hip_abductors: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(example = 0.593, exclusive_minimum = 0.0, maximum = 10.0)]
    pub hip_adductors: Option<f64>,
}

impl GroupFactors {
    pub fn get(&self, g: Group) -> Option<f64> {
        match g {
            Group::KneeFlexors => self.knee_flexors,
            Group::KneeExtensors => self.knee_extensors,
            Group::HipAbductors => self.hip_abductors,
            Group::HipAdductors => self.hip_adductors,
        }
    }

    /// All four groups at the given factors.
    pub fn all(f: impl Fn(Group) -> f64) -> GroupFactors {
        GroupFactors {
            knee_flexors: Some(f(Group::KneeFlexors)),
            knee_extensors: Some(f(Group::KneeExtensors)),
            hip_abductors: Some(f(Group::HipAbductors)),
            hip_adductors: Some(f(Group::HipAdductors)),
        }
    }
}

/// Strength scaling of Table A1: group factors, then per-muscle factors on top.
/// Absent: Table A1 as printed (every factor 1). Which factors belong with this
/// model: the ones `legforce tune` or the service's strength tuning gives for the
/// subject (docs/requests.md); the study's Table 4-2 factors were tuned on AnyBody.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct Strength {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub groups: Option<GroupFactors>,
    /// Per muscle (Table A1 name, e.g. `Soleus`): a factor multiplying its group's, above 0, at most 10.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    #[schema(schema_with = muscle_factors_schema)]
    pub muscles: BTreeMap<String, f64>,
}

fn check_factor(field: &str, x: f64) -> Result<(), FieldError> {
    if !(x.is_finite() && x > 0.0 && x <= FACTOR_MAX) {
        return Err(FieldError::new(field, format!("strength factor {x} must be above 0 and at most {FACTOR_MAX}")));
    }
    Ok(())
}

fn check_muscle(field: &str, name: &str) -> Result<(), FieldError> {
    if MODEL_MUSCLES.contains(&name) {
        Ok(())
    } else {
        Err(FieldError::new(field, "unknown muscle (expected a Table A1 name, e.g. Soleus; GET /v1/model lists them)"))
    }
}

impl Strength {
    pub fn validate(&self, prefix: &str) -> Result<(), FieldError> {
        if let Some(g) = &self.groups {
            for group in Group::ALL {
                if let Some(x) = g.get(group) {
                    check_factor(&join(prefix, &format!("groups.{}", group.name())), x)?;
                }
            }
        }
        for (name, &x) in &self.muscles {
            let f = join(prefix, &format!("muscles.{name}"));
            check_muscle(&f, name)?;
            check_factor(&f, x)?;
        }
        Ok(())
    }

    /// Strengths of one leg's 35 muscles, N: Table A1 x group factor x muscle factor.
    pub fn strengths(&self, model: &Model, side: Side) -> Vec<f64> {
        model
            .leg(side)
            .muscles
            .iter()
            .map(|&i| {
                let m = &model.muscles[i];
                let g = m.group.and_then(|g| self.groups.and_then(|f| f.get(g))).unwrap_or(1.0);
                m.strength_n * g * self.muscles.get(&m.name).copied().unwrap_or(1.0)
            })
            .collect()
    }
}

/// An object keyed by the 35 Table A1 muscle names, each value a `value` schema.
fn muscle_map_schema(value: RefOr<Schema>, description: &str) -> ObjectBuilder {
    let names = utoipa::openapi::schema::ObjectBuilder::new()
        .schema_type(SchemaType::Type(Type::String))
        .enum_values(Some(MODEL_MUSCLES));
    ObjectBuilder::new().description(Some(description)).property_names(Some(names)).additional_properties(Some(value))
}

fn muscle_factors_schema() -> ObjectBuilder {
    let factor = ObjectBuilder::new().schema_type(SchemaType::Type(Type::Number)).format(Some(SchemaFormat::KnownFormat(KnownFormat::Double)));
    let factor = factor.exclusive_minimum(Some(0.0)).maximum(Some(FACTOR_MAX));
    muscle_map_schema(RefOr::T(Schema::Object(factor.build())), "Per Table A1 muscle: a strength factor, above 0, at most 10.")
}

/// A 3-vector `[x, y, z]`: exactly three numbers, each within `max` in size (the
/// vector's magnitude within `max` is the cross-field rule `validate` adds).
fn vec3_schema(max: f64, nullable: bool, description: &str) -> utoipa::openapi::schema::ArrayBuilder {
    let item = ObjectBuilder::new().schema_type(SchemaType::Type(Type::Number)).format(Some(SchemaFormat::KnownFormat(KnownFormat::Double))).minimum(Some(-max)).maximum(Some(max));
    let ty = if nullable { SchemaType::from_iter([Type::Array, Type::Null]) } else { SchemaType::Type(Type::Array) };
    utoipa::openapi::schema::ArrayBuilder::new().schema_type(ty).items(item).min_items(Some(3)).max_items(Some(3)).description(Some(description))
}

fn point_schema() -> utoipa::openapi::schema::ArrayBuilder {
    vec3_schema(LOAD_POINT_MAX_M, false, "Point of application in the body frame, m: within 1 m of the body origin.")
}

fn force_schema() -> utoipa::openapi::schema::ArrayBuilder {
    vec3_schema(LOAD_FORCE_MAX_N, true, "Force, world frame, N (magnitude at most 20 kN). Default zero.")
}

fn moment_schema() -> utoipa::openapi::schema::ArrayBuilder {
    vec3_schema(LOAD_MOMENT_MAX_NM, true, "Moment, world frame, N m (magnitude at most 5 kN m). Default zero.")
}

fn foot_centre_schema() -> utoipa::openapi::schema::ArrayBuilder {
    vec3_schema(FOOT_CENTRE_MAX_M, true, "The foot centre where the pedal load acts, in the right calcaneus frame, m (default [0.12, -0.01, 0]; the left foot's is its mirror image; within 0.3 m).")
}

// ---------------------------------------------------------------------------
// Posture
// ---------------------------------------------------------------------------

/// The `convention` tag of a posture in the study's angles.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum SeedConvention {
    #[default]
    Seed,
}

/// The `convention` tag of a posture in the model's coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum ModelConvention {
    #[default]
    Model,
}

/// A leg's six coordinates in OpenSim's convention, degrees: hip flexion positive,
/// adduction positive, knee_angle negative in flexion (0 straight), ankle_angle
/// positive in dorsiflexion. Each within the model's range (GET /v1/model).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct ModelPosture {
    #[schema(example = 60.0, minimum = -120.0, maximum = 120.0)]
    pub hip_flexion: f64,
    #[schema(example = -5.0, minimum = -120.0, maximum = 120.0)]
    pub hip_adduction: f64,
    #[schema(example = 0.0, minimum = -120.0, maximum = 120.0)]
    pub hip_rotation: f64,
    #[schema(example = -40.0, minimum = -120.0, maximum = 10.0)]
    pub knee_angle: f64,
    #[schema(example = 10.0, minimum = -90.0, maximum = 90.0)]
    pub ankle_angle: f64,
    #[schema(example = 0.0, minimum = -90.0, maximum = 90.0)]
    pub subtalar_angle: f64,
}

impl ModelPosture {
    pub fn from_deg(q: [f64; N_COORD]) -> ModelPosture {
        let [hip_flexion, hip_adduction, hip_rotation, knee_angle, ankle_angle, subtalar_angle] = q;
        ModelPosture { hip_flexion, hip_adduction, hip_rotation, knee_angle, ankle_angle, subtalar_angle }
    }
    pub fn deg(&self) -> [f64; N_COORD] {
        [self.hip_flexion, self.hip_adduction, self.hip_rotation, self.knee_angle, self.ankle_angle, self.subtalar_angle]
    }
}

/// Postures in the model's coordinates, per leg: `left` may be left out to
/// mirror `right` (the same coordinates), and a leg that is solved must have one.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct ModelPostures {
    pub convention: ModelConvention,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub right: Option<ModelPosture>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub left: Option<ModelPosture>,
}

/// A posture: the study's angles (`"convention":"seed"`, one posture for every
/// leg solved) or the model's coordinates per leg (`"convention":"model"`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, ToSchema)]
#[serde(untagged)]
pub enum Posture {
    Seed(SeedPosture),
    Model(ModelPostures),
}

impl<'de> Deserialize<'de> for Posture {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Value::deserialize(d)?;
        match v.get("convention").and_then(Value::as_str) {
            Some("seed") => nested(v).map(Posture::Seed),
            Some("model") => nested(v).map(Posture::Model),
            Some(other) => Err(D::Error::custom(nested_message("convention", &format!("unknown convention \"{other}\" (expected seed or model)")))),
            None if v.is_object() => Err(D::Error::custom(nested_message("convention", "is required (seed: the study's angles; model: OpenSim coordinates)"))),
            None => Err(D::Error::custom("must be an object with a convention (seed or model)")),
        }
    }
}

/// Model coordinates (degrees) of each leg in `sides`, checked against the model's
/// ranges; errors name the request's own field (a seed angle, or a model coordinate).
pub(crate) fn leg_postures(posture: &Posture, model: &Model, sides: &[Side], field: &str) -> Result<Vec<LegPosture>, FieldError> {
    let mut out = Vec::with_capacity(sides.len());
    for &side in sides {
        let q = match posture {
            Posture::Seed(s) => {
                let q = LegPosture::from_degrees(s.to_model_deg());
                q.validate(model, side, &format!("{field}.")).map_err(|e| seed_error(FieldError::from(e), field))?;
                q
            }
            Posture::Model(m) => {
                let (p, f) = match (side, m.right, m.left) {
                    (Side::Right, Some(r), _) => (r, "right"),
                    (Side::Left, _, Some(l)) => (l, "left"),
                    (Side::Left, Some(r), None) => (r, "right"),
                    _ => return Err(FieldError::new(format!("{field}.{}", side.name()), "is required for the legs solved")),
                };
                let q = LegPosture::from_degrees(p.deg());
                q.validate(model, side, &format!("{field}.{f}."))?;
                q
            }
        };
        out.push(q);
    }
    Ok(out)
}

/// A model-coordinate range error said of the seed angle it comes from.
fn seed_error(mut e: FieldError, field: &str) -> FieldError {
    let coordinate = e.field.rsplit('.').next().unwrap_or("").to_string();
    let seed = match coordinate.as_str() {
        "hip_flexion" => "hip_flexion",
        "hip_adduction" => "hip_abduction",
        "knee_angle" => "knee",
        "ankle_angle" => "ankle",
        other => other,
    };
    e.reason = format!("{} (after mapping the study's angles to the model's {coordinate})", e.reason);
    e.field = format!("{field}.{seed}");
    e
}

// ---------------------------------------------------------------------------
// Criterion, supports, bounds, loads
// ---------------------------------------------------------------------------

/// The recruitment criterion: min/max (the study's), min/max lexicographic
/// (min/max repeated on the muscles below the top level), or the sum of
/// activations to the `power` (2 or 3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum CriterionName {
    #[default]
    Minmax,
    MinmaxLexicographic,
    Polynomial,
}

/// One of the six leg coordinates (OpenSim names, side suffix left off).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Coordinate {
    HipFlexion,
    HipAdduction,
    HipRotation,
    KneeAngle,
    AnkleAngle,
    SubtalarAngle,
}

impl Coordinate {
    /// Position in [`LEG_COORDINATES`](crate::model::LEG_COORDINATES) (the variants are declared in that order).
    pub fn index(self) -> usize {
        self as usize
    }
}

/// `"cartesian"`: free footplate reactions at the foot centre (lateral force,
/// moments about the fore-aft and vertical axes) in place of coordinate supports.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum SupportModel {
    Cartesian,
}

/// What holds the leg besides the muscles: coordinates held by free reactions
/// of the seat and footplate (default: hip_adduction and hip_rotation), or the
/// `"cartesian"` footplate model.
#[derive(Clone, Debug, PartialEq, Serialize, ToSchema)]
#[serde(untagged)]
pub enum TaskSupports {
    Model(SupportModel),
    Coordinates(BTreeSet<Coordinate>),
}

impl<'de> Deserialize<'de> for TaskSupports {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        match Value::deserialize(d)? {
            Value::String(s) if s == "cartesian" => Ok(TaskSupports::Model(SupportModel::Cartesian)),
            Value::String(s) => Err(D::Error::custom(format!("\"{s}\" is not a support model (expected \"cartesian\" or a list of coordinates)"))),
            v @ Value::Array(_) => nested(v).map(TaskSupports::Coordinates),
            _ => Err(D::Error::custom("must be \"cartesian\" or a list of coordinates")),
        }
    }
}

/// The seat pan under the thighs: `"thigh"`, a push-only contact under each
/// thigh solved with the muscles (the default of the braking and bracing tasks),
/// or `"none"` (no seat: only the muscles hold the thigh up; the default of
/// generic load cases).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum SeatModel {
    Thigh,
    None,
}

/// The seat of the braking and bracing tasks when a request names none.
pub const DEFAULT_TASK_SEAT: SeatModel = SeatModel::Thigh;

/// Default supports of braking and bracing: the footplate and seat hold the
/// leg out of the sagittal plane (hip ab/adduction and rotation).
pub const TASK_SUPPORTS: [usize; 2] = [1, 2];

fn support_indices(s: Option<&BTreeSet<Coordinate>>) -> Vec<usize> {
    match s {
        Some(set) => set.iter().map(|c| c.index()).collect(),
        None => TASK_SUPPORTS.to_vec(),
    }
}

/// Activation bounds of one muscle, dimensionless (force over strength).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct ActivationBound {
    /// Lower bound, 0 to 1 (default 0): a measured co-contraction, at most full activation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 1.0)]
    pub lower: Option<f64>,
    /// Upper bound, at least the lower (default none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 100.0)]
    pub upper: Option<f64>,
}

/// Activation bounds per leg, per Table A1 muscle.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct Bounds {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = bounds_map_schema)]
    pub right: Option<BTreeMap<String, ActivationBound>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = bounds_map_schema)]
    pub left: Option<BTreeMap<String, ActivationBound>>,
}

fn bounds_map_schema() -> ObjectBuilder {
    // Optional per leg: null is accepted as absent, as serde reads it.
    muscle_map_schema(ActivationBound::schema(), "Per Table A1 muscle: its activation bounds.").schema_type(SchemaType::from_iter([Type::Object, Type::Null]))
}

/// Bound ranges: what `validate` enforces (activations are force over strength).
/// A lower bound above 1 would ask a muscle for more than its strength, which no
/// measured activation gives; an upper bound may exceed 1 (min/max may go beyond strength).
pub const LOWER_BOUND: (f64, f64) = (0.0, 1.0);
pub const UPPER_BOUND: (f64, f64) = (0.0, 100.0);

impl Bounds {
    fn sides(&self) -> impl Iterator<Item = (Side, &BTreeMap<String, ActivationBound>)> {
        [(Side::Right, &self.right), (Side::Left, &self.left)].into_iter().filter_map(|(s, m)| m.as_ref().map(|m| (s, m)))
    }

    pub fn validate(&self, prefix: &str) -> Result<(), FieldError> {
        for (side, per) in self.sides() {
            for (name, b) in per {
                let f = join(prefix, &format!("{}.{name}", side.name()));
                check_muscle(&f, name)?;
                for (k, x, range) in [("lower", b.lower, LOWER_BOUND), ("upper", b.upper, UPPER_BOUND)] {
                    if let Some(x) = x {
                        check_range(&join(&f, k), x, range, "")?;
                    }
                }
                if let (Some(l), Some(u)) = (b.lower, b.upper) {
                    if u < l {
                        return Err(FieldError::new(join(&f, "upper"), format!("upper {u} is below lower {l}")));
                    }
                }
            }
        }
        Ok(())
    }

    /// Lower and upper activation bounds of each leg in `case` that has any.
    fn apply(&self, model: &Model, case: &mut LoadCase, prefix: &str) -> Result<(), FieldError> {
        for (side, per) in self.sides() {
            let leg = case.legs.iter_mut().find(|l| l.side == side).ok_or_else(|| FieldError::new(join(prefix, side.name()), "this leg is not solved"))?;
            let n = model.muscle_names.len();
            let (mut lower, mut upper) = (vec![0.0; n], vec![f64::INFINITY; n]);
            for (name, b) in per {
                let i = model.muscle_names.iter().position(|m| m == name).ok_or_else(|| FieldError::new(join(prefix, &format!("{}.{name}", side.name())), "unknown muscle"))?;
                lower[i] = b.lower.unwrap_or(0.0);
                upper[i] = b.upper.unwrap_or(f64::INFINITY);
            }
            leg.lower = Some(lower);
            leg.upper = Some(upper);
        }
        Ok(())
    }
}

/// How measured activations (`emg`) enter the recruitment (docs/recruitment.md):
/// `antagonist_lower_bounds`: the channels whose muscles oppose the leg's demand
/// (negative alignment of their moments with it) bound their muscles' activations
/// from below; `lower_bounds`: every channel given does; `track`: a second-order
/// cone stage after min/max draws the given channels' muscles towards their
/// measurements (least Euclidean distance) in equilibrium, the min/max level
/// allowed to rise by at most 5 % (min/max criterion only). Bounds that leave no
/// solution within strength are lowered by the least total amount, and the
/// response says which and by how much.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum EmgUse {
    AntagonistLowerBounds,
    LowerBounds,
    Track,
}

/// Measured activations: 0 to 1 (a fraction of the channel's maximum).
pub const EMG_ACTIVATION: (f64, f64) = (0.0, 1.0);

fn unknown_channel(field: &str) -> FieldError {
    FieldError::new(field, format!("unknown EMG channel (expected one of {})", super::channels::CHANNELS.join(", ")))
}

fn emg_schema() -> ObjectBuilder {
    let value = ObjectBuilder::new().schema_type(SchemaType::Type(Type::Number)).format(Some(SchemaFormat::KnownFormat(KnownFormat::Double))).minimum(Some(0.0)).maximum(Some(1.0));
    let names = ObjectBuilder::new().schema_type(SchemaType::Type(Type::String)).enum_values(Some(super::channels::CHANNELS));
    ObjectBuilder::new()
        .schema_type(SchemaType::from_iter([Type::Object, Type::Null]))
        .description(Some("Per study EMG channel: the measured activation, a fraction of the channel's maximum, 0 to 1."))
        .property_names(Some(names))
        .additional_properties(Some(RefOr::T(Schema::Object(value.build()))))
}

/// The EMG fields' rules (listed on [`PredictionRequest`]).
fn validate_emg(c: &Common<'_>) -> Result<(), FieldError> {
    if let Some(emg) = c.emg {
        for (name, &x) in emg {
            let field = format!("emg.{name}");
            if super::channels::channel_muscles(name).is_none() {
                return Err(unknown_channel(&field));
            }
            check_range(&field, x, EMG_ACTIVATION, "")?;
        }
    }
    match (c.session_id, c.trial) {
        (Some(id), _) if id < 1 => return Err(FieldError::new("session_id", "must be a positive integer")),
        (Some(_), None) => return Err(FieldError::new("trial", "is required with session_id (the session's trial whose EMG is used)")),
        (None, Some(_)) => return Err(FieldError::new("trial", "is only meaningful with session_id")),
        (Some(_), Some(_)) => {
            if c.subject_id.is_none() {
                return Err(FieldError::new("session_id", "needs subject_id (the session's subject)"));
            }
            if c.emg.is_some() {
                return Err(FieldError::new("emg", "give either emg inline, or session_id with trial"));
            }
        }
        (None, None) => {}
    }
    let has_emg = c.emg.is_some() || c.session_id.is_some();
    match (has_emg, c.emg_use) {
        (true, None) => return Err(FieldError::new("emg_use", "is required with emg (antagonist_lower_bounds, lower_bounds or track)")),
        (false, Some(_)) => return Err(FieldError::new("emg_use", "needs emg (or session_id with trial)")),
        _ => {}
    }
    if c.emg_use == Some(EmgUse::Track) && c.criterion != CriterionName::Minmax {
        return Err(FieldError::new("emg_use", "track follows the min/max level; it needs \"criterion\": \"minmax\""));
    }
    Ok(())
}

/// A body of a leg that a load can act on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum LoadBody {
    Femur,
    Tibia,
    Talus,
    Calcn,
    Toes,
}

impl LoadBody {
    fn name(self) -> &'static str {
        match self {
            LoadBody::Femur => "femur",
            LoadBody::Tibia => "tibia",
            LoadBody::Talus => "talus",
            LoadBody::Calcn => "calcn",
            LoadBody::Toes => "toes",
        }
    }
}

/// An external load on a body of one leg: a force through a point of the body
/// and a moment, both in the world frame (X forward, Y up, Z to the right), the
/// point in the body's own frame (OpenSim's), m.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct LoadInput {
    pub side: Side,
    pub body: LoadBody,
    /// Point of application in the body frame, m: within 1 m of the body origin.
    #[schema(schema_with = point_schema)]
    pub point_m: [f64; 3],
    /// Force, world frame, N (magnitude at most 20 kN). Default zero.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = force_schema)]
    pub force_N: Option<[f64; 3]>,
    /// Moment, world frame, N m (magnitude at most 5 kN m). Default zero.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = moment_schema)]
    pub moment_Nm: Option<[f64; 3]>,
}

fn check_vec(field: &str, v: &[f64; 3], max: f64, unit: &str, what: &str) -> Result<Vector3<f64>, FieldError> {
    for (i, x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(FieldError::new(format!("{field}[{i}]"), "must be a finite number"));
        }
    }
    let v = Vector3::from(*v);
    if v.norm() > max {
        return Err(FieldError::new(field, format!("{what} {:.6} {unit} exceeds {max} {unit}", v.norm())));
    }
    Ok(v)
}

impl LoadInput {
    pub fn validate(&self, prefix: &str) -> Result<(), FieldError> {
        check_vec(&join(prefix, "point_m"), &self.point_m, LOAD_POINT_MAX_M, "m", "distance from the body origin")?;
        check_vec(&join(prefix, "force_N"), &self.force_N.unwrap_or_default(), LOAD_FORCE_MAX_N, "N", "magnitude")?;
        check_vec(&join(prefix, "moment_Nm"), &self.moment_Nm.unwrap_or_default(), LOAD_MOMENT_MAX_NM, "N m", "magnitude")?;
        Ok(())
    }

    fn load(&self, model: &Model, field: &str) -> Result<Load, FieldError> {
        let body = model
            .body_id(&format!("{}{}", self.body.name(), self.side.suffix()))
            .ok_or_else(|| FieldError::new(join(field, "body"), format!("the model has no body {}{}", self.body.name(), self.side.suffix())))?;
        Ok(Load {
            body,
            point_m: Vector3::from(self.point_m),
            force_n: Vector3::from(self.force_N.unwrap_or_default()),
            moment_nm: Vector3::from(self.moment_Nm.unwrap_or_default()),
        })
    }
}

/// "current" or a profile version number (1, 2, ...).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ProfileSelector {
    Named(ProfileName),
    /// A version number, 1 or more.
    Version(u32),
}

// By hand: utoipa takes no `minimum` on a newtype variant, and a version is 1 or more.
impl utoipa::PartialSchema for ProfileSelector {
    fn schema() -> RefOr<Schema> {
        use utoipa::openapi::schema::OneOfBuilder;
        let current = ObjectBuilder::new().schema_type(SchemaType::Type(Type::String)).enum_values(Some(["current"])).description(Some("The subject's newest profile version."));
        let version = ObjectBuilder::new()
            .schema_type(SchemaType::Type(Type::Integer))
            .format(Some(SchemaFormat::KnownFormat(KnownFormat::Int64)))
            .minimum(Some(1))
            .maximum(Some(u32::MAX))
            .description(Some("A profile version number."));
        OneOfBuilder::new().item(current).item(version).description(Some("\"current\" or a profile version number (1, 2, ...).")).into()
    }
}

impl ToSchema for ProfileSelector {}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ProfileName {
    /// The subject's newest profile version.
    Current,
}

// ---------------------------------------------------------------------------
// The two request shapes
// ---------------------------------------------------------------------------

/// The study's braking or bracing task in its conventions: the seed posture,
/// the footplate loads as Appendix C prints them, the seat at 100 degrees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct TaskRequest {
    /// The subject the model is scaled to (absent: the unscaled model, 75.2 kg).
    /// Leave out with `subject_id`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub subject: Option<Anthropometry>,
    /// Strength factors (absent: Table A1 as printed). Leave out with `subject_id`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strength: Option<Strength>,
    /// Service only: a stored subject, whose anthropometry and strength profile
    /// (`profile`) stand in for `subject` and `strength`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1)]
    pub subject_id: Option<i64>,
    /// With `subject_id`: "current" or a profile version.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfileSelector>,
    /// one_foot_braking (right foot) or two_foot_bracing (both feet, the pedal values the plate totals).
    pub task: Task,
    pub posture: Posture,
    pub pedal: Pedal,
    #[serde(default)]
    pub criterion: CriterionName,
    /// With `"criterion":"polynomial"`: 2 (default) or 3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 2, maximum = 3)]
    pub power: Option<u8>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounds: Option<Bounds>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub supports: Option<TaskSupports>,
    /// Seatback angle from the horizontal seat, degrees (default 100, the study's; 60 to 150).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 60.0, maximum = 150.0)]
    pub seatback_deg: Option<f64>,
    /// Whether the leg's weight acts (default true).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity: Option<bool>,
    /// The foot centre where the pedal load acts, in the right calcaneus frame, m
    /// (default [0.12, -0.01, 0]; the left foot's is its mirror image; within 0.3 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = foot_centre_schema)]
    pub foot_centre_calcn_m: Option<[f64; 3]>,
    /// The seat pan under the thighs: "thigh" (a push-only contact under each thigh,
    /// solved with the muscles) or "none". Default: "thigh".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat: Option<SeatModel>,
    /// With the seat: Coulomb friction coefficient at the thigh (default 0; 0 to 2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 2.0)]
    pub seat_friction: Option<f64>,
    /// With the seat: where it pushes, as a fraction of the way from the hip centre
    /// to the knee centre (default 0.5, mid-thigh; 0.1 to 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.1, maximum = 1.0)]
    pub seat_point_fraction: Option<f64>,
    /// Measured activation per study EMG channel (MG, LG, SOL, TA, RF, VL, VM, AL,
    /// BFLH, BFSH, GMED, GMAX), as a fraction of the channel's maximum, 0 to 1 (as
    /// sessions store them). Applies to every leg solved; `emg_use` says how. A channel
    /// left out is not measured (no bound, not tracked).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = emg_schema)]
    pub emg: Option<BTreeMap<String, f64>>,
    /// With `emg` (or `session_id`): how the measurements enter the recruitment.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emg_use: Option<EmgUse>,
    /// Service only, with `subject_id` and `trial`: a stored session of that subject
    /// whose EMG for `trial` stands in for `emg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1)]
    pub session_id: Option<i64>,
    /// With `session_id`: the session's trial (test name, e.g. one_foot_braking_max_120).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial: Option<String>,
}

// The fields LoadCaseRequest shares with TaskRequest are repeated rather than
// flattened from a common struct: serde cannot combine `flatten` with
// `deny_unknown_fields`, and an unknown field must be refused.
// `PredictionRequest::common` reads them as one.

/// A generic load case: loads at named body points of either leg, the pelvis
/// upright (tilted by `pelvis_tilt_deg`), the legs given a posture or a load solved.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct LoadCaseRequest {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub subject: Option<Anthropometry>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strength: Option<Strength>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1)]
    pub subject_id: Option<i64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfileSelector>,
    /// The external loads; may be empty (then the legs in `posture` hold their own weight).
    pub loads: Vec<LoadInput>,
    /// The legs solved: those in a model posture and those loaded.
    pub posture: Posture,
    #[serde(default)]
    pub criterion: CriterionName,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 2, maximum = 3)]
    pub power: Option<u8>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounds: Option<Bounds>,
    /// Coordinates held by free reactions (default hip_adduction and hip_rotation).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub supports: Option<BTreeSet<Coordinate>>,
    /// Pelvis tilt about world Z from upright, degrees (default 0; -90 to 90).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = -90.0, maximum = 90.0)]
    pub pelvis_tilt_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity: Option<bool>,
    /// The seat pan under the thighs: "thigh" (a push-only contact under each thigh,
    /// solved with the muscles) or "none". Default: "none".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat: Option<SeatModel>,
    /// With the seat: Coulomb friction coefficient at the thigh (default 0; 0 to 2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 2.0)]
    pub seat_friction: Option<f64>,
    /// With the seat: where it pushes, as a fraction of the way from the hip centre
    /// to the knee centre (default 0.5, mid-thigh; 0.1 to 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.1, maximum = 1.0)]
    pub seat_point_fraction: Option<f64>,
    /// Measured activation per study EMG channel (MG, LG, SOL, TA, RF, VL, VM, AL,
    /// BFLH, BFSH, GMED, GMAX), as a fraction of the channel's maximum, 0 to 1 (as
    /// sessions store them). Applies to every leg solved; `emg_use` says how. A channel
    /// left out is not measured (no bound, not tracked).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = emg_schema)]
    pub emg: Option<BTreeMap<String, f64>>,
    /// With `emg` (or `session_id`): how the measurements enter the recruitment.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emg_use: Option<EmgUse>,
    /// Service only, with `subject_id` and `trial`: a stored session of that subject
    /// whose EMG for `trial` stands in for `emg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1)]
    pub session_id: Option<i64>,
    /// With `session_id`: the session's trial (test name, e.g. one_foot_braking_max_120).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial: Option<String>,
}

/// A prediction request: a task request (`task`, with `posture` and `pedal`) or a
/// generic load case (`loads`, with `posture`). Cross-field rules the schema does
/// not state: `subject_id` goes with `profile` and without `subject` and
/// `strength` (service only); `power` only with the polynomial criterion;
/// `seat_friction` and `seat_point_fraction` only with the seat (`"seat": "thigh"`,
/// the tasks' default); `emg_use` with `emg` and only with it (or, service only,
/// `session_id` with `trial` and `subject_id`, in place of `emg`), `"emg_use": "track"`
/// only with the minmax criterion; `bounds`
/// only for legs solved, upper not below lower; a model posture for every leg
/// solved; a posture within the model's coordinate ranges after mapping; load
/// points, forces and moments within their magnitudes. A load that no pulling
/// muscle forces can balance (at extreme postures the moment arms do not span the
/// demand) or that upper activation bounds forbid answers 422 with field
/// `(problem)`, naming the coordinates in conflict.
#[derive(Clone, Debug, PartialEq, Serialize, ToSchema)]
#[serde(untagged)]
pub enum PredictionRequest {
    Task(TaskRequest),
    LoadCase(LoadCaseRequest),
}

impl<'de> Deserialize<'de> for PredictionRequest {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Value::deserialize(d)?;
        let Some(o) = v.as_object() else { return Err(D::Error::custom("must be a JSON object")) };
        match (o.contains_key("task"), o.contains_key("loads")) {
            (true, true) => Err(D::Error::custom(nested_message("loads", "a task request has no loads (give task, posture and pedal; or loads and posture without task)"))),
            (true, false) => nested(v).map(PredictionRequest::Task),
            (false, true) => nested(v).map(PredictionRequest::LoadCase),
            (false, false) => Err(D::Error::custom(nested_message(
                "task",
                "is required: a prediction request is a task request (task one_foot_braking or two_foot_bracing, with posture and pedal) or a generic load case (loads, with posture); see docs/requests.md",
            ))),
        }
    }
}

/// The fields both shapes share.
pub struct Common<'a> {
    pub subject: &'a Option<Anthropometry>,
    pub strength: &'a Option<Strength>,
    pub subject_id: Option<i64>,
    pub profile: Option<ProfileSelector>,
    pub criterion: CriterionName,
    pub power: Option<u8>,
    pub bounds: &'a Option<Bounds>,
    pub gravity: Option<bool>,
    pub seat: Option<SeatModel>,
    pub seat_friction: Option<f64>,
    pub seat_point_fraction: Option<f64>,
    pub emg: &'a Option<BTreeMap<String, f64>>,
    pub emg_use: Option<EmgUse>,
    pub session_id: Option<i64>,
    pub trial: &'a Option<String>,
}

impl PredictionRequest {
    pub fn common(&self) -> Common<'_> {
        match self {
            PredictionRequest::Task(t) => Common {
                subject: &t.subject,
                strength: &t.strength,
                subject_id: t.subject_id,
                profile: t.profile,
                criterion: t.criterion,
                power: t.power,
                bounds: &t.bounds,
                gravity: t.gravity,
                seat: t.seat,
                seat_friction: t.seat_friction,
                seat_point_fraction: t.seat_point_fraction,
                emg: &t.emg,
                emg_use: t.emg_use,
                session_id: t.session_id,
                trial: &t.trial,
            },
            PredictionRequest::LoadCase(l) => Common {
                subject: &l.subject,
                strength: &l.strength,
                subject_id: l.subject_id,
                profile: l.profile,
                criterion: l.criterion,
                power: l.power,
                bounds: &l.bounds,
                gravity: l.gravity,
                seat: l.seat,
                seat_friction: l.seat_friction,
                seat_point_fraction: l.seat_point_fraction,
                emg: &l.emg,
                emg_use: l.emg_use,
                session_id: l.session_id,
                trial: &l.trial,
            },
        }
    }

    /// Puts a stored subject and strength in place of `subject_id` and `profile` (the service does this).
    pub fn substitute(&mut self, subject: Anthropometry, strength: Strength) {
        macro_rules! set {
            ($r:expr) => {{
                $r.subject = Some(subject);
                $r.strength = Some(strength);
                $r.subject_id = None;
                $r.profile = None;
            }};
        }
        match self {
            PredictionRequest::Task(t) => set!(t),
            PredictionRequest::LoadCase(l) => set!(l),
        }
    }

    /// Puts a stored session's EMG in place of `session_id` and `trial` (the service does this).
    pub fn substitute_emg(&mut self, emg: BTreeMap<String, f64>) {
        macro_rules! set {
            ($r:expr) => {{
                $r.emg = Some(emg);
                $r.session_id = None;
                $r.trial = None;
            }};
        }
        match self {
            PredictionRequest::Task(t) => set!(t),
            PredictionRequest::LoadCase(l) => set!(l),
        }
    }

    pub fn task(&self) -> Option<Task> {
        match self {
            PredictionRequest::Task(t) => Some(t.task),
            PredictionRequest::LoadCase(_) => None,
        }
    }

    /// The seat contact of every leg solved, if the request (or the task's default) has one.
    pub fn seat_contact(&self) -> Option<SeatContact> {
        let c = self.common();
        let default = if self.task().is_some() { DEFAULT_TASK_SEAT } else { SeatModel::None };
        match c.seat.unwrap_or(default) {
            SeatModel::None => None,
            SeatModel::Thigh => Some(SeatContact {
                femur_fraction: c.seat_point_fraction.unwrap_or(DEFAULT_SEAT_POINT_FRACTION),
                friction: c.seat_friction.unwrap_or(DEFAULT_SEAT_FRICTION),
            }),
        }
    }

    /// The criterion as the solver takes it.
    pub fn criterion(&self) -> Criterion {
        let c = self.common();
        match c.criterion {
            CriterionName::Minmax => Criterion::MinMax,
            CriterionName::MinmaxLexicographic => Criterion::MinMaxLexicographic,
            CriterionName::Polynomial => Criterion::Polynomial { power: u32::from(c.power.unwrap_or(2)) },
        }
    }

    /// Everything that can be checked without the model. The cross-field rules
    /// are listed on [`PredictionRequest`].
    pub fn validate(&self) -> Result<(), FieldError> {
        let c = self.common();
        if let Some(s) = c.subject {
            s.validate("subject")?;
        }
        if let Some(s) = c.strength {
            s.validate("strength")?;
        }
        match (c.subject_id, c.profile) {
            (Some(id), _) if id < 1 => return Err(FieldError::new("subject_id", "must be a positive integer")),
            (Some(_), None) => return Err(FieldError::new("profile", "is required with subject_id (\"current\" or a version number)")),
            (None, Some(_)) => return Err(FieldError::new("profile", "is only meaningful with subject_id")),
            (Some(_), Some(p)) => {
                if let ProfileSelector::Version(0) = p {
                    return Err(FieldError::new("profile", "must be \"current\" or a version number of 1 or more"));
                }
                for (k, present) in [("subject", c.subject.is_some()), ("strength", c.strength.is_some())] {
                    if present {
                        return Err(FieldError::new(k, "give either subject_id with profile, or subject and strength inline"));
                    }
                }
            }
            (None, None) => {}
        }
        match (c.criterion, c.power) {
            (CriterionName::Polynomial, Some(p)) if p != 2 && p != 3 => return Err(FieldError::new("power", format!("must be 2 or 3, got {p}"))),
            (CriterionName::Minmax | CriterionName::MinmaxLexicographic, Some(_)) => {
                return Err(FieldError::new("power", "only the polynomial criterion takes a power"))
            }
            _ => {}
        }
        if let Some(b) = c.bounds {
            b.validate("bounds")?;
        }
        validate_emg(&c)?;
        if let Some(x) = c.seat_friction {
            check_range("seat_friction", x, SEAT_FRICTION, "")?;
        }
        if let Some(x) = c.seat_point_fraction {
            check_range("seat_point_fraction", x, SEAT_POINT_FRACTION, "")?;
        }
        if self.seat_contact().is_none() {
            for (k, given) in [("seat_friction", c.seat_friction.is_some()), ("seat_point_fraction", c.seat_point_fraction.is_some())] {
                if given {
                    return Err(FieldError::new(k, "only applies with \"seat\": \"thigh\""));
                }
            }
        }
        match self {
            PredictionRequest::Task(t) => {
                t.pedal.validate("pedal")?;
                if let Posture::Seed(s) = &t.posture {
                    s.validate("posture")?;
                }
                if let Some(x) = t.seatback_deg {
                    check_range("seatback_deg", x, SEATBACK_RANGE_DEG, "deg")?;
                }
                if let Some(p) = &t.foot_centre_calcn_m {
                    check_vec("foot_centre_calcn_m", p, FOOT_CENTRE_MAX_M, "m", "distance from the calcaneus origin")?;
                }
            }
            PredictionRequest::LoadCase(l) => {
                for (i, load) in l.loads.iter().enumerate() {
                    load.validate(&format!("loads[{i}]"))?;
                }
                if let Some(x) = l.pelvis_tilt_deg {
                    check_range("pelvis_tilt_deg", x, PELVIS_TILT_DEG, "deg")?;
                }
            }
        }
        Ok(())
    }

    /// The load case on the model scaled to the subject (and that model). Does not
    /// repeat [`PredictionRequest::validate`]: callers at the boundary run it first;
    /// studies that need loads outside the study's rules (the report's sign flips) skip it.
    pub fn load_case(&self, base: &Model) -> Result<(Model, LoadCase), FieldError> {
        let c = self.common();
        if c.subject_id.is_some() {
            return Err(FieldError::new("subject_id", "names a stored subject, which only the service resolves (legforce serve); give subject and strength inline"));
        }
        if c.session_id.is_some() {
            return Err(FieldError::new("session_id", "names a stored session, which only the service resolves (legforce serve); give emg inline"));
        }
        let model = match c.subject {
            Some(s) => base.scaled(&s.segments(), Some(s.mass_kg)).map_err(|e| FieldError::new("subject", FieldError::from(e).to_string()))?,
            None => base.clone(),
        };
        let strength = c.strength.clone().unwrap_or_default();
        let leg_case = |side: Side, posture: LegPosture, loads: Vec<Load>, supports: Vec<usize>| LegCase {
            side,
            posture,
            loads,
            supports,
            plate: None,
            seat: None,
            strengths: strength.strengths(&model, side),
            lower: None,
            upper: None,
            emg: None,
        };
        let (pelvis, legs) = match self {
            PredictionRequest::Task(t) => {
                let sides: Vec<Side> = feet(t.task).iter().map(|f| f.0).collect();
                let postures = leg_postures(&t.posture, &model, &sides, "posture")?;
                let (supports, cartesian) = match &t.supports {
                    Some(TaskSupports::Model(SupportModel::Cartesian)) => (Vec::new(), true),
                    Some(TaskSupports::Coordinates(set)) => (support_indices(Some(set)), false),
                    None => (TASK_SUPPORTS.to_vec(), false),
                };
                let centre = Vector3::from(t.foot_centre_calcn_m.unwrap_or(conventions::FOOT_CENTRE_CALCN_M));
                let mut legs = Vec::new();
                for (&(side, share), posture) in feet(t.task).iter().zip(postures) {
                    let mut load = conventions::foot_load(&model, side, &t.pedal, share);
                    // Given for the right foot; the left is its mirror image.
                    load.point_m = if side == Side::Left { Vector3::new(centre.x, centre.y, -centre.z) } else { centre };
                    let mut leg = leg_case(side, posture, vec![load.clone()], supports.clone());
                    if cartesian {
                        leg.plate = Some(PlateSupport { body: load.body, point_m: load.point_m });
                    }
                    legs.push(leg);
                }
                (conventions::pelvis_pose(t.seatback_deg.unwrap_or(SEATBACK_DEG)), legs)
            }
            PredictionRequest::LoadCase(l) => {
                let mut loads = Vec::with_capacity(l.loads.len());
                for (i, load) in l.loads.iter().enumerate() {
                    loads.push((load.side, load.load(&model, &format!("loads[{i}]"))?));
                }
                let mut sides: Vec<Side> = match &l.posture {
                    Posture::Model(m) => [(Side::Right, m.right), (Side::Left, m.left)].into_iter().filter(|(_, p)| p.is_some()).map(|(s, _)| s).collect(),
                    Posture::Seed(_) => Vec::new(),
                };
                for (s, _) in &loads {
                    if !sides.contains(s) {
                        sides.push(*s);
                    }
                }
                sides.sort();
                let postures = leg_postures(&l.posture, &model, &sides, "posture")?;
                let supports = support_indices(l.supports.as_ref());
                let legs = sides
                    .iter()
                    .zip(postures)
                    .map(|(&side, posture)| {
                        let on_leg = loads.iter().filter(|(s, _)| *s == side).map(|(_, l)| l.clone()).collect();
                        leg_case(side, posture, on_leg, supports.clone())
                    })
                    .collect();
                (conventions::pelvis_pose(90.0 + l.pelvis_tilt_deg.unwrap_or(0.0)), legs)
            }
        };
        let mut case = LoadCase { pelvis, gravity: c.gravity.unwrap_or(true), criterion: self.criterion(), legs };
        let seat = self.seat_contact();
        for leg in &mut case.legs {
            leg.seat = seat;
        }
        if let Some(b) = c.bounds {
            b.apply(&model, &mut case, "bounds")?;
        }
        if let (Some(emg), Some(mode)) = (c.emg, c.emg_use) {
            let mut channels = Vec::with_capacity(emg.len());
            for (name, &value) in emg {
                let field = format!("emg.{name}");
                let muscles = super::channels::channel_muscles(name).ok_or_else(|| unknown_channel(&field))?;
                let idx = muscles
                    .iter()
                    .map(|m| model.muscle_names.iter().position(|n| n == m).ok_or_else(|| FieldError::new(field.clone(), format!("the model has no muscle {m}"))))
                    .collect::<Result<Vec<usize>, FieldError>>()?;
                channels.push((name.clone(), value, idx));
            }
            for leg in &mut case.legs {
                leg.emg = Some(LegEmg { mode, channels: channels.clone() });
            }
        }
        Ok((model, case))
    }
}

/// Solved legs of a task and each foot's share of the pedal totals.
pub fn feet(task: Task) -> &'static [(Side, f64)] {
    match task {
        Task::OneFootBraking => &[(Side::Right, 1.0)],
        Task::TwoFootBracing => &[(Side::Right, 0.5), (Side::Left, 0.5)],
    }
}

// Request structs are read from JSON objects only (see `input::ObjectsOnly`).
crate::objects_only!(Anthropometry, GroupFactors, Strength, ModelPosture, ModelPostures, ActivationBound, Bounds, LoadInput, TaskRequest, LoadCaseRequest);
