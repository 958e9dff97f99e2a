//! legforce's C3D reader: the analog channels of a C3D file, as the standard
//! (c3d.org, "The C3D File Format User Guide") defines them.
//!
//! [`super::c3d_check::parse`] reads the header and the parameter section and
//! checks every declared size first. Then, per channel `c`:
//!
//! `value = (stored - ANALOG:OFFSET[c]) x ANALOG:SCALE[c] x ANALOG:GEN_SCALE`
//!
//! for integer and floating-point files alike (processor types Intel, DEC and
//! MIPS), where `stored` is the 16-bit word, signed, or unsigned when
//! `ANALOG:FORMAT` is `UNSIGNED`, or the 32-bit float. `ANALOG:OFFSET` is
//! signed, or unsigned (0 to 65535) when `ANALOG:FORMAT` is `UNSIGNED`; where
//! `ANALOG:FORMAT` is absent the standard says 16-bit data may be unsigned: a
//! negative offset of a channel whose stored values are all whole numbers
//! from 0 to 65535 (offset-binary words, written as floats) is read as
//! unsigned, and a note says so.
//!
//! What legforce needs, and refuses the file without (the message names the
//! parameter and says why): `ANALOG:USED` (or header words 3 and 10),
//! `ANALOG:LABELS` (the manifest maps channels by label), `ANALOG:SCALE`,
//! `ANALOG:OFFSET` and `ANALOG:GEN_SCALE` (the physical value), `ANALOG:RATE`
//! (or the header's frame rate x samples per frame: the filter and the hold
//! window are in seconds). Parameters with more than 255 channels continue in
//! `LABELS2`, `SCALE2`, ... Any numeric type is read for any numeric
//! parameter (a byte, a 16-bit integer or a float). `ANALOG:UNITS` is read
//! where present (the EMG stage checks it). Nothing else is consulted: no
//! other group (`POINT` beyond the frame layout, `FORCE_PLATFORM`, `EVENT`,
//! ...) can make a file unreadable.

use super::c3d_check::{parse, Kind, Section};

/// The analog channels of a C3D file.
#[derive(Debug, Clone, PartialEq)]
pub struct C3dAnalog {
    /// `ANALOG:LABELS`, padding removed.
    pub labels: Vec<String>,
    /// `ANALOG:UNITS` per channel; empty strings where the file gives none.
    pub units: Vec<String>,
    /// Analog sample rate, Hz.
    pub rate: f64,
    /// Channel-major physical values.
    pub channels: Vec<Vec<f64>>,
    /// What the reader assumed (e.g. an offset read as unsigned).
    pub notes: Vec<String>,
}

/// `NAME`, then `NAME2`, `NAME3`, ... while fewer than `n` entries were found.
fn continued<T>(s: &Section, name: &str, n: usize, get: &dyn Fn(&Section, &super::c3d_check::Param) -> Option<Vec<T>>) -> Result<Option<Vec<T>>, String> {
    let mut out: Option<Vec<T>> = None;
    for k in 1..=8 {
        let pname = if k == 1 { name.to_string() } else { format!("{name}{k}") };
        let Some(p) = s.get("ANALOG", &pname) else { break };
        let v = get(s, p).ok_or_else(|| {
            format!("ANALOG:{pname} is {}, not {}", kind_name(p.kind), if p.kind == Kind::Char { "numbers" } else { "text" })
        })?;
        out.get_or_insert_with(Vec::new).extend(v);
        if out.as_ref().is_some_and(|o| o.len() >= n) {
            break;
        }
    }
    Ok(out)
}

fn kind_name(k: Kind) -> &'static str {
    match k {
        Kind::Char => "text",
        Kind::Byte => "bytes",
        Kind::Int => "integers",
        Kind::Float => "floats",
    }
}

fn strings(s: &Section, p: &super::c3d_check::Param) -> Option<Vec<String>> {
    s.strings(p)
}

/// A per-channel parameter legforce needs: exactly `n` values (more are cut).
fn per_channel<T: Clone>(v: Option<Vec<T>>, name: &str, n: usize, why: &str) -> Result<Vec<T>, String> {
    match v {
        None => Err(format!("ANALOG:{name} is missing: {why}")),
        Some(v) if v.len() < n => Err(format!(
            "ANALOG:{name} has {} entries for the {n} channels of ANALOG:USED: {why}",
            v.len()
        )),
        Some(mut v) => {
            v.truncate(n);
            Ok(v)
        }
    }
}

/// Read the analog channels of a C3D file (see the module docs).
pub fn read_analog(bytes: &[u8]) -> Result<C3dAnalog, String> {
    let (lay, s) = parse(bytes)?;
    let n = lay.analog_channels;
    let mut notes = Vec::new();

    let labels = per_channel(
        continued(&s, "LABELS", n, &strings)?,
        "LABELS",
        n,
        "legforce finds the EMG and force channels by their labels",
    )?;
    let units = match continued(&s, "UNITS", n, &strings)? {
        Some(mut u) => {
            u.resize(n, String::new());
            u
        }
        None => vec![String::new(); n],
    };
    let format = match s.get("ANALOG", "FORMAT") {
        None => None,
        Some(p) => {
            let v = s.strings(p).ok_or_else(|| format!("ANALOG:FORMAT is {}, not text", kind_name(p.kind)))?;
            let f = v.concat().trim().to_ascii_uppercase();
            match f.as_str() {
                "" => None,
                "SIGNED" => Some(false),
                "UNSIGNED" => Some(true),
                _ => {
                    return Err(format!(
                        "ANALOG:FORMAT is {f:?}, neither SIGNED nor UNSIGNED: legforce needs it to decode the samples"
                    ))
                }
            }
        }
    };
    let unsigned = format == Some(true);
    let why_scale = "legforce needs each channel's scale and offset to turn stored values into physical units";
    let scale = per_channel(continued(&s, "SCALE", n, &|s, p| s.numbers(p))?, "SCALE", n, why_scale)?;
    let offset_get = |s: &Section, p: &super::c3d_check::Param| if unsigned { s.unsigned_numbers(p) } else { s.numbers(p) };
    let mut offset = per_channel(continued(&s, "OFFSET", n, &offset_get)?, "OFFSET", n, why_scale)?;
    let gen_scale = match s.get("ANALOG", "GEN_SCALE") {
        None => return Err(format!("ANALOG:GEN_SCALE is missing: {why_scale}")),
        Some(p) => *s
            .numbers(p)
            .ok_or_else(|| "ANALOG:GEN_SCALE is text, not a number".to_string())?
            .first()
            .ok_or_else(|| "ANALOG:GEN_SCALE holds no value".to_string())?,
    };
    for (name, v) in [("SCALE", &scale), ("OFFSET", &offset)] {
        if let Some(c) = v.iter().position(|x| !x.is_finite()) {
            return Err(format!("ANALOG:{name} of channel {} is {}: not a finite number", labels[c], v[c]));
        }
    }
    if !gen_scale.is_finite() {
        return Err(format!("ANALOG:GEN_SCALE is {gen_scale}: not a finite number"));
    }

    let spc = lay.samples_per_channel_per_frame;
    let rate_param = match s.get("ANALOG", "RATE") {
        Some(p) => s.numbers(p).and_then(|v| v.first().copied()),
        None => None,
    };
    let rate = match rate_param {
        Some(r) if r.is_finite() && r > 0.0 => r,
        _ => {
            let h = &bytes[..512];
            let p = lay.processor;
            let frame_rate = p.f32([h[20], h[21], h[22], h[23]]) as f64;
            if frame_rate.is_finite() && frame_rate > 0.0 {
                notes.push(format!(
                    "ANALOG:RATE is {}; the analog rate is the header's frame rate {frame_rate} Hz x {spc} samples per frame",
                    rate_param.map_or("missing".to_string(), |r| r.to_string())
                ));
                frame_rate * spc as f64
            } else {
                return Err(format!(
                    "ANALOG:RATE is {} and the header's frame rate (words 11-12) is {frame_rate}: legforce needs the sample rate (the filter and the hold window are in seconds)",
                    rate_param.map_or("missing".to_string(), |r| r.to_string())
                ));
            }
        }
    };

    // The stored values, channel by channel.
    let p = lay.processor;
    let sample_bytes = if lay.float_data { 4 } else { 2 };
    let point_bytes = lay.points * if lay.float_data { 16 } else { 8 };
    let mut stored: Vec<Vec<f64>> = (0..n).map(|_| Vec::with_capacity(lay.samples_per_channel)).collect();
    for f in 0..lay.frames {
        let base = lay.data_start + f * lay.bytes_per_frame + point_bytes;
        for k in 0..spc * n {
            let at = base + k * sample_bytes;
            let b = &bytes[at..at + sample_bytes];
            let v = if lay.float_data {
                p.f32([b[0], b[1], b[2], b[3]]) as f64
            } else if unsigned {
                p.u16([b[0], b[1]]) as f64
            } else {
                p.i16([b[0], b[1]]) as f64
            };
            stored[k % n].push(v);
        }
    }
    if format.is_none() {
        let mut fixed = Vec::new();
        for (c, x) in stored.iter().enumerate() {
            if offset[c] < 0.0 && x.iter().all(|&v| (0.0..=65535.0).contains(&v) && v.fract() == 0.0) {
                fixed.push(format!("{} ({} read as {})", labels[c], offset[c], offset[c] + 65536.0));
                offset[c] += 65536.0;
            }
        }
        if !fixed.is_empty() {
            notes.push(format!(
                "ANALOG:OFFSET read as unsigned for {}: ANALOG:FORMAT is absent and these channels hold unsigned 16-bit values",
                fixed.join(", ")
            ));
        }
    }
    let channels = stored
        .into_iter()
        .enumerate()
        .map(|(c, x)| {
            let (o, g) = (offset[c], scale[c] * gen_scale);
            x.into_iter().map(|v| (v - o) * g).collect()
        })
        .collect();
    Ok(C3dAnalog { labels, units, rate, channels, notes })
}
