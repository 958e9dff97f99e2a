//! Prediction requests: the task format (braking/bracing with the study's
//! conventions) and the generic load-case format, both read into one
//! [`Request`]. Every refusal names the field.

use super::conventions::{self, Pedal, SeedPosture, SEATBACK_DEG};
use super::loadcase::{LegCase, LoadCase, PlateSupport};
use crate::cli::moment_arms::parse_posture_deg;
use crate::geometry::statics::Load;
use crate::geometry::LegPosture;
use crate::input::{self, join, FieldError};
use crate::model::{Group, Model, SegmentLengths, Side, LEG_COORDINATES};
use crate::recruit::Criterion;
use nalgebra::Vector3;
use serde_json::{Map, Value};

/// The subject as a request gives it (lengths in cm as the study prints them).
#[derive(Clone, Debug, PartialEq)]
pub struct Subject {
    pub mass_kg: f64,
    pub stature_cm: Option<f64>,
    pub segments: SegmentLengths,
}

/// Strength scaling of Table A1: group factors (Table 4-1 groups) and per-muscle factors.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Strength {
    pub groups: Vec<(Group, f64)>,
    pub muscles: Vec<(String, f64)>,
}

impl Strength {
    /// Strengths of one leg's 35 muscles, N: Table A1 x group factor x muscle factor.
    pub fn strengths(&self, model: &Model, side: Side) -> Vec<f64> {
        model
            .leg(side)
            .muscles
            .iter()
            .map(|&i| {
                let m = &model.muscles[i];
                let g = m.group.and_then(|g| self.groups.iter().find(|(k, _)| *k == g)).map(|(_, f)| *f).unwrap_or(1.0);
                let f = self.muscles.iter().find(|(n, _)| *n == m.name).map(|(_, f)| *f).unwrap_or(1.0);
                m.strength_n * g * f
            })
            .collect()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Task {
    OneFootBraking,
    TwoFootBracing,
}

impl Task {
    pub fn name(self) -> &'static str {
        match self {
            Task::OneFootBraking => "one_foot_braking",
            Task::TwoFootBracing => "two_foot_bracing",
        }
    }
    pub fn parse(s: &str) -> Option<Task> {
        match s {
            "one_foot_braking" => Some(Task::OneFootBraking),
            "two_foot_bracing" => Some(Task::TwoFootBracing),
            _ => None,
        }
    }
    /// Solved legs and each foot's share of the pedal totals.
    pub fn feet(self) -> &'static [(Side, f64)] {
        match self {
            Task::OneFootBraking => &[(Side::Right, 1.0)],
            Task::TwoFootBracing => &[(Side::Right, 0.5), (Side::Left, 0.5)],
        }
    }
}

/// A parsed prediction request.
#[derive(Clone, Debug)]
pub struct Request {
    pub subject: Option<Subject>,
    pub strength: Strength,
    pub task: Option<Task>,
    pub case: LoadCase,
}

const TASK_KEYS: &[&str] = &["subject", "strength", "task", "posture", "pedal", "criterion", "power", "bounds", "supports", "seatback_deg", "gravity", "foot_centre_calcn_m"];
const GENERIC_KEYS: &[&str] = &["subject", "strength", "posture", "loads", "criterion", "power", "bounds", "supports", "pelvis_tilt_deg", "gravity"];

/// Default supports of braking and bracing: the footplate and seat hold the
/// leg out of the sagittal plane (hip ab/adduction and rotation).
pub const TASK_SUPPORTS: [usize; 2] = [1, 2];

/// Parse a request into a load case on the scaled model `model` (see [`parse_subject`]).
pub fn parse(v: &Value, base: &Model) -> Result<(Request, Model), FieldError> {
    let o = input::object(v, "(body)")?;
    let subject = input::optional(o, "subject").map(|s| parse_subject(s, "subject")).transpose()?;
    let strength = input::optional(o, "strength").map(|s| parse_strength(s, base, "strength")).transpose()?.unwrap_or_default();
    let model = match &subject {
        Some(s) => base.scaled(&s.segments, Some(s.mass_kg)).map_err(|e| prefix_error(e.into(), "subject"))?,
        None => base.clone(),
    };
    let criterion = parse_criterion(o)?;
    let gravity = match input::optional(o, "gravity") {
        Some(Value::Bool(b)) => *b,
        Some(_) => return Err(FieldError::new("gravity", "must be true or false")),
        None => true,
    };
    let (task, pelvis, legs) = if let Some(t) = input::optional(o, "task") {
        input::only_keys(o, TASK_KEYS, "")?;
        let name = input::string(t, "task")?;
        let task = Task::parse(name).ok_or_else(|| FieldError::new("task", format!("unknown task \"{name}\" (expected one_foot_braking or two_foot_bracing)")))?;
        let seatback = input::optional(o, "seatback_deg").map(|s| input::number(s, "seatback_deg")).transpose()?.unwrap_or(SEATBACK_DEG);
        if !(60.0..=150.0).contains(&seatback) {
            return Err(FieldError::new("seatback_deg", format!("{seatback} deg is outside 60 to 150 deg")));
        }
        let sides: Vec<Side> = task.feet().iter().map(|f| f.0).collect();
        let postures = parse_posture(input::required(o, "posture", "")?, &model, &sides)?;
        let pedal = parse_pedal(input::required(o, "pedal", "")?)?;
        let (supports, cartesian) = parse_task_supports(o)?;
        let centre = match input::optional(o, "foot_centre_calcn_m") {
            Some(c) => {
                let p = vec3(c, "foot_centre_calcn_m")?;
                if p.norm() > 0.3 {
                    return Err(FieldError::new("foot_centre_calcn_m", "must be within 0.3 m of the calcaneus origin"));
                }
                p
            }
            None => Vector3::from(conventions::FOOT_CENTRE_CALCN_M),
        };
        let mut legs = Vec::new();
        for (&(side, share), posture) in task.feet().iter().zip(postures) {
            let mut load = conventions::foot_load(&model, side, &pedal, share);
            // Given for the right foot; the left is its mirror image.
            load.point_m = if side == Side::Left { Vector3::new(centre.x, centre.y, -centre.z) } else { centre };
            let mut leg = leg_case(&model, side, posture, vec![load.clone()], supports.clone(), &strength);
            if cartesian {
                leg.plate = Some(PlateSupport { body: load.body, point_m: load.point_m });
            }
            legs.push(leg);
        }
        (Some(task), conventions::pelvis_pose(seatback), legs)
    } else {
        input::only_keys(o, GENERIC_KEYS, "")?;
        let loads_v = input::array(input::required(o, "loads", "")?, "loads")?;
        let mut loads: Vec<(Side, Load)> = Vec::new();
        for (i, l) in loads_v.iter().enumerate() {
            loads.push(parse_load(l, &model, &format!("loads[{i}]"))?);
        }
        let posture_v = input::required(o, "posture", "")?;
        let po = input::object(posture_v, "posture")?;
        let mut sides: Vec<Side> = Side::BOTH.into_iter().filter(|s| po.contains_key(s.name())).collect();
        for (s, _) in &loads {
            if !sides.contains(s) {
                sides.push(*s);
            }
        }
        sides.sort();
        let postures = parse_posture(posture_v, &model, &sides)?;
        let supports = parse_supports(o)?;
        let tilt = input::optional(o, "pelvis_tilt_deg").map(|t| input::number(t, "pelvis_tilt_deg")).transpose()?.unwrap_or(0.0);
        if tilt.abs() > 90.0 {
            return Err(FieldError::new("pelvis_tilt_deg", format!("{tilt} deg is outside -90 to 90 deg")));
        }
        let legs = sides
            .iter()
            .zip(postures)
            .map(|(&side, posture)| {
                let l = loads.iter().filter(|(s, _)| *s == side).map(|(_, l)| l.clone()).collect();
                leg_case(&model, side, posture, l, supports.clone(), &strength)
            })
            .collect();
        (None, conventions::pelvis_pose(90.0 + tilt), legs)
    };
    let mut case = LoadCase { pelvis, gravity, criterion, legs };
    if let Some(b) = input::optional(o, "bounds") {
        parse_bounds(b, &model, &mut case)?;
    }
    Ok((Request { subject, strength, task, case }, model))
}

fn prefix_error(e: FieldError, prefix: &str) -> FieldError {
    // Model errors name "segment_lengths.x" or "mass_kg"; requests say subject.<field>_cm.
    let field = match e.field.as_str() {
        "segment_lengths.hip_to_hip_m" => "hip_to_hip_cm",
        "segment_lengths.femur_m" => "femur_cm",
        "segment_lengths.leg_m" => "leg_cm",
        other => other,
    };
    FieldError::new(join(prefix, field), e.reason)
}

fn leg_case(model: &Model, side: Side, posture: LegPosture, loads: Vec<Load>, supports: Vec<usize>, strength: &Strength) -> LegCase {
    LegCase { side, posture, loads, supports, plate: None, strengths: strength.strengths(model, side), lower: None, upper: None }
}

/// Task supports: a list of coordinates (default hip_adduction and hip_rotation),
/// or `"cartesian"`: free footplate reactions at the foot centre instead
/// (lateral force, moments about the fore-aft and vertical axes).
fn parse_task_supports(o: &Map<String, Value>) -> Result<(Vec<usize>, bool), FieldError> {
    match input::optional(o, "supports") {
        Some(Value::String(s)) if s == "cartesian" => Ok((Vec::new(), true)),
        Some(Value::String(s)) => Err(FieldError::new("supports", format!("\"{s}\" is not a support model (expected \"cartesian\" or a list of coordinates)"))),
        _ => Ok((parse_supports(o)?, false)),
    }
}

pub fn parse_subject(v: &Value, field: &str) -> Result<Subject, FieldError> {
    let o = input::object(v, field)?;
    input::only_keys(o, &["mass_kg", "stature_cm", "hip_to_hip_cm", "femur_cm", "leg_cm"], field)?;
    let num = |k: &str| input::number(input::required(o, k, field)?, &join(field, k));
    let mass_kg = num("mass_kg")?;
    if !(20.0..=300.0).contains(&mass_kg) {
        return Err(FieldError::new(join(field, "mass_kg"), format!("{mass_kg} kg is outside 20 to 300 kg")));
    }
    let stature_cm = input::optional(o, "stature_cm").map(|s| input::number(s, &join(field, "stature_cm"))).transpose()?;
    if let Some(s) = stature_cm {
        if !(100.0..=250.0).contains(&s) {
            return Err(FieldError::new(join(field, "stature_cm"), format!("{s} cm is outside 100 to 250 cm")));
        }
    }
    let segments = SegmentLengths { hip_to_hip_m: num("hip_to_hip_cm")? / 100.0, femur_m: num("femur_cm")? / 100.0, leg_m: num("leg_cm")? / 100.0 };
    segments.validate("segment_lengths.").map_err(|e| prefix_error(FieldError::from(e), field))?;
    Ok(Subject { mass_kg, stature_cm, segments })
}

pub fn parse_strength(v: &Value, model: &Model, field: &str) -> Result<Strength, FieldError> {
    let o = input::object(v, field)?;
    input::only_keys(o, &["groups", "muscles"], field)?;
    let mut s = Strength::default();
    let factor = |v: &Value, f: &str| -> Result<f64, FieldError> {
        let x = input::number(v, f)?;
        if x <= 0.0 || x > 10.0 {
            return Err(FieldError::new(f, format!("strength factor {x} must be positive and at most 10")));
        }
        Ok(x)
    };
    if let Some(g) = input::optional(o, "groups") {
        let gf = join(field, "groups");
        for (k, v) in input::object(g, &gf)? {
            let group = Group::parse(k).ok_or_else(|| FieldError::new(join(&gf, k), "unknown group (expected knee_flexors, knee_extensors, hip_abductors, hip_adductors)"))?;
            s.groups.push((group, factor(v, &join(&gf, k))?));
        }
    }
    if let Some(m) = input::optional(o, "muscles") {
        let mf = join(field, "muscles");
        for (k, v) in input::object(m, &mf)? {
            if !model.muscle_names.contains(k) {
                return Err(FieldError::new(join(&mf, k), "unknown muscle (expected a Table A1 name, e.g. Soleus)"));
            }
            s.muscles.push((k.clone(), factor(v, &join(&mf, k))?));
        }
    }
    Ok(s)
}

fn parse_criterion(o: &Map<String, Value>) -> Result<Criterion, FieldError> {
    let name = match input::optional(o, "criterion") {
        Some(c) => input::string(c, "criterion")?,
        None => "minmax",
    };
    let power = input::optional(o, "power");
    let c = match name {
        "minmax" => Criterion::MinMax,
        "minmax_lexicographic" => Criterion::MinMaxLexicographic,
        "polynomial" => {
            let p = power.map(|p| input::number(p, "power")).transpose()?.unwrap_or(2.0);
            if p != 2.0 && p != 3.0 {
                return Err(FieldError::new("power", format!("must be 2 or 3, got {p}")));
            }
            return Ok(Criterion::Polynomial { power: p as u32 });
        }
        other => return Err(FieldError::new("criterion", format!("unknown criterion \"{other}\" (expected minmax, minmax_lexicographic or polynomial)"))),
    };
    if power.is_some() {
        return Err(FieldError::new("power", "only the polynomial criterion takes a power"));
    }
    Ok(c)
}

/// `{"convention":"seed",...}` (one posture for every solved leg) or
/// `{"convention":"model","right":{...},"left":{...}}` (`left` may mirror `right`).
fn parse_posture(v: &Value, model: &Model, sides: &[Side]) -> Result<Vec<LegPosture>, FieldError> {
    let o = input::object(v, "posture")?;
    let conv = input::string(input::required(o, "convention", "posture")?, "posture.convention")?;
    let deg_for: Vec<(Side, [f64; 6], String)> = match conv {
        "seed" => {
            input::only_keys(o, &["convention", "hip_flexion", "hip_abduction", "knee", "ankle"], "posture")?;
            let num = |k: &str| input::number(input::required(o, k, "posture")?, &join("posture", k));
            let seed = SeedPosture { hip_flexion: num("hip_flexion")?, hip_abduction: num("hip_abduction")?, knee: num("knee")?, ankle: num("ankle")? };
            sides.iter().map(|&s| (s, seed.to_model_deg(), "posture".to_string())).collect()
        }
        "model" => {
            input::only_keys(o, &["convention", "right", "left"], "posture")?;
            let right = input::optional(o, "right").map(|r| parse_posture_deg(r, "posture.right")).transpose()?;
            let left = input::optional(o, "left").map(|l| parse_posture_deg(l, "posture.left")).transpose()?;
            let mut out = Vec::new();
            for &s in sides {
                let (q, f) = match (s, right, left) {
                    (Side::Right, Some(r), _) => (r, "posture.right"),
                    (Side::Left, _, Some(l)) => (l, "posture.left"),
                    (Side::Left, Some(r), None) => (r, "posture.right"),
                    _ => return Err(FieldError::new(format!("posture.{}", s.name()), "is required for the legs solved")),
                };
                out.push((s, q, f.to_string()));
            }
            out
        }
        other => return Err(FieldError::new("posture.convention", format!("unknown convention \"{other}\" (expected seed or model)"))),
    };
    let mut out = Vec::new();
    for (side, deg, field) in deg_for {
        let q = LegPosture::from_degrees(deg);
        q.validate(model, side, &format!("{field}.")).map_err(|e| {
            let mut fe = FieldError::from(e);
            if conv == "seed" {
                fe.reason = format!("{} (after mapping the study's angles to the model's {})", fe.reason, fe.field.rsplit('.').next().unwrap_or(""));
                fe.field = seed_field(&fe.field);
            }
            fe
        })?;
        out.push(q);
    }
    Ok(out)
}

/// The seed field a model coordinate comes from.
fn seed_field(model_field: &str) -> String {
    let c = model_field.rsplit('.').next().unwrap_or("");
    let seed = match c {
        "hip_flexion" => "hip_flexion",
        "hip_adduction" => "hip_abduction",
        "knee_angle" => "knee",
        "ankle_angle" => "ankle",
        other => other,
    };
    format!("posture.{seed}")
}

fn parse_pedal(v: &Value) -> Result<Pedal, FieldError> {
    let o = input::object(v, "pedal")?;
    input::only_keys(o, &["force_x_N", "force_y_N", "torque_z_Nm"], "pedal")?;
    let num = |k: &str| input::number(input::required(o, k, "pedal")?, &join("pedal", k));
    let p = Pedal { force_x_n: num("force_x_N")?, force_y_n: num("force_y_N")?, torque_z_nm: num("torque_z_Nm")? };
    for (k, x, lim) in [("force_x_N", p.force_x_n, 10_000.0), ("force_y_N", p.force_y_n, 10_000.0), ("torque_z_Nm", p.torque_z_nm, 2_000.0)] {
        if x.abs() > lim {
            return Err(FieldError::new(join("pedal", k), format!("|{x}| exceeds {lim}")));
        }
    }
    Ok(p)
}

fn parse_supports(o: &Map<String, Value>) -> Result<Vec<usize>, FieldError> {
    match input::optional(o, "supports") {
        None => Ok(TASK_SUPPORTS.to_vec()),
        Some(v) => {
            let list = input::array(v, "supports")?;
            let mut out = Vec::new();
            for (i, c) in list.iter().enumerate() {
                let f = format!("supports[{i}]");
                let name = input::string(c, &f)?;
                let k = LEG_COORDINATES.iter().position(|x| *x == name).ok_or_else(|| FieldError::new(&f, format!("unknown coordinate \"{name}\"")))?;
                if out.contains(&k) {
                    return Err(FieldError::new(&f, format!("{name} is listed twice")));
                }
                out.push(k);
            }
            out.sort_unstable();
            Ok(out)
        }
    }
}

fn vec3(v: &Value, field: &str) -> Result<Vector3<f64>, FieldError> {
    let a = input::array(v, field)?;
    if a.len() != 3 {
        return Err(FieldError::new(field, format!("must have 3 components, got {}", a.len())));
    }
    Ok(Vector3::new(input::number(&a[0], &format!("{field}[0]"))?, input::number(&a[1], &format!("{field}[1]"))?, input::number(&a[2], &format!("{field}[2]"))?))
}

fn parse_load(v: &Value, model: &Model, field: &str) -> Result<(Side, Load), FieldError> {
    let o = input::object(v, field)?;
    input::only_keys(o, &["side", "body", "point_m", "force_N", "moment_Nm"], field)?;
    let sname = input::string(input::required(o, "side", field)?, &join(field, "side"))?;
    let side = Side::parse(sname).ok_or_else(|| FieldError::new(join(field, "side"), format!("must be right or left, got \"{sname}\"")))?;
    let bname = input::string(input::required(o, "body", field)?, &join(field, "body"))?;
    let body = ["femur", "tibia", "talus", "calcn", "toes"]
        .iter()
        .find(|b| **b == bname)
        .and_then(|b| model.body_id(&format!("{b}{}", side.suffix())))
        .ok_or_else(|| FieldError::new(join(field, "body"), format!("unknown body \"{bname}\" (expected femur, tibia, talus, calcn or toes)")))?;
    let point_m = vec3(input::required(o, "point_m", field)?, &join(field, "point_m"))?;
    if point_m.norm() > 1.0 {
        return Err(FieldError::new(join(field, "point_m"), "must be within 1 m of the body origin"));
    }
    let force_n = input::optional(o, "force_N").map(|f| vec3(f, &join(field, "force_N"))).transpose()?.unwrap_or_else(Vector3::zeros);
    let moment_nm = input::optional(o, "moment_Nm").map(|m| vec3(m, &join(field, "moment_Nm"))).transpose()?.unwrap_or_else(Vector3::zeros);
    if force_n.norm() > 20_000.0 || moment_nm.norm() > 5_000.0 {
        return Err(FieldError::new(field, "load exceeds 20 kN or 5 kN m"));
    }
    Ok((side, Load { body, point_m, force_n, moment_nm }))
}

fn parse_bounds(v: &Value, model: &Model, case: &mut LoadCase) -> Result<(), FieldError> {
    let o = input::object(v, "bounds")?;
    for (sname, per) in o {
        let field = join("bounds", sname);
        let side = Side::parse(sname).ok_or_else(|| FieldError::new(&field, "must be right or left"))?;
        let leg = case.legs.iter_mut().find(|l| l.side == side).ok_or_else(|| FieldError::new(&field, "this leg is not solved"))?;
        let n = model.muscle_names.len();
        let (mut lower, mut upper) = (vec![0.0; n], vec![f64::INFINITY; n]);
        for (mname, b) in input::object(per, &field)? {
            let mf = join(&field, mname);
            let i = model.muscle_names.iter().position(|m| m == mname).ok_or_else(|| FieldError::new(&mf, "unknown muscle (expected a Table A1 name)"))?;
            let bo = input::object(b, &mf)?;
            input::only_keys(bo, &["lower", "upper"], &mf)?;
            if let Some(l) = input::optional(bo, "lower") {
                lower[i] = input::number(l, &join(&mf, "lower"))?;
                if lower[i] < 0.0 {
                    return Err(FieldError::new(join(&mf, "lower"), "activation bounds must be >= 0"));
                }
            }
            if let Some(u) = input::optional(bo, "upper") {
                upper[i] = input::number(u, &join(&mf, "upper"))?;
            }
            if upper[i] < lower[i] {
                return Err(FieldError::new(join(&mf, "upper"), format!("upper {} is below lower {}", upper[i], lower[i])));
            }
        }
        leg.lower = Some(lower);
        leg.upper = Some(upper);
    }
    Ok(())
}
