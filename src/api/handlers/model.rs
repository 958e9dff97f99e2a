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
        ("posture.seed", "The study's included angles (Appendix C, Table 4-3), degrees: hip_flexion is the thigh against the torso line, hip_abduction the thigh splay angle (90 = none), knee the included knee angle (180 = straight), ankle the shank-foot angle. With the pelvis tilted +10 deg (the 100-degree seatback): model hip_flexion = 180 - hip_flexion, hip_adduction = 90 - hip_abduction, knee_angle = -(180 - knee), ankle_angle = 90 - ankle, hip_rotation = subtalar_angle = 0."),
        ("frame", "World frame X forward, Y up, Z to the right; gravity 9.80665 m/s^2 along -Y; the pelvis fixed (tilted +10 deg about +Z in the braking/bracing tasks)."),
        ("coordinates", "Model coordinates are OpenSim gait2392's, signs as OpenSim: hip_flexion + flexion, hip_adduction + adduction, hip_rotation + internal rotation, knee_angle 0 straight and negative in flexion, ankle_angle + dorsiflexion, subtalar_angle + inversion."),
        ("pedal", "What the subject exerts on the footplate (Appendix C), plate frame X forward, Y down, Z to the left: force_x_N, force_y_N (N), torque_z_Nm at the foot centre (N·m). The load on the right foot is the reaction: force (-Fx, +Fy, 0) in the world frame and moment +Mz about world +Z, at calcaneus (0.12, -0.01, 0) m; the left foot is the mirror image. Two-foot bracing: the plate totals, half to each foot."),
        ("strength", "Muscle strength (maximum isometric force) from Table A1, N, times the subject's Table 4-1 group factor; activation = force / strength; within_strength when every activation <= 1."),
        ("sides", "Muscles and coordinates are per side (right, left); names here carry no side suffix."),
        ("joint_moments_Nm", "Per side and coordinate: the moments the muscles produce, C f, N·m, OpenSim signs (moment arm r = -dL/dq); supports_Nm: the free reactions of seat and footplate on the coordinates they hold; C f + supports = the demand of loads and segment weights."),
        ("joint_reactions_N", "Per side and joint (hip, knee, ankle): [x, y, z] in the world frame, N: the force the proximal segment exerts on the distal one (pelvis on femur, femur on tibia, tibia on talus); muscle_joint_forces_N: the part muscle tension alone produces."),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v.to_string()))
    .chain(std::iter::once(("emg_channels".to_string(), emg_channels())))
    .collect()
}

/// The study's EMG channels and the model muscles each stands for (as strength tuning
/// and the `emg` field of predictions use them).
fn emg_channels() -> String {
    use crate::tasks::channels::{channel_muscles, CHANNELS};
    let map: Vec<String> = CHANNELS.iter().map(|c| format!("{c} = {}", channel_muscles(c).unwrap_or(&[]).join(" + "))).collect();
    format!(
        "EMG channel to model muscles (Table 3-2, Table 4-1): {}. A channel's value in a prediction's emg bounds or tracks each of its muscles' activations; as a model activation it is its muscles' total force over their total strength.",
        map.join("; ")
    )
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
