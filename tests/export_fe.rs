//! `legforce export-fe`: activations relative to Table A1, masses, and one
//! LS-DYNA curve per muscle, from a request or from a prediction.

use legforce::cli::export_fe::{self, Format, Legs, Options, Units};
use std::collections::{BTreeMap, BTreeSet};
use legforce::tasks::MassBasis;
use legforce::model::{Model, Side};
use serde_json::{json, Value};

fn request(task: &str) -> Value {
    json!({
        "subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
        "strength": {"groups": {"knee_flexors": 0.6225, "knee_extensors": 0.561, "hip_abductors": 0.554, "hip_adductors": 0.593}},
        "task": task,
        "posture": {"convention": "seed", "hip_flexion": 111.5, "hip_abduction": 95.0, "knee": 109.7, "ankle": 64.3},
        "pedal": {"force_x_N": 478.3, "force_y_N": 356.1, "torque_z_Nm": 28.2}
    })
}

#[test]
fn activations_are_relative_to_table_a1_and_masses_follow_the_formula() {
    let model = Model::embedded();
    let prediction = serde_json::to_value(legforce::tasks::predict(&model, &legforce::input::from_value(request("one_foot_braking")).unwrap()).unwrap()).unwrap();
    let solved = Options { legs: Legs::Solved, ..Options::default() };
    let out: Value = serde_json::from_str(&export_fe::run(&model, &prediction.to_string(), Format::Json, &solved).unwrap()).unwrap();
    let ms = out["muscles"].as_array().unwrap();
    assert_eq!(ms.len(), 35);
    for (m, p) in ms.iter().zip(prediction["muscles"].as_array().unwrap()) {
        let muscle = &model.muscles[model.muscle_index(Side::Right, m["name"].as_str().unwrap()).unwrap()];
        let f = p["force_N"].as_f64().unwrap();
        assert!((m["activation_table_a1"].as_f64().unwrap() - f / muscle.strength_n).abs() < 1e-12);
        let mass = 1056.0 * muscle.pcsa_cm2 * 1e-4 * muscle.pennation_deg.to_radians().cos() * p["length_m"].as_f64().unwrap();
        assert!((m["mass_kg"].as_f64().unwrap() - mass).abs() < 1e-12);
    }
    // A request gives the same as its prediction.
    let direct: Value = serde_json::from_str(&export_fe::run(&model, &request("one_foot_braking").to_string(), Format::Json, &solved).unwrap()).unwrap();
    assert_eq!(direct, out);
}

#[test]
fn lsdyna_has_one_ramped_curve_per_muscle_and_side() {
    let model = Model::embedded();
    let deck = export_fe::run(&model, &request("two_foot_bracing").to_string(), Format::Lsdyna, &Options::default()).unwrap();
    assert_eq!(deck.lines().filter(|l| l.starts_with("*DEFINE_CURVE")).count(), 70);
    assert!(deck.contains("Soleus_right") && deck.contains("Soleus_left") && deck.trim_end().ends_with("*END"));
    // Each curve: 0 at t = 0, the target at 30 ms, held.
    let soleus: Vec<&str> = deck.lines().skip_while(|l| !l.starts_with("Soleus_right")).skip(4).take(3).collect();
    let pts: Vec<(f64, f64)> = soleus.iter().map(|l| {
        let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
        (v[0], v[1])
    }).collect();
    assert_eq!(pts[0], (0.0, 0.0));
    assert_eq!(pts[1].0, 0.03);
    assert!(pts[1].1 > 0.0 && pts[1].1 == pts[2].1);
}

/// One-foot braking solves the right leg; the study put the same forces on both FE legs.
#[test]
fn one_foot_braking_writes_both_legs_by_default_and_the_solved_leg_on_request() {
    let model = Model::embedded();
    let text = request("one_foot_braking").to_string();
    let both: Value = serde_json::from_str(&export_fe::run(&model, &text, Format::Json, &Options::default()).unwrap()).unwrap();
    let ms = both["muscles"].as_array().unwrap();
    assert_eq!(ms.len(), 70);
    for (r, l) in ms[..35].iter().zip(&ms[35..]) {
        assert_eq!((r["side"].as_str(), l["side"].as_str()), (Some("right"), Some("left")));
        assert_eq!(r["name"], l["name"]);
        assert_eq!(r["force_N"], l["force_N"]);
        assert_eq!(l["mirrored"], json!(true));
        assert!(r.get("mirrored").is_none());
    }
    let ids: Vec<u64> = ms.iter().map(|m| m["curve_id"].as_u64().unwrap()).collect();
    assert_eq!(ids, (1001..1071).collect::<Vec<u64>>());
    let solved: Value = serde_json::from_str(&export_fe::run(&model, &text, Format::Json, &Options { legs: Legs::Solved, ..Options::default() }).unwrap()).unwrap();
    assert_eq!(solved["muscles"].as_array().unwrap().len(), 35);
    // two-foot bracing solves both legs: nothing is mirrored
    let two: Value = serde_json::from_str(&export_fe::run(&model, &request("two_foot_bracing").to_string(), Format::Json, &Options::default()).unwrap()).unwrap();
    assert!(two["muscles"].as_array().unwrap().iter().all(|m| m.get("mirrored").is_none()));
    let deck = export_fe::run(&model, &text, Format::Lsdyna, &Options::default()).unwrap();
    assert_eq!(deck.matches("*DEFINE_CURVE_TITLE").count(), 70);
    assert!(deck.contains("Soleus_left") && deck.contains("(mirrored)"));
}

/// The mass bases against hand-computed values for one muscle: soleus, gait2392's
/// optimal fibre length 0.05 m and tendon slack length 0.25 m (the .osim's numbers),
/// Table A1's PCSA and pennation, the unscaled standing model.
#[test]
fn mass_bases_give_the_documented_lengths() {
    let model = Model::embedded();
    let standing = json!({"posture": {"convention": "model", "right": {"hip_flexion": 0, "hip_adduction": 0, "hip_rotation": 0, "knee_angle": 0, "ankle_angle": 0, "subtalar_angle": 0}}, "loads": [], "gravity": false}).to_string();
    let soleus = &model.muscles[model.muscle_index(Side::Right, "Soleus").unwrap()];
    let per_m = 1056.0 * soleus.pcsa_cm2 * 1e-4 * soleus.pennation_deg.to_radians().cos();
    let get = |basis: MassBasis| -> (f64, f64) {
        let v: Value = serde_json::from_str(&export_fe::run(&model, &standing, Format::Json, &Options { legs: Legs::Solved, mass_basis: basis, ..Options::default() }).unwrap()).unwrap();
        assert_eq!(v["mass_basis"], json!(basis.name()));
        let m = v["muscles"].as_array().unwrap().iter().find(|m| m["name"] == "Soleus").unwrap().clone();
        (m["mass_kg"].as_f64().unwrap(), v["total_mass_kg"].as_f64().unwrap())
    };
    let (path, path_total) = get(MassBasis::Path);
    let (fibre, fibre_total) = get(MassBasis::Fibre);
    let (tendon, tendon_total) = get(MassBasis::PathMinusTendon);
    assert!((fibre - per_m * 0.05).abs() < 1e-12, "{fibre}");
    let path_len = path / per_m;
    assert!((tendon - per_m * (path_len - 0.25)).abs() < 1e-12, "{tendon}");
    assert!(fibre_total < tendon_total.max(fibre_total) + 1e-12 && tendon_total < path_total && fibre_total < path_total);
}

// ---- the LS-DYNA deck (issue 14 part 4) ----

fn deck_options() -> Options {
    Options { units: Units::MmMsKgKn, id_offset: 5000, t0_ms: 10.0, mat_muscle: true, ..Options::default() }
}

fn prediction_text() -> String {
    let model = Model::embedded();
    serde_json::to_value(legforce::tasks::predict(&model, &legforce::input::from_value(request("one_foot_braking")).unwrap()).unwrap()).unwrap().to_string()
}

/// (keyword, data lines) in order; comment lines dropped, a `_TITLE` keyword's title line kept apart.
fn blocks(deck: &str) -> Vec<(String, Option<String>, Vec<String>)> {
    let mut out: Vec<(String, Option<String>, Vec<String>)> = Vec::new();
    let mut want_title = false;
    for l in deck.lines() {
        if l.starts_with('$') {
            continue;
        }
        if let Some(k) = l.strip_prefix('*') {
            want_title = k.ends_with("_TITLE");
            out.push((k.to_string(), None, Vec::new()));
        } else if want_title {
            out.last_mut().unwrap().1 = Some(l.to_string());
            want_title = false;
        } else {
            out.last_mut().expect("data before the first keyword").2.push(l.to_string());
        }
    }
    out
}

/// A card of fixed fields: at most `n` fields of `width`, each blank or a number, and (as written) never touching the one before.
fn fields(line: &str, width: usize, n: usize) -> Vec<f64> {
    assert!(line.len() <= width * n, "card wider than {n} x {width}: {line:?}");
    assert_eq!(line.len() % width, 0, "card not a whole number of {width}-wide fields: {line:?}");
    let widths: Vec<usize> = vec![width; line.len() / width];
    fields_of(line, &widths)
}

/// A card of fixed fields of the given widths, exactly.
fn fields_of(line: &str, widths: &[usize]) -> Vec<f64> {
    assert_eq!(line.len(), widths.iter().sum::<usize>(), "card {line:?} is not fields of {widths:?}");
    let mut at = 0;
    widths
        .iter()
        .map(|&w| {
            let f = &line[at..at + w];
            at += w;
            assert!(f.starts_with(' '), "field {f:?} fills its {w} columns in {line:?}");
            f.trim().parse::<f64>().unwrap_or_else(|_| panic!("field {f:?} of {line:?} is not a number"))
        })
        .collect()
}

fn curves(deck: &str) -> BTreeMap<String, (u32, Vec<(f64, f64)>)> {
    blocks(deck)
        .into_iter()
        .filter(|b| b.0 == "DEFINE_CURVE_TITLE")
        .map(|(_, title, lines)| {
            let id = fields(&lines[0], 10, 8)[0] as u32;
            let pts = lines[1..].iter().map(|l| {
                let v = fields(l, 20, 2);
                (v[0], v[1])
            }).collect();
            (title.unwrap(), (id, pts))
        })
        .collect()
}

#[test]
fn every_data_card_is_in_fixed_columns() {
    let model = Model::embedded();
    let map = export_fe::parse_id_map(&model, r#"{"Soleus_right": {"part": 81035}, "Soleus_left": {"part": 81070}}"#).unwrap();
    let with_mat = export_fe::run(&model, &prediction_text(), Format::Lsdyna, &Options { id_map: Some(map), ..deck_options() }).unwrap();
    let with_force = export_fe::run(&model, &prediction_text(), Format::Lsdyna, &Options { force_curves: true, ..Options::default() }).unwrap();
    for deck in [&with_mat, &with_force] {
        assert_eq!(deck.lines().next(), Some("*KEYWORD"));
        assert_eq!(deck.lines().last(), Some("*END"));
        assert!(deck.contains("*INCLUDE"), "the header says how to include it");
        let mut kinds = BTreeSet::new();
        for (k, title, lines) in blocks(deck) {
            kinds.insert(k.clone());
            if let Some(t) = title {
                assert!(!t.is_empty() && t.len() <= 80, "title {t:?}");
            }
            match k.as_str() {
                "DEFINE_CURVE_TITLE" => {
                    assert_eq!(fields(&lines[0], 10, 8).len(), 7);
                    assert!(lines.len() >= 4);
                    for l in &lines[1..] {
                        assert_eq!(fields(l, 20, 2).len(), 2, "{l:?}");
                    }
                }
                "MAT_MUSCLE_TITLE" => {
                    assert_eq!(lines.len(), 2);
                    assert_eq!(fields(&lines[0], 10, 8).len(), 8);
                    assert_eq!(fields(&lines[1], 10, 8).len(), 5);
                }
                // PID I8, ADDMASS F16, FINMASS F16: the *ELEMENT keywords' layout.
                "ELEMENT_MASS_PART" => lines.iter().for_each(|l| assert_eq!(fields_of(l, &[8, 16, 16]).len(), 3)),
                "KEYWORD" | "END" => assert!(lines.is_empty()),
                other => panic!("unexpected keyword *{other}"),
            }
        }
        assert!(kinds.contains("DEFINE_CURVE_TITLE"));
    }
    assert!(with_mat.contains("*ELEMENT_MASS_PART") && with_mat.contains("*MAT_MUSCLE_TITLE"));
}

#[test]
fn ids_start_after_the_offset_and_follow_the_muscle_not_the_list() {
    let model = Model::embedded();
    let text = prediction_text();
    let mut full = curves(&export_fe::run(&model, &text, Format::Lsdyna, &deck_options()).unwrap());
    // With *MAT_MUSCLE, Table A2's three shared curves follow the 140 per-muscle ids.
    let a2: BTreeSet<u32> = full.iter().filter(|(t, _)| t.starts_with("TableA2_")).map(|(_, c)| c.0).collect();
    assert_eq!(a2, (5141..=5143).collect::<BTreeSet<u32>>());
    full.retain(|t, _| !t.starts_with("TableA2_"));
    let ids: BTreeSet<u32> = full.values().map(|c| c.0).collect();
    assert_eq!(ids, (5001..=5070).collect::<BTreeSet<u32>>());
    assert_eq!(full["Soleus_right"].0, 5001, "Table A1's first row");
    assert_eq!(full["Soleus_left"].0, 5036);
    // The same prediction, its muscles reversed and every other one dropped, solved leg only.
    let mut p: Value = serde_json::from_str(&text).unwrap();
    let ms: Vec<Value> = p["muscles"].as_array().unwrap().iter().rev().step_by(2).cloned().collect();
    let kept = ms.len();
    p["muscles"] = Value::Array(ms);
    let mut filtered = curves(&export_fe::run(&model, &p.to_string(), Format::Lsdyna, &Options { legs: Legs::Solved, ..deck_options() }).unwrap());
    filtered.retain(|t, _| !t.starts_with("TableA2_"));
    assert_eq!(filtered.len(), kept);
    for (title, (id, _)) in &filtered {
        assert_eq!(*id, full[title].0, "{title}");
    }
    // The default offset keeps the old numbering 1001..1070.
    let default: BTreeSet<u32> = curves(&export_fe::run(&model, &text, Format::Lsdyna, &Options::default()).unwrap()).values().map(|c| c.0).collect();
    assert_eq!(default, (1001..=1070).collect::<BTreeSet<u32>>());
}

#[test]
fn times_are_in_ms_with_the_t0_offset_and_forces_in_kn() {
    let model = Model::embedded();
    let text = prediction_text();
    let json: Value = serde_json::from_str(&export_fe::run(&model, &text, Format::Json, &Options::default()).unwrap()).unwrap();
    let soleus = json["muscles"].as_array().unwrap().iter().find(|m| m["name"] == "Soleus").unwrap().clone();
    let (a, f) = (soleus["activation_table_a1"].as_f64().unwrap(), soleus["force_N"].as_f64().unwrap());
    assert!(a > 0.0);
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-8 * y.abs().max(1.0);
    let check = |pts: &[(f64, f64)], times: [f64; 4], v: f64| {
        assert_eq!(pts.len(), 4, "{pts:?}");
        for (p, t) in pts.iter().zip(times) {
            assert!(close(p.0, t), "{pts:?} against {times:?}");
        }
        assert_eq!((pts[0].1, pts[1].1), (0.0, 0.0));
        assert!(close(pts[2].1, v) && close(pts[3].1, v), "{pts:?} against {v}");
    };
    let ms = curves(&export_fe::run(&model, &text, Format::Lsdyna, &Options { mat_muscle: false, force_curves: true, ..deck_options() }).unwrap());
    check(&ms["Soleus_right"].1, [0.0, 10.0, 40.0, 1000.0], a);
    check(&ms["Soleus_right_force"].1, [0.0, 10.0, 40.0, 1000.0], f / 1000.0);
    assert_eq!(ms["Soleus_right_force"].0, 5071);
    let s = curves(&export_fe::run(&model, &text, Format::Lsdyna, &Options { t0_ms: 10.0, ramp_ms: 20.0, force_curves: true, ..Options::default() }).unwrap());
    check(&s["Soleus_right"].1, [0.0, 0.010, 0.030, 1.0], a);
    check(&s["Soleus_right_force"].1, [0.0, 0.010, 0.030, 1.0], f);
    // t0 = 0: the old three-point ramp.
    assert_eq!(curves(&export_fe::run(&model, &text, Format::Lsdyna, &Options::default()).unwrap())["Soleus_right"].1.len(), 3);
}

#[test]
fn mat_muscle_cards_reference_every_curve_with_the_table_a1_stress() {
    let model = Model::embedded();
    let deck = export_fe::run(&model, &prediction_text(), Format::Lsdyna, &deck_options()).unwrap();
    let defined: BTreeSet<u32> = curves(&deck).values().map(|c| c.0).collect();
    let mut referenced = BTreeSet::new();
    let mut n = 0;
    for (_, title, lines) in blocks(&deck).into_iter().filter(|b| b.0 == "MAT_MUSCLE_TITLE") {
        n += 1;
        let (c1, c2) = (fields(&lines[0], 10, 8), fields(&lines[1], 10, 8));
        assert!(c2[0] < 0.0, "ALM < 0 names a curve");
        referenced.insert((-c2[0]) as u32);
        assert_eq!(c1[0], -c2[0], "material id = its curve id");
        assert_eq!(c2[1], 1.0, "SFR constant");
        // SVS, SVR, SSP: Table A2's active force-length, force-velocity and passive curves.
        assert_eq!(&c2[2..5], &[-5141.0, -5142.0, -5143.0], "{title:?}");
        referenced.extend(c2[2..5].iter().map(|x| (-x) as u32));
        let title = title.unwrap();
        let (name, side) = title.rsplit_once('_').unwrap();
        let m = &model.muscles[model.muscle_index(if side == "left" { Side::Left } else { Side::Right }, name).unwrap()];
        // PIS in GPa = kN/mm^2 from N / cm^2; RO 1056 kg/m^3 in kg/mm^3.
        let pis = m.strength_n * 1e-3 / (m.pcsa_cm2 * 100.0);
        assert!((c1[4] - pis).abs() <= 1e-4 * pis, "{title}: PIS {} against {pis}", c1[4]);
        assert!((c1[1] - 1.056e-6).abs() < 1e-12, "{title}: RO {}", c1[1]);
    }
    assert_eq!(n, 70);
    assert_eq!(referenced, defined, "every curve referenced, every reference defined");
}

/// The deck's Table A2 curves are the table's points as printed (values typed here from the
/// dissertation's Appendix A, independently of the extraction tool), unit-free in either system.
#[test]
fn table_a2_curves_are_the_printed_points_whatever_the_units() {
    let model = Model::embedded();
    let text = prediction_text();
    for units in [Units::SN, Units::MmMsKgKn] {
        let c = curves(&export_fe::run(&model, &text, Format::Lsdyna, &Options { units, ..deck_options() }).unwrap());
        let (fl, fv, pe) = (&c["TableA2_active_force_length"].1, &c["TableA2_active_force_velocity"].1, &c["TableA2_passive_force_length"].1);
        assert_eq!((fl.len(), fv.len(), pe.len()), (17, 41, 13));
        // Spot points of each column: (1.045, 0.993333) the active peak; (0, 1) isometric; (1.5, 1.17) passive.
        assert!(fl.contains(&(1.045, 0.993333)) && fl.contains(&(0.40350, 0.0)) && fl[0] == (-5.0, 0.0));
        assert!(fv.contains(&(0.0, 1.0)) && fv.contains(&(-0.5, 0.166667)) && fv.last() == Some(&(1.0, 1.774455)));
        assert!(pe.contains(&(1.5, 1.17)) && pe.contains(&(1.0, 0.0)) && pe.last() == Some(&(5.0, 2.0)));
        // Shape: active force only strictly between 0.4035 and 1.61875 l0; the passive force is zero up to l0 and never falls.
        assert!(fl.iter().all(|&(x, y)| (y == 0.0) == !(0.4035 < x && x < 1.61875)), "{fl:?}");
        assert!(pe.iter().all(|&(x, y)| x > 1.0 || y == 0.0) && pe.windows(2).all(|w| w[1].1 >= w[0].1));
    }
    let json: Value = serde_json::from_str(&export_fe::run(&model, &text, Format::Json, &deck_options()).unwrap()).unwrap();
    assert_eq!(json["table_a2_curve_ids"], serde_json::json!({"active_force_length": 5141, "active_force_velocity": 5142, "passive_force_length": 5143}));
}

#[test]
fn bad_flags_and_id_maps_are_refused_with_the_flag_named() {
    let model = Model::embedded();
    let text = prediction_text();
    let err = |o: Options| export_fe::run(&model, &text, Format::Lsdyna, &o).err().expect("refused").to_string();
    assert!(err(Options { ramp_ms: 0.0, ..Options::default() }).starts_with("--ramp:"));
    assert!(err(Options { t0_ms: -1.0, ..Options::default() }).starts_with("--t0:"));
    assert!(err(Options { t0_ms: 990.0, ..Options::default() }).starts_with("--t0:"));
    assert!(err(Options { force_curves: true, mat_muscle: true, ..Options::default() }).starts_with("--force-curves:"));
    let map_err = |s: &str| export_fe::parse_id_map(&model, s).err().expect("refused").to_string();
    assert!(map_err("[1]").starts_with("--id-map:"));
    assert!(map_err(r#"{"Soleus_middle": {"part": 1}}"#).starts_with("--id-map.Soleus_middle:"));
    assert!(map_err(r#"{"Nothing_right": {"part": 1}}"#).contains("no muscle Nothing"));
    assert!(map_err(r#"{"Soleus_right": {"prt": 1}}"#).contains("prt"));
    assert!(map_err(r#"{"Soleus_right": {"part": 0}}"#).starts_with("--id-map.Soleus_right.part:"));
    assert!(map_err(r#"{"Soleus_right": {"part": 7}, "Soleus_left": {"part": 7}}"#).contains("also"));
    // A mapped part gets the muscle's mass as its final mass.
    let map = export_fe::parse_id_map(&model, r#"{"Soleus_right": {"part": 81035}}"#).unwrap();
    let deck = export_fe::run(&model, &text, Format::Lsdyna, &Options { id_map: Some(map), ..Options::default() }).unwrap();
    let json: Value = serde_json::from_str(&export_fe::run(&model, &text, Format::Json, &Options::default()).unwrap()).unwrap();
    let mass = json["muscles"][0]["mass_kg"].as_f64().unwrap();
    let (_, _, lines) = blocks(&deck).into_iter().find(|b| b.0 == "ELEMENT_MASS_PART").unwrap();
    let card = fields_of(&lines[0], &[8, 16, 16]);
    assert_eq!(card[0], 81035.0);
    assert!((card[2] - mass).abs() < 1e-5 * mass, "{} against {mass}", card[2]);
}
