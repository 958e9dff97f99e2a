//! legforce's C3D reader on files built here, one standard feature at a time:
//! what the standard allows opens (EMG-only files without a POINT group,
//! parameters stored as bytes, integers or floats, the UNSIGNED format, MIPS
//! byte order, no `ANALOG:RATE`), and what legforce needs but a file lacks is
//! refused naming the parameter and the reason.
use legforce::emg::io::{read_c3d_bytes, ReadError};

#[derive(Clone)]
enum V {
    Chars(usize, Vec<String>),
    Bytes(Vec<u8>),
    Ints(Vec<i16>),
    Floats(Vec<f32>),
}

struct Spec {
    big_endian: bool,
    float_data: bool,
    /// (group, params)
    groups: Vec<(&'static str, Vec<(&'static str, V)>)>,
    points: u16,
    channels: usize,
    spc: u16,
    frames: u16,
    frame_rate: f32,
    /// Stored value of channel c at sample k.
    stored: fn(usize, usize) -> f64,
}

fn u16b(x: u16, be: bool) -> [u8; 2] {
    if be { x.to_be_bytes() } else { x.to_le_bytes() }
}
fn f32b(x: f32, be: bool) -> [u8; 4] {
    if be { x.to_be_bytes() } else { x.to_le_bytes() }
}

fn build(s: &Spec) -> Vec<u8> {
    let be = s.big_endian;
    let mut p = vec![1u8, 0x50, 1, if be { 0x56 } else { 0x54 }];
    for (gi, (g, params)) in s.groups.iter().enumerate() {
        let id = gi as i8 + 1;
        p.push(g.len() as u8);
        p.push((-id) as u8);
        p.extend(g.bytes());
        p.extend(u16b(3, be));
        p.push(0);
        for (name, v) in params {
            let (kind, dims, data): (i8, Vec<u8>, Vec<u8>) = match v {
                V::Chars(w, strs) => (
                    -1,
                    if strs.len() == 1 { vec![*w as u8] } else { vec![*w as u8, strs.len() as u8] },
                    strs.iter().flat_map(|x| format!("{x:<w$}").into_bytes()).collect(),
                ),
                V::Bytes(b) => (1, vec![b.len() as u8], b.clone()),
                V::Ints(i) => (2, vec![i.len() as u8], i.iter().flat_map(|x| u16b(*x as u16, be)).collect()),
                V::Floats(f) => (4, vec![f.len() as u8], f.iter().flat_map(|x| f32b(*x, be)).collect()),
            };
            p.push(name.len() as u8);
            p.push(id as u8);
            p.extend(name.bytes());
            p.extend(u16b((5 + dims.len() + data.len()) as u16, be));
            p.push(kind as u8);
            p.push(dims.len() as u8);
            p.extend(&dims);
            p.extend(&data);
            p.push(0);
        }
    }
    let pblocks = p.len().div_ceil(512);
    p.resize(pblocks * 512, 0);
    p[2] = pblocks as u8;
    let mut h = vec![0u8; 512];
    let mut word = |w: usize, v: u16| h[2 * w - 2..2 * w].copy_from_slice(&u16b(v, be));
    word(1, u16::from_le_bytes([2, 0x50]));
    word(2, s.points);
    word(3, s.channels as u16 * s.spc);
    word(4, 1);
    word(5, s.frames);
    word(9, 2 + pblocks as u16);
    word(10, s.spc);
    h[0] = 2;
    h[1] = 0x50;
    h[12..16].copy_from_slice(&f32b(if s.float_data { -0.1 } else { 0.1 }, be));
    h[20..24].copy_from_slice(&f32b(s.frame_rate, be));
    let mut bytes = h;
    bytes.extend(p);
    let mut k = 0;
    for _ in 0..s.frames {
        for _ in 0..s.points * 4 {
            if s.float_data { bytes.extend(f32b(0.0, be)) } else { bytes.extend(u16b(0, be)) }
        }
        for _ in 0..s.spc {
            for c in 0..s.channels {
                let v = (s.stored)(c, k);
                if s.float_data {
                    bytes.extend(f32b(v as f32, be));
                } else {
                    bytes.extend(u16b(v as i64 as u16, be));
                }
            }
            k += 1;
        }
    }
    let len = bytes.len().div_ceil(512) * 512;
    bytes.resize(len, 0);
    bytes
}

fn chars(w: usize, s: &[&str]) -> V {
    V::Chars(w, s.iter().map(|x| x.to_string()).collect())
}

/// An EMG-only file: no POINT group at all, 4 channels in mV, ANALOG:USED as a byte.
fn emg_only() -> Spec {
    Spec {
        big_endian: false,
        float_data: false,
        groups: vec![(
            "ANALOG",
            vec![
                ("USED", V::Bytes(vec![4])),
                ("LABELS", chars(4, &["TA", "SOL", "RF", "Fz"])),
                ("UNITS", chars(2, &["mV", "mV", "mV", "N"])),
                ("SCALE", V::Floats(vec![0.01, 0.01, 0.02, 0.5])),
                ("OFFSET", V::Ints(vec![0, 10, -10, 0])),
                ("GEN_SCALE", V::Floats(vec![0.5])),
                ("RATE", V::Floats(vec![1000.0])),
            ],
        )],
        points: 0,
        channels: 4,
        spc: 10,
        frames: 20,
        frame_rate: 100.0,
        stored: |c, k| ((k * 13 + c * 7) % 400) as f64 - 200.0,
    }
}

fn physical(scale: f64, offset: f64, gen: f64, stored: f64) -> f64 {
    (stored - offset) * scale * gen
}

#[test]
fn an_emg_only_file_without_a_point_group_opens() {
    let s = emg_only();
    let r = read_c3d_bytes("emg.c3d", &build(&s)).unwrap();
    assert_eq!(r.labels, ["TA", "SOL", "RF", "Fz"]);
    assert_eq!(r.units, ["mV", "mV", "mV", "N"]);
    assert_eq!((r.sample_rate, r.len()), (1000.0, 200));
    let (sc, of) = ([0.01f32, 0.01, 0.02, 0.5], [0.0, 10.0, -10.0, 0.0]);
    for c in 0..4 {
        for k in [0, 1, 57, 199] {
            let want = physical(sc[c] as f64, of[c], 0.5, (s.stored)(c, k));
            assert_eq!(r.channels[c][k], want, "channel {c} sample {k}");
        }
    }
}

/// Counts and scales in whichever numeric type a writer chose; groups a
/// reader of analog channels does not need (FORCE_PLATFORM:USED as a byte,
/// an EVENT group with text where numbers are usual) change nothing.
#[test]
fn any_numeric_type_is_read_and_unneeded_groups_are_ignored() {
    let base = read_c3d_bytes("a.c3d", &build(&emg_only())).unwrap();
    let mut s = emg_only();
    s.groups[0].1[0].1 = V::Floats(vec![4.0]);
    s.groups[0].1[4].1 = V::Floats(vec![0.0, 10.0, -10.0, 0.0]);
    s.groups.push(("FORCE_PLATFORM", vec![("USED", V::Bytes(vec![2])), ("TYPE", V::Bytes(vec![2, 2]))]));
    s.groups.push(("EVENT", vec![("USED", chars(3, &["two"]))]));
    s.groups.push(("POINT", vec![("USED", V::Bytes(vec![0])), ("FRAMES", V::Floats(vec![20.0]))]));
    let r = read_c3d_bytes("b.c3d", &build(&s)).unwrap();
    assert_eq!(r.channels, base.channels);
    s.groups[0].1[0].1 = V::Ints(vec![4]);
    assert_eq!(read_c3d_bytes("c.c3d", &build(&s)).unwrap().channels, base.channels);
}

/// ANALOG:FORMAT UNSIGNED: 16-bit words and ANALOG:OFFSET are 0 to 65535
/// (offset binary: 32768 is zero).
#[test]
fn the_unsigned_format_reads_words_and_offsets_unsigned() {
    let mut s = emg_only();
    let g = &mut s.groups[0].1;
    g.push(("FORMAT", chars(8, &["UNSIGNED"])));
    g[4].1 = V::Ints(vec![32768u16 as i16, 32768u16 as i16, 40000u16 as i16, 0]);
    s.stored = |c, k| if c == 3 { (k % 50) as f64 } else { 32768.0 + ((k * 13 + c * 7) % 400) as f64 - 200.0 };
    let r = read_c3d_bytes("u.c3d", &build(&s)).unwrap();
    for k in [0, 3, 199] {
        let w = (s.stored)(0, k);
        assert_eq!(r.channels[0][k], physical(0.01f32 as f64, 32768.0, 0.5, w));
        assert_eq!(r.channels[2][k], physical(0.02f32 as f64, 40000.0, 0.5, (s.stored)(2, k)));
    }
    assert!(r.notes.is_empty(), "{:?}", r.notes);
}

/// The same file in MIPS (big-endian) byte order, as floats: the same values.
#[test]
fn big_endian_floating_point_files_read_alike() {
    let mut s = emg_only();
    s.float_data = true;
    let le = read_c3d_bytes("le.c3d", &build(&s)).unwrap();
    s.big_endian = true;
    let be = read_c3d_bytes("be.c3d", &build(&s)).unwrap();
    assert_eq!(le.channels, be.channels);
    assert_eq!(le.channels[1][57], physical(0.01f32 as f64, 10.0, 0.5, (s.stored)(1, 57)));
}

/// Without ANALOG:RATE the analog rate is the header's frame rate x samples
/// per frame, and a note says so.
#[test]
fn a_missing_rate_comes_from_the_header() {
    let mut s = emg_only();
    s.groups[0].1.retain(|(n, _)| *n != "RATE");
    let r = read_c3d_bytes("r.c3d", &build(&s)).unwrap();
    assert_eq!(r.sample_rate, 1000.0);
    assert!(r.notes.iter().any(|n| n.contains("ANALOG:RATE is missing")), "{:?}", r.notes);
    s.frame_rate = 0.0;
    let e = refusal(&s);
    assert!(e.contains("ANALOG:RATE is missing") && e.contains("sample rate"), "{e}");
}

fn refusal(s: &Spec) -> String {
    match read_c3d_bytes("x.c3d", &build(s)) {
        Err(ReadError::C3d(m)) => m,
        other => panic!("{:?}", other.map(|r| r.labels)),
    }
}

/// What legforce needs, missing: refused naming the parameter and why.
#[test]
fn what_legforce_needs_is_named_when_missing() {
    for (drop, words) in [
        ("LABELS", &["ANALOG:LABELS is missing", "by their labels"][..]),
        ("SCALE", &["ANALOG:SCALE is missing", "physical units"][..]),
        ("OFFSET", &["ANALOG:OFFSET is missing", "physical units"][..]),
        ("GEN_SCALE", &["ANALOG:GEN_SCALE is missing"][..]),
    ] {
        let mut s = emg_only();
        s.groups[0].1.retain(|(n, _)| *n != drop);
        let e = refusal(&s);
        for w in words {
            assert!(e.contains(w), "{drop}: {e}");
        }
    }
    let mut s = emg_only();
    s.groups[0].1[3].1 = V::Floats(vec![0.01, 0.01]);
    let e = refusal(&s);
    assert!(e.contains("ANALOG:SCALE has 2 entries for the 4 channels of ANALOG:USED"), "{e}");
    let mut s = emg_only();
    s.groups[0].1.push(("FORMAT", chars(6, &["PACKED"])));
    assert!(refusal(&s).contains("ANALOG:FORMAT is \"PACKED\""));
    // Units are not needed to read: without them the channels open, unit-less.
    let mut s = emg_only();
    s.groups[0].1.retain(|(n, _)| *n != "UNITS");
    assert_eq!(read_c3d_bytes("n.c3d", &build(&s)).unwrap().units, ["", "", "", ""]);
}

/// More than 255 channels continue in LABELS2, SCALE2, OFFSET2, UNITS2.
#[test]
fn parameters_continue_past_255_channels() {
    let n = 300usize;
    let names: Vec<String> = (0..n).map(|i| format!("C{i:03}")).collect();
    let (a, b) = names.split_at(255);
    let a: Vec<&str> = a.iter().map(|x| x.as_str()).collect();
    let b: Vec<&str> = b.iter().map(|x| x.as_str()).collect();
    let s = Spec {
        big_endian: false,
        float_data: false,
        groups: vec![(
            "ANALOG",
            vec![
                ("USED", V::Ints(vec![n as i16])),
                ("LABELS", chars(4, &a)),
                ("LABELS2", chars(4, &b)),
                ("SCALE", V::Floats(vec![1.0; 255])),
                ("SCALE2", V::Floats(vec![2.0; 45])),
                ("OFFSET", V::Ints(vec![0; 255])),
                ("OFFSET2", V::Ints(vec![1; 45])),
                ("GEN_SCALE", V::Floats(vec![1.0])),
                ("RATE", V::Floats(vec![200.0])),
            ],
        )],
        points: 0,
        channels: n,
        spc: 2,
        frames: 3,
        frame_rate: 100.0,
        stored: |c, k| (c + k) as f64,
    };
    let r = read_c3d_bytes("wide.c3d", &build(&s)).unwrap();
    assert_eq!(r.labels.len(), n);
    assert_eq!(r.labels[299], "C299");
    assert_eq!(r.channels[10][5], 15.0);
    assert_eq!(r.channels[299][5], (304.0 - 1.0) * 2.0);
}
