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
/// An EMG channel is clipped when the samples exactly at its own maximum, or
/// exactly at its own minimum (a rail), are either a run of consecutive
/// samples lasting at least this long (s) ...
pub const CLIP_RUN_S: f64 = 0.005;
/// ... (and never fewer than this many samples) ...
pub const CLIP_RUN_MIN_SAMPLES: usize = 3;
/// ... or, anywhere in the recording, at least this fraction of the samples ...
pub const CLIP_COUNT_FRACTION: f64 = 0.001;
/// ... and at least this many. (An unclipped signal reaches its extreme value
/// once, or a few times when coarsely quantized; a noise-like EMG clipped by
/// a saturating amplifier sits on the rail often but seldom for long.)
pub const CLIP_COUNT_MIN_SAMPLES: usize = 10;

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
    let mut seen: Vec<u64> = Vec::with_capacity(FLAT_MIN_DISTINCT);
    for v in x {
        let bits = if *v == 0.0 { 0 } else { v.to_bits() };
        if !seen.contains(&bits) {
            seen.push(bits);
            if seen.len() >= FLAT_MIN_DISTINCT {
                return false;
            }
        }
    }
    true
}

/// Minimum run length (samples) that counts as clipping at rate `fs`.
pub fn clip_run_samples(fs: f64) -> usize {
    ((CLIP_RUN_S * fs).ceil() as usize).max(CLIP_RUN_MIN_SAMPLES)
}

/// Minimum number of samples at one rail that counts as clipping in a
/// recording of `n` samples.
pub fn clip_count_samples(n: usize) -> usize {
    ((CLIP_COUNT_FRACTION * n as f64).ceil() as usize).max(CLIP_COUNT_MIN_SAMPLES)
}

/// Samples pinned at a rail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClipRun {
    /// Start of the longest run at this rail.
    pub start: usize,
    /// Length of that run.
    pub len: usize,
    /// Samples at this rail in the whole recording.
    pub count: usize,
    pub value: f64,
    /// True at the maximum, false at the minimum.
    pub at_max: bool,
}

/// Clipping test: the rail (maximum or minimum) whose longest run is at
/// least `min_run`, or whose total count is at least `min_count`.
pub fn clipped(x: &[f64], min_run: usize, min_count: usize) -> Option<ClipRun> {
    rails(x)
        .into_iter()
        .find(|r| r.len >= min_run || r.count >= min_count)
}

/// For the maximum and then the minimum value: longest run and total count.
pub fn rails(x: &[f64]) -> Vec<ClipRun> {
    if x.is_empty() {
        return Vec::new();
    }
    let (mn, mx) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let mut out = Vec::with_capacity(2);
    for (rail, at_max) in [(mx, true), (mn, false)] {
        let (mut best_start, mut best_len, mut count) = (0, 0, 0);
        let mut i = 0;
        while i < x.len() {
            if x[i] == rail {
                let start = i;
                while i < x.len() && x[i] == rail {
                    i += 1;
                }
                count += i - start;
                if i - start > best_len {
                    best_len = i - start;
                    best_start = start;
                }
            } else {
                i += 1;
            }
        }
        out.push(ClipRun {
            start: best_start,
            len: best_len,
            count,
            value: rail,
            at_max,
        });
    }
    out
}

/// The longest run of consecutive samples exactly equal to the channel's
/// maximum or minimum, if it is at least `min_run` long.
pub fn clipped_run(x: &[f64], min_run: usize) -> Option<ClipRun> {
    rails(x)
        .into_iter()
        .filter(|r| r.len >= min_run)
        .max_by_key(|r| r.len)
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
        assert_eq!(clip_run_samples(1000.0), 5);
        assert_eq!(clip_run_samples(2000.0), 10);
        assert_eq!(clip_run_samples(200.0), 3);
        let mut x: Vec<f64> = (0..100).map(|i| ((i * 37) % 11) as f64 - 5.0).collect();
        assert_eq!(clipped_run(&x, 5), None);
        for v in &mut x[40..47] {
            *v = 9.0;
        }
        let c = clipped_run(&x, 5).unwrap();
        assert_eq!((c.start, c.len, c.value, c.at_max), (40, 7, 9.0, true));
        for v in &mut x[60..70] {
            *v = -9.0;
        }
        let c = clipped_run(&x, 5).unwrap();
        assert_eq!((c.start, c.len, c.at_max), (60, 10, false));
        // Many short visits to a rail: clipped by count, not by run.
        let mut y: Vec<f64> = (0..2000)
            .map(|i| 50.0 * (0.1234 * i as f64).sin())
            .collect();
        assert_eq!(clipped(&y, 5, clip_count_samples(y.len())), None);
        for i in (0..2000).step_by(97) {
            y[i] = 80.0;
        }
        let c = clipped(&y, 5, clip_count_samples(y.len())).unwrap();
        assert_eq!((c.count, c.len, c.at_max), (21, 1, true));
        assert_eq!(clip_count_samples(2000), 10);
        assert_eq!(clip_count_samples(360_000), 360);
    }
}
