//! Loads every file in `subjects/` and cross-checks the data against what the
//! dissertation prints about them. Tolerances are worst-case bounds from the
//! printed rounding (half a unit of the last printed digit on each input and on
//! the printed result). Entries beyond those bounds must be listed in
//! `DOCUMENTED` (and in subjects/README.md); the tests fail on any other
//! discrepancy and also if a documented one disappears.

use legforce::subjects::{
    self, Condition, EmgChannel, Level, StudyTables, SubjectError, SubjectFile, TestName, MODEL_MUSCLES,
};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("subjects")
}

fn subjects() -> Vec<SubjectFile> {
    (1..=12)
        .map(|i| subjects::load(dir().join(format!("subject{i:02}.json"))).unwrap_or_else(|e| panic!("{e}")))
        .collect()
}

fn average() -> SubjectFile {
    subjects::load(dir().join("average.json")).unwrap_or_else(|e| panic!("{e}"))
}

fn tables() -> StudyTables {
    subjects::load_study_tables(dir().join("study_tables.json")).unwrap_or_else(|e| panic!("{e}"))
}

fn cond(s: &SubjectFile, c: Condition) -> &subjects::ConditionRecord {
    s.condition(c).unwrap_or_else(|| panic!("{}: no {c}", s.id))
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

fn sd(v: &[f64]) -> f64 {
    let m = mean(v);
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() as f64 - 1.0)).sqrt()
}

/// Worst-case effect of rounding each of n inputs by up to `h` on their sample sd.
fn sd_rounding(h: f64, n: usize) -> f64 {
    h * (n as f64 / (n as f64 - 1.0)).sqrt()
}

const EPS: f64 = 1e-9;

/// Discrepancies beyond printed rounding, as "table: entry". Keep in sync with
/// subjects/README.md ("Discrepancies").
const DOCUMENTED: &[&str] = &[
    // Table 3-6 vs sqrt(X^2+Y^2) of Appendix C (printed, computed from Appendix C).
    "3-6: subject10 one_foot_braking_max_120", // 799 vs 797.70
    "3-6: subject10 one_foot_braking_max_105", // 933 vs 930.57
    "3-6: subject10 two_foot_bracing_max_90",  // 917 vs 914.55
];

fn documented(prefix: &str) -> BTreeSet<String> {
    DOCUMENTED.iter().filter(|d| d.starts_with(prefix)).map(|d| d.to_string()).collect()
}

#[test]
fn every_file_in_subjects_loads() {
    let mut seen = BTreeSet::new();
    for entry in std::fs::read_dir(dir()).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        if name == "README.md" {
            continue;
        }
        assert!(name.ends_with(".json"), "unexpected file in subjects/: {name}");
        if name == "study_tables.json" {
            subjects::load_study_tables(&path).unwrap_or_else(|e| panic!("{e}"));
        } else {
            let f = subjects::load(&path).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(format!("{}.json", f.id), name, "id does not match file name");
            let n = if f.is_average() { 6 } else { 12 };
            assert_eq!(f.conditions.len(), n, "{name}");
        }
        seen.insert(name);
    }
    let mut want: BTreeSet<String> = (1..=12).map(|i| format!("subject{i:02}.json")).collect();
    want.insert("average.json".into());
    want.insert("study_tables.json".into());
    assert_eq!(seen, want);
}

#[test]
fn test_names() {
    let all = TestName::all();
    assert_eq!(all.len(), 18);
    let names: BTreeSet<String> = all.iter().map(|t| t.to_string()).collect();
    assert_eq!(names.len(), 18);
    for t in [
        "knee_extension",
        "knee_flexion",
        "hip_extension",
        "hip_flexion",
        "hip_abduction",
        "hip_adduction",
        "one_foot_braking_half_105",
        "two_foot_bracing_max_90",
    ] {
        assert!(names.contains(t), "{t}");
    }
    let c: Condition = "one_foot_braking_max_90".parse().unwrap();
    assert_eq!((c.task.as_str(), c.level, c.knee_target_deg), ("one_foot_braking", Level::Max, 90));
}

/// Table 4-3 (printed to 0.1) against the mean over the 12 subjects of
/// Appendix C's maximal conditions (printed as integers, so the mean is known
/// to +-0.5): tolerance 0.5 + 0.05.
#[test]
fn table_4_3_is_mean_of_appendix_c() {
    let s = subjects();
    let t = tables();
    let tol = 0.5 + 0.05 + EPS;
    let mut bad = BTreeSet::new();
    let mut not_reproduced = Vec::new();
    let mut worst: f64 = 0.0;
    for c in Condition::maximal() {
        let col = &t.table_4_3.columns[&c.to_string()];
        let rows: [(&str, f64, fn(&subjects::ConditionRecord) -> f64); 7] = [
            ("hip_extension_angle_deg", col.hip_extension_angle_deg, |r| r.posture.hip_flexion),
            ("hip_abduction_angle_deg", col.hip_abduction_angle_deg, |r| r.posture.hip_abduction),
            ("knee_angle_deg", col.knee_angle_deg, |r| r.posture.knee),
            ("ankle_angle_deg", col.ankle_angle_deg, |r| r.posture.ankle),
            ("force_x_N", col.force_x_n, |r| r.pedal.force_x_n),
            ("force_y_N", col.force_y_n, |r| r.pedal.force_y_n),
            ("torque_z_Nm", col.torque_z_nm, |r| r.pedal.torque_z_nm),
        ];
        for (name, printed, get) in rows {
            let v: Vec<f64> = s.iter().map(|x| get(cond(x, c))).collect();
            let m = mean(&v);
            let d = printed - m;
            worst = worst.max(d.abs());
            if d.abs() > tol {
                bad.insert(format!("4-3: {c} {name}"));
            }
            if d.abs() > 0.05 + EPS {
                not_reproduced.push(format!("{c} {name}: printed {printed}, mean {m:.3}, diff {d:+.3}"));
            }
        }
    }
    println!("Table 4-3 entries not reproduced to 0.1 from Appendix C's printed integers ({}):", not_reproduced.len());
    for l in &not_reproduced {
        println!("  {l}");
    }
    println!("largest |Table 4-3 - mean(Appendix C)| = {worst:.3}");
    assert_eq!(bad, documented("4-3:"));
}

/// average.json carries Table 4-3 and the Table 3-1/3-4/3-5 means verbatim.
#[test]
fn average_file_matches_printed_tables() {
    let a = average();
    let t = tables();
    for c in Condition::maximal() {
        let r = cond(&a, c);
        let col = &t.table_4_3.columns[&c.to_string()];
        assert_eq!(r.posture.hip_flexion, col.hip_extension_angle_deg);
        assert_eq!(r.posture.hip_abduction, col.hip_abduction_angle_deg);
        assert_eq!(r.posture.knee, col.knee_angle_deg);
        assert_eq!(r.posture.ankle, col.ankle_angle_deg);
        assert_eq!(r.pedal.force_x_n, col.force_x_n);
        assert_eq!(r.pedal.force_y_n, col.force_y_n);
        assert_eq!(r.pedal.torque_z_nm, col.torque_z_nm);
    }
    let an = &a.anthropometry;
    let m = &t.table_3_1.mean;
    assert_eq!(
        [an.age_yr, an.stature_cm, an.mass_kg, an.knee_height_cm, an.buttock_knee_length_cm, an.hip_breadth_cm],
        [m["age_yr"], m["stature_cm"], m["mass_kg"], m["knee_height_cm"], m["buttock_knee_length_cm"], m["hip_breadth_cm"]]
    );
    let m = &t.table_3_4.mean;
    assert_eq!(
        [a.segments.hip_to_hip_cm, a.segments.femur_cm, a.segments.leg_cm],
        [m["hip_to_hip_cm"], m["femur_cm"], m["leg_cm"]]
    );
    for test in subjects::MvcTest::ALL {
        assert_eq!(a.mvc_forces_n.get(test), t.table_3_5.mean[test.as_str()]);
    }
}

/// Table 3-6 (integers) against sqrt(X^2+Y^2) of Appendix C (integers): the
/// resultant of rounded X, Y is off by at most 0.5 (|X|+|Y|)/R, plus 0.5 for
/// Table 3-6's own rounding.
#[test]
fn table_3_6_is_resultant_of_appendix_c() {
    let s = subjects();
    let t = tables();
    let mut bad = BTreeSet::new();
    for x in &s {
        for c in Condition::maximal() {
            let p = &cond(x, c).pedal;
            let r = p.resultant_n();
            let tol = 0.5 * (p.force_x_n.abs() + p.force_y_n.abs()) / r + 0.5 + EPS;
            let printed = t.table_3_6.subjects[&x.id][&c.to_string()];
            if (printed - r).abs() > tol {
                println!("Table 3-6 {} {c}: printed {printed}, sqrt(X^2+Y^2) = {r:.2} (X {}, Y {}), diff {:+.2}, bound {tol:.2}",
                    x.id, p.force_x_n, p.force_y_n, printed - r);
                bad.insert(format!("3-6: {} {c}", x.id));
            }
        }
    }
    assert_eq!(bad, documented("3-6:"));
}

/// Table 3-6's Mean and sd rows against its own per-subject entries.
#[test]
fn table_3_6_summary_rows() {
    let t = tables().table_3_6;
    for c in Condition::maximal() {
        let k = c.to_string();
        let v: Vec<f64> = t.subjects.values().map(|m| m[&k]).collect();
        let (m, s) = (mean(&v), sd(&v));
        println!("Table 3-6 {k}: mean printed {} computed {m:.2}; sd printed {} computed {s:.2}", t.mean[&k], t.sd[&k]);
        assert!((t.mean[&k] - m).abs() <= 0.5 + 0.5 + EPS, "{k} mean");
        assert!((t.sd[&k] - s).abs() <= sd_rounding(0.5, 12) + 0.5 + EPS, "{k} sd");
    }
}

fn check_summary(name: &str, rows: &subjects::SummaryRows, values: &[(&str, Vec<f64>)], h_in: f64, h_out: f64) {
    for (k, v) in values {
        let (m, s) = (mean(v), sd(v));
        let (pm, ps) = (rows.mean[*k], rows.sd[*k]);
        println!("Table {name} {k}: mean printed {pm} computed {m:.3}; sd printed {ps} computed {s:.3}");
        assert!((pm - m).abs() <= h_in + h_out + EPS, "Table {name} {k} mean: printed {pm}, computed {m}");
        assert!((ps - s).abs() <= sd_rounding(h_in, v.len()) + h_out + EPS, "Table {name} {k} sd: printed {ps}, computed {s}");
    }
}

/// Table 3-4 (and 3-1, 3-5) Mean/sd rows against the subjects' values.
#[test]
fn table_3_4_3_1_3_5_means_are_subject_means() {
    let s = subjects();
    let t = tables();
    let col = |f: fn(&SubjectFile) -> f64| s.iter().map(f).collect::<Vec<f64>>();
    check_summary(
        "3-4",
        &t.table_3_4,
        &[
            ("hip_to_hip_cm", col(|x| x.segments.hip_to_hip_cm)),
            ("femur_cm", col(|x| x.segments.femur_cm)),
            ("leg_cm", col(|x| x.segments.leg_cm)),
        ],
        0.05,
        0.05,
    );
    check_summary("3-1", &t.table_3_1, &[("age_yr", col(|x| x.anthropometry.age_yr))], 0.5, 0.05);
    check_summary(
        "3-1",
        &t.table_3_1,
        &[
            ("stature_cm", col(|x| x.anthropometry.stature_cm)),
            ("mass_kg", col(|x| x.anthropometry.mass_kg)),
            ("knee_height_cm", col(|x| x.anthropometry.knee_height_cm)),
            ("buttock_knee_length_cm", col(|x| x.anthropometry.buttock_knee_length_cm)),
            ("hip_breadth_cm", col(|x| x.anthropometry.hip_breadth_cm)),
        ],
        0.05,
        0.05,
    );
    let mvc: Vec<(&str, Vec<f64>)> = subjects::MvcTest::ALL
        .iter()
        .map(|&m| (m.as_str(), s.iter().map(|x| x.mvc_forces_n.get(m)).collect()))
        .collect();
    check_summary("3-5", &t.table_3_5, &mvc, 0.5, 0.5);
    // The text of Section 3.2.1 says "ranged in age from 21 to 34 years"; Table 3-1
    // lists subject 7 as 20 (documented in README).
    let ages = col(|x| x.anthropometry.age_yr);
    assert_eq!(ages.iter().cloned().fold(f64::MAX, f64::min), 20.0);
    assert_eq!(ages.iter().cloned().fold(f64::MIN, f64::max), 34.0);
}

fn group_channels(group: &str) -> &'static [EmgChannel] {
    match group {
        "knee_flexors" => &[EmgChannel::BFLH, EmgChannel::BFSH],
        "knee_extensors" => &[EmgChannel::RF, EmgChannel::VL, EmgChannel::VM],
        "hip_abductors" => &[EmgChannel::GMED, EmgChannel::GMAX],
        "hip_adductors" => &[EmgChannel::AL],
        _ => unreachable!(),
    }
}

/// Table 4-2 factors against the mean of Appendix D ratios within each group
/// (ratios printed to 0.01, Table 4-2 to 0.01: tolerance 0.005 + 0.005).
#[test]
fn table_4_2_is_group_mean_of_appendix_d() {
    let s = subjects();
    let t = tables();
    let mut bad = BTreeSet::new();
    for x in &s {
        let d = x.study.appendix_d.as_ref().unwrap();
        let f = &x.study.strength_factors;
        assert_eq!(&t.table_4_2.subjects[&x.id], f, "{}: Table 4-2 in study_tables.json", x.id);
        for (g, printed) in [
            ("knee_flexors", f.knee_flexors),
            ("knee_extensors", f.knee_extensors),
            ("hip_abductors", f.hip_abductors),
            ("hip_adductors", f.hip_adductors),
        ] {
            let ratios: Vec<f64> = group_channels(g).iter().map(|&c| d.get(c).unwrap().ratio).collect();
            let m = mean(&ratios);
            if (printed - m).abs() > 0.005 + EPS {
                println!("Table 4-2 {} {g}: printed {printed}, mean of Appendix D ratios {ratios:?} = {m:.4}", x.id);
            }
            if (printed - m).abs() > 0.01 + EPS {
                bad.insert(format!("4-2: {} {g}", x.id));
            }
        }
    }
    assert_eq!(bad, documented("4-2:"));
}

/// The average subject's factors are the Table 4-2 column means (to the digits given).
#[test]
fn average_strength_factors_are_table_4_2_means() {
    let a = average();
    let t = tables();
    let f = &a.study.strength_factors;
    let col = |g: fn(&subjects::StrengthFactors) -> f64| mean(&t.table_4_2.subjects.values().map(g).collect::<Vec<_>>());
    for (name, used, m) in [
        ("knee_flexors", f.knee_flexors, col(|x| x.knee_flexors)),
        ("knee_extensors", f.knee_extensors, col(|x| x.knee_extensors)),
        ("hip_abductors", f.hip_abductors, col(|x| x.hip_abductors)),
        ("hip_adductors", f.hip_adductors, col(|x| x.hip_adductors)),
    ] {
        println!("{name}: used {used}, mean of Table 4-2 {m:.5}");
        assert!((used - m).abs() <= 0.0005 + EPS, "{name}");
    }
}

/// Appendix D: printed Model/Subject against model / subject. First-order bound
/// from rounding subject and model to 0.01 plus the printed ratio's rounding.
#[test]
fn appendix_d_ratio_is_model_over_subject() {
    let mut bad = Vec::new();
    for x in subjects() {
        for (ch, r) in x.study.appendix_d.as_ref().unwrap().iter() {
            let q = r.model / r.subject;
            let tol = 0.005 / r.subject + r.model * 0.005 / (r.subject * r.subject) + 0.005 + EPS;
            if (r.ratio - q).abs() > tol {
                bad.push(format!("{} {}: {} / {} = {q:.4}, printed {}", x.id, ch.as_str(), r.model, r.subject, r.ratio));
            }
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}

/// Appendix D's maximum-EMG trials that are braking conditions: the activation
/// (Subject column) must be the Appendix C EMG of that channel in that condition.
#[test]
fn appendix_d_maxima_agree_with_appendix_c() {
    let mut checked = 0;
    for x in subjects() {
        let m = x.emg_max.as_ref().unwrap();
        for (ch, e) in m.iter() {
            let d = &x.study.appendix_d.as_ref().unwrap().get(ch).unwrap();
            assert_eq!(e.activation, d.subject);
            assert_eq!(e.trial, d.trial);
            if let Some(c) = e.test.parse::<TestName>().unwrap().condition() {
                assert_eq!(cond(&x, c).emg.as_ref().unwrap().get(ch), e.activation, "{} {}", x.id, ch.as_str());
                checked += 1;
            }
        }
    }
    assert!(checked > 20, "{checked}");
}

/// Table 3-8 against the mean of Appendix C's RF, VL, VM (both printed to 0.01).
#[test]
fn table_3_8_is_mean_of_appendix_c() {
    let s = subjects();
    let t = tables();
    for c in Condition::maximal() {
        for ch in [EmgChannel::RF, EmgChannel::VL, EmgChannel::VM] {
            let printed = t.table_3_8.activation[&c.to_string()][ch.as_str()];
            let v: Vec<f64> = s.iter().map(|x| cond(x, c).emg.as_ref().unwrap().get(ch)).collect();
            let m = mean(&v);
            assert!((printed - m).abs() <= 0.01 + EPS, "{c} {}: printed {printed}, mean {m}", ch.as_str());
        }
    }
}

/// The one printed negative EMG level (Table C4, subject 10, LG = -0.01) is the
/// only value below zero; the loader accepts it (EMG_MIN = -0.01).
#[test]
fn negative_emg_is_only_the_documented_one() {
    let mut neg = Vec::new();
    for x in subjects() {
        for r in &x.conditions {
            for ch in EmgChannel::ALL {
                let e = r.emg.as_ref().unwrap().get(ch);
                if e < 0.0 {
                    neg.push(format!("{} {} {} {e}", x.id, r.test, ch.as_str()));
                }
            }
        }
    }
    assert_eq!(neg, vec!["subject10 one_foot_braking_half_120 LG -0.01".to_string()]);
}

/// Table 4-4 has the 35 model muscles; Table 4-1 groups all but Piriformis.
#[test]
fn table_4_4_and_4_1_muscles() {
    let t = tables();
    let t44: BTreeSet<&str> = t.table_4_4.muscles.keys().map(|s| s.as_str()).collect();
    assert_eq!(t44, MODEL_MUSCLES.iter().copied().collect());
    assert_eq!(t.table_4_4.table_order.len(), 35);
    let grouped: BTreeSet<&str> = t.table_4_1.muscle_group.keys().map(|s| s.as_str()).collect();
    let ungrouped: Vec<&str> = MODEL_MUSCLES.iter().copied().filter(|m| !grouped.contains(m)).collect();
    assert_eq!(ungrouped, vec!["Piriformis"]);
    assert_eq!(t.table_4_4.muscles["VastusLateralis"].forces_n["one_foot_braking_max_90"], 972.0);
}

// ---------------------------------------------------------------------------
// Refusal of bad files
// ---------------------------------------------------------------------------

fn subject01_json() -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir().join("subject01.json")).unwrap()).unwrap()
}

fn refuse(v: &serde_json::Value) -> SubjectError {
    let text = serde_json::to_string(v).unwrap();
    match subjects::from_json_str(&text, Path::new("bad.json")) {
        Ok(_) => panic!("accepted a bad file"),
        Err(e) => e,
    }
}

fn assert_invalid(e: SubjectError, field: &str, reason_part: &str) {
    let msg = e.to_string();
    assert_eq!(e.field(), Some(field), "{msg}");
    assert!(msg.contains(field) && msg.contains(reason_part), "{msg}");
}

#[test]
fn bad_fields_are_refused_naming_the_field() {
    let mut v = subject01_json();
    v["anthropometry"]["mass_kg"] = serde_json::json!(-74.0);
    assert_invalid(refuse(&v), "anthropometry.mass_kg", "positive");

    let mut v = subject01_json();
    v["mvc_forces_N"]["hip_flexion"] = serde_json::json!(-1.0);
    assert_invalid(refuse(&v), "mvc_forces_N.hip_flexion", "negative force");

    let mut v = subject01_json();
    v["conditions"][2]["pedal"]["force_x_N"] = serde_json::json!(-10.0);
    assert_invalid(refuse(&v), "conditions[2].pedal.force_x_N", "negative force");

    let mut v = subject01_json();
    v["conditions"][0]["emg"]["RF"] = serde_json::json!(1.2);
    assert_invalid(refuse(&v), "conditions[0].emg.RF", "outside 0..1");

    let mut v = subject01_json();
    v["conditions"][0]["emg"]["TA"] = serde_json::json!(-0.2);
    assert_invalid(refuse(&v), "conditions[0].emg.TA", "outside 0..1");

    let mut v = subject01_json();
    v["conditions"][1]["test"] = serde_json::json!("one_foot_braking_max_95");
    assert_invalid(refuse(&v), "conditions[1].test", "unknown test name");

    let mut v = subject01_json();
    v["emg_max"]["RF"]["test"] = serde_json::json!("ankle_flexion");
    assert_invalid(refuse(&v), "emg_max.RF.test", "unknown test name");

    let mut v = subject01_json();
    v["emg_max"]["RF"]["trial"] = serde_json::json!("ankle flexion");
    assert_invalid(refuse(&v), "emg_max.RF.trial", "unknown trial label");

    let mut v = subject01_json();
    v["conditions"][1]["knee_target_deg"] = serde_json::json!(90);
    assert_invalid(refuse(&v), "conditions[1].knee_target_deg", "disagrees");

    let mut v = subject01_json();
    v["conditions"].as_array_mut().unwrap().remove(4);
    assert_invalid(refuse(&v), "conditions", "missing condition");

    // Unknown and missing fields are refused by serde, naming the field.
    let mut v = subject01_json();
    v["segments"]["tibia_cm"] = serde_json::json!(40.0);
    let e = refuse(&v);
    assert!(matches!(e, SubjectError::Parse { .. }) && e.to_string().contains("tibia_cm"), "{e}");
    let mut v = subject01_json();
    v["anthropometry"].as_object_mut().unwrap().remove("stature_cm");
    let e = refuse(&v);
    assert!(e.to_string().contains("stature_cm"), "{e}");

    // Non-finite values cannot be written in JSON; validate() still refuses them.
    let mut f = subjects::load(dir().join("subject01.json")).unwrap();
    f.segments.leg_cm = f64::NAN;
    assert_invalid(f.validate(Path::new("mem")).unwrap_err(), "segments.leg_cm", "not finite");
    let mut f = subjects::load(dir().join("subject01.json")).unwrap();
    f.conditions[3].pedal.torque_z_nm = f64::INFINITY;
    assert_invalid(f.validate(Path::new("mem")).unwrap_err(), "conditions[3].pedal.torque_z_Nm", "not finite");
}
