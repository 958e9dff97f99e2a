//! A processed EMG session drives strength tuning end to end: synthetic CSV
//! recordings of the six MVC tests -> `emg::process_manifest` -> tuning input
//! -> `tuning::tune_value`, checked against tuning the same facts entered by hand.

use legforce::model::Model;
use serde_json::{json, Value};
use std::path::Path;

mod synthetic_mvc;

use synthetic_mvc::{mvc_csv, peak_test, Lcg, CHANNELS};

/// One recording file with the study's channel names as labels.
fn recording(path: &Path, test: &str, force: f64, rng: &mut Lcg) {
    let labels: [String; 12] = std::array::from_fn(|i| CHANNELS[i].to_string());
    std::fs::write(path, mvc_csv(test, force, rng, &labels, None)).unwrap();
}

#[test]
fn a_processed_session_tunes_like_the_same_facts_by_hand() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let subject: Value = serde_json::from_str(&std::fs::read_to_string(root.join("subjects/subject01.json")).unwrap()).unwrap();
    let dir = std::env::temp_dir().join(format!("legforce-emg-tuning-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng = Lcg(2026);
    let tests = ["knee_flexion", "knee_extension", "hip_flexion", "hip_extension", "hip_abduction", "hip_adduction"];
    let mut recordings = Vec::new();
    for test in tests {
        let force = subject["mvc_forces_N"][test].as_f64().unwrap();
        let file = format!("{test}_1.csv");
        recording(&dir.join(&file), test, force, &mut rng);
        recordings.push(json!({"file": file, "test": test, "repetition": 1}));
    }
    let channels: serde_json::Map<String, Value> = CHANNELS.iter().map(|c| (c.to_string(), json!(c))).chain([("Fx".to_string(), json!("force"))]).collect();
    let manifest = json!({"session_date": "2026-01-31", "channels": channels, "recordings": recordings});
    std::fs::write(dir.join("manifest.json"), manifest.to_string()).unwrap();

    let processed = legforce::emg::process_manifest(&dir.join("manifest.json")).unwrap();
    let session = serde_json::to_value(&processed).unwrap();
    for ch in CHANNELS {
        assert_eq!(session["channel_max"][ch]["test"], peak_test(ch), "{ch} peaks where designed");
    }
    let typed_subject: legforce::tuning::TuningRequest = legforce::input::from_value(subject.clone()).unwrap();
    let input = serde_json::to_value(legforce::tuning::from_session::tuning_input(&typed_subject, &processed)).unwrap();
    for test in tests {
        let (measured, designed) = (input["mvc_forces_N"][test].as_f64().unwrap(), subject["mvc_forces_N"][test].as_f64().unwrap());
        assert!((measured - designed - 2.0).abs() < 1e-6 * designed, "{test}: hold-window force {measured} vs {designed} + 2 N baseline");
    }
    let model = Model::embedded();
    let from_emg = legforce::tuning::tune_value(&model, &input).unwrap();

    let mut by_hand = subject.clone();
    by_hand["mvc_forces_N"] = input["mvc_forces_N"].clone();
    for ch in ["RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX"] {
        by_hand["emg_max"][ch] = json!({"test": peak_test(ch), "activation": 1.0});
    }
    let expected = legforce::tuning::tune_value(&model, &by_hand).unwrap();
    assert_eq!(from_emg["group_factors"], expected["group_factors"]);
    assert_eq!(from_emg["channels"], expected["channels"]);
    for g in ["knee_flexors", "knee_extensors", "hip_abductors", "hip_adductors"] {
        let f = from_emg["group_factors"][g].as_f64().unwrap();
        assert!(f.is_finite() && f > 0.0, "{g}: {f}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Keep only these columns of a CSV text.
fn columns(csv: &str, keep: &[&str]) -> String {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let idx: Vec<usize> = header.iter().enumerate().filter(|(_, h)| **h == "time_s" || keep.contains(h)).map(|(i, _)| i).collect();
    let mut out = String::new();
    for line in std::iter::once(header.join(",").as_str()).chain(lines) {
        let f: Vec<&str> = line.split(',').collect();
        out.push_str(&idx.iter().map(|&i| f[i]).collect::<Vec<_>>().join(","));
        out.push('\n');
    }
    out
}

/// Issue 16: a 4-channel EMG system (RF, VL, BFLH, TA and the force) records
/// the six MVC tests. The session processes with the four channels; tuning
/// from it tunes the knee extensors (RF, VL) and flexors (BFLH), reports that
/// the hip abductors and adductors had no channel (factor 1.0), and equals
/// tuning the same facts entered by hand.
#[test]
fn a_four_channel_session_tunes_the_groups_it_has() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let subject: Value = serde_json::from_str(&std::fs::read_to_string(root.join("subjects/subject01.json")).unwrap()).unwrap();
    let dir = std::env::temp_dir().join(format!("legforce-emg-4ch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let four = ["RF", "VL", "BFLH", "TA"];
    let mut rng = Lcg(16);
    let tests = ["knee_flexion", "knee_extension", "hip_flexion", "hip_extension", "hip_abduction", "hip_adduction"];
    let mut recordings = Vec::new();
    for test in tests {
        let force = subject["mvc_forces_N"][test].as_f64().unwrap();
        let labels: [String; 12] = std::array::from_fn(|i| CHANNELS[i].to_string());
        let csv = columns(&mvc_csv(test, force, &mut rng, &labels, None), &[four.as_slice(), &["Fx"]].concat());
        assert_eq!(csv.lines().next().unwrap(), "time_s,TA,RF,VL,BFLH,Fx");
        let file = format!("{test}_1.csv");
        std::fs::write(dir.join(&file), csv).unwrap();
        recordings.push(json!({"file": file, "test": test, "repetition": 1}));
    }
    let channels: serde_json::Map<String, Value> = four.iter().map(|c| (c.to_string(), json!(c))).chain([("Fx".to_string(), json!("force"))]).collect();
    let manifest = json!({"session_date": "2026-01-31", "channels": channels, "recordings": recordings});
    std::fs::write(dir.join("manifest.json"), manifest.to_string()).unwrap();

    let processed = legforce::emg::process_manifest(&dir.join("manifest.json")).unwrap();
    let session = serde_json::to_value(&processed).unwrap();
    assert_eq!(session["channel_max"].as_object().unwrap().keys().collect::<Vec<_>>(), ["TA", "RF", "VL", "BFLH"]);
    for t in session["trials"].as_array().unwrap() {
        assert_eq!(t["activation"].as_object().unwrap().len(), 4, "{t}");
    }
    for ch in four {
        assert_eq!(session["channel_max"][ch]["test"], peak_test(ch), "{ch}");
    }
    assert!(
        processed.notes.iter().any(|n| n.contains("maps 4 of the 12 study channels; not recorded: MG, LG, SOL, VM, AL, BFSH, GMED, GMAX")),
        "{:?}",
        processed.notes
    );

    let typed_subject: legforce::tuning::TuningRequest = legforce::input::from_value(subject.clone()).unwrap();
    let input = serde_json::to_value(legforce::tuning::from_session::tuning_input(&typed_subject, &processed)).unwrap();
    assert_eq!(input["emg_max"].as_object().unwrap().keys().collect::<Vec<_>>(), ["BFLH", "RF", "VL"]);
    let model = Model::embedded();
    let tuned = legforce::tuning::tune_value(&model, &input).unwrap();
    let warnings: Vec<&str> = tuned["warnings"].as_array().unwrap().iter().map(|w| w.as_str().unwrap()).collect();
    for w in [
        "hip_abductors: no channel tuned (needs GMED, GMAX); factor falls back to 1.0",
        "hip_adductors: no channel tuned (needs AL); factor falls back to 1.0",
    ] {
        assert!(warnings.contains(&w), "{warnings:?}");
    }
    assert!(!warnings.iter().any(|w| w.starts_with("knee_extensors") || w.starts_with("knee_flexors")), "{warnings:?}");
    assert_eq!(tuned["group_factors"]["hip_abductors"], 1.0);
    assert_eq!(tuned["group_factors"]["hip_adductors"], 1.0);
    for g in ["knee_flexors", "knee_extensors"] {
        let f = tuned["group_factors"][g].as_f64().unwrap();
        assert!(f.is_finite() && f > 0.0 && f != 1.0, "{g}: {f}");
    }
    let mut by_hand = subject.clone();
    by_hand["mvc_forces_N"] = input["mvc_forces_N"].clone();
    by_hand["emg_max"] = json!({});
    for ch in ["RF", "VL", "BFLH"] {
        by_hand["emg_max"][ch] = json!({"test": peak_test(ch), "activation": 1.0});
    }
    let expected = legforce::tuning::tune_value(&model, &by_hand).unwrap();
    assert_eq!(tuned["group_factors"], expected["group_factors"]);
    assert_eq!(tuned["channels"], expected["channels"]);
    let _ = std::fs::remove_dir_all(&dir);
}
