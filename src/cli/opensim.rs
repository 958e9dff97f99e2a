//! OpenSim storage files: `legforce export --format sto|mot` (muscle forces and
//! activations, postures of one or more predictions) and `legforce moment-arms
//! --format sto|mot` (lengths, moment arms, postures).
//!
//! The format is OpenSim's "version 1" storage (what `Storage` and `TimeSeriesTable` /
//! `STOFileAdapter` read, and the GUI plots): a header of the file's name, `version=1`,
//! `nRows`, `nColumns` (time included), `inDegrees`, `endheader`; then one tab-separated
//! row of labels with `time` first, and one row per frame. Row k is at time k x `--dt`
//! (default 1 s): the frames are the predictions or postures in the input's order, not a
//! motion in time. Labels are the model's muscle names (Table A1) with OpenSim's side
//! suffix (`Soleus_r`), and OpenSim's coordinate names (`knee_angle_r`). Units SI (N, m,
//! dimensionless activation); angles in degrees (`inDegrees=yes`) with OpenSim's signs.
//! Numbers are written in Rust's shortest round-trip form, so a reader gets the exact f64.

use super::export_fe::prediction;
use crate::input::{self, FieldError};
use crate::model::{Model, Side, LEG_COORDINATES};
use crate::tasks::moment_arms::MomentArmRequest;
use crate::tasks::Prediction;
use serde_json::Value;
use std::fmt::Write as _;
use std::path::Path;

/// What `--format` of `export` and `moment-arms` accepts besides JSON.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// OpenSim storage (.sto): forces and activations, or lengths and moment arms.
    Sto,
    /// OpenSim motion (.mot): the postures as coordinates in degrees.
    Mot,
}

/// `legforce moment-arms --format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum MomentArmsFormat {
    /// The JSON response on stdout (docs/requests.md).
    #[default]
    Json,
    /// `NAME_Length.sto` and one `NAME_MomentArm_<coordinate>.sto` per coordinate, in `--out`.
    Sto,
    /// `NAME_posture.mot`: the postures as the model's coordinates, in `--out`.
    Mot,
}

/// One storage file.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub name: String,
    pub in_degrees: bool,
    /// Column labels after `time`.
    pub labels: Vec<String>,
    pub times: Vec<f64>,
    /// One row per time, one value per label.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    pub fn render(&self) -> String {
        let mut s = String::new();
        writeln!(s, "{}", self.name).unwrap();
        writeln!(s, "version=1").unwrap();
        writeln!(s, "nRows={}", self.rows.len()).unwrap();
        writeln!(s, "nColumns={}", self.labels.len() + 1).unwrap();
        writeln!(s, "inDegrees={}", if self.in_degrees { "yes" } else { "no" }).unwrap();
        writeln!(s, "endheader").unwrap();
        s.push_str("time");
        for l in &self.labels {
            s.push('\t');
            s.push_str(l);
        }
        s.push('\n');
        for (t, row) in self.times.iter().zip(&self.rows) {
            write!(s, "{t}").unwrap();
            for v in row {
                write!(s, "\t{v}").unwrap();
            }
            s.push('\n');
        }
        s
    }
}

fn check_dt(dt: f64) -> Result<(), FieldError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(FieldError::new("--dt", "must be a positive number of seconds"));
    }
    Ok(())
}

/// `NAME` as a file-name stem: letters, digits, `_`, `-`, `.` only.
fn check_name(name: &str) -> Result<(), FieldError> {
    if name.is_empty() || name.len() > 100 || !name.chars().all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.')) || name.starts_with('.') {
        return Err(FieldError::new("--name", "must be 1 to 100 letters, digits, '_', '-' or '.' (not first)"));
    }
    Ok(())
}

/// The predictions of an input: one prediction (or request), or a JSON array of them.
pub fn predictions(model: &Model, v: Value) -> Result<Vec<Prediction>, FieldError> {
    match v {
        Value::Array(items) => {
            if items.is_empty() {
                return Err(FieldError::new("(body)", "an array must hold at least one prediction or request"));
            }
            items
                .into_iter()
                .enumerate()
                .map(|(i, item)| {
                    prediction(model, item).map_err(|mut e| {
                        e.field = if e.field == "(body)" { format!("[{i}]") } else { format!("[{i}].{}", e.field) };
                        e
                    })
                })
                .collect()
        }
        v => Ok(vec![prediction(model, v)?]),
    }
}

/// The legs a prediction solved, right first; every prediction of one file must solve the same.
fn legs(ps: &[Prediction]) -> Result<Vec<Side>, FieldError> {
    let of = |p: &Prediction| -> Vec<Side> { [Side::Right, Side::Left].into_iter().filter(|s| p.muscles.iter().any(|m| m.side == *s)).collect() };
    let first = of(&ps[0]);
    for (i, p) in ps.iter().enumerate().skip(1) {
        if of(p) != first {
            let names = |v: &[Side]| v.iter().map(|s| s.name()).collect::<Vec<_>>().join(" and ");
            return Err(FieldError::new(format!("[{i}].muscles"), format!("solves the {} leg, the first prediction the {}: one file holds the same columns throughout", names(&of(p)), names(&first))));
        }
    }
    Ok(first)
}

/// Forces (N) and activations of the predictions, muscles of each solved leg in Table A1 order.
pub fn muscle_tables(model: &Model, ps: &[Prediction], name: &str, dt: f64) -> Result<[Table; 2], FieldError> {
    let sides = legs(ps)?;
    let mut labels = Vec::new();
    let mut keys = Vec::new();
    for &side in &sides {
        for n in &model.muscle_names {
            labels.push(format!("{n}{}", side.suffix()));
            keys.push((n.clone(), side));
        }
    }
    let times: Vec<f64> = (0..ps.len()).map(|k| k as f64 * dt).collect();
    let mut force_rows = Vec::new();
    let mut act_rows = Vec::new();
    for (i, p) in ps.iter().enumerate() {
        let mut f = Vec::with_capacity(keys.len());
        let mut a = Vec::with_capacity(keys.len());
        for (n, side) in &keys {
            let m = p
                .muscles
                .iter()
                .find(|m| &m.name == n && m.side == *side)
                .ok_or_else(|| FieldError::new(format!("[{i}].muscles"), format!("has no {n} of the {} leg", side.name())))?;
            f.push(m.force_n);
            a.push(m.activation);
        }
        force_rows.push(f);
        act_rows.push(a);
    }
    let table = |suffix: &str, rows| Table { name: format!("{name}_{suffix}"), in_degrees: false, labels: labels.clone(), times: times.clone(), rows };
    Ok([table("force", force_rows), table("activation", act_rows)])
}

/// The predictions' postures as the model's coordinates, degrees (OpenSim's names and signs).
pub fn posture_table(ps: &[Prediction], name: &str, dt: f64) -> Result<Table, FieldError> {
    let sides = legs(ps)?;
    let labels = sides.iter().flat_map(|s| LEG_COORDINATES.iter().map(move |c| format!("{c}{}", s.suffix()))).collect();
    let mut rows = Vec::new();
    for (i, p) in ps.iter().enumerate() {
        let mut row = Vec::new();
        for &side in &sides {
            let q = match side {
                Side::Right => p.model_posture_deg.right.as_ref(),
                Side::Left => p.model_posture_deg.left.as_ref(),
            }
            .ok_or_else(|| FieldError::new(format!("[{i}].model_posture_deg.{}", side.name()), "is missing"))?;
            row.extend(q.deg());
        }
        rows.push(row);
    }
    Ok(Table { name: format!("{name}_posture"), in_degrees: true, labels, times: (0..ps.len()).map(|k| k as f64 * dt).collect(), rows })
}

/// Lengths (m) and one moment-arm table (m) per coordinate, as OpenSim's MuscleAnalysis
/// names its files (`_Length`, `_MomentArm_knee_angle_r`), and the postures (degrees).
pub fn moment_arm_tables(model: &Model, req: &MomentArmRequest, name: &str, dt: f64) -> Result<(Vec<Table>, Table), FieldError> {
    let resp = req.compute(model)?;
    let postures = req.model_postures_deg(model)?;
    let sfx = req.side.suffix();
    let labels: Vec<String> = resp.muscles.iter().map(|m| format!("{m}{sfx}")).collect();
    let times: Vec<f64> = (0..resp.results.len()).map(|k| k as f64 * dt).collect();
    let mut tables = vec![Table {
        name: format!("{name}_Length"),
        in_degrees: false,
        labels: labels.clone(),
        times: times.clone(),
        rows: resp.results.iter().map(|r| resp.muscles.iter().map(|m| r.length_m[m]).collect()).collect(),
    }];
    for (k, c) in LEG_COORDINATES.iter().enumerate() {
        let rows = resp
            .results
            .iter()
            .map(|r| {
                resp.muscles
                    .iter()
                    .map(|m| {
                        let v = &r.moment_arm_m[m];
                        [v.hip_flexion, v.hip_adduction, v.hip_rotation, v.knee_angle, v.ankle_angle, v.subtalar_angle][k]
                    })
                    .collect()
            })
            .collect();
        tables.push(Table { name: format!("{name}_MomentArm_{c}{sfx}"), in_degrees: false, labels: labels.clone(), times: times.clone(), rows });
    }
    let posture = Table {
        name: format!("{name}_posture"),
        in_degrees: true,
        labels: LEG_COORDINATES.iter().map(|c| format!("{c}{sfx}")).collect(),
        times,
        rows: postures.iter().map(|q| q.to_vec()).collect(),
    };
    Ok((tables, posture))
}

/// Writes each table to `DIR/<name>.sto|.mot`; answers the JSON list of files written.
fn write(dir: &Path, tables: &[Table], ext: &str) -> Result<String, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("--out {}: {e}", dir.display()))?;
    let mut files = Vec::new();
    for t in tables {
        let path = dir.join(format!("{}.{ext}", t.name));
        std::fs::write(&path, t.render()).map_err(|e| format!("{}: {e}", path.display()))?;
        files.push(serde_json::json!({"file": path.display().to_string(), "rows": t.rows.len(), "columns": t.labels.len() + 1}));
    }
    Ok(super::pretty(&serde_json::json!({ "files": files })))
}

/// Every table is built (and every input checked) before the first file is written.
pub fn export(model: &Model, text: &str, format: Format, out: &Path, name: &str, dt: f64) -> Result<String, String> {
    check_name(name).map_err(|e| e.to_string())?;
    check_dt(dt).map_err(|e| e.to_string())?;
    let ps = predictions(model, input::parse(text).map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
    match format {
        Format::Sto => write(out, &muscle_tables(model, &ps, name, dt).map_err(|e| e.to_string())?, "sto"),
        Format::Mot => write(out, &[posture_table(&ps, name, dt).map_err(|e| e.to_string())?], "mot"),
    }
}

pub fn moment_arms(model: &Model, text: &str, format: Format, out: &Path, name: &str, dt: f64) -> Result<String, String> {
    check_name(name).map_err(|e| e.to_string())?;
    check_dt(dt).map_err(|e| e.to_string())?;
    let req: MomentArmRequest = input::parse_json(text).map_err(|e| e.to_string())?;
    let (tables, posture) = moment_arm_tables(model, &req, name, dt).map_err(|e| e.to_string())?;
    match format {
        Format::Sto => write(out, &tables, "sto"),
        Format::Mot => write(out, &[posture], "mot"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_counts_time_as_a_column_and_numbers_round_trip() {
        let t = Table { name: "x_force".into(), in_degrees: false, labels: vec!["Soleus_r".into(), "Gracilis_r".into()], times: vec![0.0, 0.5], rows: vec![vec![603.1, 1e-9], vec![0.1 + 0.2, 2.0]] };
        let s = t.render();
        assert_eq!(s.lines().take(7).collect::<Vec<_>>(), ["x_force", "version=1", "nRows=2", "nColumns=3", "inDegrees=no", "endheader", "time\tSoleus_r\tGracilis_r"]);
        let row: Vec<f64> = s.lines().nth(8).unwrap().split('\t').map(|v| v.parse().unwrap()).collect();
        assert_eq!(row, [0.5, 0.1 + 0.2, 2.0]);
        let row: Vec<f64> = s.lines().nth(7).unwrap().split('\t').map(|v| v.parse().unwrap()).collect();
        assert_eq!(row, [0.0, 603.1, 1e-9]);
    }

    #[test]
    fn names_and_steps_are_checked() {
        assert!(check_name("legforce_1-a.b").is_ok());
        for bad in ["", "../x", "a/b", ".hidden", "a b"] {
            assert_eq!(check_name(bad).unwrap_err().field, "--name", "{bad}");
        }
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(check_dt(bad).unwrap_err().field, "--dt");
        }
    }
}
