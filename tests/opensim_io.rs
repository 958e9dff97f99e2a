//! The OpenSim storage files of `legforce export --format sto|mot` and `legforce
//! moment-arms --format sto|mot` against what OpenSim 4.6 read from them
//! (tests/fixtures/opensim_io/read_back.json, written by tools/opensim_sto_check.py with
//! `opensim.TimeSeriesTable` and `opensim.Storage`): same labels, inDegrees, row and column
//! counts, and values within 1e-6. And what OpenSim read is what the JSON said: the
//! predictions' forces, activations and postures, the moment-arms response's numbers.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const TOL: f64 = 1e-6;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn fixture() -> Value {
    serde_json::from_str(&std::fs::read_to_string(root().join("tests/fixtures/opensim_io/read_back.json")).unwrap()).unwrap()
}

fn temp_dir() -> PathBuf {
    let mut b = [0u8; 8];
    getrandom::fill(&mut b).unwrap();
    let d = std::env::temp_dir().join(format!("legforce-opensim-io-{}-{:x}", std::process::id(), u64::from_le_bytes(b)));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn legforce(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_legforce")).args(args).current_dir(root()).output().unwrap()
}

/// A storage file as written: header keys, labels after `time`, times, rows.
struct Parsed {
    first_line: String,
    header: Vec<(String, String)>,
    labels: Vec<String>,
    times: Vec<f64>,
    rows: Vec<Vec<f64>>,
}

fn parse(path: &Path) -> Parsed {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let first_line = lines.next().unwrap().to_string();
    let mut header = Vec::new();
    for l in lines.by_ref() {
        if l == "endheader" {
            break;
        }
        let (k, v) = l.split_once('=').unwrap_or_else(|| panic!("{}: header line {l:?} is not key=value", path.display()));
        header.push((k.to_string(), v.to_string()));
    }
    let cols: Vec<String> = lines.next().unwrap().split('\t').map(String::from).collect();
    assert_eq!(cols[0], "time");
    let (mut times, mut rows) = (Vec::new(), Vec::new());
    for l in lines {
        let v: Vec<f64> = l.split('\t').map(|x| x.parse().unwrap()).collect();
        assert_eq!(v.len(), cols.len(), "{}: a row of {} values under {} labels", path.display(), v.len(), cols.len());
        times.push(v[0]);
        rows.push(v[1..].to_vec());
    }
    Parsed { first_line, header, labels: cols[1..].to_vec(), times, rows }
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= TOL
}

/// Every file OpenSim read is written again by today's exporter, and matches.
#[test]
fn exported_files_read_back_by_opensim_match_the_exporter_within_1e_6() {
    let fx = fixture();
    let files = fx["files"].as_object().unwrap();
    assert_eq!(files.len(), 11, "force, activation, posture; length, 6 moment arms, posture");
    let out = temp_dir();
    let mut commands: Vec<&str> = files.values().map(|f| f["command"].as_str().unwrap()).collect();
    commands.dedup();
    for c in &commands {
        let mut args: Vec<&str> = c.split(' ').skip(1).collect();
        let o = out.to_str().unwrap();
        args.extend(["--out", o]);
        let r = legforce(&args);
        assert!(r.status.success(), "{c}: {}", String::from_utf8_lossy(&r.stderr));
    }
    for (name, want) in files {
        let got = parse(&out.join(name));
        let header: std::collections::BTreeMap<_, _> = got.header.iter().cloned().collect();
        assert_eq!(got.first_line, want["storage_name"].as_str().unwrap(), "{name}: the name line");
        assert_eq!(header.get("version").map(String::as_str), Some("1"), "{name}");
        for key in ["inDegrees", "nRows", "nColumns"] {
            assert_eq!(header.get(key).map(String::as_str), want["metadata"][key].as_str(), "{name}: {key}");
        }
        assert_eq!(header["nRows"].parse::<usize>().unwrap(), got.rows.len(), "{name}");
        assert_eq!(header["nColumns"].parse::<usize>().unwrap(), got.labels.len() + 1, "{name}");
        assert_eq!(want["storage_in_degrees"].as_bool().unwrap(), name.ends_with(".mot"), "{name}: OpenSim's Storage reads inDegrees");
        let labels: Vec<&str> = want["labels"].as_array().unwrap().iter().map(|l| l.as_str().unwrap()).collect();
        assert_eq!(got.labels, labels, "{name}: labels");
        let times = floats(&want["times"]);
        assert_eq!(got.times.len(), times.len(), "{name}");
        assert!(got.times.iter().zip(&times).all(|(a, b)| close(*a, *b)), "{name}: times");
        for (i, row) in want["values"].as_array().unwrap().iter().enumerate() {
            for (j, b) in floats(row).iter().enumerate() {
                let a = got.rows[i][j];
                assert!(close(a, *b), "{name} row {i} {}: exporter {a}, OpenSim read {b}", labels[j]);
            }
        }
    }
}

/// What OpenSim read is the JSON's numbers: forces and activations by muscle and side,
/// the model's posture, lengths and moment arms by muscle.
#[test]
fn what_opensim_read_is_what_the_json_said() {
    let fx = fixture();
    let f = &fx["files"];
    let preds: Value = serde_json::from_str(&std::fs::read_to_string(root().join("tests/fixtures/opensim_io/predictions.json")).unwrap()).unwrap();
    let preds = preds.as_array().unwrap();
    let column = |file: &str, label: &str| -> Vec<f64> {
        let j = f[file]["labels"].as_array().unwrap().iter().position(|l| l == label).unwrap_or_else(|| panic!("{file}: no column {label}"));
        f[file]["values"].as_array().unwrap().iter().map(|r| r[j].as_f64().unwrap()).collect()
    };
    let mut n = 0;
    for (i, p) in preds.iter().enumerate() {
        for m in p["muscles"].as_array().unwrap() {
            let sfx = if m["side"] == "right" { "_r" } else { "_l" };
            let label = format!("{}{sfx}", m["name"].as_str().unwrap());
            assert!(close(column("legforce_force.sto", &label)[i], m["force_N"].as_f64().unwrap()), "{label}");
            assert!(close(column("legforce_activation.sto", &label)[i], m["activation"].as_f64().unwrap()), "{label}");
            n += 1;
        }
        for (side, sfx) in [("right", "_r"), ("left", "_l")] {
            for (c, v) in p["model_posture_deg"][side].as_object().unwrap() {
                assert!(close(column("legforce_posture.mot", &format!("{c}{sfx}"))[i], v.as_f64().unwrap()), "{c}{sfx}");
            }
        }
    }
    assert_eq!(n, 140, "two predictions of both legs");
    let r = legforce(&["moment-arms", "--input", "tests/fixtures/opensim_io/moment_arms_request.json"]);
    assert!(r.status.success());
    let arms: Value = serde_json::from_slice(&r.stdout).unwrap();
    for (i, res) in arms["results"].as_array().unwrap().iter().enumerate() {
        for (m, l) in res["length_m"].as_object().unwrap() {
            assert!(close(column("arms_Length.sto", &format!("{m}_l"))[i], l.as_f64().unwrap()), "{m}");
            for (c, v) in res["moment_arm_m"][m].as_object().unwrap() {
                assert!(close(column(&format!("arms_MomentArm_{c}_l.sto"), &format!("{m}_l"))[i], v.as_f64().unwrap()), "{m} {c}");
            }
        }
    }
    // The first posture was given in the model's coordinates: the .mot has it back.
    let first = [60.0, -5.0, 0.0, -40.0, 10.0, 0.0];
    for (k, c) in ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle", "ankle_angle", "subtalar_angle"].iter().enumerate() {
        assert!(close(column("arms_posture.mot", &format!("{c}_l"))[0], first[k]), "{c}");
    }
}

#[test]
fn bad_export_input_exits_non_zero_with_one_line_naming_the_field() {
    let out = temp_dir();
    let o = out.to_str().unwrap();
    let cases: [(&[&str], &str); 5] = [
        (&["export", "--format", "sto", "--input", "tests/fixtures/opensim_io/moment_arms_request.json", "--out", o], "task"),
        (&["export", "--format", "sto", "--input", "tests/fixtures/opensim_io/predictions.json", "--out", o, "--dt", "0"], "--dt"),
        (&["export", "--format", "sto", "--input", "tests/fixtures/opensim_io/predictions.json", "--out", o, "--name", "../up"], "--name"),
        (&["moment-arms", "--format", "mot", "--input", "tests/fixtures/opensim_io/predictions.json", "--out", o], "(body)"),
        (&["moment-arms", "--format", "sto", "--input", "tests/fixtures/opensim_io/moment_arms_request.json"], "--out"),
    ];
    for (args, field) in cases {
        let r = legforce(args);
        assert!(!r.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(err.contains(field), "{args:?}: {err}");
    }
    // Predictions that solve different legs cannot share one file's columns.
    let preds: Value = serde_json::from_str(&std::fs::read_to_string(root().join("tests/fixtures/opensim_io/predictions.json")).unwrap()).unwrap();
    let mut one_leg = preds[1].clone();
    let right: Vec<Value> = one_leg["muscles"].as_array().unwrap().iter().filter(|m| m["side"] == "right").cloned().collect();
    one_leg["muscles"] = Value::Array(right);
    let mixed = out.join("mixed.json");
    std::fs::write(&mixed, serde_json::to_string(&vec![preds[0].clone(), one_leg]).unwrap()).unwrap();
    let fresh = out.join("none");
    let r = legforce(&["export", "--format", "sto", "--input", mixed.to_str().unwrap(), "--out", fresh.to_str().unwrap()]);
    assert!(!r.status.success());
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(err.contains("[1].muscles") && err.lines().count() == 1, "{err}");
    assert!(!fresh.exists(), "nothing written when the input is refused");
}
