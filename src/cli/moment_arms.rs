//! `legforce moment-arms --input FILE`: muscle lengths and moment arms.
//!
//! Input: `{"side":"right","segment_lengths":{"hip_to_hip_m":0.167,"femur_m":0.3958,"leg_m":0.43},
//! "postures":[{"hip_flexion":60,...}]}`, angles in degrees with OpenSim's signs;
//! `segment_lengths` optional (absent: unscaled). Output: lengths (m) and
//! moment arms (m, r = -dL/dq) per posture, in order.

use crate::geometry::{muscle_geometry, LegPosture, Workspace};
use crate::input::{self, FieldError};
use crate::model::{Model, SegmentLengths, Side, LEG_COORDINATES, N_COORD};
use serde_json::{json, Map, Value};

pub struct MomentArmRequest {
    pub side: Side,
    pub segments: Option<SegmentLengths>,
    pub postures: Vec<LegPosture>,
}

pub fn parse_segment_lengths(v: &Value, field: &str) -> Result<SegmentLengths, FieldError> {
    let o = input::object(v, field)?;
    input::only_keys(o, &["hip_to_hip_m", "femur_m", "leg_m"], field)?;
    let get = |k: &str| input::number(input::required(o, k, field)?, &input::join(field, k));
    let s = SegmentLengths { hip_to_hip_m: get("hip_to_hip_m")?, femur_m: get("femur_m")?, leg_m: get("leg_m")? };
    s.validate(&format!("{field}."))?;
    Ok(s)
}

/// A posture object with the six leg coordinates in degrees.
pub fn parse_posture_deg(v: &Value, field: &str) -> Result<[f64; N_COORD], FieldError> {
    let o = input::object(v, field)?;
    input::only_keys(o, &LEG_COORDINATES, field)?;
    let mut q = [0.0; N_COORD];
    for (k, name) in LEG_COORDINATES.iter().enumerate() {
        q[k] = input::number(input::required(o, name, field)?, &input::join(field, name))?;
    }
    Ok(q)
}

pub fn parse(text: &str, model: &Model) -> Result<MomentArmRequest, FieldError> {
    let v = input::parse(text)?;
    let o = input::object(&v, "(body)")?;
    input::only_keys(o, &["side", "segment_lengths", "postures"], "")?;
    let side_name = input::string(input::required(o, "side", "")?, "side")?;
    let side = Side::parse(side_name).ok_or_else(|| FieldError::new("side", format!("must be \"right\" or \"left\", got \"{side_name}\"")))?;
    let segments = input::optional(o, "segment_lengths").map(|s| parse_segment_lengths(s, "segment_lengths")).transpose()?;
    let list = input::array(input::required(o, "postures", "")?, "postures")?;
    if list.is_empty() {
        return Err(FieldError::new("postures", "must list at least one posture"));
    }
    let mut postures = Vec::with_capacity(list.len());
    for (i, p) in list.iter().enumerate() {
        let field = format!("postures[{i}]");
        let q = LegPosture::from_degrees(parse_posture_deg(p, &field)?);
        q.validate(model, side, &format!("{field}."))?;
        postures.push(q);
    }
    Ok(MomentArmRequest { side, segments, postures })
}

pub fn compute(model: &Model, req: &MomentArmRequest) -> Result<Value, FieldError> {
    let scaled;
    let m = match &req.segments {
        Some(s) => {
            scaled = model.scaled(s, None)?;
            &scaled
        }
        None => model,
    };
    let mut ws = Workspace::new(m);
    let mut results = Vec::with_capacity(req.postures.len());
    for q in &req.postures {
        let g = muscle_geometry(m, &mut ws, req.side, q);
        let mut lengths = Map::new();
        let mut arms = Map::new();
        for (i, name) in m.muscle_names.iter().enumerate() {
            lengths.insert(name.clone(), json!(g.lengths[i]));
            let row: Map<String, Value> = LEG_COORDINATES.iter().enumerate().map(|(k, c)| (c.to_string(), json!(g.moment_arms[(i, k)]))).collect();
            arms.insert(name.clone(), Value::Object(row));
        }
        results.push(json!({"length_m": lengths, "moment_arm_m": arms}));
    }
    Ok(json!({"muscles": m.muscle_names, "coordinates": LEG_COORDINATES, "results": results}))
}

pub fn run(model: &Model, text: &str) -> Result<String, FieldError> {
    let req = parse(text, model)?;
    let out = compute(model, &req)?;
    Ok(serde_json::to_string_pretty(&out).expect("JSON values serialize"))
}
