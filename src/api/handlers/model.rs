use crate::api::dto::{ModelCoordinate, ModelInfo, ModelMuscle};
use crate::api::state::AppState;
use crate::model::{CoordinateId, Model, Side, LEG_COORDINATES};
use axum::extract::State;
use axum::Json;
use std::collections::BTreeMap;

/// The conventions the API uses, as `GET /v1/model` states them.
pub fn conventions() -> BTreeMap<String, String> {
    [
        ("units", "SI at the edges with the unit in the field name: forces N (_N), moments N·m (_Nm), lengths cm (_cm), mass kg (_kg), angles degrees (_deg)."),
        ("posture.seed", "The study's convention (Appendix C, Table 4-3), degrees as printed: hip_flexion and hip_abduction are the study's hip angles, knee is the included knee angle (180 = straight leg), ankle is the foot-shank angle."),
        ("coordinates", "Model coordinates are OpenSim gait2392's, signs as OpenSim: hip_flexion + flexion, hip_adduction + adduction, hip_rotation + internal rotation, knee_angle 0 straight and negative in flexion, ankle_angle + dorsiflexion, subtalar_angle + inversion."),
        ("pedal", "Foot-plate loads as the study's Appendix C: force_x_N (fore-aft) and force_y_N (vertical), N; torque_z_Nm about the plate's lateral axis at the foot centre, N·m. Two-foot bracing loads are the plate totals; half goes to each foot."),
        ("strength", "Muscle strength (maximum isometric force) from Table A1, N, times the subject's Table 4-1 group factor; activation = force / strength; within_strength when every activation <= 1."),
        ("sides", "Muscles and coordinates are per side (right, left); names here carry no side suffix."),
        ("joint_reactions_N", "Per side and joint (hip, knee, ankle): [x, y, z] reaction force, N, as tasks::predict_value defines its frame."),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v.to_string()))
    .collect()
}

pub fn model_info(model: &Model) -> ModelInfo {
    let leg = model.leg(Side::Right);
    let muscles = leg
        .muscles
        .iter()
        .zip(&model.muscle_names)
        .map(|(&i, name)| {
            let m = &model.muscles[i];
            ModelMuscle {
                name: name.clone(),
                group: m.group.map(|g| g.name().to_string()),
                strength_N: m.strength_n,
                pcsa_cm2: m.pcsa_cm2,
                pennation_deg: m.pennation_deg,
            }
        })
        .collect();
    let coordinates = LEG_COORDINATES
        .iter()
        .enumerate()
        .map(|(index, name)| {
            let (lo, hi) = model.coordinate_range_rad(CoordinateId { side: Side::Right, index });
            // The model stores radians to ~9 digits; 1e-6 degree is below that precision.
            let deg = |x: f64| (x.to_degrees() * 1e6).round() / 1e6;
            ModelCoordinate { name: name.to_string(), range_deg: [deg(lo), deg(hi)] }
        })
        .collect();
    ModelInfo { muscles, coordinates, conventions: conventions() }
}

/// The model's 35 muscles (Table A1: group, strength, PCSA, pennation), its six leg
/// coordinates with their ranges, and the API's units and sign conventions. Open without a token.
#[utoipa::path(get, path = "/v1/model", tag = "model", responses((status = 200, description = "The model", body = ModelInfo)))]
pub async fn get(State(app): State<AppState>) -> Json<ModelInfo> {
    Json(model_info(&app.model))
}
