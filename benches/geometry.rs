//! All 35 lengths plus the 35 x 6 moment-arm matrix of one leg at one posture.

use criterion::{criterion_group, criterion_main, Criterion};
use legforce::geometry::{muscle_geometry, LegPosture, Workspace};
use legforce::model::{Model, SegmentLengths, Side};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let model = Model::embedded().scaled(&SegmentLengths { hip_to_hip_m: 0.167, femur_m: 0.428, leg_m: 0.412 }, Some(74.4)).unwrap();
    let mut ws = Workspace::new(&model);
    let q = LegPosture::from_degrees([58.5, -4.6, 0.0, -35.7, 1.3, 0.0]);
    c.bench_function("geometry/one_leg_lengths_and_moment_arms", |b| {
        b.iter(|| {
            let g = muscle_geometry(&model, &mut ws, Side::Right, black_box(&q));
            black_box(g.moment_arms[(0, 4)])
        })
    });
    let base = Model::embedded();
    c.bench_function("model/scale_to_subject", |b| {
        b.iter(|| black_box(base.scaled(black_box(&SegmentLengths { hip_to_hip_m: 0.18, femur_m: 0.43, leg_m: 0.41 }), Some(80.0)).unwrap()))
    });
    c.bench_function("model/load_embedded", |b| b.iter(|| black_box(Model::embedded())));
}

criterion_group!(benches, bench);
criterion_main!(benches);
