//! Certified fast path of the min/max level LP (stage 1): a bounded-variable primal
//! simplex on the small equality basis, accepted only with a KKT certificate.
//!
//! The LP is `min beta  s.t.  A a + G c = b,  lo <= a <= up,  a_i <= beta (free i),
//! c >= 0,  beta >= 0` (scaled activations `a`, frictionless contact normals `c`, supports
//! already projected out). An interior-point method needs ~8 iterations on a model of
//! n + m + 1 rows; at a vertex, though, the muscles split into those at a bound (`Lo`,
//! `Up`), those tied at the level (`Tie`, `a_i = beta`) and the basic ones strictly inside
//! (`Bas`), and the equalities become the m x m system
//! `A_B a_B + G_P c_P + (A_T 1) beta = b - A_L lo - A_U up` (m = 4 to 6 rows for a leg).
//! The level rows never enter the basis: a tied muscle only adds its column to beta's.
//! So a pivot costs one small LU, and a leg needs a few tens of them.
//!
//! States beyond the textbook ones: beta can leave the basis, pinned at 0 or at the bound
//! of a muscle that is at its bound and at the level at once (`Beta::Pin`; the optimum
//! when an EMG lower bound sets the level). Phase 1 (artificial columns on the rows, no
//! level rows: beta is still unlimited) finds a feasible vertex; phase 2 starts with
//! beta at the largest activation.
//!
//! Nothing is taken on trust from the walk: the final partition is solved afresh and
//! every KKT condition of the LP is checked against the scaled data (equalities, bounds,
//! levels, contact signs; the multipliers' signs; and the duality gap `beta - D(lambda)`
//! of a dual point built from the multipliers), each within 1e-9 relative. Degenerate or
//! ill-conditioned walks, contacts with friction (cones), and anything else the walk
//! cannot finish are refused with the reason; the caller then solves the stage with
//! Clarabel, which stays the solver of record.

use super::scaling::Scaled;

/// Pricing tolerance on reduced costs (multipliers are O(1): the tied columns' sum is 1).
const DUAL_TOL: f64 = 1e-11;
/// Smallest rate of change a ratio test takes as a blocking pivot (rows are scaled to
/// a largest coefficient of 1).
const RATE_TOL: f64 = 1e-9;
/// Smallest pivot of the basis LU, relative to the largest entry.
const PIVOT_TOL: f64 = 1e-12;
/// Relative tolerance of every certificate condition.
const CERT_TOL: f64 = 1e-9;

/// A certified optimum of the level LP.
pub(crate) struct Level {
    pub beta: f64,
    pub activations: Vec<f64>,
    /// All contact variables (scaled units; tangential ones zero).
    pub contacts: Vec<f64>,
    pub pivots: u32,
    /// The certificate's multiplier of each level row `a_i <= beta` (0 for the muscles
    /// without one): `mu_i > 0` means `a_i = beta` in every optimal solution
    /// (complementary slackness against this dual optimum).
    pub level_duals: Vec<f64>,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Mus {
    /// At the lower bound.
    Lo,
    /// At the (finite) upper bound.
    Up,
    /// At the level: `a_i = beta`.
    Tie,
    /// In the basis, strictly between its bounds and below the level.
    Bas,
    /// `lo == up`: never moves.
    Fix,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Beta {
    /// Phase 1: no level rows yet.
    Off,
    /// In the basis; its column is the sum of the tied muscles' columns.
    Basic,
    /// Held at its bound 0.
    Zero,
    /// Held at muscle k's bound (muscle k is at that bound and at the level).
    Pin(usize),
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Col {
    Mus(usize),
    Con(usize),
    Beta,
    /// Artificial column `sign e_row` of phase 1.
    Art(usize, f64),
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Enter {
    /// A muscle leaves its bound in direction +1 (from Lo) or -1 (from Up).
    Mus(usize, f64),
    /// A tied muscle drops below the level.
    Untie(usize),
    /// An idle contact starts pushing.
    Con(usize),
    /// A held beta rises (the tied muscles with it; the pinning muscle stays).
    BetaUp,
    /// Beta pinned by an upper bound falls, the pinning muscle joining the tie.
    BetaDown,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Block {
    /// The basic column at this position reaches a limit of this kind.
    Leave(usize, Limit),
    /// The entering muscle crosses from one bound to the other.
    Flip,
    /// The entering muscle reaches the level.
    SelfTie,
    /// The untied muscle reaches this bound.
    SelfBound(Mus),
    /// Tied muscle i reaches this bound: beta is pinned there.
    TieAt(usize, Mus),
    /// Beta falls to muscle i's bound value.
    Pin(usize),
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Limit {
    Lower,
    Upper,
    Level,
    Zero,
}

/// Dense LU with partial pivoting of a small square matrix (row-major), `P M = L U`.
struct Lu {
    m: usize,
    f: Vec<f64>,
    perm: Vec<usize>,
    /// `1 / U_kk` (a division per row costs more than the rest of a 6 x 6 solve).
    inv: Vec<f64>,
}

impl Lu {
    fn new(mut f: Vec<f64>, m: usize) -> Option<Lu> {
        let mut perm: Vec<usize> = (0..m).collect();
        let mut inv = vec![0.0; m];
        let scale = f.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        if !(scale > 0.0 && scale.is_finite()) {
            return None;
        }
        for k in 0..m {
            let (mut p, mut best) = (k, f[k * m + k].abs());
            for r in k + 1..m {
                let v = f[r * m + k].abs();
                if v > best {
                    (p, best) = (r, v);
                }
            }
            if !(best > PIVOT_TOL * scale) {
                return None;
            }
            if p != k {
                for c in 0..m {
                    f.swap(k * m + c, p * m + c);
                }
                perm.swap(k, p);
            }
            inv[k] = 1.0 / f[k * m + k];
            let (top, rest) = f.split_at_mut((k + 1) * m);
            let pivot_row = &top[k * m..];
            for row in rest.chunks_exact_mut(m) {
                let l = row[k] * inv[k];
                row[k] = l;
                if l != 0.0 {
                    for c in k + 1..m {
                        row[c] -= l * pivot_row[c];
                    }
                }
            }
        }
        Some(Lu { m, f, perm, inv })
    }

    /// `M x = b`.
    fn solve(&self, b: &[f64]) -> Vec<f64> {
        let m = self.m;
        let mut x: Vec<f64> = self.perm.iter().map(|&p| b[p]).collect();
        for (r, row) in self.f.chunks_exact(m).enumerate() {
            let s: f64 = row[..r].iter().zip(&x[..r]).map(|(l, v)| l * v).sum();
            x[r] -= s;
        }
        for (r, row) in self.f.chunks_exact(m).enumerate().rev() {
            let s: f64 = row[r + 1..].iter().zip(&x[r + 1..]).map(|(u, v)| u * v).sum();
            x[r] = (x[r] - s) * self.inv[r];
        }
        x
    }

    /// `M' y = c` (`M' = U' L' P`).
    fn solve_t(&self, c: &[f64]) -> Vec<f64> {
        let m = self.m;
        let mut w = c.to_vec();
        // U' w = c, column by column of U' (rows of U): forward substitution
        for (r, row) in self.f.chunks_exact(m).enumerate() {
            let wr = w[r] * self.inv[r];
            w[r] = wr;
            for (k, u) in row.iter().enumerate().skip(r + 1) {
                w[k] -= u * wr;
            }
        }
        // L' v = w: backward, L unit lower
        for (r, row) in self.f.chunks_exact(m).enumerate().rev() {
            let vr = w[r];
            for (k, l) in row[..r].iter().enumerate() {
                w[k] -= l * vr;
            }
        }
        let mut y = vec![0.0; m];
        for i in 0..m {
            y[self.perm[i]] = w[i];
        }
        y
    }
}

/// The walk's state: every variable's status; values follow from it by one solve.
struct Walk<'a> {
    sc: &'a Scaled,
    up: &'a [f64],
    free: &'a [bool],
    /// Contact normal columns of `sc.g` (the LP's contact variables).
    con: Vec<usize>,
    mus: Vec<Mus>,
    pressed: Vec<bool>,
    beta: Beta,
    basis: Vec<Col>,
    pivots: u32,
}

/// The point of one basis: the basic values and everything derived from them.
struct Point {
    lu: Lu,
    x: Vec<f64>,
    /// Beta's value (infinite in phase 1).
    beta: f64,
    /// Position of beta in the basis.
    beta_pos: Option<usize>,
    /// Beta's column: the sum of the tied muscles' columns.
    tie: Vec<f64>,
}

impl<'a> Walk<'a> {
    fn lo(&self, i: usize) -> f64 {
        self.sc.lower[i]
    }

    /// Value of a muscle that is not basic and not tied.
    fn bound_value(&self, i: usize) -> f64 {
        match self.mus[i] {
            Mus::Up => self.up[i],
            _ => self.sc.lower[i],
        }
    }

    fn held_beta(&self) -> f64 {
        match self.beta {
            Beta::Off => f64::INFINITY,
            Beta::Basic | Beta::Zero => 0.0,
            Beta::Pin(k) => self.bound_value(k),
        }
    }

    /// Column i of A (A is column-major).
    fn mus_col(&self, i: usize) -> &[f64] {
        let m = self.sc.a.nrows();
        &self.sc.a.as_slice()[i * m..(i + 1) * m]
    }

    /// The column of contact variable k.
    fn con_col(&self, k: usize) -> &[f64] {
        let m = self.sc.g.nrows();
        &self.sc.g.as_slice()[self.con[k] * m..(self.con[k] + 1) * m]
    }

    fn add_column(&self, col: Col, scale: f64, out: &mut [f64]) {
        let axpy = |v: &[f64], out: &mut [f64]| out.iter_mut().zip(v).for_each(|(o, x)| *o += scale * x);
        match col {
            Col::Mus(i) => axpy(self.mus_col(i), out),
            Col::Con(k) => axpy(self.con_col(k), out),
            Col::Beta => {
                for i in 0..self.sc.n {
                    if self.mus[i] == Mus::Tie {
                        axpy(self.mus_col(i), out);
                    }
                }
            }
            Col::Art(r, sign) => out[r] += scale * sign,
        }
    }

    fn column(&self, col: Col) -> Vec<f64> {
        let mut out = vec![0.0; self.sc.a.nrows()];
        self.add_column(col, 1.0, &mut out);
        out
    }

    /// Factor the basis and solve for the basic values.
    fn point(&self) -> Option<Point> {
        let m = self.sc.a.nrows();
        let tie = self.column(Col::Beta);
        let mut f = vec![0.0; m * m];
        let mut v = vec![0.0; m];
        for (c, &col) in self.basis.iter().enumerate() {
            let v: &[f64] = match col {
                Col::Beta => &tie,
                Col::Mus(i) => self.mus_col(i),
                Col::Con(k) => self.con_col(k),
                Col::Art(..) => {
                    v.iter_mut().for_each(|x| *x = 0.0);
                    self.add_column(col, 1.0, &mut v);
                    &v
                }
            };
            for r in 0..m {
                f[r * m + c] = v[r];
            }
        }
        let lu = Lu::new(f, m)?;
        let mut rhs: Vec<f64> = self.sc.b.iter().copied().collect();
        for i in 0..self.sc.n {
            match self.mus[i] {
                Mus::Bas => {}
                Mus::Tie if self.beta == Beta::Basic => {}
                Mus::Tie => self.add_column(Col::Mus(i), -self.held_beta(), &mut rhs),
                _ => {
                    let value = self.bound_value(i);
                    if value != 0.0 {
                        self.add_column(Col::Mus(i), -value, &mut rhs);
                    }
                }
            }
        }
        let x = lu.solve(&rhs);
        if x.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let beta_pos = self.basis.iter().position(|&c| c == Col::Beta);
        let beta = beta_pos.map_or_else(|| self.held_beta(), |p| x[p]);
        Some(Point { lu, x, beta, beta_pos, tie })
    }

    /// Multipliers of the equalities for basic costs `cost` and the muscles' and
    /// contacts' reduced gradients `A' lambda`, `G' lambda`.
    fn multipliers(&self, pt: &Point, cost: impl Fn(Col) -> f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let cb: Vec<f64> = self.basis.iter().map(|&c| cost(c)).collect();
        let lambda = pt.lu.solve_t(&cb);
        let dot = |v: &[f64]| v.iter().zip(&lambda).map(|(x, y)| x * y).sum::<f64>();
        let g: Vec<f64> = (0..self.sc.n).map(|i| dot(self.mus_col(i))).collect();
        let q: Vec<f64> = (0..self.con.len()).map(|k| dot(self.con_col(k))).collect();
        (lambda, g, q)
    }

    /// The most negative reduced cost among the nonbasic moves, if any is below `-DUAL_TOL`.
    fn price(&self, g: &[f64], q: &[f64], beta_cost: f64) -> Option<Enter> {
        let pin = match self.beta {
            Beta::Pin(k) => Some(k),
            _ => None,
        };
        let mut best: Option<(f64, Enter)> = None;
        let mut offer = |rc: f64, e: Enter| {
            if rc < -DUAL_TOL && best.map_or(true, |(b, _)| rc < b) {
                best = Some((rc, e));
            }
        };
        for i in 0..self.sc.n {
            if Some(i) == pin {
                // its moves are beta's (BetaUp, BetaDown)
                continue;
            }
            match self.mus[i] {
                Mus::Lo if self.up[i] > self.lo(i) => offer(-g[i], Enter::Mus(i, 1.0)),
                Mus::Up => offer(g[i], Enter::Mus(i, -1.0)),
                Mus::Tie => offer(g[i], Enter::Untie(i)),
                _ => {}
            }
        }
        for k in 0..self.con.len() {
            if !self.pressed[k] {
                offer(-q[k], Enter::Con(k));
            }
        }
        let tied: f64 = (0..self.sc.n).filter(|&i| self.mus[i] == Mus::Tie).map(|i| g[i]).sum();
        match self.beta {
            Beta::Zero => offer(beta_cost - tied, Enter::BetaUp),
            Beta::Pin(k) => {
                offer(beta_cost - tied, Enter::BetaUp);
                if self.mus[k] == Mus::Up && self.up[k] > self.lo(k) {
                    offer(-beta_cost + tied + g[k], Enter::BetaDown);
                }
            }
            _ => {}
        }
        best.map(|(_, e)| e)
    }

    /// The first limit met when `enter` moves (basic values move by `-M^-1 e` per unit).
    fn ratio(&self, pt: &Point, enter: Enter) -> Option<Block> {
        let levels = self.beta != Beta::Off;
        let e = match enter {
            Enter::Mus(i, dir) => {
                let mut v = self.column(Col::Mus(i));
                v.iter_mut().for_each(|x| *x *= dir);
                v
            }
            Enter::Untie(i) => self.column(Col::Mus(i)).into_iter().map(|x| -x).collect(),
            Enter::Con(k) => self.column(Col::Con(k)),
            Enter::BetaUp => pt.tie.clone(),
            Enter::BetaDown => {
                let Beta::Pin(k) = self.beta else { return None };
                let mut v = pt.tie.clone();
                self.add_column(Col::Mus(k), 1.0, &mut v);
                v.into_iter().map(|x| -x).collect()
            }
        };
        let d: Vec<f64> = pt.lu.solve(&e).into_iter().map(|x| -x).collect();
        let rb = match (enter, pt.beta_pos) {
            (Enter::BetaUp, _) => 1.0,
            (Enter::BetaDown, _) => -1.0,
            (_, Some(p)) => d[p],
            _ => 0.0,
        };
        let bv = pt.beta;
        let mut best: Option<(f64, f64, Block)> = None;
        let mut offer = |t: f64, rate: f64, b: Block| {
            let t = t.max(0.0);
            let better = match best {
                None => true,
                Some((bt, br, _)) => t < bt - 1e-13 || (t <= bt + 1e-13 && rate.abs() > br),
            };
            if better {
                best = Some((t, rate.abs(), b));
            }
        };
        for (p, &col) in self.basis.iter().enumerate() {
            let (x, r) = (pt.x[p], d[p]);
            match col {
                Col::Mus(i) => {
                    if r < -RATE_TOL {
                        offer((x - self.lo(i)) / -r, r, Block::Leave(p, Limit::Lower));
                    }
                    if r > RATE_TOL && self.up[i].is_finite() {
                        offer((self.up[i] - x) / r, r, Block::Leave(p, Limit::Upper));
                    }
                    if levels && self.free[i] && rb - r < -RATE_TOL {
                        offer((bv - x) / (r - rb), rb - r, Block::Leave(p, Limit::Level));
                    }
                }
                Col::Con(_) | Col::Art(..) | Col::Beta if r < -RATE_TOL => offer(x / -r, r, Block::Leave(p, Limit::Zero)),
                _ => {}
            }
        }
        if levels && rb.abs() > RATE_TOL {
            let untied = match enter {
                Enter::Untie(i) => Some(i),
                _ => None,
            };
            let mut followers: Vec<usize> = (0..self.sc.n).filter(|&i| self.mus[i] == Mus::Tie && Some(i) != untied).collect();
            let pin = match self.beta {
                Beta::Pin(k) => Some(k),
                _ => None,
            };
            if enter == Enter::BetaDown {
                followers.extend(pin);
            }
            for &i in &followers {
                if rb < 0.0 {
                    offer((bv - self.lo(i)) / -rb, rb, Block::TieAt(i, Mus::Lo));
                } else if self.up[i].is_finite() {
                    offer((self.up[i] - bv) / rb, rb, Block::TieAt(i, Mus::Up));
                }
            }
            if rb < 0.0 {
                let entering = match enter {
                    Enter::Mus(i, _) => Some(i),
                    _ => None,
                };
                for i in 0..self.sc.n {
                    if self.free[i] && matches!(self.mus[i], Mus::Lo | Mus::Up | Mus::Fix) && Some(i) != entering && Some(i) != pin {
                        offer((bv - self.bound_value(i)) / -rb, rb, Block::Pin(i));
                    }
                }
            }
        }
        match enter {
            Enter::Mus(i, dir) => {
                if self.up[i].is_finite() {
                    offer(self.up[i] - self.lo(i), 1.0, Block::Flip);
                }
                if levels && self.free[i] && rb - dir < -RATE_TOL {
                    offer((bv - self.bound_value(i)) / (dir - rb), rb - dir, Block::SelfTie);
                }
            }
            Enter::Untie(i) => {
                let rate = rb - 1.0;
                if rate < -RATE_TOL {
                    offer((bv - self.lo(i)) / -rate, rate, Block::SelfBound(Mus::Lo));
                } else if rate > RATE_TOL && self.up[i].is_finite() {
                    offer((self.up[i] - bv) / rate, rate, Block::SelfBound(Mus::Up));
                }
            }
            _ => {}
        }
        best.map(|(_, _, b)| b)
    }

    /// The entering move takes basis position `p`.
    fn enter_basis(&mut self, enter: Enter, p: usize) {
        self.basis[p] = match enter {
            Enter::Mus(i, _) | Enter::Untie(i) => {
                self.mus[i] = Mus::Bas;
                Col::Mus(i)
            }
            Enter::Con(k) => {
                self.pressed[k] = true;
                Col::Con(k)
            }
            Enter::BetaUp | Enter::BetaDown => {
                if let (Enter::BetaDown, Beta::Pin(k)) = (enter, self.beta) {
                    self.mus[k] = Mus::Tie;
                }
                self.beta = Beta::Basic;
                Col::Beta
            }
        };
    }

    fn apply(&mut self, enter: Enter, block: Block, pt: &Point) {
        match block {
            Block::Leave(p, limit) => {
                match (self.basis[p], limit) {
                    (Col::Mus(i), Limit::Lower) => self.mus[i] = Mus::Lo,
                    (Col::Mus(i), Limit::Upper) => self.mus[i] = Mus::Up,
                    (Col::Mus(i), _) => self.mus[i] = Mus::Tie,
                    (Col::Con(k), _) => self.pressed[k] = false,
                    (Col::Beta, _) => self.beta = Beta::Zero,
                    (Col::Art(..), _) => {}
                }
                self.enter_basis(enter, p);
            }
            Block::Flip => {
                if let Enter::Mus(i, _) = enter {
                    self.mus[i] = if self.mus[i] == Mus::Lo { Mus::Up } else { Mus::Lo };
                }
            }
            Block::SelfTie => {
                if let Enter::Mus(i, _) = enter {
                    self.mus[i] = Mus::Tie;
                }
            }
            Block::SelfBound(s) => {
                if let Enter::Untie(i) = enter {
                    self.mus[i] = s;
                }
            }
            Block::TieAt(i, _) | Block::Pin(i) => {
                if let Block::TieAt(_, s) = block {
                    self.mus[i] = s;
                }
                match pt.beta_pos {
                    Some(p) => {
                        self.beta = Beta::Pin(i);
                        self.enter_basis(enter, p);
                    }
                    None => {
                        if let (Enter::BetaDown, Beta::Pin(k)) = (enter, self.beta) {
                            if k != i {
                                self.mus[k] = Mus::Tie;
                            }
                        }
                        self.beta = Beta::Pin(i);
                    }
                }
            }
        }
    }

    /// Pivot until no move lowers the phase's cost. Phase 1 (`beta == Off`): the
    /// artificials' sum; phase 2: beta.
    fn run(&mut self, limit: u32) -> Result<(), String> {
        loop {
            let pt = self.point().ok_or("the simplex basis became singular")?;
            let phase1 = self.beta == Beta::Off;
            if phase1 && !self.basis.iter().any(|c| matches!(c, Col::Art(..))) {
                return Ok(());
            }
            let (_, g, q) = self.multipliers(&pt, |c| match c {
                Col::Art(..) if phase1 => 1.0,
                Col::Beta => 1.0,
                _ => 0.0,
            });
            let Some(enter) = self.price(&g, &q, if phase1 { 0.0 } else { 1.0 }) else { return Ok(()) };
            let block = self.ratio(&pt, enter).ok_or("the level LP looks unbounded to the simplex")?;
            self.apply(enter, block, &pt);
            self.pivots += 1;
            if self.pivots > limit {
                return Err(format!("the simplex did not finish in {limit} pivots"));
            }
        }
    }

    /// Swap artificials left in the basis at zero for muscles or contacts (degenerate pivots).
    fn drive_out_artificials(&mut self) -> Result<(), String> {
        while let Some(p) = self.basis.iter().position(|c| matches!(c, Col::Art(..))) {
            let pt = self.point().ok_or("the simplex basis became singular")?;
            let scale = 1.0 + self.sc.b.amax();
            if pt.x[p].abs() > 1e-11 * scale {
                return Err("phase 1 found no point meeting the equalities within the bounds".into());
            }
            let mut unit = vec![0.0; self.basis.len()];
            unit[p] = 1.0;
            // Row p of M^-1: a nonbasic column with a clear entry there can replace the artificial.
            let row = pt.lu.solve_t(&unit);
            let m = row.len();
            let weight = |v: Vec<f64>| (0..m).map(|r| row[r] * v[r]).sum::<f64>().abs();
            let muscle = (0..self.sc.n).filter(|&i| matches!(self.mus[i], Mus::Lo | Mus::Up)).map(|i| (weight(self.column(Col::Mus(i))), Enter::Mus(i, 1.0))).max_by(|a, b| a.0.total_cmp(&b.0));
            let contact = (0..self.con.len()).filter(|&k| !self.pressed[k]).map(|k| (weight(self.column(Col::Con(k))), Enter::Con(k))).max_by(|a, b| a.0.total_cmp(&b.0));
            let best = [muscle, contact].into_iter().flatten().max_by(|a, b| a.0.total_cmp(&b.0));
            match best {
                // a degenerate pivot: the entering variable keeps its value (bound or 0)
                Some((w, e)) if w > 1e-7 => self.enter_basis(e, p),
                _ => return Err("a redundant equality row (an artificial cannot leave the basis)".into()),
            }
        }
        Ok(())
    }

    /// Phase 2 starts with beta at the largest activation: a basic muscle there is tied
    /// (beta takes its place in the basis), a muscle at a bound there pins beta.
    fn start_levels(&mut self) -> Result<(), String> {
        let pt = self.point().ok_or("the simplex basis became singular")?;
        let value = |i: usize| match self.mus[i] {
            Mus::Bas => pt.x[self.basis.iter().position(|&c| c == Col::Mus(i)).unwrap_or(0)],
            _ => self.bound_value(i),
        };
        let top = (0..self.sc.n).filter(|&i| self.free[i]).map(|i| (value(i), i)).max_by(|a, b| a.0.total_cmp(&b.0));
        match top {
            None => self.beta = Beta::Zero,
            Some((v, _)) if v <= 0.0 => self.beta = Beta::Zero,
            Some((_, i)) if self.mus[i] == Mus::Bas => {
                let p = self.basis.iter().position(|&c| c == Col::Mus(i)).ok_or("basis bookkeeping")?;
                self.mus[i] = Mus::Tie;
                self.basis[p] = Col::Beta;
                self.beta = Beta::Basic;
            }
            Some((_, i)) => self.beta = Beta::Pin(i),
        }
        Ok(())
    }

    /// Solve the final partition afresh and check every KKT condition of the LP.
    fn certify(&self) -> Result<Level, String> {
        let (m, n) = self.sc.a.shape();
        let pt = self.point().ok_or("the final basis is singular")?;
        if self.basis.iter().any(|c| matches!(c, Col::Art(..))) {
            return Err("an artificial is left in the final basis".into());
        }
        let beta = pt.beta;
        let mut a = vec![0.0; n];
        for i in 0..n {
            a[i] = match self.mus[i] {
                Mus::Tie => beta,
                Mus::Bas => 0.0,
                _ => self.bound_value(i),
            };
        }
        let mut c = vec![0.0; self.sc.n_contact()];
        for (p, &col) in self.basis.iter().enumerate() {
            match col {
                Col::Mus(i) => a[i] = pt.x[p],
                Col::Con(k) => c[self.con[k]] = pt.x[p],
                _ => {}
            }
        }
        let size = a.iter().chain(c.iter()).fold(beta.abs(), |s, v| s.max(v.abs()));
        let tol_p = CERT_TOL * size.max(f64::MIN_POSITIVE);
        if !(beta >= -tol_p) || !beta.is_finite() {
            return Err(format!("beta {beta:e} is negative"));
        }
        for i in 0..n {
            if !(a[i] >= self.lo(i) - tol_p && a[i] <= self.up[i] + tol_p) {
                return Err(format!("muscle {i} leaves its bounds ({:e})", a[i]));
            }
            if self.free[i] && !(a[i] <= beta + tol_p) {
                return Err(format!("muscle {i} is above the level by {:e}", a[i] - beta));
            }
        }
        if c.iter().any(|&v| !(v >= -tol_p)) {
            return Err("a pressed contact pulls".into());
        }
        let bscale = self.sc.b.amax().max(size);
        for r in 0..m {
            let mut res = self.sc.b[r];
            for i in 0..n {
                res -= self.sc.a[(r, i)] * a[i];
            }
            for &col in &self.con {
                res -= self.sc.g[(r, col)] * c[col];
            }
            if !(res.abs() <= CERT_TOL * bscale.max(f64::MIN_POSITIVE)) {
                return Err(format!("equality row {r} is off by {res:e}"));
            }
        }
        // Dual feasibility. Beta basic: multipliers with cost 1 on beta (its column, the
        // tied muscles' sum, then has A_T' lambda summing to 1); beta held at 0 or at a lower
        // bound: lambda = 0 and the bound alone is the proof (beta >= a_k >= lo_k).
        match self.beta {
            Beta::Basic => {}
            Beta::Zero => {}
            Beta::Pin(k) if self.mus[k] != Mus::Up => {}
            Beta::Pin(_) => return Err("beta is held by an upper bound at the end".into()),
            Beta::Off => return Err("phase 2 did not start".into()),
        }
        let (lambda, g, q) = self.multipliers(&pt, |col| if col == Col::Beta { 1.0 } else { 0.0 });
        let gscale = g.iter().chain(q.iter()).fold(1.0f64, |s, v| s.max(v.abs()));
        let tol_d = CERT_TOL * gscale;
        let mut mu = vec![0.0; n];
        for i in 0..n {
            let ok = match self.mus[i] {
                Mus::Bas => g[i].abs() <= tol_d,
                Mus::Lo => g[i] <= tol_d,
                Mus::Up => g[i] >= -tol_d,
                Mus::Tie => g[i] >= -tol_d,
                Mus::Fix => true,
            };
            if !ok {
                return Err(format!("muscle {i}'s multiplier has the wrong sign ({:e}, {:?})", g[i], self.mus[i]));
            }
            if self.mus[i] == Mus::Tie {
                mu[i] = g[i].max(0.0);
            }
        }
        for k in 0..self.con.len() {
            let ok = if self.pressed[k] { q[k].abs() <= tol_d } else { q[k] <= tol_d };
            if !ok {
                return Err(format!("contact {k}'s multiplier has the wrong sign ({:e})", q[k]));
            }
        }
        let tied: f64 = mu.iter().sum();
        match self.beta {
            Beta::Basic if (tied - 1.0).abs() > tol_d => return Err(format!("the level's multipliers sum to {tied}, not 1")),
            Beta::Pin(k) => mu[k] = 1.0 - tied,
            _ => {}
        }
        if mu.iter().any(|&v| v < -tol_d) || mu.iter().sum::<f64>() > 1.0 + tol_d {
            return Err("the level multipliers are not a sub-probability".into());
        }
        // The dual value of (lambda, mu): b'lambda + sum_i min over [lo, up] of (mu_i - g_i) a_i.
        // It bounds beta* from below, so beta - D is the certified distance to the optimum.
        let mut dual: f64 = (0..m).map(|r| self.sc.b[r] * lambda[r]).sum();
        for i in 0..n {
            let z = mu[i] - g[i];
            dual += if z >= 0.0 {
                z * self.lo(i)
            } else if self.up[i].is_finite() {
                z * self.up[i]
            } else if z >= -tol_d {
                z * a[i]
            } else {
                return Err(format!("muscle {i} could rise without bound at negative cost"));
            };
        }
        let gap = beta - dual;
        if !(gap.abs() <= CERT_TOL * beta.abs().max(size).max(f64::MIN_POSITIVE)) {
            return Err(format!("duality gap {gap:e} at beta {beta:e}"));
        }
        for i in 0..n {
            a[i] = a[i].clamp(self.lo(i), self.up[i]);
            if self.free[i] {
                a[i] = a[i].min(beta.max(0.0));
            }
        }
        for v in c.iter_mut() {
            *v = v.max(0.0);
        }
        Ok(Level { beta: beta.max(0.0), activations: a, contacts: c, pivots: self.pivots, level_duals: mu })
    }
}

/// `min beta` over the muscles marked `free` (`a_i <= beta`), the others only capped,
/// with activation caps `up`; certified, or why not.
pub(crate) fn level(sc: &Scaled, up: &[f64], free: &[bool]) -> Result<Level, String> {
    let (m, n) = sc.a.shape();
    if sc.contacts.iter().any(|&(_, dim, mu)| dim > 1 && mu > 0.0) {
        return Err("a contact with friction (a cone the simplex does not take)".into());
    }
    if m == 0 || n == 0 {
        return Err("no equality rows or no muscles left".into());
    }
    if (0..n).any(|i| !(up[i] >= sc.lower[i])) {
        return Err("a cap below a lower bound".into());
    }
    let con: Vec<usize> = sc.contacts.iter().map(|&(first, _, _)| first).collect();
    let mus: Vec<Mus> = (0..n).map(|i| if up[i] <= sc.lower[i] { Mus::Fix } else { Mus::Lo }).collect();
    let mut rhs: Vec<f64> = sc.b.iter().copied().collect();
    for i in 0..n {
        for r in 0..m {
            rhs[r] -= sc.a[(r, i)] * sc.lower[i];
        }
    }
    let basis = (0..m).map(|r| Col::Art(r, if rhs[r] < 0.0 { -1.0 } else { 1.0 })).collect();
    let mut walk = Walk { sc, up, free, pressed: vec![false; con.len()], con, mus, beta: Beta::Off, basis, pivots: 0 };
    let limit = (6 * (n + m + walk.con.len()) + 40) as u32;
    walk.run(limit)?;
    walk.drive_out_artificials()?;
    walk.start_levels()?;
    walk.run(limit)?;
    walk.certify()
}
