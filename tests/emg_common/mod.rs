//! Synthetic EMG recordings with known answers, shared by the EMG tests.
#![allow(dead_code)]

use legforce::emg::{filter, signal, Manifest, Recording, RecordingEntry};
use std::collections::BTreeMap;

/// splitmix64: a small seeded generator written here so the tests depend on
/// nothing else.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
}

pub const LABELS: [&str; 13] = [
    "EMG1", "EMG2", "EMG3", "EMG4", "EMG5", "EMG6", "EMG7", "EMG8", "EMG9", "EMG10", "EMG11",
    "EMG12", "Fx",
];

/// Trial timing (s): rest, 2 s rise, 3 s hold, 2 s fall, rest (the study's
/// seven-second trial with half a second of rest on each side).
pub const T: [f64; 4] = [0.5, 2.5, 5.5, 7.5];
pub const DURATION: f64 = 8.0;
pub const TONES: usize = 20;

/// Trapezoid shape 0..1 at time t.
pub fn shape(t: f64, tt: [f64; 4]) -> f64 {
    if t < tt[0] || t >= tt[3] {
        0.0
    } else if t < tt[1] {
        (t - tt[0]) / (tt[1] - tt[0])
    } else if t < tt[2] {
        1.0
    } else {
        (tt[3] - t) / (tt[3] - tt[2])
    }
}

/// Carrier frequencies for one channel: 20 tones on a 12.5 Hz grid from 50 Hz
/// with +-2 Hz jitter (50-290 Hz; no two closer than 8.5 Hz, so beats average
/// out over the 1 s window).
pub fn tone_set(rng: &mut Rng) -> Vec<f64> {
    (0..TONES)
        .map(|k| 50.0 + 12.5 * k as f64 + rng.range(-2.0, 2.0))
        .collect()
}

/// Band-limited noise of unit RMS: equal-amplitude tones with random phases.
pub fn carrier(rng: &mut Rng, freqs: &[f64], fs: f64, n: usize) -> Vec<f64> {
    let a = (2.0 / freqs.len() as f64).sqrt();
    let ph: Vec<f64> = freqs
        .iter()
        .map(|_| rng.range(0.0, std::f64::consts::TAU))
        .collect();
    (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            freqs
                .iter()
                .zip(&ph)
                .map(|(f, p)| a * (std::f64::consts::TAU * f * t + p).sin())
                .sum()
        })
        .collect()
}

/// RMS the processing should find for a unit-RMS carrier of these tones:
/// each tone scaled by the zero-phase filter gain at its frequency.
pub fn filtered_rms(freqs: &[f64], fs: f64) -> f64 {
    let band = signal::emg_band(fs).unwrap();
    let sos = filter::butterworth_bandpass(filter::EMG_PROTOTYPE_ORDER, band.lo_hz, band.hi_hz, fs)
        .unwrap();
    let p: f64 = freqs
        .iter()
        .map(|f| filter::zero_phase_gain(&sos, *f, fs).powi(2))
        .sum::<f64>();
    (p / freqs.len() as f64).sqrt()
}

/// One synthetic recording: 12 EMG channels with hold-phase RMS `levels` (V)
/// and rest at 10 % of it, and a force trapezoid of `peak` N (negative when
/// `peak < 0`). `tones[m]` are channel m's carrier frequencies.
pub fn recording(
    file: &str,
    fs: f64,
    levels: &[f64; 12],
    peak: f64,
    tones: &[Vec<f64>],
    rng: &mut Rng,
) -> Recording {
    let n = (DURATION * fs).round() as usize;
    let sh: Vec<f64> = (0..n).map(|i| shape(i as f64 / fs, T)).collect();
    let mut channels = Vec::with_capacity(13);
    for m in 0..12 {
        let c = carrier(rng, &tones[m], fs, n);
        channels.push(
            c.iter()
                .zip(&sh)
                .map(|(c, s)| levels[m] * (0.1 + 0.9 * s) * c)
                .collect(),
        );
    }
    channels.push(sh.iter().map(|s| peak * s).collect());
    Recording::from_samples(
        file,
        fs,
        LABELS.iter().map(|s| s.to_string()).collect(),
        channels,
    )
}

/// Designed middle sample of the hold window for the trapezoid `T`.
pub fn designed_mid(fs: f64) -> f64 {
    let rise = T[0] + 0.8 * (T[1] - T[0]);
    let fall = T[2] + 0.2 * (T[3] - T[2]);
    0.5 * (rise + fall) * fs
}

pub fn channels_map() -> BTreeMap<String, String> {
    let names = [
        "MG", "LG", "SOL", "TA", "RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX", "force",
    ];
    LABELS
        .iter()
        .zip(names)
        .map(|(l, n)| (l.to_string(), n.to_string()))
        .collect()
}

pub fn manifest(entries: &[(&str, &str, u32)]) -> Manifest {
    Manifest {
        session_date: "2026-01-31".into(),
        channels: channels_map(),
        recordings: entries
            .iter()
            .map(|(f, t, r)| RecordingEntry {
                file: f.to_string(),
                test: t.to_string(),
                repetition: *r,
            })
            .collect(),
    }
}
