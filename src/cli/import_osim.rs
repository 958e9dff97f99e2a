//! `legforce import-osim --osim PATH --map MAP.json --out DIR`.

use crate::model::import::import_files;
use std::path::Path;

pub fn run(osim: &Path, map: &Path, out: &Path) -> Result<String, String> {
    let imported = import_files(osim, map).map_err(|e| e.to_string())?;
    // Load what was produced before writing it: never leave a model that does not load.
    crate::model::urdf::from_strings(&imported.urdf, &serde_json::to_string(&imported.sidecar).map_err(|e| e.to_string())?)
        .map_err(|e| format!("imported model does not load: {e}"))?;
    imported.write(out).map_err(|e| e.to_string())?;
    let n = imported.sidecar.muscles.len();
    let notes: String = imported.notes.iter().map(|m| format!("; {m}")).collect();
    Ok(format!("wrote {} (model.urdf, muscles.json, NOTICE): {} muscles ({} per leg){notes}", out.display(), n, n / 2))
}
