//! Issue 11, finding 1: C3D files whose header or parameter counts declare far
//! more data than they hold. `c3dio` 0.8 (the reader legforce used until issue
//! 16) sized its buffers from those counts: a few-KB file made it allocate
//! tens of GB, and the failed allocation aborted the process (CLI exit 134,
//! the server gone). legforce's own reader sizes everything from the checked
//! layout.
//!
//! Each reproducer is built here from a minimal valid file and refused by
//! `emg::c3d_check::check` before any allocation, with a message naming the
//! header word or parameter. `cli_survives_every_reproducer_under_a_memory_cap`
//! replays them through `legforce emg process` with a 1 GiB address-space
//! limit: before the checks each of them aborted it.
use legforce::emg::c3d_check::{check, C3D_MAX_PARAMETER_BLOCKS};
use legforce::emg::io::{read_c3d_bytes, MAX_RECORDING_SAMPLES};

/// A minimal Intel integer C3D file: no points, `labels.len()` analog
/// channels, `spc` samples per channel per frame, `frames` frames at 100 Hz
/// (analog rate 100 x spc). Sample k of channel c is `(k * 7 + c * 13) % 200 - 100`.
pub struct Built {
    pub bytes: Vec<u8>,
    /// Byte offsets of parameter values, for patching.
    pub point_frames_at: usize,
    pub analog_used_at: usize,
    /// Byte offset of `ANALOG:LABELS`' two dimensions.
    pub labels_dims_at: usize,
}

fn param(out: &mut Vec<u8>, group: i8, name: &str, kind: i8, dims: &[u8], data: &[u8]) -> usize {
    out.push(name.len() as u8);
    out.push(group as u8);
    out.extend(name.bytes());
    out.extend(((5 + dims.len() + data.len()) as u16).to_le_bytes());
    out.push(kind as u8);
    out.push(dims.len() as u8);
    out.extend(dims);
    let at = out.len();
    out.extend(data);
    out.push(0);
    at
}

fn group(out: &mut Vec<u8>, id: i8, name: &str) {
    out.push(name.len() as u8);
    out.push((-id) as u8);
    out.extend(name.bytes());
    out.extend(3u16.to_le_bytes());
    out.push(0);
}

fn f32s(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

fn i16s(v: &[i16]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

pub fn build(labels: &[&str], spc: u16, frames: u16) -> Built {
    build_long(labels, spc, frames as usize)
}

/// [`build`] for any number of frames: beyond 65535 the header's last frame
/// is 65535 and `POINT:LONG_FRAMES` (a float) holds the count.
pub fn build_long(labels: &[&str], spc: u16, frames: usize) -> Built {
    let n = labels.len();
    let mut p = vec![1u8, 0x50, 1, 0x54];
    group(&mut p, 1, "POINT");
    param(&mut p, 1, "USED", 2, &[], &i16s(&[0]));
    let point_frames_at = param(&mut p, 1, "FRAMES", 2, &[], &i16s(&[frames.min(65535) as u16 as i16]));
    if frames > 65535 {
        param(&mut p, 1, "LONG_FRAMES", 4, &[], &f32s(&[frames as f32]));
    }
    param(&mut p, 1, "RATE", 4, &[], &f32s(&[100.0]));
    group(&mut p, 2, "ANALOG");
    let analog_used_at = param(&mut p, 2, "USED", 2, &[], &i16s(&[n as i16]));
    let lab: Vec<u8> = labels.iter().flat_map(|l| format!("{l:<4}").into_bytes()).collect();
    let labels_dims_at = param(&mut p, 2, "LABELS", -1, &[4, n as u8], &lab) - 2;
    let units: Vec<u8> = labels.iter().flat_map(|_| *b"V   ").collect();
    param(&mut p, 2, "UNITS", -1, &[4, n as u8], &units);
    param(&mut p, 2, "SCALE", 4, &[n as u8], &f32s(&vec![0.001; n]));
    param(&mut p, 2, "OFFSET", 2, &[n as u8], &i16s(&vec![0; n]));
    param(&mut p, 2, "GEN_SCALE", 4, &[], &f32s(&[1.0]));
    param(&mut p, 2, "RATE", 4, &[], &f32s(&[100.0 * spc as f32]));
    let pblocks = p.len().div_ceil(512);
    p.resize(pblocks * 512, 0);
    p[2] = pblocks as u8;

    let spf = n as u16 * spc;
    let mut h = [0u8; 512];
    let mut word = |w: usize, v: u16| h[2 * w - 2..2 * w].copy_from_slice(&v.to_le_bytes());
    word(1, u16::from_le_bytes([2, 0x50]));
    word(2, 0);
    word(3, spf);
    word(4, 1);
    word(5, frames.min(65535) as u16);
    word(9, 2 + pblocks as u16);
    word(10, spc);
    h[12..16].copy_from_slice(&0.1f32.to_le_bytes());
    h[20..24].copy_from_slice(&100.0f32.to_le_bytes());

    let mut bytes = h.to_vec();
    let point_frames_at = point_frames_at + 512;
    let analog_used_at = analog_used_at + 512;
    let labels_dims_at = labels_dims_at + 512;
    bytes.extend(p);
    let mut k = 0usize;
    for _ in 0..frames {
        for _ in 0..spc {
            for c in 0..n {
                bytes.extend((((k * 7 + c * 13) % 200) as i16 - 100).to_le_bytes());
            }
            k += 1;
        }
    }
    let len = bytes.len().div_ceil(512).max(3 + pblocks) * 512;
    bytes.resize(len, 0);
    Built { bytes, point_frames_at, analog_used_at, labels_dims_at }
}

pub fn set_word(b: &mut [u8], w: usize, v: u16) {
    b[2 * w - 2..2 * w].copy_from_slice(&v.to_le_bytes());
}

fn refused(bytes: &[u8], parts: &[&str]) -> String {
    let msg = check(bytes).expect_err("the budget check must refuse it");
    for p in parts {
        assert!(msg.contains(p), "{msg:?} lacks {p:?}");
    }
    // And the reader refuses it with the same reason, before decoding a sample.
    match read_c3d_bytes("emg.c3d", bytes) {
        Err(legforce::emg::io::ReadError::C3d(m)) => assert_eq!(m, msg),
        other => panic!("{other:?}"),
    }
    msg
}

/// The minimal file opens with its values (the checks pass a valid file).
#[test]
fn the_minimal_file_opens() {
    let b = build(&["EMG1", "Fx"], 10, 30);
    let lay = check(&b.bytes).unwrap();
    assert_eq!((lay.analog_channels, lay.frames, lay.samples_per_channel), (2, 30, 300));
    let r = read_c3d_bytes("ok.c3d", &b.bytes).unwrap();
    assert_eq!(r.labels, ["EMG1", "Fx"]);
    assert_eq!(r.units, ["V", "V"]);
    assert_eq!(r.sample_rate, 1000.0);
    assert_eq!(r.len(), 300);
    for k in [0usize, 1, 77, 299] {
        for c in 0..2 {
            let want = (((k * 7 + c * 13) % 200) as f64 - 100.0) * 0.001f32 as f64;
            assert_eq!(r.channels[c][k], want, "sample {k} channel {c}");
        }
    }
}

/// Header words 2 and 5: 65535 points x 65535 frames. c3dio allocated the
/// points grid from the header alone: 65535 x 65535 x 24 bytes = 103 GB.
/// (Points are never decoded now, but the frames' bytes must be in the file.)
#[test]
fn header_points_and_frames_beyond_the_file_are_refused() {
    let mut b = build(&["EMG1", "Fx"], 10, 30).bytes;
    set_word(&mut b, 2, 65535);
    set_word(&mut b, 5, 65535);
    assert!(65535usize * 65535 * 24 > 100_000_000_000);
    let msg = refused(&b, &["header declares 65535 frames", "65535 points (word 2)", &format!("file has {} bytes of data", b.len() - 1024)]);
    assert!(b.len() < 5000, "a {}-byte file: {msg}", b.len());
}

/// ANALOG:USED 1000 with 65535 samples per channel per frame (word 10) and 0
/// analog samples per frame (word 3): c3dio allocated POINT:FRAMES x 65535 x
/// 1000 f64 (30000 frames: 15.7 TB) before it compared the layout.
#[test]
fn analog_layout_that_disagrees_with_the_header_is_refused() {
    let mut bb = build(&["EMG1", "Fx"], 10, 30);
    let b = &mut bb.bytes;
    set_word(b, 3, 0);
    set_word(b, 10, 65535);
    b[bb.analog_used_at..bb.analog_used_at + 2].copy_from_slice(&1000i16.to_le_bytes());
    b[bb.point_frames_at..bb.point_frames_at + 2].copy_from_slice(&30000i16.to_le_bytes());
    refused(b, &["header word 3 declares 0 analog samples per frame", "ANALOG:USED 1000 x 65535"]);
}

/// POINT:FRAMES 30000 in a file whose header says 30 frames: the header's
/// frame range defines the data (c3dio read 30000 frames and so allocated for
/// them); a parameter that disagrees with it is not a reason to refuse.
#[test]
fn point_frames_that_disagree_with_the_header_do_not_count() {
    let mut bb = build(&["EMG1", "Fx"], 10, 30);
    let at = bb.point_frames_at;
    bb.bytes[at..at + 2].copy_from_slice(&30000i16.to_le_bytes());
    let lay = check(&bb.bytes).unwrap();
    assert_eq!((lay.frames, lay.samples_per_channel), (30, 300), "{}", lay.frames_from);
    assert_eq!(read_c3d_bytes("f.c3d", &bb.bytes).unwrap().len(), 300);
}

/// More than 65535 frames: the header saturates at 65535 and
/// POINT:LONG_FRAMES counts them; the count must fit in the file.
#[test]
fn long_frames_are_read_and_must_fit_in_the_file() {
    let b = build_long(&["EMG1"], 1, 70_000);
    let lay = check(&b.bytes).unwrap();
    assert_eq!((lay.frames, lay.frames_from.as_str()), (70_000, "POINT:LONG_FRAMES"));
    let r = read_c3d_bytes("long.c3d", &b.bytes).unwrap();
    assert_eq!(r.len(), 70_000);
    // The last sample is the builder's pattern at k = 69999.
    assert_eq!(r.channels[0][69_999], ((69_999 * 7 % 200) as f64 - 100.0) * 0.001f32 as f64);
    let cut = &b.bytes[..b.bytes.len() - 4096];
    refused(cut, &["POINT:LONG_FRAMES declares 70000 frames", "but the file has"]);
}

#[test]
fn too_many_channels_are_refused() {
    let mut bb = build(&["EMG1", "Fx"], 10, 30);
    let at = bb.analog_used_at;
    bb.bytes[at..at + 2].copy_from_slice(&(-1i16).to_le_bytes());
    refused(&bb.bytes, &["ANALOG:USED is 65535", "ceiling"]);
}

#[test]
fn a_parameter_section_over_the_ceiling_is_refused() {
    let mut b = build(&["EMG1", "Fx"], 10, 30).bytes;
    let blocks = C3D_MAX_PARAMETER_BLOCKS + 3;
    b.resize((blocks + 2) * 512, 0);
    set_word(&mut b, 9, blocks as u16);
    refused(&b, &["header word 9", "ceiling of 512"]);
}

#[test]
fn truncated_and_inconsistent_sections_are_refused_without_panic() {
    let good = build(&["EMG1", "Fx"], 10, 30).bytes;
    // Every truncation point: an error, never a panic (check runs outside catch_unwind here).
    for cut in (0..good.len()).step_by(7) {
        let _ = check(&good[..cut]);
    }
    let mut b = good.clone();
    b[0] = 0;
    refused(&b, &["header word 1"]);
    let mut b = good.clone();
    b[512 + 3] = 0x99;
    refused(&b, &["processor type"]);
    let mut b = good.clone();
    set_word(&mut b, 9, 2);
    refused(&b, &["header word 9 puts the data at block 2"]);
    // A parameter whose dimensions run past the section: ANALOG:LABELS 255 x 255.
    let bb = build(&["EMG1", "Fx"], 10, 30);
    let mut b = bb.bytes.clone();
    b[bb.labels_dims_at] = 255;
    b[bb.labels_dims_at + 1] = 255;
    refused(&b, &["parameter LABELS's dimensions [255, 255] exceed the parameter section"]);
}

/// The sample ceiling: 2 channels x 10 samples x 430000 frames... is built
/// with u16 frames, so 64 channels x 10 x 13108 frames = 8.4 M samples.
#[test]
fn analog_samples_over_the_ceiling_are_refused() {
    let labels: Vec<String> = (1..=64).map(|k| format!("A{k}")).collect();
    let refs: Vec<&str> = labels.iter().map(|s| s.as_str()).collect();
    let frames = (MAX_RECORDING_SAMPLES / 640 + 1) as u16;
    let b = build(&refs, 10, frames).bytes;
    refused(&b, &["analog samples, more than the ceiling of 8388608"]);
    // One frame fewer is within it... and opens.
    let b = build(&refs, 10, frames - 1).bytes;
    assert!(check(&b).is_ok());
}

/// Before the checks every one of these aborted `legforce emg process`
/// (status 134) under this limit; now each is a one-line error, exit 1.
#[cfg(target_os = "linux")]
#[test]
fn cli_survives_every_reproducer_under_a_memory_cap() {
    use std::os::unix::process::CommandExt;
    let dir = std::env::temp_dir().join(format!("legforce-c3d-budget-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let labels = ["EMG1", "EMG2", "EMG3", "EMG4", "EMG5", "EMG6", "EMG7", "EMG8", "EMG9", "EMG10", "EMG11", "EMG12", "Fx"];
    let mut cases: Vec<(&str, Vec<u8>)> = Vec::new();
    let mut b = build(&labels, 10, 30).bytes;
    set_word(&mut b, 2, 65535);
    set_word(&mut b, 5, 65535);
    cases.push(("points.c3d", b));
    let mut bb = build(&labels, 10, 30);
    set_word(&mut bb.bytes, 3, 0);
    set_word(&mut bb.bytes, 10, 65535);
    let at = bb.analog_used_at;
    bb.bytes[at..at + 2].copy_from_slice(&1000i16.to_le_bytes());
    cases.push(("analog.c3d", bb.bytes));
    for (name, bytes) in cases {
        std::fs::write(dir.join(name), &bytes).unwrap();
        let manifest = serde_json::json!({
            "session_date": "2026-01-31",
            "channels": {"EMG1":"MG","EMG2":"LG","EMG3":"SOL","EMG4":"TA","EMG5":"RF","EMG6":"VL","EMG7":"VM","EMG8":"AL","EMG9":"BFLH","EMG10":"BFSH","EMG11":"GMED","EMG12":"GMAX","Fx":"force"},
            "recordings": [{"file": name, "test": "knee_extension", "repetition": 1}]
        });
        let mpath = dir.join(format!("{name}.json"));
        std::fs::write(&mpath, manifest.to_string()).unwrap();
        let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_legforce"));
        cmd.args(["emg", "process", "--manifest"]).arg(&mpath);
        unsafe {
            cmd.pre_exec(|| {
                let cap = libc::rlimit { rlim_cur: 1 << 30, rlim_max: 1 << 30 };
                if libc::setrlimit(libc::RLIMIT_AS, &cap) != 0 {
                    return Err(std::io::Error::last_os_error());
                }
                Ok(())
            });
        }
        let out = cmd.output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {:?} {stderr}", out.status);
        assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
        assert!(stderr.contains(name) && stderr.contains("header"), "{stderr}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
