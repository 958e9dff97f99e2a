//! The prediction half of `legforce validate`: Table 4-4 side by side for
//! the six maximal conditions of Table 4-3, the 144 subject trials of
//! Appendix C against measured EMG (Figure 4-5), and the evidence behind
//! the conventions. Everything written is deterministic (no timings), so a
//! test can regenerate it and fail on drift.

use super::plot::{scatter_grid, Panel};
use crate::model::Model;
use crate::input::FieldError;
use crate::tasks::{channels, PredictionRequest};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::Path;

pub const CONDITIONS: [&str; 6] = ["one_foot_braking_max_120", "one_foot_braking_max_105", "one_foot_braking_max_90", "two_foot_bracing_max_120", "two_foot_bracing_max_105", "two_foot_bracing_max_90"];

/// Muscle groups for comparing with Table 4-4 (Table 4-1 names the strength groups; these are the functional ones the study's text uses).
pub const REPORT_GROUPS: [(&str, &[&str]); 5] = [
    ("plantarflexors", &["Soleus", "Gastrocnemius", "FlexorDigitorumLongus", "FlexorHallucisLongus", "TibialisPosterior", "PeroneusBrevis"]),
    ("knee extensors", &["VastusLateralis", "VastusMedialis", "VastusIntermedius", "RectusFemoris"]),
    ("hip abductors", &["GluteusMinimus1", "GluteusMinimus2", "GluteusMinimus3", "GluteusMedius1", "GluteusMedius2", "GluteusMedius3", "TensorFasciaeLatae"]),
    ("hip adductors", &["AdductorLongus", "AdductorMagnus1", "AdductorMagnus2", "AdductorMagnus3"]),
    ("antagonists", &["TibialisAnterior", "ExtensorDigitorumLongus", "ExtensorHallucisLongus", "Semitendinosus", "Semimembranosus", "BicepsFemorisCaputLongum", "BicepsFemorisCaputBreve"]),
];

/// A muscle counts as active in the antagonist sentence from this force on, N.
const ACTIVE_N: f64 = 0.5;
/// How far from the study a group's force may be and still count as reproduced
/// (fraction of the study's force, either way).
const RATIO_BAND: f64 = 0.4;
/// Activation 1: the muscle's full strength.
const FULL_ACTIVATION: f64 = 1.0;
/// The effort of Appendix C's submaximal ("half") trials, percent of maximum.
const HALF_LEVEL_PERCENT: u32 = 50;
/// The seatback angles (deg beyond the documented one) the demand table tries.
const SEATBACK_TRIES_DEG: [f64; 2] = [4.0, 8.0];
/// The medial shift of the foot centre the demand table tries, m (calcn z, negative is medial).
const MEDIAL_SHIFT_M: f64 = 0.02;

/// The knee angle a Table 4-3 condition is named by ("one_foot_braking_max_120" -> "120").
fn knee_of(condition: &str) -> &str {
    condition.rsplit('_').next().unwrap_or(condition)
}

/// A Table 4-3 condition for prose ("one_foot_braking_max_120" -> "one foot braking 120").
fn prose_name(condition: &str) -> String {
    condition.replace("_max_", " ").replace('_', " ")
}
/// Total muscle mass of both legs the study's FE model carries, kg (chapter 2, section 2.2 text).
const STUDY_MUSCLE_MASS_KG: f64 = 17.75;

pub(super) fn read_json(path: &Path) -> Result<Value, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

/// A task request for one condition of a subject file (Appendix C or Table 4-3).
/// A request the report writes as JSON (from the subject files), its answer read back
/// as JSON by name. The range rules are not applied: the sign-flip evidence loads the
/// model outside the study's conventions on purpose.
fn predict_value(model: &Model, req: &Value) -> Result<Value, FieldError> {
    let typed: PredictionRequest = crate::input::from_value(req.clone())?;
    let p = crate::tasks::predict_case(model, &typed)?;
    Ok(serde_json::to_value(p).expect("a prediction serialises"))
}

pub fn condition_request(subject: &Value, condition: &Value, factors: &Value, criterion: &str) -> Value {
    let a = &subject["anthropometry"];
    let s = &subject["segments"];
    json!({
        "subject": {"mass_kg": a["mass_kg"], "stature_cm": a["stature_cm"], "hip_to_hip_cm": s["hip_to_hip_cm"], "femur_cm": s["femur_cm"], "leg_cm": s["leg_cm"]},
        "strength": {"groups": factors},
        "task": condition["task"],
        "posture": condition["posture"],
        "pedal": condition["pedal"],
        "criterion": criterion,
    })
}

fn force(r: &Value, side: &str, name: &str) -> f64 {
    r["muscles"].as_array().and_then(|ms| ms.iter().find(|m| m["name"] == name && m["side"] == side)).map(|m| f(&m["force_N"])).unwrap_or(f64::NAN)
}

fn group_sum(r: &Value, names: &[&str]) -> f64 {
    names.iter().map(|n| force(r, "right", n)).sum()
}

use crate::util::pearson;

fn fmt_num(x: f64) -> String {
    if x.is_nan() {
        "n/a".into()
    } else {
        format!("{x:.1}")
    }
}

fn ratio(ours: f64, study: f64) -> String {
    if study.abs() < 1e-9 {
        if ours.abs() < 0.5 {
            "both zero".into()
        } else {
            "(study zero)".into()
        }
    } else {
        format!("{:.2}", ours / study)
    }
}

/// Run everything, write the plots and data files into `out`, return the Markdown.
pub fn write(model: &Model, subjects_dir: &Path, out: &Path, progress: &mut dyn FnMut(&str)) -> Result<String, String> {
    let average = read_json(&subjects_dir.join("average.json"))?;
    let tables = read_json(&subjects_dir.join("study_tables.json"))?;
    let factors = average["study"]["strength_factors"].clone();
    let mut md = String::new();
    let cond = |name: &str| average["conditions"].as_array().and_then(|cs| cs.iter().find(|c| c["test"] == name)).cloned().ok_or_else(|| format!("average.json lacks {name}"));
    let t44 = &tables["table_4_4"]["muscles"];

    // Part A: the six maximal conditions, both criteria.
    let mut results = Vec::new();
    for crit in ["minmax", "minmax_lexicographic"] {
        let mut row = Vec::new();
        for name in CONDITIONS {
            progress(&format!("Table 4-3 {name} ({crit})"));
            let req = condition_request(&average, &cond(name)?, &factors, crit);
            row.push(predict_value(model, &req).map_err(|e| format!("{name}: {e}"))?);
        }
        results.push((crit, row));
    }
    writeln!(md, "## 1. Table 4-4 side by side: the six maximal conditions of Table 4-3\n").unwrap();
    let (anth, seg) = (&average["anthropometry"], &average["segments"]);
    let factor_list = ["knee_flexors", "knee_extensors", "hip_abductors", "hip_adductors"].iter().map(|g| format!("{} {}", g.replace('_', " "), factors[*g])).collect::<Vec<_>>().join(", ");
    writeln!(md, "The study's mean subject (`subjects/average.json`: {} kg, {} cm, segments {} / {} / {} cm), the mean Table 4-2 factors ({factor_list}), the postures and pedal loads of Table 4-3 in the study's conventions (docs/conventions.md). Forces in N, right leg; two-foot bracing splits the totals evenly over the feet. Ratio = legforce / study.\n", anth["mass_kg"], anth["stature_cm"], seg["hip_to_hip_cm"], seg["femur_cm"], seg["leg_cm"]).unwrap();
    for (crit, row) in &results {
        writeln!(md, "### Criterion `{crit}`\n").unwrap();
        writeln!(md, "| group | {} |", CONDITIONS.iter().map(|c| c.replace("_max_", " ")).collect::<Vec<_>>().join(" | ")).unwrap();
        writeln!(md, "|---|{}", "---|".repeat(6)).unwrap();
        writeln!(md, "| largest activation | {} |", row.iter().map(|r| format!("{:.3}", f(&r["max_activation"]))).collect::<Vec<_>>().join(" | ")).unwrap();
        for (g, names) in REPORT_GROUPS {
            let cells: Vec<String> = row
                .iter()
                .zip(CONDITIONS)
                .map(|(r, c)| {
                    let ours = group_sum(r, names);
                    let study: f64 = names.iter().map(|n| f(&t44[n]["forces_N"][c])).sum();
                    format!("{} / {} ({})", fmt_num(ours), fmt_num(study), ratio(ours, study))
                })
                .collect();
            writeln!(md, "| {g}: ours / study (ratio) | {} |", cells.join(" | ")).unwrap();
        }
        writeln!(md).unwrap();
    }
    let minmax = &results[0].1;
    writeln!(md, "### Per muscle, criterion `minmax` (ours / study)\n").unwrap();
    writeln!(md, "| muscle | {} |", CONDITIONS.iter().map(|c| c.replace("_max_", " ")).collect::<Vec<_>>().join(" | ")).unwrap();
    writeln!(md, "|---|{}", "---|".repeat(6)).unwrap();
    for name in &model.muscle_names {
        let cells: Vec<String> = minmax.iter().zip(CONDITIONS).map(|(r, c)| format!("{} / {}", fmt_num(force(r, "right", name)), fmt_num(f(&t44[name]["forces_N"][c])))).collect();
        writeln!(md, "| {name} | {} |", cells.join(" | ")).unwrap();
    }
    writeln!(md).unwrap();
    // The done criteria of the prediction issue, checked and stated.
    writeln!(md, "### Checks against the study's pattern (`minmax`)\n").unwrap();
    let pf = REPORT_GROUPS[0].1;
    let ke = REPORT_GROUPS[1].1;
    for (i, c) in CONDITIONS.iter().enumerate() {
        let r = &minmax[i];
        let study_pf: f64 = pf.iter().map(|n| f(&t44[n]["forces_N"][c])).sum();
        let study_ke: f64 = ke.iter().map(|n| f(&t44[n]["forces_N"][c])).sum();
        let (rp, rk) = (group_sum(r, pf) / study_pf, group_sum(r, ke) / study_ke);
        let band = |x: f64| format!("{} +-{:.0}%", if (x - 1.0).abs() <= RATIO_BAND { "within" } else { "OUTSIDE" }, 100.0 * RATIO_BAND);
        // The knee extensors are only required where the knee is bent beyond the first condition.
        let ke_rule = if knee_of(c) == knee_of(CONDITIONS[0]) { format!("(not required at {})", knee_of(c)) } else { band(rk) };
        writeln!(md, "- {c}: plantarflexors {rp:.2}x the study ({}), knee extensors {rk:.2}x {ke_rule}", band(rp)).unwrap();
    }
    let rising = |name: &str| (0..2).all(|k| force(&minmax[k + 1], "right", name) > force(&minmax[k], "right", name)) && (3..5).all(|k| force(&minmax[k + 1], "right", name) > force(&minmax[k], "right", name));
    writeln!(md, "- Soleus rises as the knee closes from {} to {} degrees: {}; vastus lateralis: {}.", knee_of(CONDITIONS[0]), knee_of(CONDITIONS[2]), rising("Soleus"), rising("VastusLateralis")).unwrap();
    let per_leg = |r: &Value| group_sum(r, pf) + group_sum(r, ke);
    writeln!(md, "- One-foot braking per leg exceeds two-foot bracing (plantarflexors + knee extensors): {}.", (0..3).all(|k| per_leg(&minmax[k]) > per_leg(&minmax[k + 3]))).unwrap();
    let idle: Vec<String> = REPORT_GROUPS[4].1.iter().map(|n| format!("{n} {}", minmax.iter().map(|r| format!("{:.0}", force(r, "right", n))).collect::<Vec<_>>().join("/"))).collect();
    let active: Vec<&str> = REPORT_GROUPS[4].1.iter().copied().filter(|n| minmax.iter().any(|r| force(r, "right", n) >= ACTIVE_N)).collect();
    let zero = if active.is_empty() { "every one stays at zero".to_string() } else { format!("above {ACTIVE_N} N somewhere: {} (section 2, joint demands); the rest stay at zero", active.join(", ")) };
    writeln!(md, "- Antagonists (N, six conditions): {}. Of these, {zero}.", idle.join("; ")).unwrap();
    let hipflex: Vec<String> = ["Sartorius", "Gracilis", "Iliopsoas", "RectusFemoris"].iter().map(|n| format!("{n} {}", minmax.iter().map(|r| format!("{:.0}", force(r, "right", n))).collect::<Vec<_>>().join("/"))).collect();
    writeln!(md, "- Hip flexors (N): {}. Section 1b compares them without the seat.\n", hipflex.join("; ")).unwrap();

    // The seat: both variants, and why.
    md.push_str(&seat_section(model, &average, &factors, t44, &cond, minmax, progress)?);

    // Part B: evidence for the conventions.
    md.push_str(&evidence(model, &average, &factors, t44, &cond, progress)?);

    // Part D: the 144 trials.
    md.push_str(&trials(model, subjects_dir, out, progress)?);
    md.push_str(&super::emg::section(model, subjects_dir, out, progress)?);

    // Part C: muscle mass.
    let standing = json!({"posture": {"convention": "model", "right": zero_posture(), "left": zero_posture()}, "loads": [], "gravity": false});
    let r = predict_value(model, &standing).map_err(|e| e.to_string())?;
    // The three mass bases of export-fe, summed over both legs of the unscaled standing model.
    let total = |basis: crate::tasks::MassBasis| -> f64 {
        r["muscles"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| {
                let side = crate::model::Side::parse(m["side"].as_str().unwrap_or("")).expect("a side");
                let muscle = &model.muscles[model.muscle_index(side, m["name"].as_str().unwrap_or("")).expect("a model muscle")];
                basis.length_m(muscle, f(&m["length_m"]), 1.0).map_or(f64::NAN, |l| crate::tasks::muscle_mass_kg(muscle, l))
            })
            .sum()
    };
    let (path, fibre, tendon) = (total(crate::tasks::MassBasis::Path), total(crate::tasks::MassBasis::Fibre), total(crate::tasks::MassBasis::PathMinusTendon));
    writeln!(md, "## 4. Muscle mass\n").unwrap();
    writeln!(md, "Both legs at the standing posture (every coordinate at zero), {} kg/m³ x PCSA x cos(pennation) x length (Table A1 PCSA and pennation), for the three lengths `legforce export-fe --mass-basis` offers, against the study's {STUDY_MUSCLE_MASS_KG} kg (chapter 2: \"multiplying the cross-sectional area and density of the muscle by its length\", without saying which length):\n", crate::tasks::MUSCLE_DENSITY_KG_M3).unwrap();
    writeln!(md, "| basis | length | total, both legs |\n|---|---|---|").unwrap();
    writeln!(md, "| `path` (default) | muscle-tendon path length at the posture, origin to insertion, tendon included | {path:.2} kg |").unwrap();
    writeln!(md, "| `fibre` | gait2392's optimal fibre length | {fibre:.2} kg |").unwrap();
    writeln!(md, "| `path-minus-tendon` | path length less gait2392's tendon slack length | {tendon:.2} kg |").unwrap();
    writeln!(md, "\nNone is chosen to match {STUDY_MUSCLE_MASS_KG} kg; the default stays the path length. Multi-element muscles weight their elements' lengths by strength share; for a subject the OpenSim lengths scale with the muscle's path at the default pose (as OpenSim's scale tool keeps them in proportion).\n").unwrap();
    Ok(md)
}

fn right_muscles(r: &Value) -> Vec<&Value> {
    r["muscles"].as_array().map(|ms| ms.iter().filter(|m| m["side"] == "right").collect()).unwrap_or_default()
}

/// The muscles within 1e-6 of the largest activation, with their Table 4-1 group.
fn at_level(r: &Value) -> String {
    let beta = f(&r["max_activation"]);
    let names: Vec<String> = right_muscles(r).iter().filter(|m| f(&m["activation"]) >= beta * (1.0 - 1e-6)).map(|m| m["name"].as_str().unwrap_or("?").to_string()).collect();
    names.join(", ")
}

/// The study's largest force over strength in a condition: Table 4-4's forces over the strengths used here (Table A1 times the same factors).
fn study_level(r: &Value, t44: &Value, condition: &str) -> f64 {
    right_muscles(r).iter().map(|m| f(&t44[m["name"].as_str().unwrap_or("")]["forces_N"][condition]) / f(&m["strength_N"])).filter(|v| v.is_finite()).fold(0.0, f64::max)
}

/// Agreement with Table 4-4 over its 35 muscles x 6 conditions: (r, RMS N, total force ratio).
fn table_4_4_agreement(model: &Model, rows: &[Value], t44: &Value) -> (f64, f64, f64) {
    let (mut ours, mut study) = (Vec::new(), Vec::new());
    for (r, c) in rows.iter().zip(CONDITIONS) {
        for name in &model.muscle_names {
            ours.push(force(r, "right", name));
            study.push(f(&t44[name]["forces_N"][c]));
        }
    }
    let rms = (ours.iter().zip(&study).map(|(a, b)| (a - b) * (a - b)).sum::<f64>() / ours.len() as f64).sqrt();
    (pearson(&ours, &study), rms, ours.iter().sum::<f64>() / study.iter().sum::<f64>())
}

fn seat_n(r: &Value) -> f64 {
    f(&r["seat_reactions_N"]["right"]["normal_N"])
}

fn seat_section(model: &Model, average: &Value, factors: &Value, t44: &Value, cond: &dyn Fn(&str) -> Result<Value, String>, with_seat: &[Value], progress: &mut dyn FnMut(&str)) -> Result<String, String> {
    let mut md = String::new();
    let mut no_seat = Vec::new();
    for name in CONDITIONS {
        progress(&format!("Table 4-3 {name} (no seat)"));
        no_seat.push(predict_value(model, &without_seat(condition_request(average, &cond(name)?, factors, "minmax"))).map_err(|e| format!("{name}: {e}"))?);
    }
    writeln!(md, "## 1b. The seat under the thigh\n").unwrap();
    writeln!(md, "The subjects sat on a horizontal seat (section 3.2.3; a force platform under it measured the reaction at the buttock and back). The default `\"seat\": \"thigh\"` models it as a push-only vertical force under each thigh (at mid-thigh, half-way from the hip centre to the knee centre, `seat_point_fraction` {}; frictionless, `seat_friction` {}), solved with the muscles in the same min/max problem. `\"seat\": \"none\"` is the literal variant: only the muscles hold the thigh up. The tables above use the default. Per condition (`minmax`, right leg): the largest activation with and without the seat and the study's (its Table 4-4 forces over the same strengths), the seat's normal force, the muscle moments the demand asks for (N m, OpenSim signs), and the muscles at the min/max level:\n", crate::tasks::request::DEFAULT_SEAT_POINT_FRACTION, crate::tasks::request::DEFAULT_SEAT_FRICTION).unwrap();
    writeln!(md, "| condition | largest activation: seat / none / study | seat normal (N) | muscle moments hip_flexion, knee, ankle, subtalar: seat | the same, no seat | at the level, seat | at the level, no seat |\n|---|---|---|---|---|---|---|").unwrap();
    let moments = |r: &Value| {
        let jm = &r["joint_moments_Nm"]["right"];
        ["hip_flexion", "knee_angle", "ankle_angle", "subtalar_angle"].iter().map(|k| format!("{:.1}", f(&jm[k]))).collect::<Vec<_>>().join(", ")
    };
    for ((r1, r0), c) in with_seat.iter().zip(&no_seat).zip(CONDITIONS) {
        writeln!(md, "| {} | {:.3} / {:.3} / {:.3} | {:.0} | {} | {} | {} | {} |", c.replace("_max_", " "), f(&r1["max_activation"]), f(&r0["max_activation"]), study_level(r1, t44, c), seat_n(r1), moments(r1), moments(r0), at_level(r1), at_level(r0)).unwrap();
    }
    let (rs, rmss, tots) = table_4_4_agreement(model, with_seat, t44);
    let (rn, rmsn, totn) = table_4_4_agreement(model, &no_seat, t44);
    writeln!(md, "\nAgainst Table 4-4 over its {} muscles x {} conditions: with the seat r = {rs:.2}, RMS {rmss:.0} N, total force {tots:.2}x the study's; without it r = {rn:.2}, RMS {rmsn:.0} N, total force {totn:.2}x.\n", model.muscle_names.len(), with_seat.len()).unwrap();
    let hip = ["Iliopsoas", "RectusFemoris", "TensorFasciaeLatae", "GluteusMedius1", "GluteusMedius2", "GluteusMedius3"];
    let c0 = CONDITIONS[0];
    let cells: Vec<String> = hip.iter().map(|n| format!("{n} {:.0} / {:.0} / {:.0}", force(&with_seat[0], "right", n), force(&no_seat[0], "right", n), f(&t44[*n]["forces_N"][c0]))).collect();
    writeln!(md, "Hip muscles at {} (N, seat / none / study): {}.\n", prose_name(c0), cells.join("; ")).unwrap();
    // Where the seat pushes: the seat force moves, the muscles do not (the hip's other coordinates are held).
    writeln!(md, "### Where the seat pushes, and friction\n\nThe {} condition with the contact point moved along the femur (fraction of the hip-to-knee line) and with friction. The seat force changes with the point; the muscles, whose largest change against the default is shown, do not, because only the seat's hip-flexion moment is not already carried by the hip_adduction and hip_rotation supports:\n", prose_name(c0)).unwrap();
    writeln!(md, "| variant | seat normal (N) | friction (N) | largest activation | largest muscle-force change against the default (N) |\n|---|---|---|---|---|").unwrap();
    let base = condition_request(average, &cond(c0)?, factors, "minmax");
    let variants: Vec<(String, Value)> = [0.3, 0.5, 0.7, 0.9]
        .iter()
        .map(|&x| {
            let mut r = base.clone();
            r["seat_point_fraction"] = json!(x);
            (format!("point {x}"), r)
        })
        .chain([0.3, 0.6].iter().map(|&mu| {
            let mut r = base.clone();
            r["seat_friction"] = json!(mu);
            (format!("friction {mu}"), r)
        }))
        .collect();
    for (label, req) in variants {
        progress(&format!("seat variant: {label}"));
        let r = predict_value(model, &req).map_err(|e| e.to_string())?;
        let change = model.muscle_names.iter().map(|n| (force(&r, "right", n) - force(&with_seat[0], "right", n)).abs()).fold(0.0, f64::max);
        let t = &r["seat_reactions_N"]["right"]["tangential_N"];
        writeln!(md, "| {label} | {:.0} | {:.0} | {:.3} | {:.2} |", seat_n(&r), f(&t[0]).hypot(f(&t[1])), f(&r["max_activation"]), change).unwrap();
    }
    writeln!(md).unwrap();
    Ok(md)
}

fn zero_posture() -> Value {
    json!({"hip_flexion": 0, "hip_adduction": 0, "hip_rotation": 0, "knee_angle": 0, "ankle_angle": 0, "subtalar_angle": 0})
}

fn evidence(model: &Model, average: &Value, factors: &Value, t44: &Value, cond: &dyn Fn(&str) -> Result<Value, String>, progress: &mut dyn FnMut(&str)) -> Result<String, String> {
    let mut md = String::new();
    writeln!(md, "## 2. Evidence for the conventions\n").unwrap();
    // Foot line: the calcaneus X axis (heel to toe) against the horizontal.
    writeln!(md, "### Foot line\n\nWith the seed mapping, the angle of the foot line (calcaneus X axis, heel to toe) above the horizontal in each condition; one inclined footplate should give about the same angle in all six:\n").unwrap();
    let mut ws = crate::geometry::Workspace::new(model);
    let mut angles = Vec::new();
    for name in CONDITIONS {
        let c = cond(name)?;
        let p = &c["posture"];
        let seed = crate::tasks::conventions::SeedPosture::new(f(&p["hip_flexion"]), f(&p["hip_abduction"]), f(&p["knee"]), f(&p["ankle"]));
        let q = crate::geometry::LegPosture::from_degrees(seed.to_model_deg());
        crate::geometry::forward_kinematics(model, &mut ws, crate::model::Side::Right, &q, &crate::tasks::conventions::pelvis_pose(crate::tasks::conventions::SEATBACK_DEG));
        let calcn = crate::tasks::conventions::calcaneus(model, crate::model::Side::Right);
        let x = ws.frames[calcn.0 as usize].rotation * nalgebra::Vector3::x();
        angles.push(x.y.atan2(x.x).to_degrees());
    }
    writeln!(md, "| condition | {} |\n|---|{}\n| foot line (deg) | {} |\n", CONDITIONS.join(" | "), "---|".repeat(6), angles.iter().map(|a| format!("{a:.1}")).collect::<Vec<_>>().join(" | ")).unwrap();
    // Sign conventions: flip the pedal Y force or the torque.
    writeln!(md, "### Pedal signs\n\nThe same six conditions (`minmax`) with the documented signs, with the vertical force flipped, and with the torque flipped. Largest activation; plantarflexor and knee-extensor sums (N); antagonist sum (N):\n").unwrap();
    writeln!(md, "| variant | {} |\n|---|{}", CONDITIONS.iter().map(|c| c.replace("_max_", " ")).collect::<Vec<_>>().join(" | "), "---|".repeat(6)).unwrap();
    for (label, fy, mz) in [("as documented", 1.0, 1.0), ("force_y flipped", -1.0, 1.0), ("torque_z flipped", 1.0, -1.0)] {
        let mut cells = Vec::new();
        for name in CONDITIONS {
            progress(&format!("signs {label} {name}"));
            let mut c = cond(name)?;
            c["pedal"]["force_y_N"] = json!(fy * f(&c["pedal"]["force_y_N"]));
            c["pedal"]["torque_z_Nm"] = json!(mz * f(&c["pedal"]["torque_z_Nm"]));
            let cell = match predict_value(model, &condition_request(average, &c, factors, "minmax")) {
                Ok(r) => format!("{:.2}; {:.0}; {:.0}; {:.0}", f(&r["max_activation"]), group_sum(&r, REPORT_GROUPS[0].1), group_sum(&r, REPORT_GROUPS[1].1), group_sum(&r, REPORT_GROUPS[4].1)),
                Err(e) => format!("no solution ({})", e.reason),
            };
            cells.push(cell);
        }
        writeln!(md, "| {label} | {} |", cells.join(" | ")).unwrap();
    }
    writeln!(md).unwrap();
    // Supports: generalized hip reactions (adopted) against free Cartesian plate reactions.
    writeln!(md, "### Supports: hip generalized reactions against Cartesian plate reactions\n\nWhat holds the leg out of the sagittal plane. Adopted: free generalized reactions on hip_adduction and hip_rotation. The alternative (`\"supports\": \"cartesian\"`): free plate reactions at the foot centre (lateral force, moments about the fore-aft and vertical axes). Largest activation; plantarflexors / study; knee extensors / study; tibialis anterior (N):\n").unwrap();
    writeln!(md, "| supports | {} |\n|---|{}", CONDITIONS.iter().map(|c| c.replace("_max_", " ")).collect::<Vec<_>>().join(" | "), "---|".repeat(6)).unwrap();
    let mut largest_ta = [0.0f64; 2];
    for (v, (label, sup)) in [("hip generalized (adopted)", None), ("Cartesian plate", Some("cartesian"))].into_iter().enumerate() {
        let mut cells = Vec::new();
        for name in CONDITIONS {
            progress(&format!("supports {label} {name}"));
            let mut req = condition_request(average, &cond(name)?, factors, "minmax");
            if let Some(s) = sup {
                req["supports"] = json!(s);
            }
            let r = predict_value(model, &req).map_err(|e| format!("{name}: {e}"))?;
            let study = |names: &[&str]| names.iter().map(|n| f(&t44[n]["forces_N"][name])).sum::<f64>();
            largest_ta[v] = largest_ta[v].max(force(&r, "right", "TibialisAnterior"));
            cells.push(format!("{:.2}; {:.2}x; {:.2}x; {:.0}", f(&r["max_activation"]), group_sum(&r, REPORT_GROUPS[0].1) / study(REPORT_GROUPS[0].1), group_sum(&r, REPORT_GROUPS[1].1) / study(REPORT_GROUPS[1].1), force(&r, "right", "TibialisAnterior")));
        }
        writeln!(md, "| {label} | {} |", cells.join(" | ")).unwrap();
    }
    writeln!(md, "\nWith the plate free to push sideways and twist, the inclined foot lets it take part of the ankle and subtalar moments, which changes the plantarflexor share and recruits tibialis anterior (up to {:.0} N, against at most {:.0} N with the hip reactions); the study shows no tibialis anterior, so the hip reactions stay the default.\n", largest_ta[1], largest_ta[0]).unwrap();
    // Demands: gravity, seatback angle, subtalar.
    writeln!(md, "### Joint demands at {} degrees and what moves them\n\nMuscle moments (N m) the {} condition asks for, and the knee-extensor sum (N), under variations that are *not* adopted: they show where the differences from the study come from.\n", knee_of(CONDITIONS[0]), prose_name(CONDITIONS[0])).unwrap();
    writeln!(md, "| variant | hip_flexion | knee_angle | ankle_angle | subtalar_angle | largest activation | knee extensors (N) | tibialis anterior (N) | peroneus brevis (N) |\n|---|---|---|---|---|---|---|---|---|").unwrap();
    let base = cond(CONDITIONS[0])?;
    let documented = crate::tasks::conventions::SEATBACK_DEG;
    let [back_a, back_b] = SEATBACK_TRIES_DEG;
    let seatback = |tilt: f64| {
        let mut r = condition_request(average, &base, factors, "minmax");
        r["seatback_deg"] = json!(documented + tilt);
        (format!("torso line {tilt} deg further back (seatback {})", documented + tilt), r)
    };
    let centre = crate::tasks::conventions::FOOT_CENTRE_CALCN_M;
    let medial_z = centre[2] - MEDIAL_SHIFT_M;
    let variants: Vec<(String, Value)> = vec![
        (format!("as documented (seatback {documented} deg, gravity on)"), condition_request(average, &base, factors, "minmax")),
        ("gravity off".into(), {
            let mut r = condition_request(average, &base, factors, "minmax");
            r["gravity"] = json!(false);
            r
        }),
        seatback(back_a),
        seatback(back_b),
        (format!("foot centre {} cm medial (calcn z {medial_z} m)", 100.0 * MEDIAL_SHIFT_M), {
            let mut r = condition_request(average, &base, factors, "minmax");
            r["foot_centre_calcn_m"] = json!([centre[0], centre[1], medial_z]);
            r
        }),
        ("no seat".into(), without_seat(condition_request(average, &base, factors, "minmax"))),
        ("no seat, gravity off".into(), {
            let mut r = without_seat(condition_request(average, &base, factors, "minmax"));
            r["gravity"] = json!(false);
            r
        }),
    ];
    let mut answers = Vec::new();
    for (label, req) in variants {
        progress(&format!("demand variant: {label}"));
        let r = predict_value(model, &req).map_err(|e| e.to_string())?;
        let jm = &r["joint_moments_Nm"]["right"];
        writeln!(md, "| {label} | {:.1} | {:.1} | {:.1} | {:.1} | {:.3} | {:.0} | {:.0} | {:.0} |", f(&jm["hip_flexion"]), f(&jm["knee_angle"]), f(&jm["ankle_angle"]), f(&jm["subtalar_angle"]), f(&r["max_activation"]), group_sum(&r, REPORT_GROUPS[1].1), force(&r, "right", "TibialisAnterior"), force(&r, "right", "PeroneusBrevis")).unwrap();
        answers.push(r);
    }
    writeln!(md).unwrap();
    let [doc, _, back4, back8, medial, none, none_nog] = answers.as_slice() else { unreachable!("seven variants") };
    let hip = |r: &Value| f(&r["joint_moments_Nm"]["right"]["hip_flexion"]);
    let sub = |r: &Value| f(&r["joint_moments_Nm"]["right"]["subtalar_angle"]);
    let ke = |r: &Value| group_sum(r, REPORT_GROUPS[1].1);
    let ta = |r: &Value| force(r, "right", "TibialisAnterior");
    let pb = |r: &Value| force(r, "right", "PeroneusBrevis");
    writeln!(md, "Reading: without the seat the muscles must supply {:.1} N m of hip flexion, {:.1} N m of it for the leg's weight (gravity on, as specified; {:.1} N m with gravity off), and the hip flexors set the largest activation ({:.3}: {}). The seat, pushing {:.0} N under the thigh, carries {:.1} N m of it, and the largest activation falls to {:.3}, set by {}. The knee-extensor sum at {} degrees ({:.0} N, against the study's {:.0} N) comes from the knee and hip demands of the posture: a torso line {back_a} or {back_b} degrees further back lowers it to {:.0} or {:.0} N, but the study does not give that angle, so it stays at the documented {documented}-degree seatback. The subtalar demand ({:+.1} N m, inversion) comes from the pedal load at the documented foot centre about gait2392's oblique subtalar axis; tibialis posterior carries it (tibialis anterior {:.0} N, peroneus brevis {:.0} N). With the load {} cm medial the demand falls to {:+.1} N m and peroneus brevis rises to {:.0} N (tibialis anterior {:.0} N); the foot centre stays as documented.\n",
        hip(none), hip(none) - hip(none_nog), hip(none_nog), f(&none["max_activation"]), at_level(none), seat_n(doc), hip(none) - hip(doc), f(&doc["max_activation"]), at_level(doc),
        knee_of(CONDITIONS[0]), ke(doc), REPORT_GROUPS[1].1.iter().map(|n| f(&t44[n]["forces_N"][CONDITIONS[0]])).sum::<f64>(), ke(back4), ke(back8), sub(doc), ta(doc), pb(doc), 100.0 * MEDIAL_SHIFT_M, sub(medial), pb(medial), ta(medial)).unwrap();
    Ok(md)
}

/// The same request without the seat (the literal variant: only the muscles hold the thigh up).
pub fn without_seat(mut req: Value) -> Value {
    req["seat"] = json!("none");
    req
}

/// One trial's channels: (subject, test, maximal?, channel, measured, predicted), and the trial's largest activation.
type TrialRows = (Vec<(String, String, bool, &'static str, f64, f64)>, Vec<f64>, Vec<String>);

fn run_trials(model: &Model, subjects_dir: &Path, seat: bool, progress: &mut dyn FnMut(&str)) -> Result<TrialRows, String> {
    let mut rows = Vec::new();
    let mut betas = Vec::new();
    let mut failures = Vec::new();
    for i in 1..=crate::subjects::STUDY_SUBJECTS {
        let subject = read_json(&subjects_dir.join(format!("subject{i:02}.json")))?;
        let id = subject["id"].as_str().unwrap_or("?").to_string();
        let factors = subject["study"]["strength_factors"].clone();
        progress(&format!("Appendix C trials ({}): {id}", if seat { "seat under the thigh" } else { "no seat" }));
        for c in subject["conditions"].as_array().ok_or("conditions")? {
            let test = c["test"].as_str().unwrap_or("?").to_string();
            let req = condition_request(&subject, c, &factors, "minmax");
            match predict_value(model, &if seat { req } else { without_seat(req) }) {
                Ok(r) => {
                    let strengths: Vec<f64> = r["muscles"].as_array().unwrap().iter().filter(|m| m["side"] == "right").map(|m| f(&m["strength_N"])).collect();
                    let forces: Vec<f64> = r["muscles"].as_array().unwrap().iter().filter(|m| m["side"] == "right").map(|m| f(&m["force_N"])).collect();
                    betas.push(f(&r["max_activation"]));
                    for ch in channels::CHANNELS {
                        let predicted = channels::channel_activation(model, crate::model::Side::Right, ch, &forces, &strengths).unwrap_or(f64::NAN);
                        rows.push((id.clone(), test.clone(), c["level"] == "max", ch, f(&c["emg"][ch]), predicted));
                    }
                }
                Err(e) => failures.push(format!("{id} {test}: {e}")),
            }
        }
    }
    Ok((rows, betas, failures))
}

/// Per channel: (correlation, RMS, mean measured, mean predicted, n).
fn channel_stats(rows: &[(String, String, bool, &'static str, f64, f64)], ch: &str) -> (f64, f64, f64, f64, usize) {
    let (m, p): (Vec<f64>, Vec<f64>) = rows.iter().filter(|r| r.3 == ch).map(|r| (r.4, r.5)).unzip();
    let n = m.len() as f64;
    let rms = (m.iter().zip(&p).map(|(a, b)| (a - b) * (a - b)).sum::<f64>() / n).sqrt();
    (pearson(&p, &m), rms, m.iter().sum::<f64>() / n, p.iter().sum::<f64>() / n, m.len())
}

fn trials(model: &Model, subjects_dir: &Path, out: &Path, progress: &mut dyn FnMut(&str)) -> Result<String, String> {
    let mut md = String::new();
    let (rows, betas, failures) = run_trials(model, subjects_dir, true, progress)?;
    let (rows0, betas0, failures0) = run_trials(model, subjects_dir, false, progress)?;
    let mut csv = String::from("subject,test,level,channel,measured_activation,predicted_activation,predicted_without_seat\n");
    for ((s, t, max, ch, m, p), r0) in rows.iter().zip(&rows0) {
        debug_assert!(r0.0 == *s && r0.1 == *t && r0.3 == *ch);
        writeln!(csv, "{s},{t},{},{ch},{m},{p:.6},{:.6}", if *max { "max" } else { "half" }, r0.5).unwrap();
    }
    std::fs::write(out.join("figure_4_5.csv"), csv).map_err(|e| e.to_string())?;
    // Every trial is either solved or a failure.
    let total = betas.len() + failures.len();
    writeln!(md, "## 3. The {total} subject trials against measured EMG (Figure 4-5)\n").unwrap();
    writeln!(md, "Each trial of Appendix C with the subject's own dimensions and mass and the study's Table 4-2 factors, `minmax`, right leg, with the seat under the thigh (the default) and without it (`\"seat\": \"none\"`). Predicted channel activation (force over strength; MG and LG both against Gastrocnemius; GMED and GMAX against the three gluteus medius / maximus parts as a whole, their total force over total strength) against the measured EMG level. Data: [figure_4_5.csv](figure_4_5.csv); plot (default): [figure_4_5.svg](figure_4_5.svg) (measured vertical, predicted horizontal, black maximal, gray {HALF_LEVEL_PERCENT}% trials, as the study's figure; the axes reach the largest value, nothing is clipped).\n").unwrap();
    let beyond = |b: &[f64]| b.iter().filter(|&&x| x > FULL_ACTIVATION + 1e-6).count();
    let mean = |b: &[f64]| b.iter().sum::<f64>() / b.len().max(1) as f64;
    let fails = |f: &[String]| if f.is_empty() { String::new() } else { format!("; without a solution: {}", f.join("; ")) };
    writeln!(md, "Trials solved: {} of {total} with the seat{}, {} of {total} without{}. Largest activation above {FULL_ACTIVATION} (beyond strength): **{} trials with the seat** (mean largest activation {:.2}), {} without (mean {:.2}).\n", betas.len(), fails(&failures), betas0.len(), fails(&failures0), beyond(&betas), mean(&betas), beyond(&betas0), mean(&betas0)).unwrap();
    writeln!(md, "| channel | trials | correlation, seat | RMS, seat | correlation, no seat | RMS, no seat | mean measured | mean predicted, seat | mean predicted, no seat |\n|---|---|---|---|---|---|---|---|---|").unwrap();
    let mut panels = Vec::new();
    let top = rows.iter().map(|r| r.4.max(r.5)).filter(|v| v.is_finite()).fold(1.0, f64::max);
    for ch in channels::CHANNELS {
        let (r1, rms1, mm, mp1, n) = channel_stats(&rows, ch);
        let (r0, rms0, _, mp0, _) = channel_stats(&rows0, ch);
        let r = |x: f64| if x.is_nan() { "n/a (constant)".to_string() } else { format!("{x:.2}") };
        writeln!(md, "| {ch} | {n} | {} | {rms1:.3} | {} | {rms0:.3} | {mm:.3} | {mp1:.3} | {mp0:.3} |", r(r1), r(r0)).unwrap();
        panels.push(Panel { title: ch.to_string(), x_label: "predicted", y_label: "measured", points: rows.iter().filter(|r| r.3 == ch).map(|r| (r.5, r.4, r.2)).collect(), max: (top * 10.0).ceil() / 10.0 });
    }
    writeln!(md).unwrap();
    scatter_grid(&out.join("figure_4_5.svg"), &panels, 4, &format!("Measured (vertical) vs predicted (horizontal) activation, {total} trials, minmax, seat under the thigh"), &[("maximal trials", true), (&format!("{HALF_LEVEL_PERCENT}% trials"), false)])?;
    Ok(md)
}
