//! The C3D file's header and parameter section, read and checked before any
//! sample is decoded.
//!
//! legforce reads C3D itself ([`super::c3d`]): the header, the parameter
//! section and the analog samples of the data section (points are skipped,
//! never decoded). Everything it allocates is sized from counts a file
//! declares, so [`check`] computes those sizes first and refuses the file
//! unless
//!
//! * the parameter section is at most [`C3D_MAX_PARAMETER_BLOCKS`] blocks and
//!   holds at most [`C3D_MAX_PARAMETERS`] groups and parameters, and every
//!   group and parameter lies inside it;
//! * `ANALOG:USED` (any numeric type; the header's word 3 / word 10 where the
//!   parameter is absent) is 1 to [`super::io::MAX_CHANNELS`], and the
//!   header's analog samples per frame (word 3) equal `ANALOG:USED` x the
//!   samples per channel per frame (word 10, at least 1): the two together
//!   define where each sample lies in a frame;
//! * the frames the file declares (see [`C3dLayout::frames_from`]) times the
//!   bytes of one frame fit in the data bytes the file has;
//! * the analog values those frames hold are at most
//!   [`super::io::MAX_RECORDING_SAMPLES`].
//!
//! So what the reader allocates is bounded by the file's size and by the
//! ceilings, whatever the file declares. The messages name the header word or
//! the parameter and give the numbers.
//!
//! The C3D layout (c3d.org, "The C3D File Format User Guide"): 512-byte
//! blocks; block 1 is the header, 16-bit words: word 1 byte 1 = first block of
//! the parameter section, word 2 = points per frame, word 3 = analog
//! measurements per frame (all channels), words 4-5 = first and last frame,
//! words 7-8 = scale factor (negative: floating-point data), word 9 = first
//! block of the data, word 10 = analog samples per channel per frame, words
//! 11-12 = frame rate. The parameter section's first block has the processor
//! type in byte 4 (84 Intel, 85 DEC, 86 SGI/MIPS); groups and parameters
//! follow from byte 5, each with a signed name length (negative: locked), a
//! signed group id (negative: a group; positive: a parameter of that group),
//! the name, a 16-bit offset to the next entry (0: the last), then for a
//! parameter its type (-1 character, 1 byte, 2 16-bit integer, 4 float),
//! dimensions and data.

use super::io::{MAX_CHANNELS, MAX_RECORDING_SAMPLES};

/// Most 512-byte blocks in the parameter section (256 KiB). The public files
/// in `../shared/c3d` use at most 50 blocks.
pub const C3D_MAX_PARAMETER_BLOCKS: usize = 512;
/// Most groups plus parameters in the parameter section.
pub const C3D_MAX_PARAMETERS: usize = 8192;
/// Most point samples (frames x points) a file may declare. Points are
/// skipped, not decoded; the ceiling keeps the frame arithmetic far from
/// overflow and refuses absurd headers early.
pub const C3D_MAX_POINT_SAMPLES: usize = 64 * 1024 * 1024;

/// What the header and parameters declare, after the checks.
#[derive(Debug, Clone, PartialEq)]
pub struct C3dLayout {
    /// Points per frame (header word 2).
    pub points: usize,
    /// Analog channels (`ANALOG:USED`).
    pub analog_channels: usize,
    /// Analog samples per channel per frame (header word 10).
    pub samples_per_channel_per_frame: usize,
    /// Frames read.
    pub frames: usize,
    /// Where `frames` comes from (header words 4-5, or for more than 65535
    /// frames `POINT:FRAMES`, `POINT:LONG_FRAMES` or `TRIAL:ACTUAL_*_FIELD`).
    pub frames_from: String,
    /// Bytes of one frame in the data section.
    pub bytes_per_frame: usize,
    /// Bytes from the data start block to the end of the file.
    pub data_bytes: usize,
    /// Samples per channel (frames x samples per channel per frame).
    pub samples_per_channel: usize,
    /// Floating-point data (header words 7-8 negative).
    pub float_data: bool,
    pub processor: Processor,
    /// Byte offset of the data section in the file.
    pub data_start: usize,
}

/// The processor type of parameter byte 4: how numbers are stored.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Processor {
    /// Little-endian integers, IEEE floats (84).
    Intel,
    /// Little-endian integers, VAX F floats (85).
    Dec,
    /// Big-endian integers and IEEE floats (86; SGI).
    Mips,
}

impl Processor {
    pub fn u16(self, b: [u8; 2]) -> u16 {
        match self {
            Processor::Mips => u16::from_be_bytes(b),
            _ => u16::from_le_bytes(b),
        }
    }
    pub fn i16(self, b: [u8; 2]) -> i16 {
        self.u16(b) as i16
    }
    /// DEC stores VAX F floats: the 16-bit halves of the IEEE layout swapped
    /// and an exponent bias of 128 with the hidden bit at 0.5, i.e. 4 times
    /// the IEEE value of the swapped bytes.
    pub fn f32(self, b: [u8; 4]) -> f32 {
        match self {
            Processor::Intel => f32::from_le_bytes(b),
            Processor::Mips => f32::from_be_bytes(b),
            Processor::Dec => f32::from_le_bytes([b[2], b[3], b[0], b[1]]) / 4.0,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Processor::Intel => "Intel",
            Processor::Dec => "DEC",
            Processor::Mips => "MIPS",
        }
    }
}

/// A parameter's storage type.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Kind {
    Char,
    Byte,
    Int,
    Float,
}

impl Kind {
    fn size(self) -> usize {
        match self {
            Kind::Char | Kind::Byte => 1,
            Kind::Int => 2,
            Kind::Float => 4,
        }
    }
}

/// One parameter of the parameter section: where its data is.
#[derive(Debug, Clone)]
pub struct Param {
    group_id: i8,
    /// Upper case, as the standard writes names (compared case-blind).
    name: String,
    pub kind: Kind,
    pub dims: Vec<usize>,
    data: std::ops::Range<usize>,
}

/// The parameter section, walked and bounds-checked.
pub struct Section<'a> {
    bytes: &'a [u8],
    processor: Processor,
    /// (id, upper-case name) of each group.
    groups: Vec<(i8, String)>,
    params: Vec<Param>,
}

fn range(b: &[u8], start: usize, len: usize, what: &dyn Fn() -> String) -> Result<std::ops::Range<usize>, String> {
    match start.checked_add(len) {
        Some(end) if end <= b.len() => Ok(start..end),
        _ => Err(format!("{} runs past the end of the parameter section", what())),
    }
}

impl<'a> Section<'a> {
    /// Walk the groups and parameters, checking every index.
    pub fn parse(bytes: &'a [u8], processor: Processor) -> Result<Section<'a>, String> {
        let mut s = Section { bytes, processor, groups: Vec::new(), params: Vec::new() };
        let b = bytes;
        let mut index = 4usize;
        while index + 2 <= b.len() {
            let nchars = b[index] as i8;
            let gid = b[index + 1] as i8;
            // A zero name length or group id ends the section.
            if nchars == 0 || gid == 0 {
                break;
            }
            if s.groups.len() + s.params.len() >= C3D_MAX_PARAMETERS {
                return Err(format!(
                    "the parameter section holds more than {C3D_MAX_PARAMETERS} groups and parameters (the ceiling)"
                ));
            }
            let n = nchars.unsigned_abs() as usize;
            let at = 512 + index;
            let name_r = range(b, index + 2, n, &|| format!("the name at parameter byte {at}"))?;
            let name = String::from_utf8_lossy(&b[name_r.clone()]).trim().to_ascii_uppercase();
            let off_pos = name_r.end;
            let off = range(b, off_pos, 2, &|| format!("the entry {name}"))?;
            let next = s.processor.u16([b[off.start], b[off.start + 1]]) as usize;
            let mut i = off.end;
            if gid < 0 {
                let dlen = *b.get(i).ok_or_else(|| format!("group {name} runs past the end of the parameter section"))? as usize;
                range(b, i + 1, dlen, &|| format!("group {name}'s description"))?;
                s.groups.push((gid.wrapping_neg(), name));
            } else {
                let what = || format!("parameter {name}");
                let kind_byte = *b.get(i).ok_or_else(|| format!("{} runs past the end of the parameter section", what()))? as i8;
                let kind = match kind_byte {
                    -1 => Kind::Char,
                    1 => Kind::Byte,
                    2 => Kind::Int,
                    4 => Kind::Float,
                    k => {
                        return Err(format!("parameter {name} has type {k}: not a C3D type (-1 character, 1 byte, 2 integer, 4 float)"))
                    }
                };
                let ndims = *b.get(i + 1).ok_or_else(|| format!("{} runs past the end of the parameter section", what()))? as usize;
                let d = range(b, i + 2, ndims, &what)?;
                let dims: Vec<usize> = b[d.clone()].iter().map(|&x| x as usize).collect();
                // At most 255^7 x 4 bytes: checked against the section's size below.
                let len = dims
                    .iter()
                    .try_fold(kind.size(), |acc, &x| acc.checked_mul(x))
                    .filter(|&l| l <= b.len())
                    .ok_or_else(|| format!("parameter {name}'s dimensions {dims:?} exceed the parameter section"))?;
                let data = range(b, d.end, len, &what)?;
                i = data.end;
                let dlen = *b.get(i).ok_or_else(|| format!("{} runs past the end of the parameter section", what()))? as usize;
                range(b, i + 1, dlen, &|| format!("parameter {name}'s description"))?;
                s.params.push(Param { group_id: gid, name, kind, dims, data });
            }
            if next == 0 {
                break;
            }
            index = off_pos + next;
        }
        Ok(s)
    }

    pub fn processor(&self) -> Processor {
        self.processor
    }

    /// The parameter `GROUP:NAME` (the last one given, if a file repeats it).
    pub fn get(&self, group: &str, name: &str) -> Option<&Param> {
        let ids: Vec<i8> = self.groups.iter().filter(|(_, n)| n == group).map(|(i, _)| *i).collect();
        self.params.iter().rev().find(|p| p.name == name && ids.contains(&p.group_id))
    }

    /// Whether a group of this name exists.
    pub fn has_group(&self, group: &str) -> bool {
        self.groups.iter().any(|(_, n)| n == group)
    }

    fn raw(&self, p: &Param) -> &[u8] {
        &self.bytes[p.data.clone()]
    }

    /// The values of a numeric parameter as numbers, whatever its type: bytes
    /// unsigned, integers signed 16-bit, floats in the processor's format.
    /// `None` for character data.
    pub fn numbers(&self, p: &Param) -> Option<Vec<f64>> {
        let d = self.raw(p);
        match p.kind {
            Kind::Char => None,
            Kind::Byte => Some(d.iter().map(|&x| x as f64).collect()),
            Kind::Int => Some(d.chunks_exact(2).map(|c| self.processor.i16([c[0], c[1]]) as f64).collect()),
            Kind::Float => {
                Some(d.chunks_exact(4).map(|c| self.processor.f32([c[0], c[1], c[2], c[3]]) as f64).collect())
            }
        }
    }

    /// As [`Section::numbers`], with 16-bit integers unsigned (counts, and
    /// words of the UNSIGNED analog format).
    pub fn unsigned_numbers(&self, p: &Param) -> Option<Vec<f64>> {
        if p.kind == Kind::Int {
            let d = self.raw(p);
            return Some(d.chunks_exact(2).map(|c| self.processor.u16([c[0], c[1]]) as f64).collect());
        }
        self.numbers(p)
    }

    /// The strings of a character parameter: the first dimension is the
    /// length of each, the others count them (trailing spaces and NULs removed).
    pub fn strings(&self, p: &Param) -> Option<Vec<String>> {
        if p.kind != Kind::Char {
            return None;
        }
        let d = self.raw(p);
        let width = p.dims.first().copied().unwrap_or(1);
        if width == 0 {
            return Some(Vec::new());
        }
        Some(
            d.chunks(width)
                .map(|c| String::from_utf8_lossy(c).trim_end_matches([' ', '\0']).trim_start().to_string())
                .collect(),
        )
    }

    /// A count (`ANALOG:USED`, `POINT:FRAMES`, ...): the first value of a
    /// numeric parameter of any type, integers read unsigned; a float must be
    /// a whole non-negative number. `Ok(None)` when the parameter is absent.
    pub fn count(&self, group: &str, name: &str) -> Result<Option<usize>, String> {
        let Some(p) = self.get(group, name) else { return Ok(None) };
        let v = self
            .unsigned_numbers(p)
            .ok_or_else(|| format!("{group}:{name} is text, not a number"))?;
        let x = *v.first().ok_or_else(|| format!("{group}:{name} holds no value"))?;
        if !(x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x < 1e15) {
            return Err(format!("{group}:{name} is {x}: not a whole number of at least 0"));
        }
        Ok(Some(x as usize))
    }
}

/// Header word `w` (1-based).
fn word(h: &[u8], p: Processor, w: usize) -> u16 {
    p.u16([h[2 * w - 2], h[2 * w - 1]])
}

/// Check the header and parameter counts of a C3D file against its size and
/// the ceilings (see the module docs). `Err` is the reason, naming the field.
pub fn check(bytes: &[u8]) -> Result<C3dLayout, String> {
    parse(bytes).map(|(layout, _)| layout)
}

/// [`check`], also giving the parameter section.
pub fn parse(bytes: &[u8]) -> Result<(C3dLayout, Section<'_>), String> {
    let len = bytes.len();
    if len < 512 {
        return Err(format!("{len} bytes: shorter than the 512-byte header"));
    }
    let h = &bytes[..512];
    let pblock = h[0] as usize;
    if pblock < 2 {
        return Err(format!("header word 1 puts the parameter section at block {pblock}; it must be 2 or later"));
    }
    if len < 512 * pblock {
        return Err(format!("header word 1 puts the parameter section at block {pblock}, but the file has {len} bytes"));
    }
    let processor = match bytes[512 * (pblock - 1) + 3] {
        0x54 => Processor::Intel,
        0x55 => Processor::Dec,
        0x56 => Processor::Mips,
        p => return Err(format!("parameter section byte 4 is {p}: not a processor type (84 Intel, 85 DEC, 86 MIPS)")),
    };
    let w = |n| word(h, processor, n);
    let dblock = w(9) as usize;
    if dblock <= pblock {
        return Err(format!("header word 9 puts the data at block {dblock}, not after the parameter section (block {pblock})"));
    }
    let pblocks = dblock - pblock;
    if pblocks > C3D_MAX_PARAMETER_BLOCKS {
        return Err(format!(
            "header word 9 puts the data at block {dblock}: a parameter section of {pblocks} blocks, more than the ceiling of {C3D_MAX_PARAMETER_BLOCKS}"
        ));
    }
    if len < 512 * (dblock - 1) {
        return Err(format!("header word 9 puts the data at block {dblock}, but the file has {len} bytes"));
    }
    let section = Section::parse(&bytes[512 * (pblock - 1)..512 * (dblock - 1)], processor)?;
    let data_start = 512 * (dblock - 1);
    let data_bytes = len - data_start;

    let points = w(2) as usize;
    let spf = w(3) as usize;
    let (first, last) = (w(4) as usize, w(5) as usize);
    let scale = processor.f32([h[12], h[13], h[14], h[15]]);
    let float_data = scale < 0.0;
    let spc = w(10) as usize;

    // ANALOG:USED in any numeric type; where absent, as the standard defines
    // it from the header (word 3 / word 10).
    let used = match section.count("ANALOG", "USED")? {
        Some(u) => u,
        None if spc > 0 => spf / spc,
        None => 0,
    };
    if used == 0 {
        return Err(
            "ANALOG:USED is 0: the file holds no analog channels, and legforce reads its EMG and force from analog channels"
                .into(),
        );
    }
    if used > MAX_CHANNELS {
        return Err(format!("ANALOG:USED is {used}: more than the ceiling of {MAX_CHANNELS} channels"));
    }
    if spc == 0 || spf != used * spc {
        return Err(format!(
            "header word 3 declares {spf} analog samples per frame, but ANALOG:USED {used} x {spc} samples per channel per frame (word 10) = {}: the two must agree to locate the samples in a frame",
            used * spc
        ));
    }
    let (point_bytes, sample_bytes) = if float_data { (16, 4) } else { (8, 2) };
    let bytes_per_frame = points * point_bytes + spf * sample_bytes;

    // Frames: the header's range; beyond 65535 frames (a saturated header)
    // the parameters that can count them.
    let header_frames = if last >= first { last - first + 1 } else { 0 };
    let mut frames = header_frames;
    let mut frames_from = format!("the header (words 4-5: first frame {first}, last {last})");
    if last == 65535 || header_frames == 0 {
        let mut long = Vec::new();
        if let Some(n) = section.count("POINT", "FRAMES")? {
            long.push((n, "POINT:FRAMES".to_string()));
        }
        if let Some(n) = section.count("POINT", "LONG_FRAMES")? {
            long.push((n, "POINT:LONG_FRAMES".to_string()));
        }
        let field = |name: &str| -> Option<usize> {
            let p = section.get("TRIAL", name)?;
            let v = section.unsigned_numbers(p)?;
            // c3d.org: low word + high word x 65535.
            (v.len() >= 2).then(|| v[0] as usize + v[1] as usize * 65535)
        };
        if let (Some(s), Some(e)) = (field("ACTUAL_START_FIELD"), field("ACTUAL_END_FIELD")) {
            if e >= s {
                long.push((e - s + 1, format!("TRIAL:ACTUAL_START_FIELD {s} to ACTUAL_END_FIELD {e}")));
            }
        }
        if let Some((n, from)) = long.into_iter().max_by_key(|(n, _)| *n) {
            if n > frames {
                frames = n;
                frames_from = from;
            }
        }
    }
    let point_samples = frames.saturating_mul(points);
    let declared = frames.checked_mul(bytes_per_frame);
    if point_samples > C3D_MAX_POINT_SAMPLES || declared.is_none_or(|d| d > data_bytes) {
        // "header declares N frames (words 4-5: ...)" or "POINT:FRAMES declares N frames".
        let who = match frames_from.strip_prefix("the header ") {
            Some(words) => format!("header declares {frames} frames {words}"),
            None => format!("{frames_from} declares {frames} frames"),
        };
        return Err(format!(
            "{who} x ({points} points (word 2) x {point_bytes} bytes + {spf} analog samples (word 3) x {sample_bytes} bytes) = {} bytes, but the file has {data_bytes} bytes of data{}",
            declared.map_or("more than 2^64".to_string(), |d| d.to_string()),
            if point_samples > C3D_MAX_POINT_SAMPLES {
                format!(" (and the ceiling is {C3D_MAX_POINT_SAMPLES} point samples)")
            } else {
                String::new()
            }
        ));
    }
    let samples_per_channel = frames * spc;
    if samples_per_channel.saturating_mul(used) > MAX_RECORDING_SAMPLES {
        return Err(format!(
            "{frames} frames x {used} analog channels x {spc} samples = {} analog samples, more than the ceiling of {MAX_RECORDING_SAMPLES}",
            samples_per_channel * used
        ));
    }
    if samples_per_channel == 0 {
        return Err(format!("{frames_from}: no frames, so no analog samples"));
    }
    Ok((
        C3dLayout {
            points,
            analog_channels: used,
            samples_per_channel_per_frame: spc,
            frames,
            frames_from,
            bytes_per_frame,
            data_bytes,
            samples_per_channel,
            float_data,
            processor,
            data_start,
        },
        section,
    ))
}
