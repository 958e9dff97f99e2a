//! Certified fast path of the min-norm stage: semismooth Newton on its dual.
//!
//! The stage is `min 1/2 ||a||^2  s.t.  A a + G c = b,  lo <= a <= hi,  c >= 0` (scaled
//! activations `a`, push-only contacts `c`, supports already projected out). With the
//! pressed contacts projected out as well, its dual has one variable per remaining
//! equality (4 to 6 for a leg): `max D(lambda) = b'lambda - sum psi(A_i' lambda)`, where
//! `psi(y) = max_{lo <= x <= hi} (x y - x^2 / 2)`, so that `a(lambda) = clip(A' lambda)` and
//! `grad D = b - A a(lambda)`. D is concave and piecewise quadratic; Newton steps with
//! the generalized Hessian `A_F A_F'` (F: the muscles strictly inside their bounds) and an
//! Armijo line search find the active set in a few steps.
//!
//! Nothing is taken on trust from the iteration: the active set it ends with is handed to
//! the polishing KKT solve (`polish::polish_with`), which solves the equalities exactly on
//! that set and checks every KKT condition (equalities, bounds, multiplier signs). A
//! pressed contact must come out pushing (c >= 0) and an idle one must have no use
//! (`G_k' lambda <= 0`: pushing would not lower the cost); a contact that fails is flipped
//! and the solve repeated. The answer is returned only with that certificate; otherwise
//! the reason, and the caller solves the stage with Clarabel.

use super::polish::{polish_with, pressed_forces, project_out, Held, Verdict};
use super::scaling::Scaled;
use nalgebra::{DMatrix, DVector};

/// Newton steps before giving up (the active set is usually found in 3 to 8).
const MAX_NEWTON: u32 = 60;
/// Ridge of the Newton system, relative to the mean diagonal of `A A'`.
const RIDGE: f64 = 1e-13;
/// Contact press/release flips before giving up.
const MAX_FLIPS: usize = 4;

/// A certified answer: activations, contact variables (scaled units), Newton steps taken.
pub(crate) struct Certified {
    pub activations: Vec<f64>,
    pub contacts: Vec<f64>,
    pub newton_steps: u32,
}

/// `D(lambda)`, `y = A' lambda` and the activations `clip(y)` it is attained at.
fn dual_value(a: &DMatrix<f64>, b: &DVector<f64>, lo: &[f64], hi: &[f64], lambda: &DVector<f64>) -> (f64, DVector<f64>, DVector<f64>) {
    let y = a.tr_mul(lambda);
    let x = DVector::from_fn(y.len(), |i, _| y[i].clamp(lo[i], hi[i]));
    let psi: f64 = (0..y.len()).map(|i| x[i] * y[i] - 0.5 * x[i] * x[i]).sum();
    (b.dot(lambda) - psi, y, x)
}

/// Semismooth Newton on the dual of `min 1/2 ||x||^2, A x = b, lo <= x <= hi`. Each active
/// set (held at a bound where `A_i' lambda` leaves the box) that repeats from one step to
/// the next is offered to `certify`; the first it accepts is returned with the steps taken.
fn newton_active_set<T>(a: &DMatrix<f64>, b: &DVector<f64>, lo: &[f64], hi: &[f64], mut certify: impl FnMut(&[Held]) -> Option<T>) -> Result<(T, u32), String> {
    let (m, n) = a.shape();
    let held_of = |y: &DVector<f64>| -> Vec<Held> {
        (0..n)
            .map(|i| {
                if lo[i] >= hi[i] {
                    Held::Fixed
                } else if y[i] >= hi[i] {
                    Held::Upper
                } else if y[i] <= lo[i] {
                    Held::Lower
                } else {
                    Held::Free
                }
            })
            .collect()
    };
    if m == 0 {
        let held = held_of(&DVector::zeros(n));
        return certify(&held).map(|t| (t, 0)).ok_or_else(|| "the bounds alone fail the KKT check".into());
    }
    let aat = a * a.transpose();
    let typical = (aat.trace() / m as f64).max(1e-300);
    let scale = 1.0 + b.amax();
    // Start at the unconstrained minimum-norm point's multipliers.
    let mut lambda = (&aat + DMatrix::identity(m, m) * (1e-13 * typical)).cholesky().map(|c| c.solve(b)).unwrap_or_else(|| DVector::zeros(m));
    let mut previous: Option<Vec<Held>> = None;
    // The dual at lambda, carried over from the line search that accepted it.
    let mut here = dual_value(a, b, lo, hi, &lambda);
    for step in 0..MAX_NEWTON {
        let (d0, y, x) = &here;
        let grad = b - a * x;
        let held = held_of(y);
        let offered = previous.as_ref() == Some(&held) || grad.amax() <= 1e-12 * scale;
        if offered {
            if let Some(t) = certify(&held) {
                return Ok((t, step));
            }
        }
        // A tiny ridge keeps the step defined when too few muscles are free to span the
        // rows; the line search and the exact KKT solve make the answer independent of it.
        let ridge = RIDGE * typical;
        let mut j = DMatrix::<f64>::identity(m, m) * ridge;
        for (i, h) in held.iter().enumerate() {
            if *h == Held::Free {
                let col = a.column(i);
                j.ger(1.0, &col, &col, 1.0);
            }
        }
        let Some(dir) = j.cholesky().map(|c| c.solve(&grad)) else { return Err("the dual Newton system is singular".into()) };
        let slope = grad.dot(&dir);
        if !(slope > 0.0) {
            return Err("no ascent direction on the dual".into());
        }
        let mut t = 1.0;
        let mut accepted = None;
        for _ in 0..50 {
            let trial = &lambda + &dir * t;
            let value = dual_value(a, b, lo, hi, &trial);
            if value.0 >= d0 + 1e-4 * t * slope {
                accepted = Some((trial, value));
                break;
            }
            t *= 0.5;
        }
        let Some((trial, value)) = accepted else {
            // At the optimum to rounding: the current active set is the iteration's last
            // word (already refused above if it was offered there).
            let answer = if offered { None } else { certify(&held) };
            return answer.map(|t| (t, step)).ok_or_else(|| "the dual Newton stalled on an active set that fails the KKT check".into());
        };
        lambda = trial;
        here = value;
        previous = Some(held);
    }
    Err(format!("the dual Newton did not converge in {MAX_NEWTON} steps"))
}

/// The min-norm stage with caps `hi`, certified, or why not. `contact_guess`: the
/// contact variables of the min/max stage (a contact pushing there starts pressed).
pub(crate) fn min_norm(sc: &Scaled, hi: &[f64], contact_guess: Option<&[f64]>) -> Result<Certified, String> {
    if sc.contacts.iter().any(|&(_, dim, mu)| dim > 1 && mu > 0.0) {
        return Err("a contact with friction (a cone the dual path does not take)".into());
    }
    // Frictionless contacts: their normal column; a zero-friction cone's tangential
    // components are held at zero.
    let normals: Vec<usize> = sc.contacts.iter().map(|&(first, _, _)| first).collect();
    let mut pressed: Vec<usize> = normals.iter().copied().filter(|&k| contact_guess.is_some_and(|g| g.get(k).is_some_and(|&v| v > 1e-9))).collect();
    let mut tried: Vec<Vec<usize>> = Vec::new();
    let mut steps = 0;
    for _ in 0..=MAX_FLIPS {
        pressed.sort_unstable();
        if tried.contains(&pressed) {
            return Err("the contacts' press/release flips cycle".into());
        }
        tried.push(pressed.clone());
        let (reduced, projection) = project_out(sc, &pressed);
        // polish_with at p = 2 takes the held activations from their bounds and solves the
        // free ones outright: the point it is given is never read, so any will do.
        let certify = |held: &[Held]| {
            match polish_with(&reduced, hi, &sc.lower, held, 2) {
                Verdict::Optimal(a, lambda) => Some((a, lambda)),
                _ => None,
            }
        };
        let ((a, lambda), k) = newton_active_set(&reduced.a, &reduced.b, &sc.lower, hi, certify)?;
        steps += k;
        let c = match pressed_forces(sc, &pressed, &a) {
            Ok(c) => c,
            Err(usize::MAX) => return Err("the pressed contacts cannot balance the muscles' remainder".into()),
            Err(k) => {
                pressed.retain(|&p| p != k);
                continue;
            }
        };
        // An idle contact is right only if pushing would not lower the cost: G_k' lambda <= 0
        // with lambda the full system's multipliers (a = A' lambda on the free muscles).
        let full = match &projection {
            Some(p) => p.tr_mul(&lambda),
            None => lambda,
        };
        let tol = 1e-9 * (1.0 + a.iter().cloned().fold(0.0, f64::max));
        let wrong: Option<usize> = normals.iter().copied().filter(|k| !pressed.contains(k)).find(|&k| sc.g.column(k).dot(&full) > tol);
        match wrong {
            Some(k) => pressed.push(k),
            None => return Ok(Certified { activations: a, contacts: c, newton_steps: steps }),
        }
    }
    Err(format!("no certified contact state in {} tries", MAX_FLIPS + 1))
}
