//! Synthetic MVC recordings for the EMG tests: a force trapezoid and 12 EMG
//! channels of band-limited noise that follow it, each channel peaking in the
//! MVC test `peak_test` names.
#![allow(dead_code)]

use std::fmt::Write as _;

pub const CHANNELS: [&str; 12] = ["MG", "LG", "SOL", "TA", "RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX"];

/// The MVC test in which each channel is designed to peak.
pub fn peak_test(ch: &str) -> &'static str {
    match ch {
        "RF" | "VL" | "VM" => "knee_extension",
        "BFLH" | "BFSH" | "MG" | "LG" => "knee_flexion",
        "AL" => "hip_adduction",
        "GMED" => "hip_abduction",
        "GMAX" => "hip_extension",
        _ => "hip_flexion",
    }
}

/// A seeded linear congruential generator (no RNG crate needed).
pub struct Lcg(pub u64);
impl Lcg {
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// CSV text of 6 s at 1 kHz: `time_s`, the 12 EMG channels under `labels[c]`
/// (V), then `Fx`, a trapezoid to `force` N on a 2 N baseline. `flat` makes
/// that channel a constant 0.
pub fn mvc_csv(test: &str, force: f64, rng: &mut Lcg, labels: &[String; 12], flat: Option<&str>) -> String {
    let fs = 1000.0;
    let n = 6000;
    let envelope = |t: f64| ((t - 0.5) / 1.5).clamp(0.0, 1.0).min(((5.5 - t) / 1.5).clamp(0.0, 1.0));
    let tones: Vec<Vec<(f64, f64)>> =
        CHANNELS.iter().map(|_| (0..12).map(|k| (60.0 + 18.0 * k as f64 + 5.0 * rng.next(), 2.0 * std::f64::consts::PI * rng.next())).collect()).collect();
    let mut csv = String::from("time_s");
    for l in labels {
        write!(csv, ",{l}").unwrap();
    }
    csv.push_str(",Fx\n");
    for i in 0..n {
        let t = i as f64 / fs;
        write!(csv, "{t:.4}").unwrap();
        let e = envelope(t);
        for (c, ch) in CHANNELS.iter().enumerate() {
            if flat == Some(*ch) {
                csv.push_str(",0.0");
                continue;
            }
            let amp = if peak_test(ch) == test { 1e-3 } else { 0.3e-3 };
            let x: f64 = tones[c].iter().map(|(f, p)| (2.0 * std::f64::consts::PI * f * t + p).sin()).sum::<f64>() / 12f64.sqrt();
            write!(csv, ",{:.9e}", amp * (0.05 + e) * x).unwrap();
        }
        writeln!(csv, ",{:.6}", force * e + 2.0).unwrap();
    }
    csv
}
