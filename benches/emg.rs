//! Processing a 3-minute EMG session of 16 analog channels at 2 kHz,
//! generated in memory: 18 recordings (one per study test) of 10 s each,
//! 12 EMG channels, the force channel and 3 unmapped channels.
//!
//! `cargo bench --bench emg`
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use legforce::emg::{
    emg_level, process_session, signal, Manifest, Recording, RecordingEntry, TestName,
};

const FS: f64 = 2000.0;
const SECONDS: f64 = 10.0;

fn session() -> (Manifest, Vec<Recording>) {
    let n = (FS * SECONDS) as usize;
    let mut labels: Vec<String> = (1..=12).map(|k| format!("EMG{k}")).collect();
    labels.push("Fx".into());
    labels.extend(["AUX1", "AUX2", "AUX3"].map(String::from));
    let names = [
        "MG", "LG", "SOL", "TA", "RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX", "force",
    ];
    let channels = labels
        .iter()
        .zip(names)
        .map(|(l, n)| (l.clone(), n.to_string()))
        .collect();
    let mut recs = Vec::new();
    let mut entries = Vec::new();
    for (ti, test) in TestName::all().enumerate() {
        let mut ch = Vec::with_capacity(16);
        for k in 0..16 {
            let f: [f64; 4] =
                std::array::from_fn(|j| 60.0 + 47.0 * j as f64 + 3.0 * k as f64 + ti as f64);
            ch.push(
                (0..n)
                    .map(|i| {
                        let t = i as f64 / FS;
                        let env = 1e-4 * (1.0 + k as f64) * (0.2 + 0.8 * trapezoid(t));
                        env * f
                            .iter()
                            .map(|f| (std::f64::consts::TAU * f * t + k as f64).sin())
                            .sum::<f64>()
                    })
                    .collect::<Vec<f64>>(),
            );
        }
        ch[12] = (0..n)
            .map(|i| 500.0 * trapezoid(i as f64 / FS) + 0.01 * (i % 7) as f64)
            .collect();
        let file = format!("{test}_1.csv");
        recs.push(Recording::from_samples(&file, FS, labels.clone(), ch));
        entries.push(RecordingEntry {
            file,
            test: test.as_str().into(),
            repetition: 1,
        });
    }
    (
        Manifest {
            session_date: "2026-01-31".into(),
            channels,
            recordings: entries,
        },
        recs,
    )
}

fn trapezoid(t: f64) -> f64 {
    (t / 2.0).min(1.0).min((SECONDS - t) / 2.0).max(0.0)
}

fn bench(c: &mut Criterion) {
    let (man, recs) = session();
    let total: usize = recs.iter().map(|r| r.len()).sum();
    assert_eq!(total as f64 / FS, 180.0);
    let mut g = c.benchmark_group("emg");
    g.sample_size(10);
    g.bench_function("process_session 3 min x 16 ch @ 2 kHz (13 mapped)", |b| {
        b.iter(|| black_box(process_session("bench.json", &man, &recs).unwrap()))
    });
    // Band-pass, RMS and window mean on every one of the 16 channels.
    let band = signal::emg_band(FS).unwrap();
    g.bench_function("filter+rms+mean all 16 ch x 3 min @ 2 kHz", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for r in &recs {
                let w = signal::detect_hold_window(&r.channels[12], FS, 0.5).unwrap();
                for ch in &r.channels {
                    s += emg_level(ch, FS, &band, &w);
                }
            }
            black_box(s)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
