//! C3D reader: `emg::io::read_c3d_bytes` (budget check, then legforce's own
//! reader). A crash is any panic, an allocation over libFuzzer's
//! -malloc_limit_mb, or a file the budget check passed whose samples exceed it.
#![no_main]
use legforce::emg::{c3d_check, io};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let checked = c3d_check::check(data);
    match io::read_c3d_bytes("fuzz.c3d", data) {
        Ok(r) => {
            let lay = checked.expect("a file the reader opens passed the check");
            let n: usize = r.channels.iter().map(Vec::len).sum();
            assert!(n <= io::MAX_RECORDING_SAMPLES, "{n} samples");
            assert!(r.len() <= lay.samples_per_channel);
        }
        Err(_) => {}
    }
});
