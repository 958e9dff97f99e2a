//! Predictions: a request (the study's braking/bracing task, or a generic
//! load case) becomes a scaled model and a [`LoadCase`], solved by inverse
//! statics and recruitment; the answer is the response JSON the CLI prints
//! and the service returns.

pub mod channels;
pub mod conventions;
pub mod loadcase;
pub mod request;

pub use loadcase::{solve, LegCase, LegSolution, LoadCase, Solution, SolveError};
pub use request::{Request, Strength, Subject, Task};

use crate::geometry::Workspace;
use crate::input::FieldError;
use crate::model::{Model, LEG_COORDINATES};
use crate::recruit::{Criterion, RecruitSettings};
use serde_json::{json, Map, Value};

/// A prediction request to its response JSON. Malformed input and problems
/// without a solution (infeasible, no convergence) are a [`FieldError`]
/// naming the field, or `(problem)` with the reason.
pub fn predict_value(model: &Model, request: &Value) -> Result<Value, FieldError> {
    let (req, scaled) = request::parse(request, model)?;
    let mut ws = Workspace::new(&scaled);
    let solution = solve(&scaled, &req.case, &mut ws, &RecruitSettings::default()).map_err(|e| FieldError::new("(problem)", e.to_string()))?;
    Ok(to_json(&scaled, &req, &solution))
}

/// Muscle density used by the study's FE model, kg/m^3 (section 5.2.1).
pub const MUSCLE_DENSITY_KG_M3: f64 = 1056.0;

/// Muscle mass at a length: density x PCSA x cos(pennation) x length (Table A1 PCSA and pennation).
pub fn muscle_mass_kg(m: &crate::model::Muscle, length_m: f64) -> f64 {
    MUSCLE_DENSITY_KG_M3 * m.pcsa_cm2 * 1e-4 * m.pennation_deg.to_radians().cos() * length_m
}

pub fn criterion_name(c: Criterion) -> &'static str {
    match c {
        Criterion::MinMax => "minmax",
        Criterion::MinMaxLexicographic => "minmax_lexicographic",
        Criterion::Polynomial { power: 2 } => "polynomial2",
        Criterion::Polynomial { .. } => "polynomial3",
    }
}

fn coords(values: &[f64]) -> Value {
    Value::Object(LEG_COORDINATES.iter().zip(values).map(|(c, v)| (c.to_string(), json!(v))).collect())
}

fn vec3(v: &nalgebra::Vector3<f64>) -> Value {
    json!([v.x, v.y, v.z])
}

/// The response: the recruitment contract (max_activation, within_strength,
/// muscles, joint_moments_Nm, joint_reactions_N, model_posture_deg, solver)
/// plus supports_Nm and the muscle-only joint forces.
pub fn to_json(model: &Model, req: &Request, s: &Solution) -> Value {
    let mut muscles = Vec::new();
    let (mut moments, mut supports, mut reactions, mut muscle_forces, mut posture, mut plates) = (Map::new(), Map::new(), Map::new(), Map::new(), Map::new(), Map::new());
    let (mut iterations, mut solve_us, mut geometry_us) = (0u32, 0u64, 0u64);
    let mut stages = Vec::new();
    for leg in &s.legs {
        let side = leg.side.name();
        let r = &leg.recruitment;
        for (i, name) in model.muscle_names.iter().enumerate() {
            let m = &model.muscles[model.leg(leg.side).muscles[i]];
            muscles.push(json!({
                "name": name, "side": side,
                "force_N": r.forces[i], "activation": r.activations[i], "strength_N": leg.strengths[i],
                "group": m.group.map(|g| g.name()),
                "length_m": leg.lengths[i],
                "mass_kg": muscle_mass_kg(m, leg.lengths[i]),
            }));
        }
        moments.insert(side.into(), coords(&leg.muscle_moments));
        supports.insert(side.into(), Value::Object(leg.supports.iter().map(|(k, v)| (LEG_COORDINATES[*k].to_string(), json!(v))).collect()));
        if let Some(p) = leg.plate {
            plates.insert(side.into(), Value::Object(loadcase::PLATE_REACTIONS.iter().zip(p).map(|(n, v)| (n.to_string(), json!(v))).collect()));
        }
        reactions.insert(side.into(), json!({"hip": vec3(&leg.reactions.hip), "knee": vec3(&leg.reactions.knee), "ankle": vec3(&leg.reactions.ankle)}));
        muscle_forces.insert(side.into(), json!({"hip": vec3(&leg.muscle_reactions.hip), "knee": vec3(&leg.muscle_reactions.knee), "ankle": vec3(&leg.muscle_reactions.ankle)}));
        posture.insert(side.into(), coords(&leg.posture.0.map(f64::to_degrees)));
        iterations += r.iterations;
        solve_us += r.solve_time_us;
        geometry_us += leg.geometry_us;
        for st in &r.stages {
            stages.push(json!({"side": side, "name": st.name, "status": st.status, "iterations": st.iterations, "time_us": st.time_us}));
        }
    }
    let mut out = json!({
        "max_activation": s.max_activation(),
        "within_strength": s.within_strength(),
        "criterion": criterion_name(s.criterion),
        "muscles": muscles,
        "joint_moments_Nm": moments,
        "supports_Nm": supports,
        "joint_reactions_N": reactions,
        "muscle_joint_forces_N": muscle_forces,
        "model_posture_deg": posture,
        "solver": {"status": "Solved", "iterations": iterations, "solve_time_us": solve_us, "geometry_time_us": geometry_us, "stages": stages},
    });
    if let Some(t) = req.task {
        out["task"] = json!(t.name());
    }
    if !plates.is_empty() {
        out["plate_reactions"] = Value::Object(plates);
    }
    if let Some(subj) = &req.subject {
        out["subject"] = json!({"mass_kg": subj.mass_kg, "stature_cm": subj.stature_cm, "segment_lengths_m": subj.segments});
    }
    out
}
