//! `muscles.json`: what URDF cannot carry — the knee's coupled translation,
//! muscle paths with conditional and moving points, Table A1 parameters.
//! All lengths in metres, angles in radians, forces in newtons.

use super::function::Function;
use serde::{Deserialize, Serialize};

pub const FORMAT: &str = "legforce-musculoskeletal/1";

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sidecar {
    pub format: String,
    pub credit: String,
    pub source: Source,
    pub units: String,
    /// Total body mass the segment masses stand for (the .osim's, torso included), kg.
    pub body_mass_kg: f64,
    pub baseline: BaselineLengths,
    /// Joint-centre translations that move with a coordinate, in the joint's parent offset frame.
    pub coupled_translations: Vec<CoupledSpec>,
    /// Joints a revolute URDF joint cannot carry, in OpenSim's own terms (the URDF
    /// holds a fixed joint of the same name, posed at coordinate 0, for viewers).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub spatial_joints: Vec<SpatialSpec>,
    /// Wrap surfaces the muscle paths name.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub wrap_objects: Vec<WrapSpec>,
    pub muscles: Vec<MuscleSpec>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpatialSpec {
    /// The URDF (fixed) joint this replaces: the OpenSim joint's name.
    pub joint: String,
    /// OpenSim's parent and child offset frames: translation (m) and body-fixed x-y-z orientation (rad).
    pub parent_offset: FrameSpec,
    pub child_offset: FrameSpec,
    /// Rotations about successive body-fixed axes, then translations in the parent offset frame.
    pub rotations: Vec<AxisSpec>,
    pub translations: Vec<AxisSpec>,
    /// The leg coordinates the joint owns, with their ranges.
    pub coordinates: Vec<RangeSpec>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrameSpec {
    pub translation: [f64; 3],
    pub orientation_xyz: [f64; 3],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisSpec {
    pub axis: [f64; 3],
    /// Leg coordinate the function takes (absent: a constant).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coordinate: Option<String>,
    pub function: Function,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RangeSpec {
    pub coordinate: String,
    pub range: [f64; 2],
}

/// An OpenSim WrapCylinder fixed in a body.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WrapSpec {
    pub name: String,
    pub body: String,
    pub frame: FrameSpec,
    pub radius: f64,
    pub length: f64,
    /// OpenSim's quadrant: `all`, `+x`, `-x`, `+y`, `-y`.
    pub quadrant: String,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Source {
    pub osim_model: String,
    pub osim_sha256: String,
    pub map_sha256: String,
    pub generator: String,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaselineLengths {
    pub hip_to_hip_m: f64,
    pub femur_m: f64,
    pub leg_m: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoupledSpec {
    /// URDF joint whose origin translation follows the functions.
    pub joint: String,
    /// OpenSim coordinate name, e.g. `knee_angle_r`.
    pub coordinate: String,
    /// x, y, z translation functions of the coordinate, m.
    pub functions: [Function; 3],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MuscleSpec {
    pub name: String,
    pub side: super::Side,
    pub group: Option<super::Group>,
    pub strength_n: f64,
    pub pcsa_cm2: f64,
    pub pennation_deg: f64,
    pub elements: Vec<ElementSpec>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementSpec {
    pub osim: String,
    /// Fraction of the muscle's strength, elements sum to 1.
    pub share: f64,
    /// OpenSim's optimal fibre length and tendon slack length, m (unscaled model).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimal_fiber_length_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tendon_slack_length_m: Option<f64>,
    pub path: Vec<PointSpec>,
    /// The path's PathWraps, in order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub wraps: Vec<PathWrapSpec>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathWrapSpec {
    pub wrap_object: String,
    /// OpenSim's range: the 1-based first and last path points the wrap may
    /// act between; -1 -1 for the whole path.
    pub range: [i32; 2],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointSpec {
    pub name: String,
    pub body: String,
    /// Location in the body frame (fixed and conditional points), m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub location: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub condition: Option<ConditionSpec>,
    /// Location functions (moving points).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moving: Option<[MovingAxisSpec; 3]>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionSpec {
    pub coordinate: String,
    /// Active while min <= q <= max, rad.
    pub range: [f64; 2],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MovingAxisSpec {
    pub coordinate: String,
    pub function: Function,
}
