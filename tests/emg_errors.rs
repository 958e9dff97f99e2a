//! One test per kind of bad recording: each error names the file and, where a
//! channel is concerned, the channel (label and study name).
mod emg_common;

use emg_common::*;
use legforce::emg::{process_manifest, process_session, EmgError, Recording};

const FS: f64 = 1000.0;

fn good(file: &str, seed: u64) -> Recording {
    let mut rng = Rng::new(seed);
    let tones: Vec<Vec<f64>> = (0..12).map(|_| tone_set(&mut rng)).collect();
    let levels: [f64; 12] = std::array::from_fn(|m| 1e-4 * (m + 1) as f64);
    recording(file, FS, &levels, 700.0, &tones, &mut rng)
}

fn one(rec: Recording) -> Result<legforce::emg::ProcessedSession, EmgError> {
    let file = rec.file.clone();
    process_session("m.json", &manifest(&[(&file, "knee_extension", 1)]), &[rec])
}

fn expect(err: EmgError, parts: &[&str]) -> EmgError {
    let msg = err.to_string();
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} lacks {p:?}");
    }
    err
}

fn set(rec: &mut Recording, label: &str, f: impl Fn(&mut Vec<f64>)) {
    let k = rec.labels.iter().position(|l| l == label).unwrap();
    f(&mut rec.channels[k]);
}

#[test]
fn the_good_recording_passes() {
    let out = one(good("ok.csv", 1)).unwrap();
    assert_eq!(out.trials.len(), 1);
    assert!((out.trials[0].force_n - 700.0).abs() < 1e-9);
}

#[test]
fn missing_channel() {
    let mut r = good("trial_a.csv", 2);
    r.labels[4] = "EMG5_old".into();
    let e = expect(
        one(r).unwrap_err(),
        &["trial_a.csv", "EMG5", "RF", "missing"],
    );
    assert!(matches!(e, EmgError::MissingChannel { .. }));
}

#[test]
fn flat_channel() {
    let mut r = good("trial_b.c3d", 3);
    set(&mut r, "EMG3", |x| x.iter_mut().for_each(|v| *v = 0.0));
    let e = expect(one(r).unwrap_err(), &["trial_b.c3d", "EMG3", "SOL", "flat"]);
    assert!(matches!(e, EmgError::Flat { .. }));
    // Two ADC codes only is still flat.
    let mut r = good("trial_b2.c3d", 3);
    set(&mut r, "Fx", |x| {
        x.iter_mut()
            .enumerate()
            .for_each(|(i, v)| *v = (i % 2) as f64 * 0.05)
    });
    expect(
        one(r).unwrap_err(),
        &["trial_b2.c3d", "Fx", "force", "flat"],
    );
}

#[test]
fn clipped_channel() {
    let mut r = good("trial_c.csv", 4);
    set(&mut r, "EMG7", |x| {
        let rail = 0.3 * x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        x.iter_mut().for_each(|v| *v = v.clamp(-rail, rail));
    });
    let e = expect(
        one(r).unwrap_err(),
        &["trial_c.csv", "EMG7", "VM", "clipped"],
    );
    assert!(matches!(e, EmgError::Clipped { count, .. } if count >= 10));
}

#[test]
fn force_without_hold_phase() {
    let mut r = good("trial_d.csv", 5);
    // A 2 s triangle: 80 % of peak held for only 0.4 s.
    set(&mut r, "Fx", |x| {
        for (i, v) in x.iter_mut().enumerate() {
            let t = i as f64 / FS;
            *v = 900.0 * (1.0 - ((t - 4.0) / 1.0).abs()).max(0.0);
        }
    });
    let e = expect(
        one(r).unwrap_err(),
        &["trial_d.csv", "Fx", "force", "no hold phase"],
    );
    assert!(matches!(e, EmgError::NoHold { interval_s, .. } if (interval_s - 0.4).abs() < 0.01));
}

#[test]
fn recording_shorter_than_window() {
    let mut r = good("trial_e.csv", 6);
    for c in &mut r.channels {
        c.drain(..1000); // keep 1.0-1.8 s: on the rise, not flat
        c.truncate(800);
    }
    let e = expect(
        one(r).unwrap_err(),
        &["trial_e.csv", "Fx", "force", "shorter than the 1001-sample"],
    );
    assert!(matches!(
        e,
        EmgError::TooShort {
            samples: 800,
            needed: 1001,
            ..
        }
    ));
}

#[test]
fn non_finite_sample() {
    let mut r = good("trial_f.csv", 7);
    set(&mut r, "EMG2", |x| x[1234] = f64::NAN);
    let e = expect(
        one(r).unwrap_err(),
        &["trial_f.csv", "EMG2", "LG", "non-finite", "1234"],
    );
    assert!(matches!(e, EmgError::NonFinite { index: 1234, .. }));
    let mut r = good("trial_f2.csv", 7);
    set(&mut r, "Fx", |x| x[10] = f64::INFINITY);
    expect(one(r).unwrap_err(), &["trial_f2.csv", "Fx", "force", "inf"]);
}

#[test]
fn non_finite_sample_from_a_csv_file_on_disk() {
    // Through process_manifest: the CSV says "nan"; the message names the file
    // as the manifest gives it.
    let dir = std::env::temp_dir().join(format!("legforce-emg-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    let r = good("x", 8);
    let mut text = String::from("time_s,");
    text.push_str(&r.labels.join(","));
    text.push('\n');
    for i in 0..r.len() {
        text.push_str(&format!("{:.6}", i as f64 / FS));
        for (k, c) in r.channels.iter().enumerate() {
            if k == 8 && i == 4000 {
                text.push_str(",nan");
            } else {
                text.push_str(&format!(",{}", c[i]));
            }
        }
        text.push('\n');
    }
    std::fs::write(dir.join("sub/bad.csv"), text).unwrap();
    let m = manifest(&[("sub/bad.csv", "hip_extension", 1)]);
    std::fs::write(dir.join("m.json"), serde_json::to_string(&m).unwrap()).unwrap();
    let e = process_manifest(&dir.join("m.json")).unwrap_err();
    std::fs::remove_dir_all(&dir).ok();
    let e = expect(e, &["sub/bad.csv", "EMG9", "BFLH", "non-finite", "4000"]);
    assert!(matches!(e, EmgError::NonFinite { .. }));
}

#[test]
fn sample_rate_below_200_hz() {
    let mut r = good("slow.csv", 9);
    r.sample_rate = 150.0;
    let e = expect(
        one(r).unwrap_err(),
        &["slow.csv", "150 Hz", "below the 200 Hz"],
    );
    assert!(matches!(e, EmgError::RateTooLow { .. }));
}

#[test]
fn unknown_test_name() {
    let r = good("press.csv", 10);
    let m = manifest(&[("press.csv", "leg_press", 1)]);
    let e = expect(
        process_session("m.json", &m, &[r]).unwrap_err(),
        &["press.csv", "leg_press", "unknown test"],
    );
    assert!(matches!(e, EmgError::UnknownTest { .. }));
}

#[test]
fn duplicate_test_and_repetition() {
    let (a, b) = (good("a.csv", 11), good("b.csv", 12));
    let m = manifest(&[("a.csv", "hip_flexion", 2), ("b.csv", "hip_flexion", 2)]);
    let e = expect(
        process_session("m.json", &m, &[a, b]).unwrap_err(),
        &["b.csv", "a.csv", "hip_flexion", "repetition 2"],
    );
    assert!(matches!(e, EmgError::Duplicate { .. }));
}

#[test]
fn all_or_nothing() {
    // One good and one bad recording: the whole session fails.
    let a = good("good.csv", 13);
    let mut b = good("bad.csv", 14);
    set(&mut b, "EMG11", |x| x.iter_mut().for_each(|v| *v = 1.0));
    let m = manifest(&[
        ("good.csv", "knee_flexion", 1),
        ("bad.csv", "hip_adduction", 1),
    ]);
    let e = process_session("m.json", &m, &[a, b]).unwrap_err();
    expect(e, &["bad.csv", "EMG11", "GMED"]);
}

#[test]
fn unreadable_files_are_named() {
    let dir = std::env::temp_dir().join(format!("legforce-emg-r-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("junk.c3d"), vec![1u8; 2048]).unwrap();
    let m = manifest(&[
        ("junk.c3d", "knee_extension", 1),
        ("absent.csv", "knee_flexion", 1),
    ]);
    std::fs::write(dir.join("m.json"), serde_json::to_string(&m).unwrap()).unwrap();
    let e = process_manifest(&dir.join("m.json")).unwrap_err();
    expect(e, &["junk.c3d", "C3D"]);
    let m = manifest(&[("absent.csv", "knee_flexion", 1)]);
    std::fs::write(dir.join("m.json"), serde_json::to_string(&m).unwrap()).unwrap();
    let e = process_manifest(&dir.join("m.json")).unwrap_err();
    expect(e, &["absent.csv", "cannot read"]);
    std::fs::remove_dir_all(&dir).ok();
}

/// Issue 16: "clipped" means a pile-up at a rail. A coarsely quantized EMG
/// channel (7 ADC codes) sits on its extremes less often than on the codes
/// next to them: it passes, with a note that names it as coarse.
#[test]
fn coarse_quantization_is_a_note_not_clipping() {
    let mut r = good("coarse.csv", 11);
    set(&mut r, "EMG2", |x| {
        let step = x.iter().fold(0.0f64, |m, v| m.max(v.abs())) / 3.0;
        x.iter_mut().for_each(|v| *v = (*v / step).round() * step);
    });
    let k = r.labels.iter().position(|l| l == "EMG2").unwrap();
    let rails = legforce::emg::signal::rails(&r.channels[k]);
    assert!(rails.iter().all(|r| r.ratio() < 1.0), "{rails:?}");
    let out = one(r).unwrap();
    assert!(
        out.notes.iter().any(|n| n.contains("EMG2 (LG) is coarsely quantized: 7 distinct values")),
        "{:?}",
        out.notes
    );
}

/// EMG units: V, mV and uV give the same session; anything else is refused.
#[test]
fn emg_units_are_converted_or_refused() {
    let volts = one(good("u.csv", 12)).unwrap();
    for (unit, k) in [("mV", 1e3), ("uV", 1e6), ("µV", 1e6), ("V", 1.0)] {
        let mut r = good("u.csv", 12);
        r.units = vec![String::new(); 13];
        for c in 0..12 {
            r.units[c] = unit.to_string();
            r.channels[c].iter_mut().for_each(|v| *v *= k);
        }
        let out = one(r).unwrap();
        for (m, a) in out.trials[0].activation.iter() {
            assert_eq!(*a, 1.0, "{unit} {m}");
        }
        assert_eq!(out.trials[0].force_n, volts.trials[0].force_n);
        if k != 1.0 {
            assert!(out.notes.iter().any(|n| n.contains(&format!("EMG1 (MG) is in {unit}; converted to V"))), "{:?}", out.notes);
        }
    }
    let mut r = good("n.csv", 12);
    r.units = vec![String::new(); 13];
    r.units[6] = "N".into();
    let e = expect(one(r).unwrap_err(), &["n.csv", "EMG7", "VM", "is in \"N\"", "V, mV or uV"]);
    assert!(matches!(e, EmgError::EmgUnit { .. }));
    // A force channel in kN is converted to N.
    let mut r = good("k.csv", 12);
    r.units = vec![String::new(); 13];
    r.units[12] = "kN".into();
    set(&mut r, "Fx", |x| x.iter_mut().for_each(|v| *v /= 1000.0));
    let out = one(r).unwrap();
    assert!((out.trials[0].force_n - 700.0).abs() < 1e-9);
}

/// Issue 16: a noise-only force plate (peak 1.66 N) produced a full session.
/// Its force channel is now refused, naming it, for each reason in turn.
#[test]
fn implausible_force_channels_are_refused() {
    let noise = |seed: u64, sd: f64, offset: f64| -> Vec<f64> {
        let mut rng = Rng::new(seed);
        (0..8000)
            .map(|_| {
                // Sum of 12 uniforms: near-Gaussian, unit variance.
                let g: f64 = (0..12).map(|_| rng.uniform()).sum::<f64>() - 6.0;
                offset + sd * g
            })
            .collect()
    };
    // A zeroed plate, noise only: peak about 1.7 N.
    let mut r = good("plate.csv", 13);
    set(&mut r, "Fx", |x| *x = noise(1, 0.4, 0.0));
    let e = one(r).unwrap_err();
    let e = expect(e, &["plate.csv", "Fx", "force", "not a plausible force", "below the 10 N minimum"]);
    assert!(matches!(e, EmgError::ImplausibleForce { .. }));
    // An unzeroed plate, noise on a 200 N offset: its rise is noise.
    let mut r = good("offset.csv", 13);
    set(&mut r, "Fx", |x| *x = noise(2, 0.4, 200.0));
    expect(one(r).unwrap_err(), &["offset.csv", "Fx", "times its noise floor", "a force, not noise"]);
    // Raw EMG mapped as force: bursts, not a held force.
    let mut r = good("emg_as_force.csv", 13);
    let k = r.labels.iter().position(|l| l == "EMG12").unwrap();
    let emg: Vec<f64> = r.channels[k].iter().map(|v| v * 1e6).collect();
    set(&mut r, "Fx", |x| *x = emg.clone());
    expect(one(r).unwrap_err(), &["emg_as_force.csv", "Fx", "not a plausible force"]);
    // The same noise on the designed 700 N hold passes.
    let mut r = good("real.csv", 13);
    let n = noise(3, 2.0, 0.0);
    set(&mut r, "Fx", |x| x.iter_mut().zip(&n).for_each(|(v, e)| *v += e));
    one(r).unwrap();
}
