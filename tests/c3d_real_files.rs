//! The public C3D files in `../shared/c3d` (real labs' files, kept beside the
//! repository, never copied into it): a lock on exactly what legforce's reader
//! gives, the labels, units, rate and samples (a SHA-256 over the f64 samples)
//! of each file, or its refusal. `tests/c3d_survey.rs` checks the values
//! against independent readers; this test catches any change at all.
//!
//! `tests/fixtures/c3d/real_files.json` is written by this test
//! (`UPDATE_C3D_REAL=1`). History: first written with the `c3dio` crate; when
//! legforce's own reader replaced it, 13 files gave bit-identical samples, 3
//! that `c3dio` refused opened (`c3dorg_Vicon_analysis`, `ezc3d_FP_Type1`,
//! `ezc3d_Kistler`), and `c3dorg_16bitanalog` changed in the 7 channels whose
//! `ANALOG:OFFSET` -32768 is read as unsigned (`c3dio` gave LFSW 65493 to
//! 65542, ezc3d and legforce -43 to 6).
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use legforce::emg::io::read_c3d_bytes;
use serde_json::{json, Value};
use sha2::{Digest, Sha256};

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

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/c3d/real_files.json")
}

fn digest(name: &str, bytes: &[u8]) -> Value {
    match read_c3d_bytes(name, bytes) {
        Ok(r) => {
            let mut h = Sha256::new();
            for c in &r.channels {
                for v in c {
                    h.update(v.to_le_bytes());
                }
            }
            json!({
                "ok": true,
                "labels": r.labels,
                "units": r.units,
                "rate": r.sample_rate,
                "samples": r.len(),
                "sha256_samples": legforce::util::hex(&h.finalize()),
            })
        }
        Err(e) => json!({"ok": false, "error": format!("{e:?}")}),
    }
}

#[test]
fn real_files_read_exactly_as_locked() {
    let Some(dir) = shared() else { return };
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e} (the CI keeps ../shared beside the repository)", dir.display()))
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.to_ascii_lowercase().ends_with(".c3d"))
        .collect();
    names.sort();
    assert!(names.len() >= 18, "{names:?}");
    let now: BTreeMap<String, Value> = names
        .iter()
        .map(|n| (n.clone(), digest(n, &std::fs::read(dir.join(n)).unwrap())))
        .collect();
    if std::env::var_os("UPDATE_C3D_REAL").is_some() {
        std::fs::write(fixture(), serde_json::to_string_pretty(&now).unwrap() + "\n").unwrap();
        return;
    }
    let before: BTreeMap<String, Value> =
        serde_json::from_slice(&std::fs::read(fixture()).unwrap()).unwrap();
    assert_eq!(now.keys().collect::<Vec<_>>(), before.keys().collect::<Vec<_>>());
    for (name, was) in &before {
        assert_eq!(&now[name], was, "{name}: the reader's result changed (UPDATE_C3D_REAL=1 rewrites the lock once the change is checked)");
    }
}
