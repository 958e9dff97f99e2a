//! One-leg and two-leg predictions (validation, scaling, geometry, recruitment,
//! the response), and their parts: JSON parsing, validation with subject
//! scaling, the response's JSON, geometry (kinematics, lengths,
//! moment arms, load Jacobians), and the recruitment solves alone.

use criterion::{criterion_group, criterion_main, Criterion};
use legforce::geometry::Workspace;
use legforce::model::Model;
use legforce::recruit::RecruitSettings;
use legforce::tasks::{predict, solve, PredictionRequest};
use serde_json::{json, Value};
use std::hint::black_box;

fn request_for(task: &str) -> Value {
    json!({
        "subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
        "strength": {"groups": {"knee_flexors": 0.6225, "knee_extensors": 0.561, "hip_abductors": 0.554, "hip_adductors": 0.593}},
        "task": task,
        "posture": {"convention": "seed", "hip_flexion": 115.4, "hip_abduction": 95.1, "knee": 125.8, "ankle": 76.5},
        "pedal": {"force_x_N": 564.6, "force_y_N": 366.9, "torque_z_Nm": 33.2},
        "criterion": "minmax"
    })
}

fn bench(c: &mut Criterion) {
    let model = Model::embedded();
    let typed = |v: &Value| -> PredictionRequest { legforce::input::from_value(v.clone()).unwrap() };
    let one_json = request_for("one_foot_braking");
    let (one, two) = (typed(&one_json), typed(&request_for("two_foot_bracing")));
    c.bench_function("predict/one_leg_minmax", |b| b.iter(|| black_box(predict(&model, black_box(&one)).unwrap())));
    c.bench_function("predict/two_legs_minmax", |b| b.iter(|| black_box(predict(&model, black_box(&two)).unwrap())));
    let mut lex = one_json.clone();
    lex["criterion"] = json!("minmax_lexicographic");
    let lex = typed(&lex);
    c.bench_function("predict/one_leg_lexicographic", |b| b.iter(|| black_box(predict(&model, black_box(&lex)).unwrap())));
    let text = one_json.to_string();
    c.bench_function("stage/parse_json", |b| b.iter(|| black_box(legforce::input::parse_json::<PredictionRequest>(black_box(&text)).unwrap())));
    c.bench_function("stage/validate_and_scale", |b| b.iter(|| black_box({ one.validate().unwrap(); one.load_case(&model).unwrap() })));
    c.bench_function("stage/response_json", |b| {
        let p = predict(&model, &one).unwrap();
        b.iter(|| black_box(serde_json::to_string(black_box(&p)).unwrap()))
    });
    let (scaled, case) = one.load_case(&model).unwrap();
    let mut ws = Workspace::new(&scaled);
    let leg = &case.legs[0];
    c.bench_function("stage/geometry_and_loads", |b| {
        b.iter(|| {
            legforce::geometry::forward_kinematics(&scaled, &mut ws, leg.side, &leg.posture, &case.pelvis);
            let q = legforce::geometry::statics::generalized_forces(&scaled, &ws, leg.side, &leg.loads, true);
            let g = legforce::geometry::muscles::muscle_geometry_at_current_pose(&scaled, &mut ws, leg.side, &leg.posture);
            black_box((q, g.moment_arms[(0, 4)]))
        })
    });
    c.bench_function("stage/solve_whole_case", |b| b.iter(|| black_box(solve(&scaled, &case, &mut ws, &RecruitSettings::default()).unwrap())));
    // The same with the min-norm stage left to Clarabel (the certified dual path off).
    let clarabel = RecruitSettings { dual_fast_path: false, ..RecruitSettings::default() };
    c.bench_function("stage/solve_whole_case_clarabel_stage_2", |b| b.iter(|| black_box(solve(&scaled, &case, &mut ws, &clarabel).unwrap())));
    // And with the min/max level LP left to Clarabel (the certified simplex off).
    let clarabel = RecruitSettings { lp_fast_path: false, ..RecruitSettings::default() };
    c.bench_function("stage/solve_whole_case_clarabel_stage_1", |b| b.iter(|| black_box(solve(&scaled, &case, &mut ws, &clarabel).unwrap())));
}

criterion_group!(benches, bench);
criterion_main!(benches);
