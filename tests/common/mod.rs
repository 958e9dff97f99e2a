//! Shared fixtures for the recruitment tests and benches: a deterministic PRNG,
//! a generator of realistic random leg problems, and an independent dense
//! two-phase simplex (Bland's rule) for the min/max LP.
#![allow(dead_code)]

use legforce::recruit::{Criterion, RecruitmentProblem};
use nalgebra::{DMatrix, DVector};

/// splitmix64: deterministic, dependency-free.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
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
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

/// A random valid prediction request of `task` with `seat` ("thigh" or "none"), across
/// and beyond the study's ranges (subject, posture, pedal load), without a criterion.
pub fn random_request(rng: &mut Rng, task: &str, seat: &str) -> serde_json::Value {
    serde_json::json!({
        "subject": {"mass_kg": rng.uniform(50.0, 110.0), "stature_cm": rng.uniform(160.0, 195.0), "hip_to_hip_cm": rng.uniform(14.0, 19.0), "femur_cm": rng.uniform(38.0, 48.0), "leg_cm": rng.uniform(36.0, 46.0)},
        "task": task,
        "posture": {"convention": "seed", "hip_flexion": rng.uniform(90.0, 140.0), "hip_abduction": rng.uniform(80.0, 110.0), "knee": rng.uniform(70.0, 170.0), "ankle": rng.uniform(50.0, 130.0)},
        "pedal": {"force_x_N": rng.uniform(0.0, 1500.0), "force_y_N": rng.uniform(0.0, 1500.0), "torque_z_Nm": rng.uniform(-150.0, 150.0)},
        "seat": seat,
    })
}

pub const DOFS: [&str; 6] = ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r", "ankle_angle_r", "subtalar_angle_r"];

/// Which dofs each of the 35 muscles crosses: 12 hip, 5 hip+knee, 4 knee, 2 knee+ankle, 12 ankle/foot.
fn crossings(i: usize) -> &'static [usize] {
    match i {
        0..=11 => &[0, 1, 2],
        12..=16 => &[0, 1, 2, 3],
        17..=20 => &[3],
        21..=22 => &[3, 4, 5],
        _ => &[4, 5],
    }
}

/// Options of a random one-leg problem.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    pub supports: bool,
    pub bounds: bool,
    /// Largest activation of the generating point f0 (> 1 gives beta > 1 problems).
    pub amax: f64,
}

/// A random, feasible 6 x 35 problem: d = C f0 (+ S s0).
pub fn leg_problem(rng: &mut Rng, spec: Spec) -> RecruitmentProblem {
    let (m, n) = (6, 35);
    let mut c = DMatrix::zeros(m, n);
    for i in 0..n {
        for &j in crossings(i) {
            // realistic: mostly a few cm, occasionally near zero
            c[(j, i)] = rng.uniform(-0.06, 0.06);
        }
    }
    let strengths = DVector::from_fn(n, |_, _| rng.uniform(100.0, 3000.0));
    let a0 = DVector::from_fn(n, |_, _| if rng.chance(0.3) { 0.0 } else { rng.uniform(0.0, spec.amax) });
    let mut d = &c * a0.component_mul(&strengths);
    let mut p = RecruitmentProblem::new(c, d.clone(), strengths).with_criterion(Criterion::MinMax);
    if spec.supports {
        let mut s = DMatrix::zeros(m, 2);
        s[(1, 0)] = 1.0;
        s[(2, 1)] = 1.0;
        d[1] += rng.uniform(-50.0, 50.0);
        d[2] += rng.uniform(-50.0, 50.0);
        p.supports = s;
        p.demand = d;
    }
    if spec.bounds {
        let lower = DVector::from_fn(n, |i, _| if rng.chance(0.15) { a0[i] * rng.unit() } else { 0.0 });
        let upper = DVector::from_fn(n, |i, _| if rng.chance(0.3) { a0[i] + rng.uniform(0.0, 0.2) } else { f64::INFINITY });
        p.lower = Some(lower);
        p.upper = Some(upper);
    }
    p.dof_names = DOFS.iter().map(|s| s.to_string()).collect();
    p.muscle_names = (0..n).map(|i| format!("m{i:02}")).collect();
    p
}

/// Two legs as one block-diagonal 12 x 70 problem.
pub fn two_leg_problem(rng: &mut Rng, spec: Spec) -> RecruitmentProblem {
    let l = leg_problem(rng, spec);
    let r = leg_problem(rng, spec);
    let (m, n, k) = (l.n_dof(), l.n_muscles(), l.n_supports());
    let mut c = DMatrix::zeros(2 * m, 2 * n);
    c.view_mut((0, 0), (m, n)).copy_from(&l.moment_arms);
    c.view_mut((m, n), (m, n)).copy_from(&r.moment_arms);
    let mut s = DMatrix::zeros(2 * m, 2 * k);
    s.view_mut((0, 0), (m, k)).copy_from(&l.supports);
    s.view_mut((m, k), (m, k)).copy_from(&r.supports);
    let cat = |a: &DVector<f64>, b: &DVector<f64>| DVector::from_iterator(a.len() + b.len(), a.iter().chain(b.iter()).cloned());
    let mut p = RecruitmentProblem::new(c, cat(&l.demand, &r.demand), cat(&l.strengths, &r.strengths)).with_supports(s);
    p.lower = l.lower.as_ref().zip(r.lower.as_ref()).map(|(a, b)| cat(a, b));
    p.upper = l.upper.as_ref().zip(r.upper.as_ref()).map(|(a, b)| cat(a, b));
    p
}

/// `min c'x  s.t.  A x = b, x >= 0` by a dense two-phase simplex with Bland's rule.
/// Returns the optimal value, or None if infeasible.
pub fn simplex(a: &DMatrix<f64>, b: &DVector<f64>, c: &DVector<f64>) -> Option<f64> {
    let (m, n) = a.shape();
    let eps = 1e-11;
    // tableau: m rows of [A | I_art | b], sign-normalized so that b >= 0
    let w = n + m;
    let mut t = DMatrix::<f64>::zeros(m, w + 1);
    for i in 0..m {
        let sg = if b[i] < 0.0 { -1.0 } else { 1.0 };
        for j in 0..n {
            t[(i, j)] = sg * a[(i, j)];
        }
        t[(i, n + i)] = 1.0;
        t[(i, w)] = sg * b[i];
    }
    let mut basis: Vec<usize> = (n..n + m).collect();
    let run = |t: &mut DMatrix<f64>, basis: &mut Vec<usize>, cost: &[f64], allowed: usize| -> bool {
        for _ in 0..50_000 {
            // reduced costs
            let mut enter = None;
            for j in 0..allowed {
                if basis.contains(&j) {
                    continue;
                }
                let mut r = cost[j];
                for i in 0..m {
                    r -= cost[basis[i]] * t[(i, j)];
                }
                if r < -1e-10 {
                    enter = Some(j);
                    break;
                }
            }
            let Some(j) = enter else { return true };
            let mut leave: Option<(usize, f64)> = None;
            for i in 0..m {
                if t[(i, j)] > eps {
                    let ratio = t[(i, w)] / t[(i, j)];
                    match leave {
                        None => leave = Some((i, ratio)),
                        Some((li, lr)) => {
                            if ratio < lr - 1e-13 || (ratio <= lr + 1e-13 && basis[i] < basis[li]) {
                                leave = Some((i, ratio));
                            }
                        }
                    }
                }
            }
            let Some((r, _)) = leave else { return false }; // unbounded
            pivot(t, r, j);
            basis[r] = j;
        }
        false
    };
    // phase 1
    let mut cost1 = vec![0.0; w];
    for j in n..w {
        cost1[j] = 1.0;
    }
    run(&mut t, &mut basis, &cost1, w);
    let infeas: f64 = (0..m).filter(|&i| basis[i] >= n).map(|i| t[(i, w)]).sum();
    let bscale = 1.0 + b.amax();
    if infeas > 1e-8 * bscale {
        return None;
    }
    // drive artificials out
    for i in 0..m {
        if basis[i] >= n {
            if let Some(j) = (0..n).find(|&j| !basis.contains(&j) && t[(i, j)].abs() > 1e-9) {
                pivot(&mut t, i, j);
                basis[i] = j;
            }
        }
    }
    // phase 2 (artificials may not enter)
    let mut cost2 = vec![0.0; w];
    for j in 0..n {
        cost2[j] = c[j];
    }
    if !run(&mut t, &mut basis, &cost2, n) {
        return None;
    }
    Some((0..m).map(|i| cost2[basis[i]] * t[(i, w)]).sum())
}

fn pivot(t: &mut DMatrix<f64>, r: usize, j: usize) {
    let p = t[(r, j)];
    let cols = t.ncols();
    for k in 0..cols {
        t[(r, k)] /= p;
    }
    for i in 0..t.nrows() {
        if i != r {
            let f = t[(i, j)];
            if f != 0.0 {
                for k in 0..cols {
                    let v = t[(r, k)];
                    t[(i, k)] -= f * v;
                }
            }
        }
    }
}

/// The min/max optimum of `p` by the simplex:
/// variables x = [a - lower (n), beta, s+ (k), s- (k), w (n), v (finite uppers)],
/// rows: C N (a' + l) + S (s+ - s-) = d;  a'_i - beta + w_i = -l_i;  a'_i + v_i = u_i - l_i.
/// Frictionless contacts add their normal forces `c >= 0` (columns G) to the first rows
/// (a contact with friction is refused: its cone is not a polyhedron).
/// Equality rows are scaled by their largest coefficient.
pub fn minmax_by_simplex(p: &RecruitmentProblem) -> Option<f64> {
    level_by_simplex(p, &vec![None; p.n_muscles()])
}

/// One lexicographic level by the simplex: `min beta` over the muscles not held, the
/// held ones (`held[i] = Some(cap)`) only capped, `a_i <= cap`, as the level before them left them.
pub fn level_by_simplex(p: &RecruitmentProblem, held: &[Option<f64>]) -> Option<f64> {
    let (m, n, k) = (p.n_dof(), p.n_muscles(), p.n_supports());
    assert!(p.contacts.iter().all(|c| c.friction == 0.0), "the simplex takes frictionless contacts only");
    let g: Vec<DVector<f64>> = p.contacts.iter().map(|c| c.directions.column(0).into_owned()).collect();
    let lo: Vec<f64> = (0..n).map(|i| p.lower_bound(i)).collect();
    let up: Vec<f64> = (0..n).map(|i| held[i].map_or(p.upper_bound(i), |c| c.min(p.upper_bound(i)))).collect();
    let fin: Vec<usize> = (0..n).filter(|&i| up[i].is_finite()).collect();
    let first_contact = n + 1 + 2 * k + n + fin.len();
    let nv = first_contact + g.len();
    let nr = m + n + fin.len();
    let mut a = DMatrix::zeros(nr, nv);
    let mut b = DVector::zeros(nr);
    let beta = n;
    for j in 0..m {
        let mut rhs = p.demand[j];
        for i in 0..n {
            let v = p.moment_arms[(j, i)] * p.strengths[i];
            a[(j, i)] = v;
            rhs -= v * lo[i];
        }
        for s in 0..k {
            a[(j, n + 1 + s)] = p.supports[(j, s)];
            a[(j, n + 1 + k + s)] = -p.supports[(j, s)];
        }
        for (c, col) in g.iter().enumerate() {
            a[(j, first_contact + c)] = col[j];
        }
        let scale = a.row(j).amax().max(1e-300);
        for col in 0..nv {
            a[(j, col)] /= scale;
        }
        b[j] = rhs / scale;
    }
    for i in 0..n {
        let r = m + i;
        if held[i].is_some() {
            // no level row for a held muscle: w_i = 0 satisfies it, the cap row holds a_i
            a[(r, n + 1 + 2 * k + i)] = 1.0;
            continue;
        }
        a[(r, i)] = 1.0;
        a[(r, beta)] = -1.0;
        a[(r, n + 1 + 2 * k + i)] = 1.0;
        b[r] = -lo[i];
    }
    for (c, &i) in fin.iter().enumerate() {
        let r = m + n + c;
        a[(r, i)] = 1.0;
        a[(r, n + 1 + 2 * k + n + c)] = 1.0;
        b[r] = up[i] - lo[i];
    }
    let mut cost = DVector::zeros(nv);
    cost[beta] = 1.0;
    simplex(&a, &b, &cost)
}
