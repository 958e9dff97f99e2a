//! The study's EMG processing steps (section 3.2.4), each a pure function:
//! band choice, moving RMS, hold-window detection, window mean, averaging,
//! normalization, and the signal checks that refuse bad recordings.

/// Lower band-pass cut-off (Hz), as the study's amplifier (10-500 Hz).
pub const BAND_LO_HZ: f64 = 10.0;
/// Upper band-pass cut-off (Hz) where the Nyquist frequency allows it.
pub const BAND_HI_HZ: f64 = 500.0;
/// Where Nyquist is at or below [`BAND_HI_HZ`], the upper cut-off becomes this
/// fraction of Nyquist.
pub const NYQUIST_FRACTION: f64 = 0.9;
/// Recordings sampled below this rate (Hz) are refused.
pub const MIN_SAMPLE_RATE_HZ: f64 = 200.0;
/// Moving-RMS window (s), the study's 55 ms.
pub const RMS_WINDOW_S: f64 = 0.055;
/// Hold window half-width (s): the middle point plus and minus 0.5 s.
pub const HOLD_HALF_WIDTH_S: f64 = 0.5;
/// Fraction of the peak force that marks the rise and fall instants.
pub const HOLD_THRESHOLD: f64 = 0.8;
/// Fewer distinct sample values than this over a whole recording make a
/// channel flat (a dead channel reads one ADC code, or flickers between two
/// or three).
pub const FLAT_MIN_DISTINCT: usize = 4;
/// Clipping test (EMG channels). A saturating amplifier or ADC maps every
/// value beyond its range onto the range's end, so a clipped channel piles
/// samples onto its extreme value (a rail): markedly more of them than sit at
/// the values just inside it. An unclipped signal's density falls towards
/// its extremes, so its extreme value holds no more samples than its
/// neighbours, however coarsely it is quantized (a 4- to 12-valued signal
/// sits on its extreme less often than on the next value). A channel is
/// clipped at a rail when the samples exactly at that value are
///
/// * at least [`CLIP_PILEUP_RATIO`] times the most samples at any of the
///   [`CLIP_NEIGHBOURS`] nearest distinct values inside it, and
/// * at least [`CLIP_COUNT_FRACTION`] of the recording's samples and at least
///   [`CLIP_COUNT_MIN_SAMPLES`] (a few samples at the extreme are not a pile-up).
///
/// On the public files of `../shared/c3d` the ratio separates cleanly: the
/// saturated EMG channels reach 18 to 437 (Vicon ZeroWire "EMG 8", Qualisys
/// "EMG 14"), every coarse channel with 10 or more samples on a rail stays
/// below 0.3 (`tests/emg_real_signals.rs`).
pub const CLIP_PILEUP_RATIO: f64 = 4.0;
/// Distinct values inside a rail its count is compared with.
pub const CLIP_NEIGHBOURS: usize = 3;
/// Least fraction of the samples at a rail for clipping ...
pub const CLIP_COUNT_FRACTION: f64 = 0.001;
/// ... and least number.
pub const CLIP_COUNT_MIN_SAMPLES: usize = 10;
/// A channel with fewer distinct values than this over a recording is
/// coarsely quantized: not an error, reported in the session's `notes` (its
/// amplitude resolution is coarse compared with its range).
pub const COARSE_DISTINCT: usize = 64;

/// Force-channel plausibility (the channel that defines the hold window): a
/// force channel in N whose largest excursion (the hold detector's peak) is
/// below this is refused: no test or trial of the study is this weak, and a
/// noise-only plate's peak is of this order (1.66 N in the case of issue 16).
pub const FORCE_MIN_PEAK_N: f64 = 10.0;
/// The rise of the force (peak minus its resting level, the
/// [`FORCE_REST_QUANTILE`] quantile of the trace) must be at least this many
/// times its noise floor ([`noise_floor`]). White noise alone rises about
/// 5.5 of its standard deviations over its 5 % quantile in a few thousand
/// samples; an MVC hold rises hundreds.
pub const FORCE_MIN_RISE_OVER_NOISE: f64 = 10.0;
/// Quantile of the (sign-corrected) trace taken as its resting level.
pub const FORCE_REST_QUANTILE: f64 = 0.05;
/// The hold window's mean must be at least this fraction of the peak: a held
/// force, not a spike or a burst (raw EMG read as force has a window mean
/// near zero).
pub const FORCE_MIN_HOLD_FRACTION: f64 = 0.5;

/// The band-pass band used for a sample rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    pub lo_hz: f64,
    pub hi_hz: f64,
    /// True when the upper cut-off was lowered to 0.9 x Nyquist.
    pub lowered: bool,
}

/// 10-500 Hz, or 10 Hz to 0.9 x Nyquist where Nyquist <= 500 Hz; `None`
/// below [`MIN_SAMPLE_RATE_HZ`] (or for a non-finite rate).
pub fn emg_band(fs: f64) -> Option<Band> {
    if !fs.is_finite() || fs < MIN_SAMPLE_RATE_HZ {
        return None;
    }
    let nyq = fs / 2.0;
    if nyq <= BAND_HI_HZ {
        Some(Band {
            lo_hz: BAND_LO_HZ,
            hi_hz: NYQUIST_FRACTION * nyq,
            lowered: true,
        })
    } else {
        Some(Band {
            lo_hz: BAND_LO_HZ,
            hi_hz: BAND_HI_HZ,
            lowered: false,
        })
    }
}

/// Padding (samples) for forward-backward filtering: three periods of the
/// lower cut-off, enough for its transient to die out.
pub fn filtfilt_padlen(fs: f64, band: &Band) -> usize {
    (3.0 * fs / band.lo_hz).ceil() as usize
}

/// Half-width `h` (samples) of the centred RMS window of `2h + 1` samples
/// closest to `window_s`: 55 samples at 1000 Hz, 111 at 2000 Hz.
pub fn rms_half_width(fs: f64, window_s: f64) -> usize {
    ((window_s * fs - 1.0) / 2.0).round().max(0.0) as usize
}

/// Centred moving RMS over `2 half + 1` samples; near the ends the window is
/// cut to the samples that exist. Same length as `x`, no lag.
pub fn moving_rms(x: &[f64], half: usize) -> Vec<f64> {
    let n = x.len();
    let mut cum = Vec::with_capacity(n + 1);
    let mut acc = 0.0f64;
    cum.push(0.0);
    for v in x {
        acc += v * v;
        cum.push(acc);
    }
    (0..n)
        .map(|i| {
            let lo = i.saturating_sub(half);
            let hi = (i + half + 1).min(n);
            ((cum[hi] - cum[lo]) / (hi - lo) as f64).max(0.0).sqrt()
        })
        .collect()
}

/// The hold window found on a force trace. Indices are samples; `start..=end`
/// is the averaging window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoldWindow {
    /// First sample at or above 80 % of peak.
    pub rise: usize,
    /// Last sample at or above 80 % of peak.
    pub fall: usize,
    /// Middle point `(rise + fall) / 2` (rounded down).
    pub mid: usize,
    pub start: usize,
    /// Inclusive.
    pub end: usize,
    /// True when the trace goes negative (the peak is a minimum); the
    /// detection then runs on the negated trace.
    pub negative_going: bool,
    /// Peak of the (possibly negated) trace.
    pub peak: f64,
}

/// Why no hold window could be found.
#[derive(Debug, Clone, PartialEq)]
pub enum HoldError {
    /// The recording has fewer samples than the window.
    TooShort { samples: usize, needed: usize },
    /// The 80 %-of-peak rise and fall are closer than the window.
    NoHold { interval_s: f64, needed_s: f64 },
    /// The trace never leaves zero in either direction.
    NoForce,
}

/// Hold-window detection (section 3.2.4): the middle point between the first
/// and last samples at or above 80 % of the peak, plus and minus
/// `half_width_s` (rounded to whole samples `h`; the window has `2h + 1`
/// samples). A trace whose largest excursion is negative is negated first.
/// Values are taken as recorded (no baseline removal).
pub fn detect_hold_window(
    force: &[f64],
    fs: f64,
    half_width_s: f64,
) -> Result<HoldWindow, HoldError> {
    let h = (half_width_s * fs).round() as usize;
    let needed = 2 * h + 1;
    if force.len() < needed {
        return Err(HoldError::TooShort {
            samples: force.len(),
            needed,
        });
    }
    let (mn, mx) = force
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let negative_going = -mn > mx;
    let sign = if negative_going { -1.0 } else { 1.0 };
    let peak = sign * if negative_going { mn } else { mx };
    if peak.is_nan() || peak <= 0.0 {
        return Err(HoldError::NoForce);
    }
    let thr = HOLD_THRESHOLD * peak;
    let rise = force
        .iter()
        .position(|&v| sign * v >= thr)
        .expect("peak is above threshold");
    let fall = force
        .iter()
        .rposition(|&v| sign * v >= thr)
        .expect("peak is above threshold");
    if fall - rise < 2 * h {
        return Err(HoldError::NoHold {
            interval_s: (fall - rise) as f64 / fs,
            needed_s: (2 * h) as f64 / fs,
        });
    }
    let mid = (rise + fall) / 2;
    Ok(HoldWindow {
        rise,
        fall,
        mid,
        start: mid - h,
        end: mid + h,
        negative_going,
        peak,
    })
}

/// Mean of `x[w.start..=w.end]`.
pub fn window_mean(x: &[f64], w: &HoldWindow) -> f64 {
    let s = &x[w.start..=w.end];
    s.iter().sum::<f64>() / s.len() as f64
}

/// Arithmetic mean (NaN for an empty slice).
pub fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// Divide each value by the largest; returns the scaled values and the index of
/// the (first) largest, or `None` when the largest is not positive and finite.
pub fn normalize_by_max(v: &[f64]) -> Option<(Vec<f64>, usize)> {
    let (imax, &max) = v
        .iter()
        .enumerate()
        .fold(None, |best: Option<(usize, &f64)>, (i, x)| match best {
            Some((_, b)) if *b >= *x => best,
            _ => Some((i, x)),
        })?;
    if !(max > 0.0 && max.is_finite()) {
        return None;
    }
    Some((
        v.iter()
            .map(|x| if *x == max { 1.0 } else { x / max })
            .collect(),
        imax,
    ))
}

/// First non-finite sample: `(index, value)`.
pub fn first_non_finite(x: &[f64]) -> Option<(usize, f64)> {
    x.iter().position(|v| !v.is_finite()).map(|i| (i, x[i]))
}

/// Flat: fewer than [`FLAT_MIN_DISTINCT`] distinct values (zero variance is
/// the one-value case). Stops as soon as enough distinct values are seen.
pub fn is_flat(x: &[f64]) -> bool {
    distinct_up_to(x, FLAT_MIN_DISTINCT) < FLAT_MIN_DISTINCT
}

/// Least number of samples at one rail that can count as clipping in a
/// recording of `n` samples.
pub fn clip_count_samples(n: usize) -> usize {
    ((CLIP_COUNT_FRACTION * n as f64).ceil() as usize).max(CLIP_COUNT_MIN_SAMPLES)
}

/// A rail of a channel: its extreme value and how many samples sit there
/// and at the nearest values inside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailCount {
    pub value: f64,
    /// Samples exactly at the rail.
    pub count: usize,
    /// The most samples at any of the [`CLIP_NEIGHBOURS`] nearest distinct
    /// values inside the rail (0 if there are none).
    pub neighbours: usize,
    /// True at the maximum, false at the minimum.
    pub at_max: bool,
}

impl RailCount {
    /// Samples at the rail over the most at a neighbouring value.
    pub fn ratio(&self) -> f64 {
        self.count as f64 / self.neighbours.max(1) as f64
    }
}

/// The `CLIP_NEIGHBOURS + 1` largest distinct values of `x` (by `key`) with
/// their counts, largest first, in one pass. A value dropped from the set is
/// below that many others already seen, so it can never return to it: the
/// counts kept are exact.
fn top_counts(x: &[f64], key: impl Fn(f64) -> f64) -> Vec<(f64, usize)> {
    let k = CLIP_NEIGHBOURS + 1;
    let mut top: Vec<(f64, usize)> = Vec::with_capacity(k + 1);
    for &v in x {
        let v = key(v);
        if let Some(e) = top.iter_mut().find(|e| e.0 == v) {
            e.1 += 1;
        } else if top.len() < k || v > top[top.len() - 1].0 {
            let at = top.iter().position(|e| v > e.0).unwrap_or(top.len());
            top.insert(at, (v, 1));
            top.truncate(k);
        }
    }
    top
}

/// The maximum and the minimum rail of a channel (finite samples).
pub fn rails(x: &[f64]) -> [RailCount; 2] {
    let make = |t: Vec<(f64, usize)>, at_max: bool, sign: f64| RailCount {
        value: sign * t.first().map_or(f64::NAN, |e| e.0),
        count: t.first().map_or(0, |e| e.1),
        neighbours: t.iter().skip(1).map(|e| e.1).max().unwrap_or(0),
        at_max,
    };
    [make(top_counts(x, |v| v), true, 1.0), make(top_counts(x, |v| -v), false, -1.0)]
}

/// The clipping test (see [`CLIP_PILEUP_RATIO`]): the first rail (maximum,
/// then minimum) with a pile-up of at least `min_count` samples.
pub fn clipped(x: &[f64], min_count: usize) -> Option<RailCount> {
    rails(x)
        .into_iter()
        .find(|r| r.count >= min_count && r.count as f64 >= CLIP_PILEUP_RATIO * r.neighbours as f64)
}

/// Distinct values of `x`, counting no further than `limit`.
pub fn distinct_up_to(x: &[f64], limit: usize) -> usize {
    let mut seen = std::collections::HashSet::with_capacity(limit.min(x.len()));
    for v in x {
        seen.insert(if *v == 0.0 { 0 } else { v.to_bits() });
        if seen.len() >= limit {
            break;
        }
    }
    seen.len()
}

/// The `q` quantile (nearest rank) of `x`, `x` finite and not empty.
pub fn quantile(x: &[f64], q: f64) -> f64 {
    let mut v = x.to_vec();
    let k = ((q * (v.len() - 1) as f64).round() as usize).min(v.len() - 1);
    *v.select_nth_unstable_by(k, |a, b| a.total_cmp(b)).1
}

/// The noise floor of a trace: the standard deviation of its white noise,
/// estimated from the sample-to-sample differences, robustly (their median
/// absolute deviation / 0.6745, over sqrt 2). A slow force (ramps, a hold)
/// barely moves these differences; sensor noise sets them.
pub fn noise_floor(x: &[f64]) -> f64 {
    if x.len() < 3 {
        return 0.0;
    }
    let d: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let med = quantile(&d, 0.5);
    let dev: Vec<f64> = d.iter().map(|v| (v - med).abs()).collect();
    quantile(&dev, 0.5) / 0.6745 / std::f64::consts::SQRT_2
}

/// What the force channel's plausibility check measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceCheck {
    /// The hold detector's peak, in the channel's units.
    pub peak: f64,
    /// Resting level ([`FORCE_REST_QUANTILE`] quantile of the sign-corrected trace).
    pub rest: f64,
    pub noise: f64,
    /// Mean of the sign-corrected trace over the hold window.
    pub hold_mean: f64,
}

/// Why a force channel is not a plausible force.
#[derive(Debug, Clone, PartialEq)]
pub enum ForceProblem {
    /// Peak below [`FORCE_MIN_PEAK_N`] (checked only for a channel in N).
    Weak { peak_n: f64 },
    /// Rise over the noise floor below [`FORCE_MIN_RISE_OVER_NOISE`].
    Noise { rise: f64, noise: f64 },
    /// Hold-window mean below [`FORCE_MIN_HOLD_FRACTION`] of the peak.
    NotHeld { hold_mean: f64, peak: f64 },
}

/// Force plausibility (see [`FORCE_MIN_PEAK_N`] and the constants after it).
/// `to_newtons` converts the channel's unit to N, `None` when its unit is not
/// a force unit (the peak is then not checked in N).
pub fn check_force(x: &[f64], w: &HoldWindow, to_newtons: Option<f64>) -> Result<ForceCheck, ForceProblem> {
    let sign = if w.negative_going { -1.0 } else { 1.0 };
    let corrected: Vec<f64> = x.iter().map(|v| sign * v).collect();
    let c = ForceCheck {
        peak: w.peak,
        rest: quantile(&corrected, FORCE_REST_QUANTILE),
        noise: noise_floor(x),
        hold_mean: window_mean(&corrected, w),
    };
    if let Some(k) = to_newtons {
        if c.peak * k < FORCE_MIN_PEAK_N {
            return Err(ForceProblem::Weak { peak_n: c.peak * k });
        }
    }
    let rise = c.peak - c.rest;
    if rise < FORCE_MIN_RISE_OVER_NOISE * c.noise {
        return Err(ForceProblem::Noise { rise, noise: c.noise });
    }
    if c.hold_mean < FORCE_MIN_HOLD_FRACTION * c.peak {
        return Err(ForceProblem::NotHeld { hold_mean: c.hold_mean, peak: c.peak });
    }
    Ok(c)
}

/// Factor from an EMG channel's unit to volts: V, mV, uV (also µV, μV and
/// the words), any case; an empty unit (CSV, or a C3D file without
/// `ANALOG:UNITS`) is taken as V. `None`: not a voltage.
pub fn emg_unit_to_volts(unit: &str) -> Option<f64> {
    let u = unit.trim().replace(['µ', 'μ'], "u").to_ascii_lowercase();
    match u.as_str() {
        "" | "v" | "volt" | "volts" => Some(1.0),
        "mv" | "millivolt" | "millivolts" => Some(1e-3),
        "uv" | "microvolt" | "microvolts" => Some(1e-6),
        _ => None,
    }
}

/// Factor from a force channel's unit to newtons: N or kN (any case); empty
/// (CSV) is N. `None`: not a force unit (e.g. an uncalibrated channel in V).
pub fn force_unit_to_newtons(unit: &str) -> Option<f64> {
    match unit.trim().to_ascii_lowercase().as_str() {
        "" | "n" | "newton" | "newtons" => Some(1.0),
        "kn" => Some(1e3),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_choice() {
        assert_eq!(
            emg_band(2000.0),
            Some(Band {
                lo_hz: 10.0,
                hi_hz: 500.0,
                lowered: false
            })
        );
        let b = emg_band(1000.0).unwrap();
        assert!(b.lowered && (b.hi_hz - 450.0).abs() < 1e-12);
        let b = emg_band(1001.0).unwrap();
        assert!(!b.lowered && b.hi_hz == 500.0);
        assert!((emg_band(200.0).unwrap().hi_hz - 90.0).abs() < 1e-12);
        assert_eq!(emg_band(199.9), None);
        assert_eq!(emg_band(f64::NAN), None);
    }

    #[test]
    fn rms_window_lengths() {
        assert_eq!(2 * rms_half_width(1000.0, RMS_WINDOW_S) + 1, 55);
        assert_eq!(2 * rms_half_width(2000.0, RMS_WINDOW_S) + 1, 111);
    }

    #[test]
    fn moving_rms_of_a_sine_and_a_step() {
        let fs = 1000.0;
        let x: Vec<f64> = (0..2000)
            .map(|i| 2.0 * (2.0 * std::f64::consts::PI * 100.0 * i as f64 / fs).sin())
            .collect();
        let h = rms_half_width(fs, RMS_WINDOW_S);
        let r = moving_rms(&x, h);
        assert_eq!(r.len(), x.len());
        for v in &r[100..1900] {
            assert!((v - 2f64.sqrt()).abs() < 0.03, "{v}");
        }
        // Centred: a step in amplitude is seen symmetrically about the step.
        let y: Vec<f64> = (0..200).map(|i| if i < 100 { 1.0 } else { 3.0 }).collect();
        let r = moving_rms(&y, 5);
        assert!((r[100 - 6] - 1.0).abs() < 1e-12 && (r[100 + 5] - 3.0).abs() < 1e-12);
        assert!((r[99] * r[99] - (6.0 + 5.0 * 9.0) / 11.0).abs() < 1e-12);
        // Edges use the samples that exist.
        assert!((r[0] - 1.0).abs() < 1e-12);
    }

    fn trapezoid(fs: f64, t: [f64; 4], total: f64, peak: f64) -> Vec<f64> {
        let n = (total * fs).round() as usize;
        (0..n)
            .map(|i| {
                let ti = i as f64 / fs;
                peak * if ti < t[0] {
                    0.0
                } else if ti < t[1] {
                    (ti - t[0]) / (t[1] - t[0])
                } else if ti < t[2] {
                    1.0
                } else if ti < t[3] {
                    (t[3] - ti) / (t[3] - t[2])
                } else {
                    0.0
                }
            })
            .collect()
    }

    #[test]
    fn hold_window_of_a_trapezoid() {
        for fs in [60.0, 1000.0, 2000.0] {
            let t = [1.0, 3.0, 6.0, 8.0];
            let f = trapezoid(fs, t, 9.0, 800.0);
            let w = detect_hold_window(&f, fs, HOLD_HALF_WIDTH_S).unwrap();
            let rise = t[0] + 0.8 * (t[1] - t[0]);
            let fall = t[2] + 0.2 * (t[3] - t[2]);
            let mid = 0.5 * (rise + fall) * fs;
            assert!(
                (w.mid as f64 - mid).abs() <= 1.0,
                "fs {fs}: {} vs {mid}",
                w.mid
            );
            let h = (0.5 * fs).round() as usize;
            assert_eq!((w.start, w.end), (w.mid - h, w.mid + h));
            assert!(!w.negative_going);
            let neg: Vec<f64> = f.iter().map(|v| -v).collect();
            let wn = detect_hold_window(&neg, fs, HOLD_HALF_WIDTH_S).unwrap();
            assert!(wn.negative_going);
            assert_eq!(wn.mid, w.mid);
            assert!((window_mean(&f, &w) - 800.0).abs() < 1e-9);
        }
    }

    #[test]
    fn hold_window_refusals() {
        let fs = 1000.0;
        // Peak with only 0.6 s above 80 %.
        let f = trapezoid(fs, [1.0, 2.0, 2.4, 3.4], 5.0, 500.0);
        assert!(matches!(
            detect_hold_window(&f, fs, 0.5),
            Err(HoldError::NoHold { .. })
        ));
        assert!(matches!(
            detect_hold_window(&f[..900], fs, 0.5),
            Err(HoldError::TooShort {
                samples: 900,
                needed: 1001
            })
        ));
        assert_eq!(
            detect_hold_window(&vec![0.0; 2000], fs, 0.5),
            Err(HoldError::NoForce)
        );
    }

    #[test]
    fn normalization_and_means() {
        let (v, i) = normalize_by_max(&[0.2, 0.8, 0.4, 0.8]).unwrap();
        assert_eq!(i, 1);
        assert_eq!(v, vec![0.25, 1.0, 0.5, 1.0]);
        assert!(normalize_by_max(&[0.0, 0.0]).is_none());
        assert!(normalize_by_max(&[]).is_none());
        assert_eq!(mean(&[1.0, 2.0, 6.0]), 3.0);
    }

    #[test]
    fn checks() {
        assert_eq!(first_non_finite(&[1.0, f64::NAN]).map(|p| p.0), Some(1));
        assert_eq!(first_non_finite(&[1.0, 2.0]), None);
        assert_eq!(first_non_finite(&[f64::INFINITY]).map(|p| p.0), Some(0));
        assert!(is_flat(&[0.0; 100]));
        assert!(is_flat(&[1.0, 2.0, 1.0, 3.0, 2.0]));
        assert!(!is_flat(&[1.0, 2.0, 3.0, 4.0]));
        // An unclipped sine, finely quantized: its extremes hold no pile-up.
        let mut y: Vec<f64> = (0..2000).map(|i| (50.0 * (0.1234 * i as f64).sin()).round()).collect();
        let lim = clip_count_samples(y.len());
        assert_eq!(clipped(&y, lim), None, "{:?}", rails(&y));
        // Clipped at +40: every sample beyond piles onto the rail.
        for v in y.iter_mut() {
            *v = v.min(40.0);
        }
        let c = clipped(&y, lim).unwrap();
        assert!(c.at_max && c.value == 40.0 && c.count > 100 && c.ratio() > 4.0, "{c:?}");
        // A coarse signal of 5 values, its extremes rarer than their neighbours: not clipped.
        let coarse: Vec<f64> = (0..3000).map(|i| [0.0, 1.0, 1.0, 2.0, 2.0, 2.0, 3.0, 3.0, 4.0, 2.0][i % 10]).collect();
        let r = rails(&coarse);
        assert_eq!((r[0].value, r[0].count, r[0].neighbours), (4.0, 300, 1200));
        assert_eq!((r[1].value, r[1].count, r[1].neighbours), (0.0, 300, 1200));
        assert_eq!(clipped(&coarse, clip_count_samples(3000)), None);
        assert_eq!(distinct_up_to(&coarse, COARSE_DISTINCT), 5);
        // A pile-up of a few samples is not clipping.
        let mut z: Vec<f64> = (0..2000).map(|i| i as f64 * 0.01).collect();
        z.extend([500.0; 9]);
        assert_eq!(clipped(&z, clip_count_samples(z.len())), None);
        z.push(500.0);
        assert_eq!(clipped(&z, clip_count_samples(z.len())).map(|c| c.count), Some(10));
        assert_eq!(clip_count_samples(2000), 10);
        assert_eq!(clip_count_samples(360_000), 360);
    }
}
