//! Synthetic sessions with known answers: activation levels within 2 % of the
//! designed ones and hold windows within one sample, at 1000 and 2000 Hz.
mod emg_common;

use emg_common::*;
use legforce::emg::{process_recording, process_session, Muscle, MuscleMap, TestName};

/// (test, repetitions, peak force N): some tests pull negative.
const PLAN: [(&str, u32, f64); 5] = [
    ("knee_extension", 3, 812.0),
    ("knee_flexion", 2, -450.0),
    ("hip_abduction", 1, 300.0),
    ("one_foot_braking_max_90", 3, 1200.0),
    ("two_foot_bracing_half_120", 2, 640.0),
];

struct Designed {
    /// Per test in PLAN order: mean over repetitions of the designed levels.
    avg: Vec<[f64; 12]>,
    force: Vec<f64>,
}

fn build(
    fs: f64,
    seed: u64,
) -> (
    legforce::emg::Manifest,
    Vec<legforce::emg::Recording>,
    Designed,
    Vec<Vec<f64>>,
) {
    let mut rng = Rng::new(seed);
    let tones: Vec<Vec<f64>> = (0..12).map(|_| tone_set(&mut rng)).collect();
    let mut entries = Vec::new();
    let mut recs = Vec::new();
    let mut avg = Vec::new();
    let mut force = Vec::new();
    for (ti, (test, reps, peak)) in PLAN.iter().enumerate() {
        let base: [f64; 12] = std::array::from_fn(|_| rng.range(0.05e-3, 1.0e-3));
        let mut sum = [0.0; 12];
        let mut fsum = 0.0;
        for r in 1..=*reps {
            // Repetitions differ by a few percent in activation and force.
            let k = 1.0 + 0.04 * (r as f64 - 2.0);
            let lv: [f64; 12] =
                std::array::from_fn(|m| base[m] * k * (1.0 + 0.01 * m as f64 * (r as f64 - 1.0)));
            for m in 0..12 {
                sum[m] += lv[m];
            }
            fsum += (peak * k).abs();
            let file = format!("t{ti}_{test}_{r}.csv");
            recs.push(recording(&file, fs, &lv, peak * k, &tones, &mut rng));
            entries.push((file, test.to_string(), r));
        }
        avg.push(sum.map(|s| s / *reps as f64));
        force.push(fsum / *reps as f64);
    }
    let e: Vec<(&str, &str, u32)> = entries
        .iter()
        .map(|(f, t, r)| (f.as_str(), t.as_str(), *r))
        .collect();
    (manifest(&e), recs, Designed { avg, force }, tones)
}

fn check_session(fs: f64, seed: u64) {
    let (man, recs, des, tones) = build(fs, seed);

    // Per recording: hold window within one sample, raw level within 2 % of
    // the designed RMS times the filter's gain on the carrier's tones.
    let valid = man.validate().unwrap();
    let mid = designed_mid(fs);
    let h = (0.5 * fs).round() as usize;
    let mut worst_raw = 0.0f64;
    for rec in &recs {
        let lv = process_recording(rec, &valid.emg_labels, &valid.force_label).unwrap();
        assert!(
            (lv.window.mid as f64 - mid).abs() <= 1.0,
            "{}: mid {} vs {mid}",
            rec.file,
            lv.window.mid
        );
        assert_eq!(lv.window.end - lv.window.start, 2 * h);
        // Designed levels of this recording: recompute from the file's RMS in the hold.
        for m in Muscle::ALL {
            let x = &rec.channels[m.index()];
            let w = &x[lv.window.start..=lv.window.end];
            let design_rms = (w.iter().map(|v| v * v).sum::<f64>() / w.len() as f64).sqrt();
            let want = design_rms * filtered_rms(&tones[m.index()], fs);
            let got = *lv.emg.get(m).unwrap();
            worst_raw = worst_raw.max((got / want - 1.0).abs());
            assert!(
                (got / want - 1.0).abs() < 0.02,
                "{} {m}: {got} vs {want}",
                rec.file
            );
        }
    }

    eprintln!("fs {fs}: worst raw level error {:.3} %", 100.0 * worst_raw);
    let out = process_session("synthetic.json", &man, &recs).unwrap();
    // Tests in the fixed order.
    let order: Vec<usize> = out.trials.iter().map(|t| t.test.index()).collect();
    let mut sorted = order.clone();
    sorted.sort();
    assert_eq!(order, sorted);
    assert_eq!(out.trials.len(), PLAN.len());

    // Designed normalized activations.
    let mut max = [0.0f64; 12];
    let mut arg = [0usize; 12];
    for (ti, a) in des.avg.iter().enumerate() {
        for m in 0..12 {
            if a[m] > max[m] {
                max[m] = a[m];
                arg[m] = ti;
            }
        }
    }
    let mut worst = 0.0f64;
    for trial in &out.trials {
        let ti = PLAN
            .iter()
            .position(|p| p.0 == trial.test.as_str())
            .unwrap();
        assert_eq!(trial.repetitions as u32, PLAN[ti].1);
        assert!(
            (trial.force_n - des.force[ti]).abs() < 1e-9 * des.force[ti],
            "{} force {}",
            trial.test,
            trial.force_n
        );
        for m in Muscle::ALL {
            let want = des.avg[ti][m.index()] / max[m.index()];
            let got = *trial.activation.get(m).unwrap();
            worst = worst.max((got - want).abs() / want);
            assert!(
                (got - want).abs() <= 0.02 * want,
                "fs {fs} {} {m}: {got} vs {want}",
                trial.test
            );
        }
    }
    eprintln!(
        "fs {fs}: worst normalized activation error {:.3} %",
        100.0 * worst
    );
    for m in Muscle::ALL {
        let cm = out.channel_max.get(m).unwrap();
        assert_eq!(cm.activation, 1.0);
        assert_eq!(cm.test.as_str(), PLAN[arg[m.index()]].0, "{m}");
        let t = out.trials.iter().find(|t| t.test == cm.test).unwrap();
        assert_eq!(*t.activation.get(m).unwrap(), 1.0);
        assert!(out.trials.iter().all(|t| *t.activation.get(m).unwrap() <= 1.0));
    }
    assert_eq!(out.sources.len(), recs.len());
    // knee_flexion pulls negative: one note per recording of it.
    let neg = out
        .notes
        .iter()
        .filter(|n| n.contains("negative-going"))
        .count();
    assert_eq!(neg, 2);
    let lowered = out
        .notes
        .iter()
        .filter(|n| n.contains("upper cut-off 450 Hz"))
        .count();
    assert_eq!(lowered, if fs <= 1000.0 { recs.len() } else { 0 });
}

#[test]
fn session_at_1000_hz() {
    check_session(1000.0, 1);
}

#[test]
fn session_at_2000_hz() {
    check_session(2000.0, 2);
}

#[test]
fn output_json_contract() {
    let (man, recs, _, _) = build(1000.0, 3);
    let out = process_session("synthetic.json", &man, &recs).unwrap();
    let v: serde_json::Value = serde_json::to_value(&out).unwrap();
    let obj = v.as_object().unwrap();
    let keys: Vec<&str> = obj.keys().map(|k| k.as_str()).collect();
    assert_eq!(keys.len(), 4);
    for k in ["trials", "channel_max", "sources", "notes"] {
        assert!(obj.contains_key(k), "{k}");
    }
    let t0 = &v["trials"][0];
    assert_eq!(t0["test"], "knee_extension");
    assert_eq!(t0["repetitions"], 3);
    assert!(t0["force_N"].as_f64().unwrap() > 0.0);
    let act = t0["activation"].as_object().unwrap();
    assert_eq!(act.len(), 12);
    assert_eq!(v["channel_max"]["MG"]["activation"], 1.0);
    assert!(
        TestName::all().any(|t| t.as_str() == v["channel_max"]["GMAX"]["test"].as_str().unwrap())
    );
    assert_eq!(v["sources"][0]["sha256"].as_str().unwrap().len(), 64);
    assert!(v["notes"].is_array());
    // Key order in the serialized text: study order of muscles.
    let s = serde_json::to_string(&out).unwrap();
    assert!(s.contains(r#""activation":{"MG":"#), "{s}");
    // Deserializes back to the same value.
    let back: legforce::emg::ProcessedSession = serde_json::from_str(&s).unwrap();
    assert_eq!(back, out);
    // Same input, same output.
    assert_eq!(
        serde_json::to_string(&process_session("synthetic.json", &man, &recs).unwrap()).unwrap(),
        s
    );
    let _ = MuscleMap([0.0; 12]);
}
