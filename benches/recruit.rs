//! Recruitment timings: one leg (6 x 35) and two legs (12 x 70 block problem solved
//! jointly as one problem, and as two separate one-leg solves).

#[path = "../tests/common/mod.rs"]
mod common;

use common::{leg_problem, two_leg_problem, Rng, Spec};
use criterion::{criterion_group, criterion_main, Criterion as Bench};
use legforce::recruit::{certified_minmax_level, solve, Criterion, RecruitSettings, RecruitmentProblem};
use std::hint::black_box;

const CRITERIA: [(&str, Criterion); 4] = [
    ("minmax", Criterion::MinMax),
    ("lexicographic", Criterion::MinMaxLexicographic),
    ("poly2", Criterion::Polynomial { power: 2 }),
    ("poly3", Criterion::Polynomial { power: 3 }),
];

fn bench(c: &mut Bench) {
    let spec = Spec { supports: true, bounds: false, amax: 0.6 };
    let leg = leg_problem(&mut Rng::new(11), spec);
    let legs = two_leg_problem(&mut Rng::new(12), spec);
    let (left, right) = {
        let mut rng = Rng::new(12);
        (leg_problem(&mut rng, spec), leg_problem(&mut rng, spec))
    };
    let settings = RecruitSettings::default();
    let mut g = c.benchmark_group("recruit");
    for (name, crit) in CRITERIA {
        let p1: RecruitmentProblem = leg.clone().with_criterion(crit);
        g.bench_function(format!("{name}/one_leg_6x35"), |b| b.iter(|| solve(black_box(&p1), &settings).unwrap()));
        let p2 = legs.clone().with_criterion(crit);
        g.bench_function(format!("{name}/two_legs_joint_12x70"), |b| b.iter(|| solve(black_box(&p2), &settings).unwrap()));
        let (l, r) = (left.clone().with_criterion(crit), right.clone().with_criterion(crit));
        g.bench_function(format!("{name}/two_legs_separate_2x6x35"), |b| {
            b.iter(|| (solve(black_box(&l), &settings).unwrap(), solve(black_box(&r), &settings).unwrap()))
        });
    }
    // Stage 1 alone: the certified simplex of the min/max level LP (with the reduction
    // to the scaled system), and the same LP by Clarabel inside a whole min/max solve with
    // the simplex off, for comparison with `minmax/one_leg_6x35`.
    assert!(certified_minmax_level(&leg).unwrap().is_ok(), "the bench problem certifies");
    g.bench_function("stage1_simplex/one_leg_6x35", |b| b.iter(|| certified_minmax_level(black_box(&leg)).unwrap()));
    let clarabel = RecruitSettings { lp_fast_path: false, ..RecruitSettings::default() };
    g.bench_function("minmax_stage1_clarabel/one_leg_6x35", |b| b.iter(|| solve(black_box(&leg), &clarabel).unwrap()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
