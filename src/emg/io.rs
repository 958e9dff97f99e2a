//! Readers for raw recordings: C3D analog channels and CSV.
//!
//! Both give a [`Recording`]: labels, one sample rate, channel-major samples
//! in SI units as recorded (EMG in volts, force in newtons).
//!
//! * **C3D** (read by legforce itself, [`super::c3d`]): analog channels
//!   only; files without marker data are fine. Labels are `ANALOG:LABELS`
//!   with the standard's space padding removed; the rate is `ANALOG:RATE`;
//!   values are `(stored - ANALOG:OFFSET) * ANALOG:SCALE * ANALOG:GEN_SCALE`,
//!   for integer and floating-point files alike, signed or unsigned.
//! * **CSV**: a header row whose first column is `time_s`, then one column per
//!   label; comma-separated; one row per sample. The sample rate is
//!   `(n - 1) / (t_last - t_first)`, and every step must be within 1 % of the
//!   mean step.
//!
//! Budgets (checked before anything is allocated from a declared count):
//! at most [`MAX_CHANNELS`] channels and [`MAX_RECORDING_SAMPLES`] samples
//! (channels x samples per channel) per recording. C3D files go through
//! [`super::c3d_check::check`] (header and parameter counts against the file's
//! size and these ceilings) before any sample is decoded; CSV rows are counted as
//! they are read and the reader stops at the ceiling.

use sha2::{Digest, Sha256};
use std::collections::HashSet;

/// Most channels in one recording (C3D `ANALOG:USED`, CSV columns after `time_s`).
pub const MAX_CHANNELS: usize = 1024;
/// Most samples in one recording, all channels together (8 Mi: 64 MiB as f64;
/// e.g. 13 channels at 2 kHz for 5 minutes).
pub const MAX_RECORDING_SAMPLES: usize = 8 * 1024 * 1024;
/// Largest recording or manifest file `legforce emg process` reads (256 MiB);
/// over HTTP the body limit (64 MiB) comes first.
pub const MAX_FILE_BYTES: u64 = 256 * 1024 * 1024;

/// Read a file of at most [`MAX_FILE_BYTES`].
pub fn read_bounded(path: &std::path::Path) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    let f = std::fs::File::open(path)?;
    let mut bytes = Vec::new();
    // One byte more than the ceiling tells "too large" from "exactly the ceiling".
    f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("larger than the ceiling of {MAX_FILE_BYTES} bytes"),
        ));
    }
    Ok(bytes)
}

/// A recording in memory.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// File name as given in the manifest (used in every message).
    pub file: String,
    /// Hex SHA-256 of the file's bytes (for in-memory data: of the samples,
    /// see [`Recording::from_samples`]).
    pub sha256: String,
    pub sample_rate: f64,
    pub labels: Vec<String>,
    /// `channels[k]` holds the samples of `labels[k]`; all of one length.
    pub channels: Vec<Vec<f64>>,
    /// Units per channel where the file states them (C3D `ANALOG:UNITS`,
    /// padding removed); empty for CSV and in-memory data. Not converted:
    /// only reported in `notes` when the force channel is not in N.
    pub units: Vec<String>,
    /// What the reader assumed where the file left a choice (C3D: e.g. an
    /// `ANALOG:OFFSET` read as unsigned); carried into the session's `notes`.
    pub notes: Vec<String>,
}

/// Why a file could not be read as a recording (the caller adds the file name).
#[derive(Debug, Clone, PartialEq)]
pub enum ReadError {
    C3d(String),
    Csv { line: usize, msg: String },
}

/// Relative tolerance on the CSV time steps.
pub const CSV_TIME_STEP_TOLERANCE: f64 = 0.01;

pub use crate::util::sha256_hex;

impl Recording {
    /// A recording built in memory. Its `sha256` is taken over the samples
    /// (channel after channel, little-endian f64), the labels and the rate.
    pub fn from_samples(
        file: &str,
        sample_rate: f64,
        labels: Vec<String>,
        channels: Vec<Vec<f64>>,
    ) -> Recording {
        let mut h = Sha256::new();
        h.update(sample_rate.to_le_bytes());
        for (l, c) in labels.iter().zip(&channels) {
            h.update(l.as_bytes());
            h.update([0u8]);
            for v in c {
                h.update(v.to_le_bytes());
            }
        }
        let sha256 = crate::util::hex(&h.finalize());
        Recording {
            file: file.to_string(),
            sha256,
            sample_rate,
            labels,
            channels,
            units: Vec::new(),
            notes: Vec::new(),
        }
    }

    /// Number of samples per channel.
    pub fn len(&self) -> usize {
        self.channels.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Samples of the channel with this label, if exactly one has it.
    pub fn channel(&self, label: &str) -> Option<&[f64]> {
        let mut it = self
            .labels
            .iter()
            .zip(&self.channels)
            .filter(|(l, _)| *l == label);
        match (it.next(), it.next()) {
            (Some((_, c)), None) => Some(c),
            _ => None,
        }
    }
}

/// Parse a C3D file's analog channels ([`super::c3d::read_analog`]).
pub fn read_c3d_bytes(file: &str, bytes: &[u8]) -> Result<Recording, ReadError> {
    let a = super::c3d::read_analog(bytes).map_err(ReadError::C3d)?;
    Ok(Recording {
        file: file.to_string(),
        sha256: sha256_hex(bytes),
        sample_rate: a.rate,
        labels: a.labels,
        channels: a.channels,
        units: a.units,
        notes: a.notes,
    })
}

/// Parse a CSV recording (see the module docs for the format).
pub fn read_csv_bytes(file: &str, bytes: &[u8]) -> Result<Recording, ReadError> {
    let err = |line: usize, msg: String| ReadError::Csv { line, msg };
    let text = std::str::from_utf8(bytes).map_err(|e| err(0, format!("not UTF-8: {e}")))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')));
    let (_, header) = lines.next().ok_or_else(|| err(1, "empty file".into()))?;
    let cols: Vec<String> = header.split(',').map(|s| s.trim().to_string()).collect();
    if cols[0] != "time_s" {
        return Err(err(
            1,
            format!("first column is {:?}, expected \"time_s\"", cols[0]),
        ));
    }
    let labels: Vec<String> = cols[1..].to_vec();
    if labels.is_empty() {
        return Err(err(1, "no channel columns after time_s".into()));
    }
    if labels.len() > MAX_CHANNELS {
        return Err(err(
            1,
            format!("{} channel columns: more than the ceiling of {MAX_CHANNELS}", labels.len()),
        ));
    }
    // Linear: a set of the labels seen (a scan of the earlier labels per label
    // was quadratic, ~31 s of CPU for a 2 MB header).
    let mut seen: HashSet<&str> = HashSet::with_capacity(labels.len());
    for (i, l) in labels.iter().enumerate() {
        if l.is_empty() {
            return Err(err(1, format!("column {} has an empty label", i + 2)));
        }
        if !seen.insert(l.as_str()) {
            return Err(err(1, format!("label {l} appears twice")));
        }
    }
    // Rows x channels within the budget: the rows are counted as they are read.
    let max_rows = MAX_RECORDING_SAMPLES / labels.len();
    let mut time = Vec::new();
    let mut line_no = Vec::new();
    let mut channels: Vec<Vec<f64>> = vec![Vec::new(); labels.len()];
    for (ln, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        if time.len() >= max_rows {
            return Err(err(
                ln,
                format!(
                    "more than {max_rows} rows of {} channels: over the ceiling of {MAX_RECORDING_SAMPLES} samples per recording",
                    labels.len()
                ),
            ));
        }
        let mut fields = line.split(',');
        let mut parse = |name: &str| -> Result<f64, ReadError> {
            let f = fields
                .next()
                .ok_or_else(|| err(ln, format!("too few fields (column {name} missing)")))?;
            f.trim()
                .parse::<f64>()
                .map_err(|_| err(ln, format!("column {name}: {:?} is not a number", f.trim())))
        };
        time.push(parse("time_s")?);
        line_no.push(ln);
        for (k, l) in labels.iter().enumerate() {
            let v = parse(l)?;
            channels[k].push(v);
        }
        if fields.next().is_some() {
            return Err(err(ln, format!("more than {} fields", labels.len() + 1)));
        }
    }
    if time.len() < 2 {
        return Err(err(2, "fewer than two samples".into()));
    }
    if let Some(i) = time.iter().position(|t| !t.is_finite()) {
        return Err(err(line_no[i], "time_s is not finite".into()));
    }
    let n = time.len();
    let dt = (time[n - 1] - time[0]) / (n - 1) as f64;
    if dt.is_nan() || dt <= 0.0 {
        return Err(err(line_no[0], "time_s does not increase".into()));
    }
    for i in 1..n {
        let step = time[i] - time[i - 1];
        if (step - dt).abs() > CSV_TIME_STEP_TOLERANCE * dt {
            return Err(err(
                line_no[i],
                format!("time_s is not uniform: step {step} s where the mean step is {dt} s"),
            ));
        }
    }
    Ok(Recording {
        file: file.to_string(),
        sha256: sha256_hex(bytes),
        sample_rate: 1.0 / dt,
        labels,
        channels,
        units: Vec::new(),
        notes: Vec::new(),
    })
}

/// Choose the reader by extension (`.c3d` or `.csv`, any case).
pub fn read_recording_bytes(file: &str, bytes: &[u8]) -> Result<Recording, ReadError> {
    let lower = file.to_ascii_lowercase();
    if lower.ends_with(".c3d") {
        read_c3d_bytes(file, bytes)
    } else if lower.ends_with(".csv") {
        read_csv_bytes(file, bytes)
    } else {
        Err(ReadError::C3d(
            "unknown file type (expected .c3d or .csv)".into(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_reads_and_derives_rate() {
        let csv = "time_s, EMG1 ,Fx\n0.000,1e-4,0\n0.001,-2e-4,1.5\n0.002,3e-4,3\n";
        let r = read_csv_bytes("a.csv", csv.as_bytes()).unwrap();
        assert_eq!(r.labels, vec!["EMG1", "Fx"]);
        assert!((r.sample_rate - 1000.0).abs() < 1e-6);
        assert_eq!(r.channel("Fx").unwrap(), &[0.0, 1.5, 3.0]);
        assert_eq!(r.sha256, sha256_hex(csv.as_bytes()));
        assert_eq!(r.sha256.len(), 64);
    }

    #[test]
    fn csv_refusals() {
        let bad = [
            ("t,EMG1\n0,1\n1,2\n", 1),
            (
                "time_s,EMG1\n0,1\n0.001,2\n0.002,3\n\n0.0035,4\n0.0045,5\n",
                3,
            ),
            ("time_s,EMG1\n0,1\n\n0.001,2\n0.002,y\n", 5),
            ("time_s,EMG1\n0,1\n0.001,x\n", 3),
            ("time_s,EMG1\n0,1\n0.001\n", 3),
            ("time_s,EMG1\n0,1\n0.001,1,2\n", 3),
            ("time_s,EMG1,EMG1\n0,1,1\n0.001,1,2\n", 1),
            ("time_s,EMG1\n0,1\n", 2),
        ];
        for (text, line) in bad {
            match read_csv_bytes("b.csv", text.as_bytes()) {
                Err(ReadError::Csv { line: l, .. }) => assert_eq!(l, line, "{text:?}"),
                other => panic!("{text:?}: {other:?}"),
            }
        }
        // "nan" parses; the non-finite check comes later and names the channel.
        assert!(read_csv_bytes("c.csv", b"time_s,EMG1\n0,nan\n0.001,1\n").is_ok());
    }

    /// Issue 11, finding 5: the duplicate-label check scanned the earlier labels
    /// for each label (a 2 MB header cost ~31 s of CPU). Now a set, and the
    /// column count has a ceiling that is checked first.
    #[test]
    fn a_2_mb_csv_header_is_refused_at_once() {
        let mut text = String::from("time_s");
        for k in 0..300_000 {
            text.push_str(&format!(",c{k}"));
        }
        assert!(text.len() > 2_000_000);
        text.push_str("\n0,1\n");
        let t = std::time::Instant::now();
        match read_csv_bytes("big.csv", text.as_bytes()) {
            Err(ReadError::Csv { line: 1, msg }) => assert!(msg.contains("ceiling of 1024"), "{msg}"),
            other => panic!("{other:?}"),
        }
        assert!(t.elapsed().as_secs_f64() < 2.0, "{:?}", t.elapsed());
        // Within the ceiling, the duplicate is still found, in linear time.
        let labels: Vec<String> = (0..MAX_CHANNELS).map(|k| format!("{k:0>2000}")).collect();
        let mut text = format!("time_s,{}", labels.join(","));
        text.push_str(&format!(",{}\n", labels[3]));
        match read_csv_bytes("dup.csv", text.as_bytes()) {
            Err(ReadError::Csv { line: 1, msg }) => assert!(msg.contains("ceiling"), "{msg}"),
            other => panic!("{other:?}"),
        }
        let text = format!("time_s,{},{}\n0,1,1\n", labels[..10].join(","), labels[3]);
        match read_csv_bytes("dup.csv", text.as_bytes()) {
            Err(ReadError::Csv { line: 1, msg }) => assert!(msg.contains("appears twice"), "{msg}"),
            other => panic!("{other:?}"),
        }
    }

    /// Rows x channels: the reader stops at the ceiling, naming the line.
    #[test]
    fn csv_rows_times_channels_have_a_ceiling() {
        let nch = MAX_CHANNELS;
        let rows = MAX_RECORDING_SAMPLES / nch + 1;
        let mut text = String::from("time_s");
        for k in 0..nch {
            text.push_str(&format!(",c{k}"));
        }
        text.push('\n');
        let row = ",0".repeat(nch);
        for i in 0..rows {
            text.push_str(&format!("{i}{row}\n"));
        }
        match read_csv_bytes("rows.csv", text.as_bytes()) {
            Err(ReadError::Csv { line, msg }) => {
                assert_eq!(line, rows + 1, "{msg}");
                assert!(msg.contains("ceiling of 8388608 samples"), "{msg}");
            }
            other => panic!("{:?}", other.map(|r| r.len())),
        }
    }

    #[test]
    fn garbage_is_not_a_c3d() {
        assert!(read_c3d_bytes("x.c3d", &[0u8; 100]).is_err());
        assert!(read_c3d_bytes("x.c3d", &[7u8; 3000]).is_err());
    }
}
