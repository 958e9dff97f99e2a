//! Min/max recruitment on the real leg: 240 random seated postures with random
//! foot loads, solved end to end (geometry, statics, supports, recruitment), and
//! checked against the independent dense simplex of tests/common on the same
//! matrices: the largest activation equals the LP optimum to 1e-6 relative,
//! equilibrium holds to 1e-6 ||d||, bounds hold, two runs are bit-identical,
//! and a small change of the load moves the forces continuously.

mod common;

use common::{minmax_by_simplex, Rng};
use legforce::geometry::statics::Load;
use legforce::geometry::{forward_kinematics, muscles::muscle_geometry_at_current_pose, statics::generalized_forces, LegPosture, Workspace};
use legforce::model::{Model, Side, N_COORD};
use legforce::recruit::{solve, Criterion, RecruitSettings, RecruitStatus, RecruitmentProblem};
use legforce::tasks::conventions::{calcaneus, pelvis_pose, FOOT_CENTRE_CALCN_M, SEATBACK_DEG};
use nalgebra::{DMatrix, DVector, Vector3};

fn problem(model: &Model, ws: &mut Workspace, q: &LegPosture, load: &Load, strengths: &DVector<f64>) -> RecruitmentProblem {
    forward_kinematics(model, ws, Side::Right, q, &pelvis_pose(SEATBACK_DEG));
    let ext = generalized_forces(model, ws, Side::Right, std::slice::from_ref(load), true);
    let c = muscle_geometry_at_current_pose(model, ws, Side::Right, q).moment_arms.transpose();
    let mut s = DMatrix::zeros(N_COORD, 2);
    s[(1, 0)] = 1.0;
    s[(2, 1)] = 1.0;
    RecruitmentProblem::new(c, DVector::from_iterator(N_COORD, ext.iter().map(|x| -x)), strengths.clone()).with_supports(s).with_criterion(Criterion::MinMax)
}

#[test]
fn real_leg_problems_match_the_simplex() {
    let model = Model::embedded();
    let mut ws = Workspace::new(&model);
    let strengths = DVector::from_iterator(35, model.leg(Side::Right).muscles.iter().map(|&i| model.muscles[i].strength_n));
    let mut rng = Rng::new(20261214);
    let settings = RecruitSettings::default();
    let (mut worst_beta, mut worst_resid, mut worst_jump) = (0.0f64, 0.0f64, 0.0f64);
    let mut beyond = 0;
    let mut n = 0;
    while n < 240 {
        let q = LegPosture::from_degrees([rng.uniform(30.0, 100.0), rng.uniform(-15.0, 10.0), rng.uniform(-15.0, 15.0), rng.uniform(-110.0, -20.0), rng.uniform(-25.0, 25.0), rng.uniform(-10.0, 10.0)]);
        let load = Load {
            body: calcaneus(&model, Side::Right),
            point_m: Vector3::from(FOOT_CENTRE_CALCN_M),
            force_n: Vector3::new(-rng.uniform(50.0, 900.0), rng.uniform(0.0, 500.0), rng.uniform(-30.0, 30.0)),
            moment_nm: Vector3::new(0.0, 0.0, rng.uniform(-20.0, 60.0)),
        };
        let p = problem(&model, &mut ws, &q, &load, &strengths);
        let Some(lp) = minmax_by_simplex(&p) else { continue };
        n += 1;
        let r = solve(&p, &settings).unwrap();
        assert_eq!(r.status, RecruitStatus::Solved, "problem {n}");
        let rel = (r.max_activation - lp).abs() / lp.max(1e-12);
        worst_beta = worst_beta.max(rel);
        assert!(rel <= 1e-6, "problem {n}: beta {} vs simplex {lp}", r.max_activation);
        if r.max_activation > 1.0 {
            beyond += 1;
            assert!(!r.within_strength);
        }
        let resid = (&p.moment_arms * &r.forces + &p.supports * &r.supports - &p.demand).norm();
        worst_resid = worst_resid.max(resid / p.demand.norm());
        assert!(resid <= 1e-6 * p.demand.norm(), "problem {n}: residual {resid}");
        assert!(r.activations.iter().all(|a| *a >= 0.0 && *a <= r.max_activation * (1.0 + 1e-12)));
        let again = solve(&p, &settings).unwrap();
        assert!(again.forces == r.forces && again.activations == r.activations, "problem {n}: not bit-identical");
        // A 1e-6 relative change of the load: the forces move by a comparable, small amount.
        let mut nudged = load.clone();
        nudged.force_n *= 1.0 + 1e-6;
        let r2 = solve(&problem(&model, &mut ws, &q, &nudged, &strengths), &settings).unwrap();
        let jump = (&r2.activations - &r.activations).amax() / r.max_activation.max(1e-9) / 1e-6;
        worst_jump = worst_jump.max(jump);
        assert!(jump < 1e3, "problem {n}: activations jump {jump} x the load change");
    }
    eprintln!("240 real-leg problems ({beyond} beyond strength): worst |beta - LP|/LP {worst_beta:.2e}, residual/||d|| {worst_resid:.2e}, sensitivity {worst_jump:.1}");
    assert!(beyond > 0 && beyond < 240, "the sample spans loads within and beyond strength");
}
