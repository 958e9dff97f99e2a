//! Every public C3D file in `../shared/c3d` (real labs' files, kept beside
//! the repository, never copied into it) against what independent readers
//! read from it: `tests/fixtures/c3d/survey.json`, written by
//! `tools/c3d_survey.py` with ezc3d 1.7.2 (and, for the MIPS files ezc3d
//! refuses, the `c3d` package 0.6.0).
//!
//! A file with analog channels must open with the reference's labels, units,
//! rate and sample count, and its values at the recorded samples, its
//! extremes, mean and RMS within the file's resolution: half a count
//! (`|ANALOG:SCALE x ANALOG:GEN_SCALE| / 2`) for integer files, 1e-6 relative
//! (float32) for floating-point files. A file without analog channels must be
//! refused naming `ANALOG:USED`.
//!
//! Without `../shared` the test prints that it skipped, and fails when
//! `CI=true` (CI has `../shared`).
use std::path::{Path, PathBuf};

use legforce::emg::io::{read_c3d_bytes, Recording};
use serde_json::Value;

fn shared() -> Option<PathBuf> {
    let d = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/c3d");
    if d.is_dir() {
        return Some(d);
    }
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("{} is missing: CI must have ../shared beside the repository", d.display());
    }
    eprintln!("SKIPPED: {} is missing (the public C3D files live in ../shared)", d.display());
    None
}

fn survey() -> Value {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/c3d/survey.json");
    serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"))
}

/// Largest difference over the resolution, for the report; panics past 1.
fn compare(name: &str, rec: &Recording, want: &Value) -> f64 {
    let labels: Vec<String> = want["labels"].as_array().unwrap().iter().map(|l| l.as_str().unwrap().to_string()).collect();
    assert_eq!(rec.labels, labels, "{name}: labels");
    let units: Vec<String> = want["units"].as_array().unwrap().iter().map(|l| l.as_str().unwrap().to_string()).collect();
    if !units.is_empty() {
        assert_eq!(rec.units, units, "{name}: units");
    }
    assert_eq!(rec.sample_rate, f(&want["rate"]), "{name}: rate");
    let float = want["float_data"].as_bool().unwrap();
    let gen = f(&want["gen_scale"]);
    let mut worst = 0.0f64;
    for (c, w) in want["channels"].as_array().unwrap().iter().enumerate() {
        let x = &rec.channels[c];
        let label = &rec.labels[c];
        assert_eq!(x.len() as u64, w["samples"].as_u64().unwrap(), "{name} {label}: samples");
        let sg = (f(&want["scale"][c]) * gen).abs();
        let tol = |b: f64| if float { 1e-6 * b.abs().max(sg) + 1e-12 } else { 0.5 * sg + 1e-12 * b.abs() };
        let mut check = |what: String, a: f64, b: f64| {
            let r = (a - b).abs() / tol(b);
            assert!(r <= 1.0, "{name} {label} {what}: legforce {a}, reference {b} (tolerance {})", tol(b));
            worst = worst.max(r);
        };
        for (i, v) in w["at"].as_array().unwrap().iter().zip(w["values"].as_array().unwrap()) {
            let i = i.as_u64().unwrap() as usize;
            check(format!("sample {i}"), x[i], f(v));
        }
        let n = x.len() as f64;
        let (mut imin, mut imax) = (0, 0);
        for (i, v) in x.iter().enumerate() {
            if *v < x[imin] {
                imin = i;
            }
            if *v > x[imax] {
                imax = i;
            }
        }
        check("min".into(), x[imin], f(&w["min"]));
        check("max".into(), x[imax], f(&w["max"]));
        check("mean".into(), x.iter().sum::<f64>() / n, f(&w["mean"]));
        check("rms".into(), (x.iter().map(|v| v * v).sum::<f64>() / n).sqrt(), f(&w["rms"]));
    }
    worst
}

#[test]
fn every_public_c3d_file_reads_as_the_independent_readers_do() {
    let Some(dir) = shared() else { return };
    let s = survey();
    let files = s["files"].as_object().unwrap();
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.to_ascii_lowercase().ends_with(".c3d"))
        .collect();
    names.sort();
    assert_eq!(names, files.keys().cloned().collect::<Vec<_>>(), "the survey covers exactly the files in {}", dir.display());
    let (mut opened, mut refused) = (0, 0);
    for name in &names {
        let want = &files[name];
        let bytes = std::fs::read(dir.join(name)).unwrap();
        assert_eq!(legforce::util::sha256_hex(&bytes), want["sha256"].as_str().unwrap(), "{name}: the survey is of this file");
        let got = read_c3d_bytes(name, &bytes);
        if want["used"].as_u64() == Some(0) {
            match got {
                Err(legforce::emg::io::ReadError::C3d(m)) => {
                    assert!(m.contains("ANALOG:USED"), "{name}: {m}");
                    eprintln!("{name}: refused: {m}");
                    refused += 1;
                }
                other => panic!("{name}: no analog channels, yet {:?}", other.map(|r| r.labels)),
            }
            continue;
        }
        let rec = got.unwrap_or_else(|e| panic!("{name}: {} reads it, legforce refuses: {e:?}", want["reference"]));
        let worst = compare(name, &rec, want);
        eprintln!(
            "{name}: {} channels x {} samples at {} Hz equal {} within {:.2e} of the tolerance{}",
            rec.labels.len(),
            rec.len(),
            rec.sample_rate,
            want["reference"].as_str().unwrap(),
            worst,
            if rec.notes.is_empty() { String::new() } else { format!("; notes: {}", rec.notes.join("; ")) }
        );
        opened += 1;
    }
    eprintln!("{opened} files open and match, {refused} refused for having no analog channels");
    assert_eq!(opened + refused, names.len());
}

/// The same trial written for DEC, Intel and MIPS processors, as integers and
/// as floats: the three processors give the same values, sample for sample.
#[test]
fn the_three_processor_types_read_alike() {
    let Some(dir) = shared() else { return };
    let read = |n: &str| read_c3d_bytes(n, &std::fs::read(dir.join(n)).unwrap()).unwrap();
    for kind in ["int", "real"] {
        let pc = read(&format!("c3dorg_pc_{kind}.c3d"));
        for other in ["dec", "sgi"] {
            let o = read(&format!("c3dorg_{other}_{kind}.c3d"));
            assert_eq!(o.labels, pc.labels);
            assert_eq!(o.sample_rate, pc.sample_rate);
            assert_eq!(o.channels, pc.channels, "{other}_{kind} vs pc_{kind}");
        }
    }
}
