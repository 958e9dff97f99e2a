//! r = -dL/dq by central differences (OpenSim's testMomentArms.cpp idea),
//! independent of the analytic derivative used in the code. Postures are
//! kept away from conditional-point switches, where L has a kink.

use legforce::geometry::{muscle_geometry, LegPosture, Workspace};
use legforce::model::{Model, PointKind, SegmentLengths, Side, N_COORD};

/// Deterministic pseudo-random numbers (xorshift), so the test needs no RNG crate.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fn near_switch(model: &Model, side: Side, q: &LegPosture, h: f64) -> bool {
    model.leg(side).muscles.iter().any(|&m| {
        model.muscles[m].elements.iter().any(|e| {
            e.path.iter().any(|p| match &p.kind {
                PointKind::Conditional { coordinate, range_rad, .. } => {
                    let v = q.0[coordinate.index];
                    (v - range_rad.0).abs() < 10.0 * h + 1e-5 || (v - range_rad.1).abs() < 10.0 * h + 1e-5
                }
                _ => false,
            })
        })
    })
}

#[test]
fn moment_arms_equal_minus_dl_dq() {
    let base = Model::embedded();
    let subject = base.scaled(&SegmentLengths { hip_to_hip_m: 0.181, femur_m: 0.416, leg_m: 0.379 }, Some(80.0)).unwrap();
    let ranges = [(20.0, 110.0), (-20.0, 15.0), (-20.0, 20.0), (-119.0, -1.0), (-30.0, 30.0), (-15.0, 15.0)];
    let h = 1e-6;
    let mut rng = Rng(0x9e3779b97f4a7c15);
    let mut worst = 0.0f64;
    let mut tested = 0;
    for model in [&base, &subject] {
        let mut ws = Workspace::new(model);
        for side in Side::BOTH {
            while tested < 400 {
                let q = LegPosture::from_degrees(ranges.map(|(lo, hi)| rng.uniform(lo, hi)));
                if near_switch(model, side, &q, h) {
                    continue;
                }
                let arms = muscle_geometry(model, &mut ws, side, &q).moment_arms.clone();
                for k in 0..N_COORD {
                    let (mut qp, mut qm) = (q, q);
                    qp.0[k] += h;
                    qm.0[k] -= h;
                    let lp = muscle_geometry(model, &mut ws, side, &qp).lengths.to_vec();
                    let lm = muscle_geometry(model, &mut ws, side, &qm).lengths.to_vec();
                    for i in 0..lp.len() {
                        let fd = -(lp[i] - lm[i]) / (2.0 * h);
                        worst = worst.max((fd - arms[(i, k)]).abs());
                    }
                }
                tested += 1;
                if tested % 100 == 0 {
                    break;
                }
            }
        }
    }
    eprintln!("{tested} postures, worst |r + dL/dq| = {worst:.3e} m");
    // Central differences of lengths ~0.3 m at h = 1e-6 are good to ~1e-9 m.
    assert!(worst < 1e-7, "worst |r + dL/dq| = {worst:.3e} m");
}
