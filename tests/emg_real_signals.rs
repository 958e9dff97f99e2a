//! The clipping test on the channels of real files (`../shared/c3d`, read by
//! legforce's reader): which channels pile samples onto a rail.
//!
//! Of the voltage channels (EMG and other analog inputs in V or mV), exactly
//! two are clipped: the Vicon ZeroWire file's "EMG 8" (the saturated channel
//! its source describes; both rails) and Qualisys "EMG 14" (18 and 14 samples
//! at its extremes where its neighbouring values hold 1 or 2). No coarsely
//! quantized channel (fewer than 64 distinct values) is clipped, whatever its
//! unit. Without `../shared` the test skips, and fails when `CI=true`.
use legforce::emg::io::read_c3d_bytes;
use legforce::emg::signal::{clip_count_samples, clipped, distinct_up_to, rails, COARSE_DISTINCT, FLAT_MIN_DISTINCT};
use std::path::Path;

#[test]
fn only_saturated_channels_of_real_files_are_clipped() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/c3d");
    if !dir.is_dir() {
        assert!(std::env::var("CI").map_or(true, |v| v != "true"), "{} is missing in CI", dir.display());
        eprintln!("SKIPPED: {} is missing", dir.display());
        return;
    }
    let mut names: Vec<String> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    let (mut volts_clipped, mut coarse, mut checked, mut worst_coarse) = (Vec::new(), 0, 0, 0.0f64);
    for name in &names {
        let Ok(r) = read_c3d_bytes(name, &std::fs::read(dir.join(name)).unwrap()) else { continue };
        for (k, x) in r.channels.iter().enumerate() {
            let distinct = distinct_up_to(x, COARSE_DISTINCT);
            if distinct < FLAT_MIN_DISTINCT {
                continue;
            }
            checked += 1;
            let c = clipped(x, clip_count_samples(x.len()));
            let unit = r.units[k].to_ascii_lowercase();
            if distinct < COARSE_DISTINCT {
                coarse += 1;
                assert!(c.is_none(), "{name} {}: coarse ({distinct} values) but clipped: {c:?}", r.labels[k]);
                for rail in rails(x) {
                    if rail.count >= clip_count_samples(x.len()) {
                        worst_coarse = worst_coarse.max(rail.ratio());
                    }
                }
            }
            if let Some(c) = c {
                if ["v", "mv", "volt"].contains(&unit.as_str()) {
                    volts_clipped.push(format!("{name} {}", r.labels[k]));
                }
                eprintln!("{name} {} ({}): clipped: {} at {} (ratio {:.1})", r.labels[k], r.units[k], c.count, c.value, c.ratio());
            }
        }
    }
    eprintln!("{checked} channels checked, {coarse} coarse (largest rail ratio among them {worst_coarse:.2})");
    assert_eq!(volts_clipped, ["c3dorg_vicon_zerowire.c3d EMG 8", "ezc3d_Qualisys.c3d EMG 14"]);
    assert!(worst_coarse < 1.0);
}
