//! Butterworth band-pass design (bilinear transform with pre-warping, as
//! second-order sections) and zero-phase forward-backward filtering.
//!
//! Design, for a prototype order `n` (the study's EMG filter uses
//! [`EMG_PROTOTYPE_ORDER`] = 2):
//!
//! 1. Pre-warp both cut-offs: `W = 2 fs tan(pi f / fs)`.
//! 2. Analog low-pass Butterworth prototype poles
//!    `p_k = exp(j pi (2k + n - 1) / (2n))`, `k = 1..n`.
//! 3. Low-pass to band-pass: `s -> (s^2 + W0^2) / (B s)` with
//!    `W0 = sqrt(W1 W2)`, `B = W2 - W1`; each prototype pole gives the two roots
//!    of `s^2 - p B s + W0^2`. The band-pass has `2n` poles, `n` zeros at `s = 0`
//!    and `n` at infinity: it is of order `2n`.
//! 4. Bilinear transform `z = (2 fs + s) / (2 fs - s)`: zeros at `z = +1` and
//!    `z = -1`, so every section's numerator is `g (1 - z^-2)`; poles paired
//!    into conjugate pairs, one pair per section (`n` sections).
//! 5. Gain set so that `|H| = 1` at the digital image of `W0`, where the
//!    analog Butterworth band-pass has exactly unit gain.
//!
//! The designed cut-offs are the -3 dB points of one pass. [`filtfilt`] runs the
//! cascade forward and backward: zero phase, magnitude `|H|^2` (-6 dB at the
//! cut-offs), effective order `4n`.

use nalgebra::Complex;

/// Prototype order of the study's EMG band-pass: a 4th-order band-pass
/// (two biquads), run forward and backward.
pub const EMG_PROTOTYPE_ORDER: usize = 2;

/// One second-order section, `a[0] == 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Biquad {
    pub b: [f64; 3],
    pub a: [f64; 3],
}

/// Why a band-pass cannot be designed.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignError(pub String);

impl std::fmt::Display for DesignError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// Butterworth band-pass from a prototype of order `n`: `n` sections, band-pass
/// order `2n`, -3 dB at `f_lo` and `f_hi` (Hz) for sample rate `fs` (Hz).
pub fn butterworth_bandpass(
    n: usize,
    f_lo: f64,
    f_hi: f64,
    fs: f64,
) -> Result<Vec<Biquad>, DesignError> {
    if n == 0 {
        return Err(DesignError("filter order must be at least 1".into()));
    }
    if !(fs.is_finite() && fs > 0.0 && f_lo > 0.0 && f_lo < f_hi && f_hi < fs / 2.0) {
        return Err(DesignError(format!(
            "band {f_lo}..{f_hi} Hz is not inside 0..{} Hz (Nyquist)",
            fs / 2.0
        )));
    }
    let c = 2.0 * fs;
    let w1 = c * (std::f64::consts::PI * f_lo / fs).tan();
    let w2 = c * (std::f64::consts::PI * f_hi / fs).tan();
    let w0sq = w1 * w2;
    let bw = w2 - w1;

    // Analog band-pass poles.
    let mut poles_z: Vec<Complex<f64>> = Vec::with_capacity(2 * n);
    for k in 1..=n {
        let theta = std::f64::consts::PI * (2 * k + n - 1) as f64 / (2 * n) as f64;
        let p = Complex::new(theta.cos(), theta.sin());
        let pb = p * bw;
        let disc = (pb * pb - Complex::new(4.0 * w0sq, 0.0)).sqrt();
        for s in [(pb + disc) * 0.5, (pb - disc) * 0.5] {
            let cz = Complex::new(c, 0.0);
            poles_z.push((cz + s) / (cz - s));
        }
    }

    // Pair into conjugate pairs (real poles pair with each other).
    let scale = poles_z.iter().map(|z| z.norm()).fold(1.0, f64::max);
    let tol = 1e-10 * scale;
    let mut upper: Vec<Complex<f64>> = poles_z.iter().copied().filter(|z| z.im > tol).collect();
    let mut real: Vec<f64> = poles_z
        .iter()
        .filter(|z| z.im.abs() <= tol)
        .map(|z| z.re)
        .collect();
    upper.sort_by(|a, b| a.re.total_cmp(&b.re));
    real.sort_by(f64::total_cmp);
    let mut sections: Vec<Biquad> = Vec::with_capacity(n);
    for z in &upper {
        sections.push(Biquad {
            b: [1.0, 0.0, -1.0],
            a: [1.0, -2.0 * z.re, z.norm_sqr()],
        });
    }
    for pair in real.chunks(2) {
        let (r1, r2) = (pair[0], *pair.get(1).unwrap_or(&0.0));
        sections.push(Biquad {
            b: [1.0, 0.0, -1.0],
            a: [1.0, -(r1 + r2), r1 * r2],
        });
    }
    if sections.len() != n {
        return Err(DesignError(format!(
            "internal: {} sections for order {n}",
            sections.len()
        )));
    }

    // Unit gain at the digital centre frequency.
    let f_centre = (w0sq.sqrt() / c).atan() * fs / std::f64::consts::PI;
    let g = response(&sections, f_centre, fs).norm();
    let per = g.powf(-1.0 / n as f64);
    for s in &mut sections {
        for b in &mut s.b {
            *b *= per;
        }
    }
    Ok(sections)
}

/// Complex frequency response of the cascade at `f` Hz (one pass).
pub fn response(sos: &[Biquad], f: f64, fs: f64) -> Complex<f64> {
    let w = 2.0 * std::f64::consts::PI * f / fs;
    let z1 = Complex::new(w.cos(), -w.sin()); // z^-1
    let z2 = z1 * z1;
    sos.iter().fold(Complex::new(1.0, 0.0), |h, s| {
        let num = Complex::new(s.b[0], 0.0) + z1 * s.b[1] + z2 * s.b[2];
        let den = Complex::new(s.a[0], 0.0) + z1 * s.a[1] + z2 * s.a[2];
        h * num / den
    })
}

/// Magnitude of the zero-phase (forward-backward) response: `|H(f)|^2`.
pub fn zero_phase_gain(sos: &[Biquad], f: f64, fs: f64) -> f64 {
    response(sos, f, fs).norm_sqr()
}

/// Section states (transposed direct form II) for the steady state under a
/// constant input `x0`.
fn steady_state(sos: &[Biquad], x0: f64) -> Vec<[f64; 2]> {
    let mut x = x0;
    sos.iter()
        .map(|s| {
            let dc = (s.b[0] + s.b[1] + s.b[2]) / (s.a[0] + s.a[1] + s.a[2]);
            let y = dc * x;
            let s2 = s.b[2] * x - s.a[2] * y;
            let s1 = s.b[1] * x - s.a[1] * y + s2;
            x = y;
            [s1, s2]
        })
        .collect()
}

/// Run the cascade over `x` in place, from section states `zi`
/// (zero state if `None`).
pub fn sosfilt_in_place(sos: &[Biquad], x: &mut [f64], zi: Option<&[[f64; 2]]>) {
    for (k, s) in sos.iter().enumerate() {
        let [b0, b1, b2] = s.b;
        let (a1, a2) = (s.a[1], s.a[2]);
        let [mut s1, mut s2] = zi.map(|z| z[k]).unwrap_or([0.0, 0.0]);
        for v in x.iter_mut() {
            let xin = *v;
            let y = b0 * xin + s1;
            s1 = b1 * xin - a1 * y + s2;
            s2 = b2 * xin - a2 * y;
            *v = y;
        }
    }
}

/// Causal filtering from zero state (one pass).
pub fn sosfilt(sos: &[Biquad], x: &[f64]) -> Vec<f64> {
    let mut y = x.to_vec();
    sosfilt_in_place(sos, &mut y, None);
    y
}

/// Zero-phase filtering: odd (point-symmetric) extension of `padlen` samples
/// at each end (capped at `len - 1`), forward pass, backward pass, each
/// started from the steady state for its first sample, padding removed.
pub fn filtfilt(sos: &[Biquad], x: &[f64], padlen: usize) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return x.to_vec();
    }
    let pad = padlen.min(n - 1);
    let mut ext = Vec::with_capacity(n + 2 * pad);
    let (first, last) = (x[0], x[n - 1]);
    ext.extend((1..=pad).rev().map(|i| 2.0 * first - x[i]));
    ext.extend_from_slice(x);
    ext.extend((1..=pad).map(|i| 2.0 * last - x[n - 1 - i]));

    let zi = steady_state(sos, ext[0]);
    sosfilt_in_place(sos, &mut ext, Some(&zi));
    ext.reverse();
    let zi = steady_state(sos, ext[0]);
    sosfilt_in_place(sos, &mut ext, Some(&zi));
    ext.reverse();
    ext.drain(..pad);
    ext.truncate(n);
    ext
}

#[cfg(test)]
mod tests {
    use super::*;

    fn db(g: f64) -> f64 {
        20.0 * g.log10()
    }

    #[test]
    fn unit_gain_at_centre_and_3db_at_cutoffs() {
        for &(fs, lo, hi) in &[
            (1000.0, 10.0, 450.0),
            (2000.0, 10.0, 500.0),
            (4000.0, 10.0, 500.0),
        ] {
            for n in 1..=4 {
                let sos = butterworth_bandpass(n, lo, hi, fs).unwrap();
                assert_eq!(sos.len(), n);
                // Digital centre: image of sqrt(W1 W2).
                let c = 2.0 * fs;
                let w1 = c * (std::f64::consts::PI * lo / fs).tan();
                let w2 = c * (std::f64::consts::PI * hi / fs).tan();
                let fc = ((w1 * w2).sqrt() / c).atan() * fs / std::f64::consts::PI;
                let g0 = response(&sos, fc, fs).norm();
                assert!((g0 - 1.0).abs() < 1e-12, "centre gain {g0}");
                for f in [lo, hi] {
                    let g = db(response(&sos, f, fs).norm());
                    assert!((g + 3.0103).abs() < 1e-6, "n={n} fs={fs} f={f}: {g} dB");
                    let gz = db(zero_phase_gain(&sos, f, fs));
                    assert!((gz + 6.0206).abs() < 1e-6, "zero-phase {gz} dB");
                }
                // Pass band flat, stop band attenuated.
                assert!(zero_phase_gain(&sos, 100.0, fs) > 0.99);
                assert!(zero_phase_gain(&sos, 1.0, fs) < 2.0 * 0.1f64.powi(2 * n as i32));
                // All poles inside the unit circle.
                for s in &sos {
                    assert!(s.a[2].abs() < 1.0);
                }
            }
        }
    }

    #[test]
    fn sosfilt_matches_response_for_a_sine() {
        let fs = 1000.0;
        let sos = butterworth_bandpass(2, 10.0, 450.0, fs).unwrap();
        let f = 200.0;
        let x: Vec<f64> = (0..4000)
            .map(|i| (2.0 * std::f64::consts::PI * f * i as f64 / fs).sin())
            .collect();
        let y = sosfilt(&sos, &x);
        // RMS over 2 s (400 whole periods) times sqrt(2).
        let amp = (y[2000..].iter().map(|v| v * v).sum::<f64>() / 2000.0).sqrt() * 2f64.sqrt();
        let want = response(&sos, f, fs).norm();
        assert!((amp - want).abs() < 1e-4, "{amp} vs {want}");
    }

    #[test]
    fn zero_phase_keeps_a_symmetric_pulse_symmetric_and_in_place() {
        let fs = 2000.0;
        let sos = butterworth_bandpass(2, 10.0, 500.0, fs).unwrap();
        let n = 4001;
        let mid = 2000usize;
        // Gaussian-windowed 100 Hz burst, symmetric about `mid`.
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = (i as f64 - mid as f64) / fs;
                (-(t / 0.01).powi(2)).exp() * (2.0 * std::f64::consts::PI * 100.0 * t).cos()
            })
            .collect();
        let y = filtfilt(&sos, &x, 600);
        let peak = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut worst = 0.0f64;
        for k in 0..1500 {
            worst = worst.max((y[mid - k] - y[mid + k]).abs());
        }
        assert!(worst < 1e-9 * peak, "asymmetry {worst}");
        let argmax = (0..n).max_by(|&a, &b| y[a].total_cmp(&y[b])).unwrap();
        assert_eq!(argmax, mid);
        // Causal filtering would shift and distort it: check the test would notice.
        let yc = sosfilt(&sos, &x);
        let asym_c = (0..500).fold(0.0f64, |m, k| m.max((yc[mid - k] - yc[mid + k]).abs()));
        assert!(asym_c > 1e-3 * peak);
    }

    #[test]
    fn filtfilt_removes_offset_without_edge_blowup() {
        let fs = 1000.0;
        let sos = butterworth_bandpass(2, 10.0, 450.0, fs).unwrap();
        let x: Vec<f64> = (0..3000)
            .map(|i| 0.5 + 1e-3 * (2.0 * std::f64::consts::PI * 120.0 * i as f64 / fs).sin())
            .collect();
        let y = filtfilt(&sos, &x, 300);
        // The offset is gone; the edges (where the odd extension bends the
        // sine) stay bounded, and 200 ms in the sine is back to its amplitude.
        let worst = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(worst < 2e-3, "{worst}");
        let inner = y[200..2800].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(inner < 1.01e-3, "{inner}");
        let mid_mean: f64 = y[1000..2000].iter().sum::<f64>() / 1000.0;
        assert!(mid_mean.abs() < 1e-5);
    }

    #[test]
    fn bad_designs_are_refused() {
        assert!(butterworth_bandpass(2, 10.0, 500.0, 1000.0).is_err());
        assert!(butterworth_bandpass(2, 0.0, 100.0, 1000.0).is_err());
        assert!(butterworth_bandpass(0, 10.0, 100.0, 1000.0).is_err());
        assert!(butterworth_bandpass(2, 200.0, 100.0, 1000.0).is_err());
    }
}
