//! Exact polishing of the strictly convex stages (min-norm and polynomial).
//!
//! The interior-point answer of `min sum phi(a_i)` (phi' = a^(p-1), p = 2 for the
//! min-norm stages) is accurate only to about the square root of its duality gap.
//! Its active set, read from the slack/dual pair of every bound row (active iff
//! slack <= dual), fixes the bound-held muscles; the rest then solve the KKT system
//! `a_F = g(A_F' lambda)`, `A_F a_F = b - A_B a_B` with `g = phi'^-1`: one SVD solve
//! for p = 2 (the minimum-norm solution), Newton on `lambda` for p = 3. The
//! polished point is accepted only if it satisfies the KKT conditions (free
//! activations within their bounds, bound multipliers of the right sign) and lies
//! near the interior-point answer. Failing that, a short active-set walk changes one
//! muscle per step (hold the worst bound violator; free the held muscle with the
//! wrong-sign multiplier, or, if the held values make the equalities unsolvable, the
//! least surely held one by s/z; this is what resolves muscles that the equalities
//! pin just under a relaxed level cap). If the walk fails the interior-point answer
//! stands.

use super::conic::{ConicModel, RowTag, StageOutcome};
use super::scaling::Scaled;
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Held {
    Free,
    Fixed,
    Lower,
    Upper,
}

/// Bound rows tagged in `model`, classified by the solved pair (s, z): held iff
/// `s <= z`. Also returns each held muscle's confidence `s / z` (smaller = surer).
fn active_set(model: &ConicModel, out: &StageOutcome, n: usize) -> (Vec<Held>, Vec<f64>) {
    let mut held = vec![Held::Free; n];
    let mut doubt = vec![0.0; n];
    for (r, tag) in model.tags.iter().enumerate() {
        let on = out.s[r] <= out.z[r];
        let d = out.s[r] / out.z[r].max(1e-300);
        match *tag {
            RowTag::Fixed(i) => held[i] = Held::Fixed,
            RowTag::Lower(i) if on => (held[i], doubt[i]) = (Held::Lower, d),
            RowTag::Upper(i) if on => (held[i], doubt[i]) = (Held::Upper, d),
            _ => {}
        }
    }
    (held, doubt)
}

/// What one KKT solve says about an active set.
pub(crate) enum Verdict {
    /// KKT point found: the activations and the equalities' multipliers (`a_F = A_F' lambda`).
    Optimal(Vec<f64>, DVector<f64>),
    /// The held activations leave the equalities unsolvable: free one.
    Inconsistent,
    /// Free muscle `i` leaves its bounds: hold it at the violated one.
    Violates(usize, Held),
    /// Held muscle `i` has a multiplier of the wrong sign: free it.
    WrongSign(usize),
    /// Numerical failure.
    Failed,
}

/// Pseudo-inverse pieces of `m` (rows x cols): returns (U, sigma, V) with small singular values dropped.
fn svd_parts(m: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>, DMatrix<f64>) {
    let svd = m.clone().svd(true, true);
    let u = svd.u.expect("U");
    let vt = svd.v_t.expect("V'");
    let smax = svd.singular_values.iter().cloned().fold(0.0, f64::max);
    let tol = smax * 1e-13 * (m.nrows().max(m.ncols()) as f64);
    let sig: Vec<f64> = svd.singular_values.iter().map(|&s| if s > tol { s } else { 0.0 }).collect();
    (u, sig, vt.transpose())
}

/// Polish a stage with contacts too: activations and contact variables (scaled
/// units). A frictionless contact is pressed iff its row's slack exceeds its dual in
/// the interior-point answer; a pressed contact is a free reaction, so it is
/// projected out of the equalities (as `scaling.rs` does with supports), the
/// activations are polished on the rest, and its force is recovered and must come
/// out >= 0. Contacts with friction are not polished (`None`: the interior-point
/// answer stands).
pub(crate) fn polish_point(sc: &Scaled, ub: &[f64], model: &ConicModel, out: &StageOutcome, p: u32) -> Option<(Vec<f64>, Vec<f64>)> {
    let nc = sc.n_contact();
    if nc == 0 {
        return polish(sc, ub, model, out, p).map(|a| (a, Vec::new()));
    }
    if sc.contacts.iter().any(|&(_, dim, mu)| dim > 1 && mu > 0.0) {
        return None;
    }
    let mut pressed: Vec<usize> = Vec::new();
    for (r, tag) in model.tags.iter().enumerate() {
        if let RowTag::Contact(k) = *tag {
            if out.s[r] > out.z[r] {
                pressed.push(sc.contacts[k].0);
            }
        }
    }
    let (reduced, _) = project_out(sc, &pressed);
    let a = polish(&reduced, ub, model, out, p)?;
    let y = pressed_forces(sc, &pressed, &a).ok()?;
    Some((a, y))
}

/// `sc` with the contact columns `pressed` (free reactions) projected out of the
/// equalities, and the projection `P` (rows of the reduced system = `P` x rows of `sc`):
/// an orthonormal basis of the complement of their range, the left singular vectors with
/// zero singular value of the columns padded with zeros to a square (as scaling.rs
/// projects out the supports).
pub(crate) fn project_out(sc: &Scaled, pressed: &[usize]) -> (Scaled, Option<DMatrix<f64>>) {
    if pressed.is_empty() {
        return (sc.clone(), None);
    }
    let rows = sc.a.nrows();
    let mut square = DMatrix::<f64>::zeros(rows, rows.max(pressed.len()));
    for (c, &col) in pressed.iter().enumerate() {
        square.column_mut(c).copy_from(&sc.g.column(col));
    }
    let (u, sig, _) = svd_parts(&square);
    let basis: Vec<usize> = (0..rows).filter(|&k| sig[k] == 0.0).collect();
    let ub_t = DMatrix::from_fn(basis.len(), rows, |i, r| u[(r, basis[i])]);
    (Scaled { a: &ub_t * &sc.a, b: &ub_t * &sc.b, ..sc.clone() }, Some(ub_t))
}

/// The pressed contacts' forces that balance what the activations `a` leave of `b`
/// (all contact variables, zero for the others). `Err(k)`: contact column `k` would have
/// to pull; `Err(usize::MAX)`: the pressed columns cannot balance the rest.
pub(crate) fn pressed_forces(sc: &Scaled, pressed: &[usize], a: &[f64]) -> Result<Vec<f64>, usize> {
    let mut y = vec![0.0; sc.n_contact()];
    if pressed.is_empty() {
        return Ok(y);
    }
    let gf = DMatrix::from_fn(sc.a.nrows(), pressed.len(), |r, c| sc.g[(r, pressed[c])]);
    let resid = &sc.b - &sc.a * DVector::from_column_slice(a);
    let yf = gf.clone().svd(true, true).solve(&resid, 1e-13).map_err(|_| usize::MAX)?;
    let scale = 1.0 + resid.amax();
    if (&gf * &yf - &resid).amax() > 1e-10 * scale {
        return Err(usize::MAX);
    }
    for (c, &col) in pressed.iter().enumerate() {
        if yf[c] < -1e-9 * scale {
            return Err(col);
        }
        y[col] = yf[c].max(0.0);
    }
    Ok(y)
}

/// Polish the answer `out` of `model` (activation variables `0..n`) for power `p`.
pub(crate) fn polish(sc: &Scaled, ub: &[f64], model: &ConicModel, out: &StageOutcome, p: u32) -> Option<Vec<f64>> {
    let n = sc.n;
    let a_ipm = &out.x[..n];
    let (mut held, mut doubt) = active_set(model, out, n);
    let mut tried: Vec<Vec<Held>> = Vec::new();
    // A short active-set walk from the interior-point guess: each step changes one muscle.
    for _ in 0..(2 * n + 4) {
        if tried.contains(&held) {
            return None;
        }
        tried.push(held.clone());
        match polish_with(sc, ub, a_ipm, &held, p) {
            Verdict::Optimal(a, _) => {
                let scale_a = 1.0 + a_ipm.iter().cloned().fold(0.0, f64::max);
                if a.iter().zip(a_ipm).any(|(x, y)| (x - y).abs() > 1e-3 * scale_a) {
                    return None;
                }
                return Some(a);
            }
            Verdict::Inconsistent => {
                let i = (0..n)
                    .filter(|&i| matches!(held[i], Held::Lower | Held::Upper))
                    .max_by(|&i, &j| doubt[i].total_cmp(&doubt[j]))?;
                held[i] = Held::Free;
            }
            Verdict::Violates(i, h) => {
                held[i] = h;
                doubt[i] = 0.0;
            }
            Verdict::WrongSign(i) => held[i] = Held::Free,
            Verdict::Failed => return None,
        }
    }
    None
}

/// Solve the KKT system for one active set and check it: the equalities to 1e-11 of the
/// right-hand side, the free activations within their bounds (1e-10), the held ones'
/// multipliers of the right sign (1e-7 of the largest gradient). `a_ipm` seeds only the
/// free values of p = 3's Newton and the scale of the bound check.
pub(crate) fn polish_with(sc: &Scaled, ub: &[f64], a_ipm: &[f64], held: &[Held], p: u32) -> Verdict {
    let n = sc.n;
    let mut a: Vec<f64> = (0..n)
        .map(|i| match held[i] {
            Held::Lower | Held::Fixed => sc.lower[i],
            Held::Upper => ub[i],
            Held::Free => a_ipm[i],
        })
        .collect();
    let free: Vec<usize> = (0..n).filter(|&i| held[i] == Held::Free).collect();
    let m = sc.a.nrows();
    let mut r = sc.b.clone();
    for i in 0..n {
        if held[i] != Held::Free {
            for row in 0..m {
                r[row] -= sc.a[(row, i)] * a[i];
            }
        }
    }
    let rscale = 1.0 + r.amax();
    let mut lambda = DVector::<f64>::zeros(m);
    if m == 0 {
        // nothing to balance (a contact took every row): the free muscles' optimum is 0
        for &i in &free {
            a[i] = 0.0;
        }
    }
    if !free.is_empty() && m > 0 {
        let af = DMatrix::from_fn(m, free.len(), |row, c| sc.a[(row, free[c])]);
        if p == 2 {
            // a_F = V S^-1 U' r (minimum-norm), lambda = U S^-2 U' r
            let (u, sig, v) = svd_parts(&af);
            let utr = u.tr_mul(&r);
            let mut x = DVector::zeros(free.len());
            for (k, &s) in sig.iter().enumerate() {
                if s > 0.0 {
                    x += v.column(k) * (utr[k] / s);
                    lambda += u.column(k) * (utr[k] / (s * s));
                }
            }
            for (c, &i) in free.iter().enumerate() {
                a[i] = x[c];
            }
        } else {
            // Newton on lambda for A_F sqrt(A_F' lambda) = r; start from the fit A_F' lambda ~ a_F^2.
            let target = DVector::from_fn(free.len(), |c, _| a_ipm[free[c]].max(0.0).powi(2));
            let (u, sig, v) = svd_parts(&af);
            let vtt = v.tr_mul(&target);
            for (k, &s) in sig.iter().enumerate() {
                if s > 0.0 {
                    lambda += u.column(k) * (vtt[k] / s);
                }
            }
            let mut converged = false;
            for _ in 0..50 {
                let y = af.tr_mul(&lambda);
                if y.iter().any(|&v| !(v > 0.0)) {
                    return Verdict::Failed;
                }
                let x = y.map(f64::sqrt);
                let f = &af * &x - &r;
                if f.amax() <= 1e-14 * rscale {
                    converged = true;
                    for (c, &i) in free.iter().enumerate() {
                        a[i] = x[c];
                    }
                    break;
                }
                let mut j = DMatrix::<f64>::zeros(m, m);
                for c in 0..free.len() {
                    let w = 0.5 / x[c];
                    let col = af.column(c);
                    j += col * col.transpose() * w;
                }
                let Ok(step) = j.svd(true, true).solve(&f, 1e-15) else { return Verdict::Failed };
                lambda -= step;
            }
            if !converged {
                return Verdict::Failed;
            }
        }
    }
    // KKT checks
    let mut resid = r.clone();
    for &i in &free {
        for row in 0..m {
            resid[row] -= sc.a[(row, i)] * a[i];
        }
    }
    if resid.amax() > 1e-11 * rscale {
        return Verdict::Inconsistent;
    }
    let scale_a = 1.0 + a_ipm.iter().cloned().fold(0.0, f64::max);
    let grad = |v: f64| if p == 2 { v } else { v * v };
    let aty = sc.a.tr_mul(&lambda);
    let gscale = 1e-12 + a.iter().map(|&v| grad(v).abs()).fold(0.0, f64::max);
    let (mut worst_bound, mut worst_sign) = ((0.0, None), (0.0, None));
    for i in 0..n {
        let mu = grad(a[i]) - aty[i];
        match held[i] {
            Held::Free => {
                let below = sc.lower[i] - a[i];
                let above = a[i] - ub[i];
                if below > 1e-10 * scale_a && below > worst_bound.0 {
                    worst_bound = (below, Some((i, Held::Lower)));
                }
                if above > 1e-10 * scale_a && above > worst_bound.0 {
                    worst_bound = (above, Some((i, Held::Upper)));
                }
            }
            Held::Lower if mu < -1e-7 * gscale && -mu > worst_sign.0 => worst_sign = (-mu, Some(i)),
            Held::Upper if mu > 1e-7 * gscale && mu > worst_sign.0 => worst_sign = (mu, Some(i)),
            _ => {}
        }
    }
    if let Some((i, h)) = worst_bound.1 {
        return Verdict::Violates(i, h);
    }
    if let Some(i) = worst_sign.1 {
        return Verdict::WrongSign(i);
    }
    for i in 0..n {
        a[i] = a[i].clamp(sc.lower[i], ub[i]);
    }
    Verdict::Optimal(a, lambda)
}
