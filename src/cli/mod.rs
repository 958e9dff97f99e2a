//! The command-line subcommands as library functions: each takes its input
//! and returns the JSON text to print, so `main.rs` only parses arguments.

pub mod export_fe;
pub mod import_osim;
pub mod injury_risk;
pub mod moment_arms;
pub mod opensim;
pub mod predict;
pub mod tune;
pub mod service;

use crate::model::Model;
use serde::Serialize;
use std::path::Path;

/// Indented JSON of a response type (plain data: it always serialises).
pub fn pretty<T: Serialize>(value: &T) -> String {
    serde_json::to_string_pretty(value).expect("response types serialise")
}

/// The model a command works on: a directory written by `import-osim`, or the embedded default.
pub fn load_model(dir: Option<&Path>) -> Result<Model, String> {
    match dir {
        Some(d) => Model::load(d).map_err(|e| e.to_string()),
        None => Ok(Model::embedded()),
    }
}

/// Largest JSON input file (or stdin) a command reads: 64 MiB.
pub const INPUT_MAX_BYTES: u64 = 64 * 1024 * 1024;

pub fn read_input(path: &Path) -> Result<String, String> {
    use std::io::Read;
    let mut s = String::new();
    let limit = INPUT_MAX_BYTES + 1;
    if path == Path::new("-") {
        std::io::stdin().take(limit).read_to_string(&mut s).map_err(|e| format!("stdin: {e}"))?;
    } else {
        std::fs::File::open(path)
            .and_then(|f| f.take(limit).read_to_string(&mut s))
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    if s.len() as u64 > INPUT_MAX_BYTES {
        let name = if path == Path::new("-") { "stdin".to_string() } else { path.display().to_string() };
        return Err(format!("{name}: larger than the ceiling of {INPUT_MAX_BYTES} bytes"));
    }
    Ok(s)
}
