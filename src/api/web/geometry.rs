//! `POST /v1/leg-geometry`: where the leg's bodies and muscle paths are at a posture,
//! for drawing it (the results page's side view). The same kinematics and path points
//! the lengths and moment arms come from (`geometry`), nothing approximated for the picture.

use crate::api::dto::from_value;
use crate::api::error::ApiError;
use crate::api::extract::{JsonBody, ReadAccess};
use crate::api::state::AppState;
use crate::geometry::statics::active_points;
use crate::geometry::{forward_kinematics, LegPosture, Workspace};
use crate::input::FieldError;
use crate::model::{Model, SegmentLengths, Side};
use crate::tasks::request::ModelPosture;
use axum::extract::State;
use axum::Json;
use nalgebra::{Isometry3, Point3};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// A leg at a posture, on the model scaled to the segment lengths when given (a
/// prediction's `subject.segment_lengths_m` and `model_posture_deg.<side>` draw what it solved).
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct LegGeometryRequest {
    pub side: Side,
    /// Absent: the unscaled model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub segment_lengths_m: Option<SegmentLengths>,
    /// The six coordinates, degrees, OpenSim's signs, within the model's ranges.
    pub posture_deg: ModelPosture,
}

/// One body of the leg: its frame's origin (the joint centre it hangs from).
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
pub struct GeometryBody {
    #[schema(example = "femur_r")]
    pub name: String,
    /// m, pelvis frame.
    pub origin_m: [f64; 3],
}

/// One muscle: the path of each of its OpenSim elements through the points active at the posture.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
pub struct GeometryMuscle {
    /// Table A1 name, as in a prediction's `muscles[].name`.
    #[schema(example = "Soleus")]
    pub name: String,
    /// Per element, its path points in order, m, pelvis frame.
    pub paths_m: Vec<Vec<[f64; 3]>>,
}

/// Positions in the pelvis frame (OpenSim's: x forward, y up, z to the right), m; the
/// sagittal side view is (x, y).
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
pub struct LegGeometry {
    pub side: Side,
    /// Pelvis first, then the leg's bodies from hip to toes.
    pub bodies: Vec<GeometryBody>,
    /// The 35 muscles, Table A1 order.
    pub muscles: Vec<GeometryMuscle>,
}

fn point(p: &Point3<f64>) -> [f64; 3] {
    [p.x, p.y, p.z]
}

pub fn leg_geometry(model: &Model, req: &LegGeometryRequest) -> Result<LegGeometry, FieldError> {
    let scaled;
    let m = match &req.segment_lengths_m {
        Some(s) => {
            scaled = model.scaled(s, None).map_err(|e| {
                let mut f = FieldError::from(e);
                f.field = f.field.replacen("segment_lengths.", "segment_lengths_m.", 1);
                f
            })?;
            &scaled
        }
        None => model,
    };
    let q = LegPosture::from_degrees(req.posture_deg.deg());
    q.validate(m, req.side, "posture_deg.").map_err(FieldError::from)?;
    let mut ws = Workspace::new(m);
    forward_kinematics(m, &mut ws, req.side, &q, &Isometry3::identity());
    let leg = m.leg(req.side);
    let origin = |b: crate::model::BodyId| point(&(ws.frames[b.0 as usize] * Point3::origin()));
    let mut bodies = vec![GeometryBody { name: m.bodies[m.root.0 as usize].name.clone(), origin_m: origin(m.root) }];
    bodies.extend(leg.bodies.iter().map(|&b| GeometryBody { name: m.bodies[b.0 as usize].name.clone(), origin_m: origin(b) }));
    let muscles = leg
        .muscles
        .iter()
        .zip(&m.muscle_names)
        .map(|(&mi, name)| GeometryMuscle {
            name: name.clone(),
            paths_m: m.muscles[mi]
                .elements
                .iter()
                .map(|e| active_points(m, &ws, e, &q).iter().map(|(_, p)| point(p)).collect())
                .collect(),
        })
        .collect();
    Ok(LegGeometry { side: req.side, bodies, muscles })
}

/// Where the leg's bodies and muscle paths are at a posture (pelvis frame, m), for drawing it.
#[utoipa::path(post, path = "/v1/leg-geometry", tag = "model", request_body = LegGeometryRequest,
    responses((status = 200, description = "Body origins and muscle paths", body = LegGeometry)),
    security(("bearer" = ["read"])))]
pub async fn post(_: ReadAccess, State(app): State<AppState>, JsonBody(body): JsonBody) -> Result<Json<LegGeometry>, ApiError> {
    let req: LegGeometryRequest = from_value(body)?;
    let out = app.cpu(move |model| leg_geometry(model, &req)).await??;
    Ok(Json(out))
}
