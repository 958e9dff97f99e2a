//! Scalar functions of one coordinate, as OpenSim evaluates them.
//!
//! `SimmSpline` is the Forsythe–Malcolm–Moler cubic spline of OpenSim's
//! `SimmSpline.cpp` (end conditions: third derivatives matched to the cubics
//! through the first and last four knots; linear extrapolation outside the
//! knots with the end slope). Matching it knot for knot is what makes the
//! knee translation and the quadriceps insertions agree with OpenSim to
//! machine precision rather than to a spline-fit tolerance. OpenSim 4.6 reads
//! a `NaturalCubicSpline` as a `SimmSpline` (its object registry maps the old
//! name to the new class), and so does the importer.
//!
//! `PiecewiseLinear` is OpenSim's `PiecewiseLinearFunction`: straight lines
//! between the knots, extended beyond them with the first and the last
//! segment's slope.

use serde::{Deserialize, Serialize};

/// A function y(x). x is a coordinate value (radians); y is metres or radians.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Function {
    Constant { value: f64 },
    /// y = slope * x + intercept (OpenSim `LinearFunction` coefficients `slope intercept`).
    Linear { slope: f64, intercept: f64 },
    SimmSpline(SimmSpline),
    /// OpenSim `PiecewiseLinearFunction`.
    PiecewiseLinear(PiecewiseLinear),
    /// `factor * inner(x)`: what OpenSim's scaling does to a translation function.
    Scaled { factor: f64, inner: Box<Function> },
    /// OpenSim `PolynomialFunction`: coefficients from the highest power down.
    Polynomial { coefficients: Vec<f64> },
    /// `outer(inner(x))`: a function of a coordinate that a CoordinateCouplerConstraint
    /// drives (`inner`, the coupler function of the independent coordinate), so the
    /// chain rule carries the coupling into every moment arm.
    Composed { outer: Box<Function>, inner: Box<Function> },
}

impl Function {
    pub fn value(&self, x: f64) -> f64 {
        match self {
            Function::Constant { value } => *value,
            Function::Linear { slope, intercept } => slope * x + intercept,
            Function::SimmSpline(s) => s.value(x),
            Function::PiecewiseLinear(s) => s.value(x),
            Function::Scaled { factor, inner } => factor * inner.value(x),
            Function::Polynomial { coefficients } => coefficients.iter().fold(0.0, |acc, c| acc * x + c),
            Function::Composed { outer, inner } => outer.value(inner.value(x)),
        }
    }

    /// dy/dx.
    pub fn derivative(&self, x: f64) -> f64 {
        match self {
            Function::Constant { .. } => 0.0,
            Function::Linear { slope, .. } => *slope,
            Function::SimmSpline(s) => s.derivative(x),
            Function::PiecewiseLinear(s) => s.derivative(x),
            Function::Scaled { factor, inner } => factor * inner.derivative(x),
            Function::Polynomial { coefficients } => {
                let n = coefficients.len();
                coefficients[..n.saturating_sub(1)].iter().enumerate().fold(0.0, |acc, (i, c)| acc * x + c * (n - 1 - i) as f64)
            }
            Function::Composed { outer, inner } => outer.derivative(inner.value(x)) * inner.derivative(x),
        }
    }

    /// True when the function does not depend on x.
    pub fn is_constant(&self) -> bool {
        match self {
            Function::Constant { .. } => true,
            Function::Linear { slope, .. } => *slope == 0.0,
            Function::SimmSpline(_) => false,
            Function::PiecewiseLinear(s) => s.y.iter().all(|y| *y == s.y[0]),
            Function::Scaled { inner, .. } => inner.is_constant(),
            Function::Polynomial { coefficients } => coefficients.len() <= 1 || coefficients[..coefficients.len() - 1].iter().all(|c| *c == 0.0),
            Function::Composed { outer, inner } => outer.is_constant() || inner.is_constant(),
        }
    }

    /// This function multiplied by `factor`; factors of nested scalings multiply.
    pub fn scaled(&self, factor: f64) -> Function {
        if factor == 1.0 {
            return self.clone();
        }
        match self {
            Function::Constant { value } => Function::Constant { value: value * factor },
            Function::Scaled { factor: f, inner } => Function::Scaled { factor: f * factor, inner: inner.clone() },
            other => Function::Scaled { factor, inner: Box::new(other.clone()) },
        }
    }
}

/// OpenSim's `SimmSpline`: knots `x` (strictly increasing) and values `y`.
/// The polynomial coefficients are derived on construction and not serialized.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SplineKnots", into = "SplineKnots")]
pub struct SimmSpline {
    x: Vec<f64>,
    y: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    d: Vec<f64>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SplineKnots {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

impl From<SimmSpline> for SplineKnots {
    fn from(s: SimmSpline) -> Self {
        SplineKnots { x: s.x, y: s.y }
    }
}

impl TryFrom<SplineKnots> for SimmSpline {
    type Error = String;
    fn try_from(k: SplineKnots) -> Result<Self, String> {
        SimmSpline::new(k.x, k.y)
    }
}

/// The knots OpenSim's interpolating functions can evaluate: at least two, finite,
/// x strictly increasing (OpenSim does not check; its binary search assumes it).
fn check_knots(kind: &str, x: &[f64], y: &[f64]) -> Result<(), String> {
    let n = x.len();
    if n < 2 || y.len() != n {
        return Err(format!("a {kind} needs at least 2 knots and as many y as x (got {} x, {} y)", n, y.len()));
    }
    if x.iter().chain(y.iter()).any(|v| !v.is_finite()) {
        return Err(format!("{kind} knots must be finite"));
    }
    if x.windows(2).any(|w| w[1] <= w[0]) {
        return Err(format!("{kind} x must be strictly increasing"));
    }
    Ok(())
}

/// Index k of the interval [x_k, x_k+1] holding `t` (OpenSim's binary search, which
/// decides which side's polynomial a knot gets, hence its derivative there).
fn interval(x: &[f64], t: f64) -> usize {
    let n = x.len();
    if t >= x[n - 1] {
        return n - 1;
    }
    let (mut i, mut j) = (0usize, n);
    loop {
        let k = (i + j) / 2;
        if t < x[k] {
            j = k;
        } else if t > x[k + 1] {
            i = k;
        } else {
            return k;
        }
    }
}

impl SimmSpline {
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Self, String> {
        check_knots("SimmSpline", &x, &y)?;
        let (b, c, d) = fmm_coefficients(&x, &y);
        Ok(SimmSpline { x, y, b, c, d })
    }

    pub fn knots(&self) -> (&[f64], &[f64]) {
        (&self.x, &self.y)
    }

    fn interval(&self, t: f64) -> usize {
        interval(&self.x, t)
    }

    pub fn value(&self, t: f64) -> f64 {
        let n = self.x.len();
        if t < self.x[0] {
            return self.y[0] + (t - self.x[0]) * self.b[0];
        }
        if t > self.x[n - 1] {
            return self.y[n - 1] + (t - self.x[n - 1]) * self.b[n - 1];
        }
        let k = self.interval(t);
        let dx = t - self.x[k];
        self.y[k] + dx * (self.b[k] + dx * (self.c[k] + dx * self.d[k]))
    }

    pub fn derivative(&self, t: f64) -> f64 {
        let n = self.x.len();
        if t < self.x[0] {
            return self.b[0];
        }
        if t > self.x[n - 1] {
            return self.b[n - 1];
        }
        let k = self.interval(t);
        let dx = t - self.x[k];
        self.b[k] + dx * (2.0 * self.c[k] + 3.0 * dx * self.d[k])
    }
}

/// OpenSim's `PiecewiseLinearFunction`: knots `x` (strictly increasing) and values `y`;
/// the slopes are derived on construction and not serialized.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SplineKnots", into = "SplineKnots")]
pub struct PiecewiseLinear {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Slope of segment k; the last knot takes the last segment's, which is also the
    /// slope beyond it (PiecewiseLinearFunction::calcCoefficients).
    slope: Vec<f64>,
}

impl From<PiecewiseLinear> for SplineKnots {
    fn from(s: PiecewiseLinear) -> Self {
        SplineKnots { x: s.x, y: s.y }
    }
}

impl TryFrom<SplineKnots> for PiecewiseLinear {
    type Error = String;
    fn try_from(k: SplineKnots) -> Result<Self, String> {
        PiecewiseLinear::new(k.x, k.y)
    }
}

impl PiecewiseLinear {
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Self, String> {
        check_knots("PiecewiseLinearFunction", &x, &y)?;
        // OpenSim divides by at least its TINY_NUMBER, 1e-7.
        let mut slope: Vec<f64> = x.windows(2).zip(y.windows(2)).map(|(x, y)| (y[1] - y[0]) / (x[1] - x[0]).max(1e-7)).collect();
        slope.push(slope[slope.len() - 1]);
        Ok(PiecewiseLinear { x, y, slope })
    }

    pub fn knots(&self) -> (&[f64], &[f64]) {
        (&self.x, &self.y)
    }

    /// The knot a segment starts at and its slope: the first segment's below the knots,
    /// the last knot's (the last segment's) above them, OpenSim's search in between.
    fn segment(&self, t: f64) -> usize {
        let n = self.x.len();
        if t < self.x[0] {
            0
        } else if t > self.x[n - 1] {
            n - 1
        } else {
            interval(&self.x, t)
        }
    }

    pub fn value(&self, t: f64) -> f64 {
        let k = self.segment(t);
        self.y[k] + (t - self.x[k]) * self.slope[k]
    }

    pub fn derivative(&self, t: f64) -> f64 {
        self.slope[self.segment(t)]
    }
}

/// Forsythe, Malcolm & Moler (1977) `spline`, as OpenSim's SimmSpline::calcCoefficients.
fn fmm_coefficients(x: &[f64], y: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = x.len();
    let mut b = vec![0.0; n];
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    if n == 2 {
        let slope = (y[1] - y[0]) / (x[1] - x[0]);
        b[0] = slope;
        b[1] = slope;
        return (b, c, d);
    }
    let nm1 = n - 1;
    let nm2 = n - 2;
    d[0] = x[1] - x[0];
    c[1] = (y[1] - y[0]) / d[0];
    for i in 1..nm1 {
        d[i] = x[i + 1] - x[i];
        b[i] = 2.0 * (d[i - 1] + d[i]);
        c[i + 1] = (y[i + 1] - y[i]) / d[i];
        c[i] = c[i + 1] - c[i];
    }
    b[0] = -d[0];
    b[nm1] = -d[nm2];
    c[0] = 0.0;
    c[nm1] = 0.0;
    if n > 3 {
        let d31 = x[3] - x[1];
        let d20 = x[2] - x[0];
        let d1 = x[nm1] - x[n - 3];
        let d2 = x[nm2] - x[n - 4];
        let d30 = x[3] - x[0];
        let d3 = x[nm1] - x[n - 4];
        c[0] = c[2] / d31 - c[1] / d20;
        c[nm1] = c[nm2] / d1 - c[n - 3] / d2;
        c[0] = c[0] * d[0] * d[0] / d30;
        c[nm1] = -c[nm1] * d[nm2] * d[nm2] / d3;
    }
    for i in 1..n {
        let t = d[i - 1] / b[i - 1];
        b[i] -= t * d[i - 1];
        c[i] -= t * c[i - 1];
    }
    c[nm1] /= b[nm1];
    for i in (0..nm1).rev() {
        c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
    }
    b[nm1] = (y[nm1] - y[nm2]) / d[nm2] + d[nm2] * (c[nm2] + 2.0 * c[nm1]);
    for i in 0..nm1 {
        b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
        d[i] = (c[i + 1] - c[i]) / d[i];
        c[i] *= 3.0;
    }
    c[nm1] *= 3.0;
    d[nm1] = d[nm2];
    (b, c, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    // gait2392's knee knots, as the .osim prints them (not pi/3).
    #[allow(clippy::approx_constant)]
    fn knee_x() -> SimmSpline {
        SimmSpline::new(
            vec![-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944],
            vec![-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525],
        )
        .unwrap()
    }

    #[test]
    fn interpolates_knots() {
        let s = knee_x();
        let (x, y) = s.knots();
        for (xi, yi) in x.iter().zip(y) {
            assert!((s.value(*xi) - yi).abs() < 1e-15, "{xi}");
        }
    }

    #[test]
    fn reproduces_a_cubic_exactly() {
        // FMM end conditions make the spline exact for any cubic.
        let f = |t: f64| 0.3 - 0.2 * t + 0.05 * t * t - 0.01 * t * t * t;
        let x: Vec<f64> = vec![-2.0, -1.3, -0.4, 0.1, 0.9, 1.7];
        let s = SimmSpline::new(x.clone(), x.iter().map(|t| f(*t)).collect()).unwrap();
        for i in 0..=40 {
            let t = -2.0 + 3.7 * i as f64 / 40.0;
            assert!((s.value(t) - f(t)).abs() < 1e-12);
            let df = -0.2 + 0.1 * t - 0.03 * t * t;
            assert!((s.derivative(t) - df).abs() < 1e-11);
        }
    }

    #[test]
    fn derivative_matches_central_difference_and_extrapolates_linearly() {
        let s = knee_x();
        for i in 0..200 {
            let t = -2.3 + 4.6 * i as f64 / 199.0;
            let h = 1e-6;
            let fd = (s.value(t + h) - s.value(t - h)) / (2.0 * h);
            assert!((s.derivative(t) - fd).abs() < 1e-7, "t = {t}");
        }
        let slope = s.derivative(-2.2);
        assert!((s.value(-2.5) - s.value(-2.2) - slope * (-0.3)).abs() < 1e-15);
    }

    #[test]
    fn polynomial_and_composition_follow_the_chain_rule() {
        // 2x^3 - x + 0.5, highest power first as OpenSim writes it.
        let p = Function::Polynomial { coefficients: vec![2.0, 0.0, -1.0, 0.5] };
        assert_eq!(p.value(2.0), 16.0 - 2.0 + 0.5);
        assert_eq!(p.derivative(2.0), 24.0 - 1.0);
        assert!(Function::Polynomial { coefficients: vec![0.0, 3.0] }.is_constant());
        let c = Function::Composed { outer: Box::new(p.clone()), inner: Box::new(Function::Linear { slope: 0.5, intercept: 1.0 }) };
        let x = 0.7;
        assert!((c.value(x) - p.value(0.5 * x + 1.0)).abs() < 1e-15);
        assert!((c.derivative(x) - 0.5 * p.derivative(0.5 * x + 1.0)).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_knots() {
        assert!(SimmSpline::new(vec![0.0, 0.0], vec![1.0, 2.0]).is_err());
        assert!(SimmSpline::new(vec![0.0], vec![1.0]).is_err());
        assert!(SimmSpline::new(vec![0.0, f64::NAN], vec![1.0, 2.0]).is_err());
    }

    #[test]
    fn serde_round_trip_keeps_only_knots() {
        let f = Function::SimmSpline(knee_x()).scaled(1.08);
        let json = serde_json::to_string(&f).unwrap();
        assert!(!json.contains("\"b\""));
        let back: Function = serde_json::from_str(&json).unwrap();
        assert_eq!(back, f);
    }
}
