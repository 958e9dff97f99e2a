//! Print the processed session of a manifest as JSON:
//! `cargo run --example emg_process -- tests/fixtures/emg/session_c3d.json`
fn main() {
    let path = std::env::args()
        .nth(1)
        .expect("usage: emg_process MANIFEST.json");
    match legforce::emg::process_manifest(std::path::Path::new(&path)) {
        Ok(s) => println!(
            "{}",
            serde_json::to_string_pretty(&s).expect("serializable")
        ),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
