//! The command-line subcommands as library functions: each takes its input
//! and returns the JSON text to print, so `main.rs` only parses arguments.

pub mod export_fe;
pub mod import_osim;
pub mod injury_risk;
pub mod moment_arms;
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

pub fn read_input(path: &Path) -> Result<String, String> {
    if path == Path::new("-") {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut std::io::stdin(), &mut s).map_err(|e| format!("stdin: {e}"))?;
        return Ok(s);
    }
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}
