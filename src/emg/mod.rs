//! EMG sessions from raw recordings (C3D or CSV) with the study's processing
//! (dissertation sections 3.2.2 to 3.2.4).
//!
//! Per recording:
//! 1. checks on every mapped channel: finite samples, not flat (fewer than
//!    [`signal::FLAT_MIN_DISTINCT`] = 4 distinct values), and for EMG channels
//!    a unit of V, mV or uV (converted to V; none given: V) and not clipped: a
//!    pile-up of samples at the channel's maximum or minimum value (a rail),
//!    at least [`signal::CLIP_PILEUP_RATIO`] times the most at any of the 3
//!    nearest values and at least 0.1 % of the samples (at least 10)
//!    ([`signal::clipped`]); a channel of fewer than
//!    [`signal::COARSE_DISTINCT`] distinct values is noted as coarsely
//!    quantized. The force channel is not checked for clipping (a clean
//!    plateau would look clipped) but for plausibility after step 4
//!    ([`signal::check_force`]: a peak of at least 10 N, a rise of at least
//!    10 noise floors over its resting level, a hold-window mean of at least
//!    half its peak);
//! 2. zero-phase Butterworth band-pass 10-500 Hz: a 4th-order band-pass (a
//!    2nd-order prototype, two second-order sections) run forward and backward
//!    (effective 8th order, magnitude `|H|^2`), designed by bilinear transform
//!    with pre-warping for the file's sample rate ([`filter`]). Where Nyquist
//!    is at or below 500 Hz the upper cut-off is 0.9 x Nyquist and `notes`
//!    says so; below 200 Hz the recording is refused;
//! 3. centred moving RMS over 55 ms ([`signal::rms_half_width`]);
//! 4. hold window from the force channel: middle point between the first and
//!    last samples at or above 80 % of peak, plus and minus 0.5 s
//!    ([`signal::detect_hold_window`]);
//! 5. mean of each EMG envelope and of the force over that window. A force
//!    channel whose largest excursion is negative is detected on its negation,
//!    and `force_N` is the absolute value of its window mean.
//!
//! Per session: repetitions of a test averaged; each channel divided by its
//! largest test average, so each channel's maximum is exactly 1.0. A manifest
//! may map any subset of the 12 study channels (at least one): the others are
//! absent from `activation` and `channel_max`, and `notes` names them. Tests are
//! reported in the fixed order of [`TestName::all`]. Processing is
//! all-or-nothing: any bad recording fails the whole session.
//!
//! Budgets: a manifest names each file once (a file named twice is refused,
//! so no file is read, decoded or processed twice); each recording is within
//! [`io::MAX_RECORDING_SAMPLES`] and [`io::MAX_CHANNELS`], and a session's
//! recordings hold at most [`MAX_SESSION_SAMPLES`] samples in all (checked
//! after each file is read, so at most one recording over the ceiling is ever
//! in memory). Every stage is linear in the samples, so the cost of a session
//! is bounded by these ceilings (docs/service.md, "Limits and budgets").

pub mod c3d;
pub mod c3d_check;
pub mod filter;
pub mod io;
pub mod manifest;
pub mod signal;

use std::path::Path;

use serde::{Deserialize, Serialize};

pub use io::Recording;
pub use manifest::{
    ChannelRole, Manifest, Muscle, MuscleMap, MuscleSubset, RecordingEntry, TestName,
    ValidManifest,
};
pub use signal::{Band, HoldWindow};

/// Most samples (all channels of all recordings together) in one session:
/// 16 Mi, 128 MiB as f64.
pub const MAX_SESSION_SAMPLES: usize = 16 * 1024 * 1024;

/// Add a recording's samples to a session's running total; `Err` names the
/// recording that takes the session over [`MAX_SESSION_SAMPLES`].
pub fn add_to_session_budget(total: usize, rec: &Recording) -> Result<usize, EmgError> {
    let n = rec.len().saturating_mul(rec.channels.len());
    let sum = total.saturating_add(n);
    if sum > MAX_SESSION_SAMPLES {
        return Err(EmgError::Budget {
            file: rec.file.clone(),
            msg: format!(
                "its {n} samples bring the session to {sum}, more than the ceiling of {MAX_SESSION_SAMPLES} samples per session"
            ),
        });
    }
    Ok(sum)
}

/// Every way a session can fail. Messages name the file, and the channel
/// (`label (name)`) where one is concerned.
#[derive(Debug, thiserror::Error)]
pub enum EmgError {
    #[error("{file}: cannot read: {source}")]
    Io {
        file: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{file}: bad manifest: {msg}")]
    Manifest { file: String, msg: String },
    #[error("{file}: unknown test name {test:?}")]
    UnknownTest { file: String, test: String },
    #[error("{file}: duplicate recording of test {test} repetition {repetition} (already given by {other})")]
    Duplicate {
        file: String,
        other: String,
        test: String,
        repetition: u32,
    },
    #[error("{file}: named again by recordings[{index}] (already recordings[{first}]): each file is one recording; name it once")]
    DuplicateFile {
        file: String,
        index: usize,
        first: usize,
    },
    #[error("{file}: too large: {msg}")]
    Budget { file: String, msg: String },
    #[error("{file}: not a readable C3D file: {msg}")]
    C3d { file: String, msg: String },
    #[error("{file}: CSV line {line}: {msg}")]
    Csv {
        file: String,
        line: usize,
        msg: String,
    },
    #[error("{file}: sample rate {rate} Hz is below the 200 Hz minimum; recording refused")]
    RateTooLow { file: String, rate: f64 },
    #[error("{file}: channel {label} ({name}) is missing (labels in file: {available})")]
    MissingChannel {
        file: String,
        label: String,
        name: String,
        available: String,
    },
    #[error("{file}: channel {label} ({name}) appears more than once")]
    AmbiguousChannel {
        file: String,
        label: String,
        name: String,
    },
    #[error("{file}: channel {label} ({name}): non-finite sample {value} at sample {index}")]
    NonFinite {
        file: String,
        label: String,
        name: String,
        index: usize,
        value: f64,
    },
    #[error(
        "{file}: channel {label} ({name}): flat signal (fewer than {} distinct sample values)",
        signal::FLAT_MIN_DISTINCT
    )]
    Flat {
        file: String,
        label: String,
        name: String,
    },
    #[error("{file}: channel {label} ({name}): clipped at its {rail} value {value}: {count} samples there, {ratio:.1} times the most at any of its {} nearest values ({neighbours}); a saturating amplifier piles samples on its rail (limits: {count_limit} samples and {} times the neighbours)", signal::CLIP_NEIGHBOURS, signal::CLIP_PILEUP_RATIO)]
    Clipped {
        file: String,
        label: String,
        name: String,
        count: u32,
        neighbours: u32,
        ratio: f64,
        rail: Rail,
        value: f64,
        count_limit: u32,
    },
    #[error("{file}: channel {label} ({name}) is in {unit:?}: an EMG channel must be in V, mV or uV")]
    EmgUnit {
        file: String,
        label: String,
        name: String,
        unit: String,
    },
    #[error("{file}: channel {label} ({name}) is not a plausible force: {reason}")]
    ImplausibleForce {
        file: String,
        label: String,
        name: String,
        reason: String,
    },
    #[error("{file}: channel {label} ({name}): recording of {samples} samples is shorter than the {needed}-sample hold window")]
    TooShort {
        file: String,
        label: String,
        name: String,
        samples: usize,
        needed: usize,
    },
    #[error("{file}: channel {label} ({name}): no hold phase: 80%-of-peak rise to fall is {interval_s:.3} s, shorter than the {needed_s:.3} s window")]
    NoHold {
        file: String,
        label: String,
        name: String,
        interval_s: f64,
        needed_s: f64,
    },
    #[error("{file}: channel {label} ({name}): no force (the trace never leaves zero)")]
    NoForce {
        file: String,
        label: String,
        name: String,
    },
    #[error("channel {label} ({name}): zero activation in every test; cannot normalize")]
    ZeroChannel { label: String, name: String },
}

/// Which rail a clipped channel sits on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rail {
    Maximum,
    Minimum,
}

impl std::fmt::Display for Rail {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Rail::Maximum => "maximum",
            Rail::Minimum => "minimum",
        })
    }
}

/// One test's result: repetitions averaged, activations normalized.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialResult {
    pub test: TestName,
    pub repetitions: usize,
    /// Hold-window mean force (N), absolute value, averaged over repetitions.
    #[serde(rename = "force_N")]
    pub force_n: f64,
    /// Normalized activation, 0..=1, per recorded muscle.
    pub activation: MuscleSubset<f64>,
}

/// The test where a channel reached its session maximum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChannelMax {
    pub test: TestName,
    /// Always 1.0 (the normalized maximum).
    pub activation: f64,
}

/// A file that went into the session.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Source {
    pub file: String,
    pub sha256: String,
}

/// A processed session; serializes to the JSON contract
/// `{"trials":[...],"channel_max":{...},"sources":[...],"notes":[...]}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProcessedSession {
    pub trials: Vec<TrialResult>,
    /// Per recorded muscle (all twelve, or the subset the manifest maps).
    pub channel_max: MuscleSubset<ChannelMax>,
    pub sources: Vec<Source>,
    pub notes: Vec<String>,
}

/// What one recording yields before session averaging (un-normalized).
#[derive(Debug, Clone, PartialEq)]
pub struct RecordingLevels {
    /// Hold-window mean of each RMS envelope, in V (converted from the
    /// channel's mV or uV), for the mapped muscles.
    pub emg: MuscleSubset<f64>,
    /// Hold-window mean force, absolute value (N, converted from kN; in the
    /// channel's own unit when that is not a force unit, with a note).
    pub force: f64,
    pub window: HoldWindow,
    pub band: Band,
    /// What the checks noted (coarse quantization, units), for the session's `notes`.
    pub notes: Vec<String>,
}

/// The unit of channel `label` as the file states it ("" if none).
fn unit_of<'a>(rec: &'a Recording, label: &str) -> &'a str {
    rec.labels.iter().position(|l| l == label).and_then(|k| rec.units.get(k)).map_or("", String::as_str)
}

fn find<'a>(rec: &'a Recording, label: &str, role: ChannelRole) -> Result<&'a [f64], EmgError> {
    let n = rec.labels.iter().filter(|l| *l == label).count();
    match n {
        0 => Err(EmgError::MissingChannel {
            file: rec.file.clone(),
            label: label.to_string(),
            name: role.name().to_string(),
            available: rec.labels.join(" "),
        }),
        1 => Ok(rec.channel(label).expect("one channel")),
        _ => Err(EmgError::AmbiguousChannel {
            file: rec.file.clone(),
            label: label.to_string(),
            name: role.name().to_string(),
        }),
    }
}

/// The checks of one mapped channel; `Ok(Some(note))` for a coarsely
/// quantized channel.
fn check_channel(
    rec: &Recording,
    label: &str,
    role: ChannelRole,
    x: &[f64],
) -> Result<Option<String>, EmgError> {
    let ctx = || (rec.file.clone(), label.to_string(), role.name().to_string());
    if let Some((index, value)) = signal::first_non_finite(x) {
        let (file, label, name) = ctx();
        return Err(EmgError::NonFinite {
            file,
            label,
            name,
            index,
            value,
        });
    }
    if signal::is_flat(x) {
        let (file, label, name) = ctx();
        return Err(EmgError::Flat { file, label, name });
    }
    if let ChannelRole::Emg(_) = role {
        let count_limit = signal::clip_count_samples(x.len());
        if let Some(c) = signal::clipped(x, count_limit) {
            let (file, label, name) = ctx();
            return Err(EmgError::Clipped {
                file,
                label,
                name,
                count: c.count as u32,
                neighbours: c.neighbours as u32,
                ratio: c.ratio(),
                rail: if c.at_max { Rail::Maximum } else { Rail::Minimum },
                value: c.value,
                count_limit: count_limit as u32,
            });
        }
    }
    let distinct = signal::distinct_up_to(x, signal::COARSE_DISTINCT);
    Ok((distinct < signal::COARSE_DISTINCT).then(|| {
        format!(
            "{}: channel {label} ({}) is coarsely quantized: {distinct} distinct values (fewer than {}); not clipped (no pile-up at its extremes), but its amplitude resolution is coarse",
            rec.file,
            role.name(),
            signal::COARSE_DISTINCT
        )
    }))
}

/// Band-pass, moving RMS, and hold-window mean of one EMG channel.
pub fn emg_level(x: &[f64], fs: f64, band: &Band, window: &HoldWindow) -> f64 {
    let sos = filter::butterworth_bandpass(filter::EMG_PROTOTYPE_ORDER, band.lo_hz, band.hi_hz, fs)
        .expect("band checked by emg_band");
    let y = filter::filtfilt(&sos, x, signal::filtfilt_padlen(fs, band));
    let env = signal::moving_rms(&y, signal::rms_half_width(fs, signal::RMS_WINDOW_S));
    signal::window_mean(&env, window)
}

/// Check and process one recording: hold window, EMG levels, force.
pub fn process_recording(
    rec: &Recording,
    emg_labels: &MuscleSubset<String>,
    force_label: &str,
) -> Result<RecordingLevels, EmgError> {
    let fs = rec.sample_rate;
    let band = signal::emg_band(fs).ok_or_else(|| EmgError::RateTooLow {
        file: rec.file.clone(),
        rate: fs,
    })?;
    let mut notes = Vec::new();
    let force = find(rec, force_label, ChannelRole::Force)?;
    let mut emg_x = Vec::with_capacity(12);
    for (m, label) in emg_labels.iter() {
        let x = find(rec, label, ChannelRole::Emg(m))?;
        let unit = unit_of(rec, label);
        let to_volts = signal::emg_unit_to_volts(unit).ok_or_else(|| EmgError::EmgUnit {
            file: rec.file.clone(),
            label: label.clone(),
            name: m.to_string(),
            unit: unit.to_string(),
        })?;
        emg_x.push((m, label, x, to_volts));
    }
    notes.extend(check_channel(rec, force_label, ChannelRole::Force, force)?);
    for (m, label, x, _) in &emg_x {
        notes.extend(check_channel(rec, label, ChannelRole::Emg(*m), x)?);
    }
    let fctx = || {
        (
            rec.file.clone(),
            force_label.to_string(),
            "force".to_string(),
        )
    };
    let window = signal::detect_hold_window(force, fs, signal::HOLD_HALF_WIDTH_S).map_err(|e| {
        let (file, label, name) = fctx();
        match e {
            signal::HoldError::TooShort { samples, needed } => EmgError::TooShort {
                file,
                label,
                name,
                samples,
                needed,
            },
            signal::HoldError::NoHold {
                interval_s,
                needed_s,
            } => EmgError::NoHold {
                file,
                label,
                name,
                interval_s,
                needed_s,
            },
            signal::HoldError::NoForce => EmgError::NoForce { file, label, name },
        }
    })?;
    let funit = unit_of(rec, force_label);
    let to_newtons = signal::force_unit_to_newtons(funit);
    signal::check_force(force, &window, to_newtons).map_err(|p| {
        let (file, label, name) = fctx();
        let reason = match p {
            signal::ForceProblem::Weak { peak_n } => format!(
                "its peak is {peak_n:.3} N, below the {} N minimum of a test or trial",
                signal::FORCE_MIN_PEAK_N
            ),
            signal::ForceProblem::Noise { rise, noise } => format!(
                "it rises {rise:.4} above its resting level, {:.1} times its noise floor {noise:.4} (at least {} times: a force, not noise)",
                rise / noise,
                signal::FORCE_MIN_RISE_OVER_NOISE
            ),
            signal::ForceProblem::NotHeld { hold_mean, peak } => format!(
                "its hold-window mean {hold_mean:.4} is {:.0}% of its peak {peak:.4} (at least {:.0}%: a held force, not a burst)",
                100.0 * hold_mean / peak,
                100.0 * signal::FORCE_MIN_HOLD_FRACTION
            ),
        };
        EmgError::ImplausibleForce { file, label, name, reason }
    })?;
    if to_newtons.is_none() {
        notes.push(format!(
            "{}: force channel {force_label} is in {funit:?}, not N; force_N is in the file's unit",
            rec.file
        ));
    } else if to_newtons != Some(1.0) {
        notes.push(format!("{}: force channel {force_label} is in {funit}; converted to N", rec.file));
    }
    let mut levels = MuscleSubset::default();
    for (m, label, x, to_volts) in &emg_x {
        levels.0[m.index()] = Some(emg_level(x, fs, &band, &window) * to_volts);
        if *to_volts != 1.0 {
            notes.push(format!(
                "{}: channel {label} ({m}) is in {}; converted to V",
                rec.file,
                unit_of(rec, label)
            ));
        }
    }
    Ok(RecordingLevels {
        emg: levels,
        force: signal::window_mean(force, &window).abs() * to_newtons.unwrap_or(1.0),
        window,
        band,
        notes,
    })
}

/// Process recordings already in memory. `recordings[i]` is the data of
/// `manifest.recordings[i]`; `manifest_name` is used in manifest messages.
pub fn process_session(
    manifest_name: &str,
    manifest: &Manifest,
    recordings: &[Recording],
) -> Result<ProcessedSession, EmgError> {
    let refs: Vec<&Recording> = recordings.iter().collect();
    process_session_refs(manifest_name, manifest, &refs)
}

/// [`process_session`] on borrowed recordings (no copy of the samples).
pub fn process_session_refs(
    manifest_name: &str,
    manifest: &Manifest,
    recordings: &[&Recording],
) -> Result<ProcessedSession, EmgError> {
    let valid = validate(manifest_name, manifest)?;
    if recordings.len() != valid.recordings.len() {
        return Err(EmgError::Manifest {
            file: manifest_name.to_string(),
            msg: format!(
                "{} recordings listed, {} given",
                valid.recordings.len(),
                recordings.len()
            ),
        });
    }
    let mut notes = Vec::new();
    let missing: Vec<&str> = valid.emg_labels.missing().map(|m| m.as_str()).collect();
    if !missing.is_empty() {
        notes.push(format!(
            "the manifest maps {} of the 12 study channels; not recorded: {} (absent from activation and channel_max; tuning falls back for groups without channels)",
            valid.emg_labels.len(),
            missing.join(", ")
        ));
    }
    // Per test: sums of levels, force, count.
    let ntests = TestName::all().count();
    let mut sums = vec![([0.0f64; 12], 0.0f64, 0usize); ntests];
    for (entry, &rec) in valid.recordings.iter().zip(recordings) {
        let lv = process_recording(rec, &valid.emg_labels, &valid.force_label)?;
        notes.extend(rec.notes.iter().map(|n| format!("{}: {n}", rec.file)));
        if lv.band.lowered {
            notes.push(format!(
                "{}: sample rate {} Hz, Nyquist {} Hz is at or below 500 Hz: band-pass upper cut-off {} Hz",
                rec.file,
                hz(rec.sample_rate),
                hz(rec.sample_rate / 2.0),
                hz(lv.band.hi_hz)
            ));
        }
        if lv.window.negative_going {
            notes.push(format!(
                "{}: force channel {} is negative-going; its absolute value is used",
                rec.file, valid.force_label
            ));
        }
        notes.extend(lv.notes);
        let s = &mut sums[entry.test.index()];
        for (m, v) in lv.emg.iter() {
            s.0[m.index()] += v;
        }
        s.1 += lv.force;
        s.2 += 1;
    }
    let present: Vec<(TestName, [f64; 12], f64, usize)> = TestName::all()
        .filter_map(|t| {
            let (e, f, n) = sums[t.index()];
            (n > 0).then(|| (t, e.map(|v| v / n as f64), f / n as f64, n))
        })
        .collect();
    let mut activation = vec![MuscleSubset::<f64>::default(); present.len()];
    let mut maxes = MuscleSubset::default();
    for (m, label) in valid.emg_labels.iter() {
        let col: Vec<f64> = present.iter().map(|p| p.1[m.index()]).collect();
        let (norm, imax) = signal::normalize_by_max(&col).ok_or_else(|| EmgError::ZeroChannel {
            label: label.clone(),
            name: m.to_string(),
        })?;
        for (row, v) in activation.iter_mut().zip(norm) {
            row.0[m.index()] = Some(v);
        }
        maxes.0[m.index()] = Some(ChannelMax {
            test: present[imax].0,
            activation: 1.0,
        });
    }
    let trials = present
        .iter()
        .zip(activation)
        .map(|(p, a)| TrialResult {
            test: p.0,
            repetitions: p.3,
            force_n: p.2,
            activation: a,
        })
        .collect();
    Ok(ProcessedSession {
        trials,
        channel_max: maxes,
        sources: recordings
            .iter()
            .map(|r| Source {
                file: r.file.clone(),
                sha256: r.sha256.clone(),
            })
            .collect(),
        notes,
    })
}

/// A frequency for a note: at most three decimals, no trailing zeros.
fn hz(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

fn validate(manifest_name: &str, manifest: &Manifest) -> Result<ValidManifest, EmgError> {
    manifest.validate().map_err(|p| match p {
        manifest::ManifestProblem::General(msg) => EmgError::Manifest {
            file: manifest_name.to_string(),
            msg,
        },
        manifest::ManifestProblem::UnknownTest { file, test } => {
            EmgError::UnknownTest { file, test }
        }
        manifest::ManifestProblem::Duplicate {
            file,
            other,
            test,
            repetition,
        } => EmgError::Duplicate {
            file,
            other,
            test,
            repetition,
        },
        manifest::ManifestProblem::DuplicateFile { file, index, first } => {
            EmgError::DuplicateFile { file, index, first }
        }
    })
}

/// Read a manifest file and every recording it lists (paths relative to the
/// manifest's folder), then process the session. Nothing is returned unless
/// every recording passes.
pub fn process_manifest(path: &Path) -> Result<ProcessedSession, EmgError> {
    let mname = path.display().to_string();
    let text = io::read_bounded(path).map_err(|source| EmgError::Io {
        file: mname.clone(),
        source,
    })?;
    let manifest: Manifest = serde_json::from_slice(&text).map_err(|e| EmgError::Manifest {
        file: mname.clone(),
        msg: e.to_string(),
    })?;
    // Names and duplicates (of a test and repetition, or of a file) first,
    // before any recording is read: each file is read once.
    validate(&mname, &manifest)?;
    let dir = path.parent().unwrap_or_else(|| Path::new(""));
    let mut recordings = Vec::with_capacity(manifest.recordings.len());
    let mut total = 0usize;
    for r in &manifest.recordings {
        let bytes = io::read_bounded(&dir.join(&r.file)).map_err(|source| EmgError::Io {
            file: r.file.clone(),
            source,
        })?;
        let rec = io::read_recording_bytes(&r.file, &bytes).map_err(|e| match e {
            io::ReadError::C3d(msg) => EmgError::C3d {
                file: r.file.clone(),
                msg,
            },
            io::ReadError::Csv { line, msg } => EmgError::Csv {
                file: r.file.clone(),
                line,
                msg,
            },
        })?;
        total = add_to_session_budget(total, &rec)?;
        recordings.push(rec);
    }
    process_session(&mname, &manifest, &recordings)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_session_budget_names_the_recording_that_exceeds_it() {
        let rec = Recording::from_samples("r.csv", 1000.0, vec!["a".into(), "b".into()], vec![vec![0.0; 6]; 2]);
        assert_eq!(add_to_session_budget(0, &rec).unwrap(), 12);
        assert_eq!(add_to_session_budget(MAX_SESSION_SAMPLES - 12, &rec).unwrap(), MAX_SESSION_SAMPLES);
        let e = add_to_session_budget(MAX_SESSION_SAMPLES - 11, &rec).unwrap_err();
        assert!(matches!(&e, EmgError::Budget { file, .. } if file == "r.csv"), "{e}");
        assert!(e.to_string().contains("ceiling of 16777216 samples per session"), "{e}");
    }

    #[test]
    fn error_is_small_enough_for_clippy() {
        assert!(
            std::mem::size_of::<super::EmgError>() <= 128,
            "{}",
            std::mem::size_of::<super::EmgError>()
        );
    }
}
