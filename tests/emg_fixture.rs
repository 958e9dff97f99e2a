//! The C3D fixture written by an independent tool (the Python `c3d` package,
//! tools/make_c3d_fixture.py) and its CSV twin: read, compared sample for
//! sample, and processed to the same result.
use std::path::{Path, PathBuf};

use legforce::emg::io::{read_c3d_bytes, read_csv_bytes};
use legforce::emg::{process_manifest, process_recording, Manifest, Muscle};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/emg")
}

fn design() -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir().join("mvc_fixture.json")).unwrap()).unwrap()
}

#[test]
fn c3d_and_csv_agree_sample_for_sample() {
    let c3d = read_c3d_bytes(
        "mvc_fixture.c3d",
        &std::fs::read(dir().join("mvc_fixture.c3d")).unwrap(),
    )
    .unwrap();
    let csv = read_csv_bytes(
        "mvc_fixture.csv",
        &std::fs::read(dir().join("mvc_fixture.csv")).unwrap(),
    )
    .unwrap();
    let d = design();
    let labels: Vec<String> = d["labels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    // Padding stripped ("Fx" is stored as "Fx   ").
    assert_eq!(c3d.labels, labels);
    let mut units = vec!["V"; 12];
    units.push("N");
    assert_eq!(c3d.units, units);
    assert_eq!(csv.labels, labels);
    assert_eq!(c3d.sample_rate, 1000.0);
    assert!((csv.sample_rate - 1000.0).abs() < 1e-9);
    assert_eq!(c3d.len(), 3000);
    assert_eq!(csv.len(), 3000);
    for (k, (a, b)) in c3d.channels.iter().zip(&csv.channels).enumerate() {
        let range = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            // The CSV holds 9 significant digits of the values the Python
            // reader got: agreement to single precision.
            assert!(
                (x - y).abs() <= 1e-8 * range.max(x.abs()),
                "{} sample {i}: {x} vs {y}",
                labels[k]
            );
        }
    }
    // Scale, offset and gen_scale applied: hold-phase RMS and force as designed.
    let levels = d["emg_hold_rms_V"].as_array().unwrap();
    let (s, e) = (1000, 2000); // inside the 0.75..2.25 s plateau
    for (k, lv) in levels.iter().enumerate() {
        let w = &c3d.channels[k][s..e];
        let rms = (w.iter().map(|v| v * v).sum::<f64>() / w.len() as f64).sqrt();
        let want = lv.as_f64().unwrap();
        assert!(
            (rms / want - 1.0).abs() < 0.03,
            "{}: rms {rms} vs {want}",
            labels[k]
        );
    }
    let f = &c3d.channels[12][s..e];
    let fmean = f.iter().sum::<f64>() / f.len() as f64;
    assert!((fmean - 800.0).abs() < 1.0, "force {fmean}");
}

#[test]
fn c3d_and_csv_process_to_the_same_result() {
    let c3d = read_c3d_bytes(
        "a.c3d",
        &std::fs::read(dir().join("mvc_fixture.c3d")).unwrap(),
    )
    .unwrap();
    let csv = read_csv_bytes(
        "a.csv",
        &std::fs::read(dir().join("mvc_fixture.csv")).unwrap(),
    )
    .unwrap();
    let man: Manifest =
        serde_json::from_slice(&std::fs::read(dir().join("session_c3d.json")).unwrap()).unwrap();
    let v = man.validate().unwrap();
    let a = process_recording(&c3d, &v.emg_labels, &v.force_label).unwrap();
    let b = process_recording(&csv, &v.emg_labels, &v.force_label).unwrap();
    assert_eq!(
        (a.window.rise, a.window.fall, a.window.start, a.window.end),
        (b.window.rise, b.window.fall, b.window.start, b.window.end)
    );
    assert!(a.band.lowered && (a.band.hi_hz - 450.0).abs() < 1e-9);
    assert!((a.force - b.force).abs() < 1e-6 * a.force);
    for m in Muscle::ALL {
        let (x, y) = (a.emg.get(m).unwrap(), b.emg.get(m).unwrap());
        assert!((x - y).abs() < 1e-6 * x, "{m}: {x} vs {y}");
    }

    let out_c3d = process_manifest(&dir().join("session_c3d.json")).unwrap();
    let out_csv = process_manifest(&dir().join("session_csv.json")).unwrap();
    assert_eq!(out_c3d.trials.len(), 1);
    let (t1, t2) = (&out_c3d.trials[0], &out_csv.trials[0]);
    assert_eq!(t1.test, t2.test);
    assert!((t1.force_n - t2.force_n).abs() < 1e-6 * t1.force_n);
    assert!((t1.force_n - 800.0).abs() < 1.0, "{}", t1.force_n);
    assert_eq!(t1.activation, t2.activation); // all 1.0: a single test
    assert_eq!(out_c3d.notes.len(), 1);
    assert!(
        out_c3d.notes[0].starts_with("mvc_fixture.c3d:") && out_c3d.notes[0].contains("450 Hz"),
        "{:?}",
        out_c3d.notes
    );
    assert_eq!(out_c3d.sources[0].file, "mvc_fixture.c3d");
    assert_ne!(out_c3d.sources[0].sha256, out_csv.sources[0].sha256);

    // Both files as two repetitions of one test: averaging twins changes nothing.
    let both = process_manifest(&dir().join("session_both.json")).unwrap();
    assert_eq!(both.trials[0].repetitions, 2);
    assert!((both.trials[0].force_n - t1.force_n).abs() < 1e-6 * t1.force_n);
    assert_eq!(both.sources.len(), 2);
}
