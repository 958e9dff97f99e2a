//! What the leg IS: the immutable musculoskeletal model, built once and shared
//! (`Send + Sync`, no interior mutability). Per-call buffers live in
//! [`crate::geometry::Workspace`].
//!
//! Frames and signs are OpenSim's: pelvis frame X forward, Y up, Z right;
//! coordinates in radians with gait2392's signs (knee_angle negative in
//! flexion, ankle_angle positive in dorsiflexion).

pub mod function;
pub mod import;
pub mod osim;
pub mod scaling;
pub mod sidecar;
pub mod urdf;

use function::Function;
use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::path::Path;
use thiserror::Error;

pub use scaling::{SegmentLengths, BASELINE};

/// A leg.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    Right,
    Left,
}

impl Side {
    pub const BOTH: [Side; 2] = [Side::Right, Side::Left];
    pub fn name(self) -> &'static str {
        match self {
            Side::Right => "right",
            Side::Left => "left",
        }
    }
    pub fn suffix(self) -> &'static str {
        match self {
            Side::Right => "_r",
            Side::Left => "_l",
        }
    }
    pub fn index(self) -> usize {
        self as usize
    }
    pub fn parse(s: &str) -> Option<Side> {
        match s {
            "right" => Some(Side::Right),
            "left" => Some(Side::Left),
            _ => None,
        }
    }
}

/// The six coordinates of a leg, in this order everywhere (rows of the moment-arm matrix).
pub const LEG_COORDINATES: [&str; 6] = ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle", "ankle_angle", "subtalar_angle"];
pub const N_COORD: usize = 6;

/// A leg coordinate: side and index into [`LEG_COORDINATES`].
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub struct CoordinateId {
    pub side: Side,
    pub index: usize,
}

impl CoordinateId {
    /// OpenSim's name, e.g. `knee_angle_r`.
    pub fn osim_name(self) -> String {
        format!("{}{}", LEG_COORDINATES[self.index], self.side.suffix())
    }
    pub fn from_osim_name(name: &str) -> Option<CoordinateId> {
        let (base, side) = if let Some(b) = name.strip_suffix("_r") {
            (b, Side::Right)
        } else {
            (name.strip_suffix("_l")?, Side::Left)
        };
        LEG_COORDINATES.iter().position(|c| *c == base).map(|index| CoordinateId { side, index })
    }
}

/// A body (link) of the skeleton.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub struct BodyId(pub u16);

#[derive(Clone, Debug)]
pub struct Body {
    pub name: String,
    pub mass_kg: f64,
    /// Centre of mass in the body frame, m.
    pub com_m: Vector3<f64>,
    /// Inertia about the centre of mass, body axes, kg m^2.
    pub inertia: Matrix3<f64>,
    /// Scale category of the body (which segment length scales it).
    pub segment: Segment,
}

/// The segments whose lengths a subject changes; everything else is unscaled.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Segment {
    Pelvis,
    Femur,
    Tibia,
    Unscaled,
}

/// A joint of the skeleton: a revolute (one coordinate) or fixed joint.
#[derive(Clone, Debug)]
pub struct Joint {
    /// URDF joint name (the OpenSim coordinate name for revolute joints).
    pub name: String,
    pub parent: BodyId,
    pub child: BodyId,
    /// Joint frame in the parent body at coordinate 0 (URDF origin).
    pub origin: Isometry3<f64>,
    /// Rotation axis in the joint frame (None: fixed).
    pub axis: Option<Unit<Vector3<f64>>>,
    pub coordinate: Option<CoordinateId>,
    /// Joint-centre translation that moves with a coordinate (the knee).
    pub coupled: Option<CoupledTranslation>,
    /// OpenSim coordinate range, rad.
    pub range_rad: (f64, f64),
    /// The whole OpenSim transform, for a joint a revolute URDF joint cannot carry
    /// (child offset frames, rotations that follow a coordinate through splines or
    /// a coupler, a PinJoint's frames). When set, `origin`, `axis` and `coupled` are
    /// only the pose at coordinate 0 written to the URDF for viewers.
    pub spatial: Option<SpatialJoint>,
}

impl Joint {
    /// The leg this joint belongs to, from its coordinates (None: none of a leg).
    pub fn side(&self) -> Option<Side> {
        self.coordinate.map(|c| c.side).or_else(|| self.spatial.as_ref().and_then(|s| s.axes().find_map(|a| a.coordinate).map(|c| c.side)))
    }
}

/// OpenSim's joint transform, as Simbody's function-based mobilizer composes it:
/// child body frame = parent body frame * `parent_offset` * translation t(q) (in
/// the offset frame) * R(r1) R(r2) R(r3) (successive body-fixed axes) * `child_in_joint`.
#[derive(Clone, Debug)]
pub struct SpatialJoint {
    pub parent_offset: Isometry3<f64>,
    /// The child body's frame in the joint's child frame: the inverse of OpenSim's child offset frame.
    pub child_in_joint: Isometry3<f64>,
    pub rotations: Vec<JointAxis>,
    pub translations: Vec<JointAxis>,
    /// The leg coordinates this joint owns (their ranges), not those it follows through a coupler.
    pub own: Vec<(CoordinateId, (f64, f64))>,
}

/// One TransformAxis: displacement `function(q)` along or about `axis`.
#[derive(Clone, Debug)]
pub struct JointAxis {
    pub axis: Unit<Vector3<f64>>,
    /// None: a constant displacement.
    pub coordinate: Option<CoordinateId>,
    pub function: Function,
}

impl SpatialJoint {
    pub fn axes(&self) -> impl Iterator<Item = &JointAxis> {
        self.rotations.iter().chain(&self.translations)
    }

    /// Bit k set when leg coordinate k moves the child.
    pub fn mask(&self) -> u8 {
        self.axes().filter(|a| !a.function.is_constant()).filter_map(|a| a.coordinate).fold(0, |m, c| m | 1 << c.index)
    }

    /// The joint frame's motion in the parent offset frame at `q` (coordinates of the leg).
    pub fn motion(&self, q: &[f64; N_COORD]) -> Isometry3<f64> {
        let at = |a: &JointAxis| a.function.value(a.coordinate.map_or(0.0, |c| q[c.index]));
        let t: Vector3<f64> = self.translations.iter().map(|a| a.axis.into_inner() * at(a)).sum();
        let r = self.rotations.iter().fold(UnitQuaternion::identity(), |r, a| r * UnitQuaternion::from_axis_angle(&a.axis, at(a)));
        Isometry3::from_parts(Translation3::from(t), r)
    }
}

/// Translation t(q) of a joint centre, in the parent offset frame (OpenSim's
/// SpatialTransform translations). The URDF origin holds t at q = 0; the
/// joint origin at q is `origin.translation + R_origin (t(q) - t(0))`.
#[derive(Clone, Debug)]
pub struct CoupledTranslation {
    pub coordinate: CoordinateId,
    pub functions: [Function; 3],
}

impl CoupledTranslation {
    pub fn value(&self, q: f64) -> Vector3<f64> {
        Vector3::new(self.functions[0].value(q), self.functions[1].value(q), self.functions[2].value(q))
    }
    pub fn derivative(&self, q: f64) -> Vector3<f64> {
        Vector3::new(self.functions[0].derivative(q), self.functions[1].derivative(q), self.functions[2].derivative(q))
    }
}

/// A point of a muscle path, fixed in a body.
#[derive(Clone, Debug)]
pub struct PathPoint {
    pub body: BodyId,
    pub kind: PointKind,
}

#[derive(Clone, Debug)]
pub enum PointKind {
    Fixed { location_m: Vector3<f64> },
    /// Part of the path only while `coordinate` is within `range_rad` (inclusive).
    Conditional { location_m: Vector3<f64>, coordinate: CoordinateId, range_rad: (f64, f64) },
    /// Location in the body frame as functions of coordinates (x, y, z).
    Moving { coordinates: [CoordinateId; 3], functions: [Function; 3] },
}

/// One OpenSim muscle element of a study muscle.
#[derive(Clone, Debug)]
pub struct Element {
    pub osim_name: String,
    /// Fraction of the muscle's strength this element carries (elements sum to 1).
    pub share: f64,
    /// OpenSim's optimal fibre length and tendon slack length of the unscaled model, m.
    pub optimal_fiber_length_m: Option<f64>,
    pub tendon_slack_length_m: Option<f64>,
    pub path: Vec<PathPoint>,
    /// OpenSim's PathWraps of the path, in order.
    pub wraps: Vec<PathWrap>,
}

/// A path's use of a wrap surface (OpenSim's PathWrap).
#[derive(Clone, Debug)]
pub struct PathWrap {
    /// Index into `Model::wraps`.
    pub wrap: usize,
    /// OpenSim's 1-based first and last path points the wrap may act between
    /// (below 1: the path's first or last point), counting inactive points.
    pub range: (i32, i32),
}

/// OpenSim's WrapCylinder: axis along z of its frame, centred on the frame's origin.
#[derive(Clone, Debug)]
pub struct WrapCylinder {
    pub name: String,
    pub body: BodyId,
    /// The cylinder's frame in its body.
    pub frame: Isometry3<f64>,
    pub radius_m: f64,
    pub length_m: f64,
    /// OpenSim's quadrant: the wrap-frame axis (0 x, 1 y, 2 z) and side (+1, -1)
    /// the path must wrap on; None for `all`.
    pub quadrant: Option<(usize, i8)>,
}

/// OpenSim's quadrant names (WrapObject::extendFinalizeFromProperties).
pub fn parse_quadrant(name: &str) -> Result<Option<(usize, i8)>, String> {
    let (sign, axis) = match name.strip_prefix('-') {
        Some(a) => (-1, a),
        None => (1, name.strip_prefix('+').unwrap_or(name)),
    };
    match (axis, sign) {
        ("all" | "ALL" | "All" | "Unassigned", 1) if !name.starts_with('+') => Ok(None),
        ("x" | "X", _) => Ok(Some((0, sign))),
        ("y" | "Y", _) => Ok(Some((1, sign))),
        ("z" | "Z", _) => Ok(Some((2, sign))),
        _ => Err(format!("quadrant '{name}' is not one of all, x, +x, -x, y, +y, -y, z, +z, -z")),
    }
}

/// Table 4-1's strength groups.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Group {
    KneeFlexors,
    KneeExtensors,
    HipAbductors,
    HipAdductors,
}

impl Group {
    pub const ALL: [Group; 4] = [Group::KneeFlexors, Group::KneeExtensors, Group::HipAbductors, Group::HipAdductors];
    pub fn name(self) -> &'static str {
        match self {
            Group::KneeFlexors => "knee_flexors",
            Group::KneeExtensors => "knee_extensors",
            Group::HipAbductors => "hip_abductors",
            Group::HipAdductors => "hip_adductors",
        }
    }
    pub fn parse(s: &str) -> Option<Group> {
        Group::ALL.into_iter().find(|g| g.name() == s)
    }
}

/// A study muscle (Table A1) on one side.
#[derive(Clone, Debug)]
pub struct Muscle {
    pub name: String,
    pub side: Side,
    pub group: Option<Group>,
    /// Table A1 strength (maximum isometric force), N.
    pub strength_n: f64,
    pub pcsa_cm2: f64,
    pub pennation_deg: f64,
    pub elements: Vec<Element>,
}

/// Muscles of one leg, in Table A1 order, as ids into `Model::muscles`.
#[derive(Clone, Debug)]
pub struct Leg {
    pub side: Side,
    /// Joints from the pelvis to the toes, parents first.
    pub joints: Vec<usize>,
    /// The joint of each leg coordinate.
    pub coordinate_joints: [usize; N_COORD],
    /// OpenSim range of each leg coordinate, rad.
    pub ranges_rad: [(f64, f64); N_COORD],
    pub muscles: Vec<usize>,
    /// Bodies of this leg (excluding the pelvis).
    pub bodies: Vec<BodyId>,
}

/// The musculoskeletal model, SI units.
#[derive(Clone, Debug)]
pub struct Model {
    pub bodies: Vec<Body>,
    pub joints: Vec<Joint>,
    pub muscles: Vec<Muscle>,
    pub legs: [Leg; 2],
    pub root: BodyId,
    /// Segment lengths this model is scaled to.
    pub segments: SegmentLengths,
    /// Total body mass the segment masses stand for, kg (the .osim's, with torso).
    pub body_mass_kg: f64,
    /// Wrap surfaces the muscle paths use.
    pub wraps: Vec<WrapCylinder>,
    /// Names of the 35 muscles of a leg, Table A1 order.
    pub muscle_names: Vec<String>,
    pub credit: String,
    /// Per body: bit k set when leg coordinate k moves the body (parents-first walk).
    pub coordinate_mask: Vec<u8>,
    /// Per body: bit k set when the body is distal to the joint that owns leg
    /// coordinate k (the mask above without what a coupler moves, e.g. the patella).
    pub distal_mask: Vec<u8>,
}

#[derive(Debug, Error)]
pub enum ModelError {
    #[error("{file}: {reason}")]
    Load { file: String, reason: String },
    #[error("{field}: {reason}")]
    Invalid { field: String, reason: String },
}

impl Model {
    /// Load the model from a directory written by `legforce import-osim`
    /// (`model.urdf` read with urdf-rs, `muscles.json` sidecar).
    pub fn load(dir: &Path) -> Result<Model, ModelError> {
        urdf::load(dir)
    }

    /// The committed baseline model (musculoskeletal/delp1990), embedded in the binary.
    pub fn embedded() -> Model {
        urdf::from_strings(EMBEDDED_URDF, EMBEDDED_SIDECAR).expect("embedded model is valid (checked by tests)")
    }

    pub fn leg(&self, side: Side) -> &Leg {
        &self.legs[side.index()]
    }

    pub fn body_id(&self, name: &str) -> Option<BodyId> {
        self.bodies.iter().position(|b| b.name == name).map(|i| BodyId(i as u16))
    }

    pub fn body(&self, id: BodyId) -> &Body {
        &self.bodies[id.0 as usize]
    }

    pub fn coordinate_range_rad(&self, c: CoordinateId) -> (f64, f64) {
        self.leg(c.side).ranges_rad[c.index]
    }

    /// The muscle of a leg by Table A1 name.
    pub fn muscle_index(&self, side: Side, name: &str) -> Option<usize> {
        self.leg(side).muscles.iter().copied().find(|&m| self.muscles[m].name == name)
    }
}

pub const EMBEDDED_URDF: &str = include_str!("../../musculoskeletal/delp1990/model.urdf");
pub const EMBEDDED_SIDECAR: &str = include_str!("../../musculoskeletal/delp1990/muscles.json");
