//! The tuning report: all 12 subjects tuned, next to the study's Appendix D and
//! Table 4-2; belt-position sensitivity; knee moment capacity of the model
//! against knee angle and what the study's results imply for AnyBody's leg.
//! Writes `TUNING.md`, `tuning.json` and SVG figures into a directory;
//! progress goes to stderr. Deterministic: no times or dates in the files.

use crate::tasks::request::SeatModel;
use super::capacity::{baseline_strengths, knee_capacity, AnkleIn, KneeAction, UNIT_DEMAND_NM};
use super::mvc::{BeltPositions, DEFAULT_BELT_FRACTION, MVC_POSTURE_DEG};
use crate::subjects::STUDY_SUBJECTS;
use crate::tasks::conventions::SEATBACK_DEG;
use super::{parse_input, tune, TuningResult, AT_LEVEL_REL_TOL, FALLBACK_FACTOR, GROUP_CHANNELS, IDLE_REL, TUNING_CHANNELS};
use crate::geometry::Workspace;
use crate::model::{Group, Model};
use crate::subjects::{self, EmgChannel, SubjectFile};
use plotters::prelude::*;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Belt fractions of the sensitivity study (both belts moved together).
pub const BELT_SENSITIVITY: [f64; 3] = [0.8, 0.9, 1.0];

/// Knee angles of the capacity curve, degrees (OpenSim sign).
pub fn capacity_angles() -> Vec<f64> {
    (0..=16).map(|i| -30.0 - 5.0 * i as f64).collect()
}

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("{path}: {reason}")]
    Subject { path: PathBuf, reason: String },
    #[error("knee capacity: {0}")]
    Capacity(String),
    #[error("figure {path}: {reason}")]
    Plot { path: PathBuf, reason: String },
}

/// One subject's outcome.
#[derive(Clone, Debug)]
pub struct SubjectTuning {
    pub id: String,
    pub study: SubjectFile,
    pub result: TuningResult,
    /// Group factors at each belt fraction of [`BELT_SENSITIVITY`].
    pub sensitivity: Vec<Vec<(Group, f64)>>,
    /// Group factors tuned without the seat under the thigh (`"seat": "none"`).
    pub without_seat: Vec<(Group, f64)>,
}

/// Knee moment capacity at one knee angle, N m at activation 1.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct CapacityRow {
    pub knee_angle_deg: f64,
    /// Ankle and subtalar held by supports.
    pub extension_ankle_held: f64,
    pub flexion_ankle_held: f64,
    /// Ankle and subtalar the muscles' (MVC test conditions).
    pub extension_mvc: f64,
    pub flexion_mvc: f64,
}

/// The report's headline numbers.
#[derive(Clone, Debug)]
pub struct ReportSummary {
    pub subjects: Vec<SubjectTuning>,
    /// Per group: Pearson r of our factors against Table 4-2 across subjects.
    pub correlation: Vec<(Group, f64)>,
    /// Per group: mean factor (ours, Table 4-2).
    pub mean_factors: Vec<(Group, f64, f64)>,
    /// Knee capacity of the unscaled leg at activation 1, Table A1 strengths, against knee angle.
    pub capacity: Vec<CapacityRow>,
    /// Capacities the study implies for AnyBody's leg at the MVC posture (extension, flexion), N m, and the subject counts.
    pub implied_capacity: (f64, usize, f64, usize),
    pub files: Vec<PathBuf>,
}

pub use crate::util::pearson;

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

fn study_factor(s: &SubjectFile, g: Group) -> f64 {
    let f = &s.study.strength_factors;
    match g {
        Group::KneeFlexors => f.knee_flexors,
        Group::KneeExtensors => f.knee_extensors,
        Group::HipAbductors => f.hip_abductors,
        Group::HipAdductors => f.hip_adductors,
    }
}

fn channel(name: &str) -> EmgChannel {
    *EmgChannel::APPENDIX_D.iter().find(|c| c.as_str() == name).expect("an Appendix D channel")
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> ReportError + '_ {
    move |source| ReportError::Io { path: path.to_path_buf(), source }
}

/// Tune one subject file with the given belts.
fn tune_file(model: &Model, path: &Path, belts: BeltPositions, seat: SeatModel) -> Result<TuningResult, ReportError> {
    let text = std::fs::read_to_string(path).map_err(io(path))?;
    let v: Value = serde_json::from_str(&text).map_err(|e| ReportError::Subject { path: path.into(), reason: e.to_string() })?;
    let mut input = parse_input(&v).map_err(|e| ReportError::Subject { path: path.into(), reason: e.to_string() })?;
    input.belts = belts;
    input.seat = seat;
    tune(model, &input).map_err(|e| ReportError::Subject { path: path.into(), reason: e.to_string() })
}

/// Tune the study's subjects of `subjects_dir` (subject01.json .. subject12.json) and write the report into `out_dir`.
pub fn write(model: &Model, subjects_dir: &Path, out_dir: &Path) -> Result<ReportSummary, ReportError> {
    std::fs::create_dir_all(out_dir).map_err(io(out_dir))?;
    let mut subjects = Vec::new();
    for n in 1..=STUDY_SUBJECTS {
        let id = format!("subject{n:02}");
        let path = subjects_dir.join(format!("{id}.json"));
        eprintln!("tuning report: {id} ({n}/{STUDY_SUBJECTS})");
        let study = subjects::load(&path).map_err(|e| ReportError::Subject { path: path.clone(), reason: e.to_string() })?;
        let result = tune_file(model, &path, BeltPositions::default(), SeatModel::Thigh)?;
        let mut sensitivity = Vec::new();
        for &f in &BELT_SENSITIVITY {
            let r = tune_file(model, &path, BeltPositions { tibia: f, femur: f }, SeatModel::Thigh)?;
            sensitivity.push(r.group_factors.iter().map(|g| (g.group, g.factor)).collect());
        }
        let without_seat = tune_file(model, &path, BeltPositions::default(), SeatModel::None)?.group_factors.iter().map(|g| (g.group, g.factor)).collect();
        subjects.push(SubjectTuning { id, study, result, sensitivity, without_seat });
    }
    eprintln!("tuning report: knee capacity");
    let mut ws = Workspace::new(model);
    let strengths = baseline_strengths(model);
    let mut capacity = Vec::new();
    for k in capacity_angles() {
        let mut c = |a, ankle| knee_capacity(model, &mut ws, k, a, ankle, &strengths).map_err(ReportError::Capacity);
        capacity.push(CapacityRow {
            knee_angle_deg: k,
            extension_ankle_held: c(KneeAction::Extension, AnkleIn::Held)?,
            flexion_ankle_held: c(KneeAction::Flexion, AnkleIn::Held)?,
            extension_mvc: c(KneeAction::Extension, AnkleIn::Muscles)?,
            flexion_mvc: c(KneeAction::Flexion, AnkleIn::Muscles)?,
        });
    }
    let correlation: Vec<(Group, f64)> = GROUP_CHANNELS
        .iter()
        .map(|(g, _)| {
            let ours: Vec<f64> = subjects.iter().map(|s| s.result.factor(*g)).collect();
            let theirs: Vec<f64> = subjects.iter().map(|s| study_factor(&s.study, *g)).collect();
            (*g, pearson(&ours, &theirs))
        })
        .collect();
    let mean_factors: Vec<(Group, f64, f64)> = GROUP_CHANNELS
        .iter()
        .map(|(g, _)| (*g, mean(&subjects.iter().map(|s| s.result.factor(*g)).collect::<Vec<_>>()), mean(&subjects.iter().map(|s| study_factor(&s.study, *g)).collect::<Vec<_>>())))
        .collect();
    let implied_capacity = implied(&subjects);

    let mut files = Vec::new();
    let fig1 = out_dir.join("factors_vs_table_4_2.svg");
    plot_factors(&subjects, &fig1)?;
    files.push(fig1);
    let fig2 = out_dir.join("knee_capacity.svg");
    plot_capacity(&capacity, implied_capacity, &fig2)?;
    files.push(fig2);
    let fig3 = out_dir.join("belt_sensitivity.svg");
    plot_sensitivity(&subjects, &fig3)?;
    files.push(fig3);

    let summary = ReportSummary { subjects, correlation, mean_factors, capacity, implied_capacity, files: Vec::new() };
    let md = out_dir.join("TUNING.md");
    std::fs::write(&md, markdown(&summary)).map_err(io(&md))?;
    files.push(md);
    let js = out_dir.join("tuning.json");
    std::fs::write(&js, serde_json::to_string_pretty(&summary_json(&summary)).expect("JSON values serialize") + "\n").map_err(io(&js))?;
    files.push(js);
    eprintln!("tuning report: wrote {}", out_dir.join("TUNING.md").display());
    Ok(ReportSummary { files, ..summary })
}

/// The knee moment capacity the study's numbers imply for AnyBody's leg: the knee moment the
/// subject's MVC force demands (our belt geometry and gravity) over Appendix D's model activation,
/// for subjects whose RF (extension) or BFLH (flexion) trial is the knee MVC test.
fn implied(subjects: &[SubjectTuning]) -> (f64, usize, f64, usize) {
    let mut out = [Vec::new(), Vec::new()];
    for s in subjects {
        let Some(d) = s.study.study.appendix_d.as_ref() else { continue };
        for (k, (ch, test)) in [("RF", "knee_extension"), ("BFLH", "knee_flexion")].into_iter().enumerate() {
            let row = d.get(channel(ch)).expect("appendix D has every channel");
            let Some(t) = s.result.trials.iter().find(|t| t.trial == test) else { continue };
            if s.result.channel(ch).map(|c| c.trial.as_str()) == Some(test) && row.model > 0.0 {
                out[k].push(t.demand_nm[3].abs() / row.model);
            }
        }
    }
    (mean(&out[0]), out[0].len(), mean(&out[1]), out[1].len())
}

/// Our capacity at the MVC posture implied the same way (demand over the trial's beta), per action.
fn ours_implied(subjects: &[SubjectTuning], test: &str) -> f64 {
    let v: Vec<f64> = subjects.iter().filter_map(|s| s.result.trials.iter().find(|t| t.trial == test)).map(|t| t.demand_nm[3].abs() / t.beta).collect();
    mean(&v)
}

fn group_title(g: Group) -> &'static str {
    match g {
        Group::KneeFlexors => "Knee flexors",
        Group::KneeExtensors => "Knee extensors",
        Group::HipAbductors => "Hip abductors",
        Group::HipAdductors => "Hip adductors",
    }
}

fn colour(i: usize) -> RGBColor {
    [RGBColor(31, 119, 180), RGBColor(214, 39, 40), RGBColor(44, 160, 44), RGBColor(148, 103, 189)][i % 4]
}

fn plot_err(path: &Path) -> impl Fn(String) -> ReportError + '_ {
    move |reason| ReportError::Plot { path: path.to_path_buf(), reason }
}

fn plot_factors(subjects: &[SubjectTuning], path: &Path) -> Result<(), ReportError> {
    let pe = plot_err(path);
    let root = SVGBackend::new(path, (760, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| pe(e.to_string()))?;
    let ymax = subjects.iter().flat_map(|s| s.result.group_factors.iter().map(|g| g.factor)).fold(1.4f64, f64::max) * 1.05;
    let mut chart = ChartBuilder::on(&root)
        .caption("Strength factors: legforce (gait2392) vs Table 4-2 (AnyBody)", ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(0f64..1.4f64, 0f64..ymax)
        .map_err(|e| pe(e.to_string()))?;
    chart.configure_mesh().x_desc("Table 4-2 factor (study)").y_desc("legforce factor").draw().map_err(|e| pe(e.to_string()))?;
    chart
        .draw_series(LineSeries::new(vec![(0.0, 0.0), (1.4, 1.4)], BLACK.mix(0.4)))
        .map_err(|e| pe(e.to_string()))?
        .label("y = x")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.4)));
    for (i, (g, _)) in GROUP_CHANNELS.iter().enumerate() {
        let c = colour(i);
        let pts: Vec<(f64, f64)> = subjects.iter().map(|s| (study_factor(&s.study, *g), s.result.factor(*g))).collect();
        chart
            .draw_series(pts.into_iter().map(|p| Circle::new(p, 4, c.filled())))
            .map_err(|e| pe(e.to_string()))?
            .label(group_title(*g))
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
    }
    chart.configure_series_labels().position(SeriesLabelPosition::LowerRight).background_style(WHITE.mix(0.9)).border_style(BLACK).draw().map_err(|e| pe(e.to_string()))?;
    root.present().map_err(|e| pe(e.to_string()))?;
    Ok(())
}

fn plot_capacity(cap: &[CapacityRow], implied: (f64, usize, f64, usize), path: &Path) -> Result<(), ReportError> {
    let pe = plot_err(path);
    let root = SVGBackend::new(path, (760, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| pe(e.to_string()))?;
    let ymax = cap.iter().map(|c| c.extension_ankle_held.max(c.extension_mvc)).fold(implied.0.max(implied.2), f64::max) * 1.15;
    let mut chart = ChartBuilder::on(&root)
        .caption("Knee moment capacity at full activation (Table A1 strengths)", ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(25f64..115f64, 0f64..ymax)
        .map_err(|e| pe(e.to_string()))?;
    chart.configure_mesh().x_desc("knee flexion, deg (knee_angle = -x)").y_desc("moment, N m").draw().map_err(|e| pe(e.to_string()))?;
    type Sel = fn(&CapacityRow) -> f64;
    let lines: [(&str, usize, bool, Sel); 4] = [
        ("gait2392 extension, ankle muscles' (MVC)", 0, false, |r| r.extension_mvc),
        ("gait2392 flexion, ankle muscles' (MVC)", 1, false, |r| r.flexion_mvc),
        ("gait2392 extension, ankle held", 0, true, |r| r.extension_ankle_held),
        ("gait2392 flexion, ankle held", 1, true, |r| r.flexion_ankle_held),
    ];
    for (name, i, dashed, sel) in lines {
        let c = colour(i);
        let style = if dashed { c.mix(0.5).stroke_width(1) } else { c.stroke_width(2) };
        let pts: Vec<(f64, f64)> = cap.iter().map(|r| (-r.knee_angle_deg, sel(r))).collect();
        chart.draw_series(LineSeries::new(pts, style)).map_err(|e| pe(e.to_string()))?.label(name).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    for (i, (name, v)) in [("implied by the study, extension", implied.0), ("implied by the study, flexion", implied.2)].into_iter().enumerate() {
        let c = colour(i);
        chart
            .draw_series(std::iter::once(TriangleMarker::new((90.0, v), 8, c.filled())))
            .map_err(|e| pe(e.to_string()))?
            .label(name)
            .legend(move |(x, y)| TriangleMarker::new((x + 10, y), 6, c.filled()));
    }
    chart.configure_series_labels().position(SeriesLabelPosition::LowerLeft).background_style(WHITE.mix(0.9)).border_style(BLACK).draw().map_err(|e| pe(e.to_string()))?;
    root.present().map_err(|e| pe(e.to_string()))?;
    Ok(())
}

fn plot_sensitivity(subjects: &[SubjectTuning], path: &Path) -> Result<(), ReportError> {
    let pe = plot_err(path);
    let root = SVGBackend::new(path, (760, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| pe(e.to_string()))?;
    let means = sensitivity_means(subjects);
    let ymax = means.iter().flat_map(|(_, v)| v.iter().copied()).fold(1.0f64, f64::max) * 1.15;
    let mut chart = ChartBuilder::on(&root)
        .caption("Mean group factor vs belt position (both belts)", ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(0.78f64..1.02f64, 0f64..ymax)
        .map_err(|e| pe(e.to_string()))?;
    chart.configure_mesh().x_desc("belt position, fraction of segment from the proximal joint").y_desc(format!("mean factor over {} subjects", subjects.len())).draw().map_err(|e| pe(e.to_string()))?;
    for (i, (g, v)) in means.iter().enumerate() {
        let c = colour(i);
        let pts: Vec<(f64, f64)> = BELT_SENSITIVITY.iter().copied().zip(v.iter().copied()).collect();
        chart.draw_series(LineSeries::new(pts.clone(), c.stroke_width(2))).map_err(|e| pe(e.to_string()))?.label(group_title(*g)).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, c.filled()))).map_err(|e| pe(e.to_string()))?;
    }
    chart.configure_series_labels().position(SeriesLabelPosition::LowerRight).background_style(WHITE.mix(0.9)).border_style(BLACK).draw().map_err(|e| pe(e.to_string()))?;
    root.present().map_err(|e| pe(e.to_string()))?;
    Ok(())
}

/// Per group, the mean factor over subjects at each belt fraction.
fn sensitivity_means(subjects: &[SubjectTuning]) -> Vec<(Group, Vec<f64>)> {
    GROUP_CHANNELS
        .iter()
        .map(|(g, _)| {
            let v = (0..BELT_SENSITIVITY.len())
                .map(|k| mean(&subjects.iter().map(|s| s.sensitivity[k].iter().find(|x| x.0 == *g).map(|x| x.1).unwrap_or(1.0)).collect::<Vec<_>>()))
                .collect();
            (*g, v)
        })
        .collect()
}

fn sensitivity_correlations(subjects: &[SubjectTuning]) -> Vec<(Group, Vec<f64>)> {
    GROUP_CHANNELS
        .iter()
        .map(|(g, _)| {
            let theirs: Vec<f64> = subjects.iter().map(|s| study_factor(&s.study, *g)).collect();
            let v = (0..BELT_SENSITIVITY.len())
                .map(|k| pearson(&subjects.iter().map(|s| s.sensitivity[k].iter().find(|x| x.0 == *g).map(|x| x.1).unwrap_or(1.0)).collect::<Vec<_>>(), &theirs))
                .collect();
            (*g, v)
        })
        .collect()
}

/// Subjects for which Appendix D's model column repeats: GMED = AL and BFLH = BFSH.
fn appendix_d_repeats(subjects: &[SubjectTuning]) -> (usize, usize) {
    let (mut gmed_al, mut bf) = (0, 0);
    for s in subjects {
        if let Some(d) = &s.study.study.appendix_d {
            gmed_al += (d.gmed.model == d.al.model) as usize;
            bf += (d.bflh.model == d.bfsh.model) as usize;
        }
    }
    (gmed_al, bf)
}

/// A group factor that moves by more than this with the seat removed counts as changed.
const SEAT_CHANGE: f64 = 1e-6;

/// What the hip abduction MVC test asks of gait2392: its largest level over the subjects and
/// the GMED/GMAX parts idle in it (activation <= [`IDLE_REL`] x beta), with how many of the
/// subjects tested leave each idle.
fn hip_abduction_sentence(subjects: &[SubjectTuning]) -> String {
    let trial = "hip_abduction";
    let tested: Vec<&SubjectTuning> = subjects.iter().filter(|s| s.result.trials.iter().any(|t| t.trial == trial)).collect();
    let top = tested.iter().filter_map(|s| s.result.trials.iter().find(|t| t.trial == trial)).map(|t| t.beta).fold(f64::NAN, f64::max);
    // (part, subjects whose hip abduction test solved it, subjects in which it was idle)
    let mut parts: Vec<(String, usize, usize)> = Vec::new();
    for s in &tested {
        let mut seen: Vec<&str> = Vec::new();
        for c in s.result.channels.iter().filter(|c| c.trial == trial && matches!(c.channel, "GMED" | "GMAX")) {
            for (name, a) in &c.muscles {
                if seen.contains(&name.as_str()) {
                    continue;
                }
                seen.push(name);
                let i = parts.iter().position(|(n, _, _)| n == name).unwrap_or_else(|| {
                    parts.push((name.clone(), 0, 0));
                    parts.len() - 1
                });
                parts[i].1 += 1;
                parts[i].2 += (*a <= IDLE_REL * c.beta) as usize;
            }
        }
    }
    let idle: Vec<String> = parts.iter().filter(|p| p.2 > 0).map(|(n, t, k)| format!("{n} in {k} of {t}")).collect();
    let parts = if idle.is_empty() {
        "no GMED or GMAX part idle".to_string()
    } else {
        format!("idle: {} (subjects whose test has the part's channel), so the strength-weighted GMED and GMAX activations sit below beta", idle.join(", "))
    };
    format!("in gait2392 at {} deg hip flexion the hip abduction test needs high levels (beta up to {top:.2} over the {} subjects tested; {parts})", MVC_POSTURE_DEG[0], tested.len())
}

/// The first subject whose Appendix D gives BFLH and BFSH the same model value from two
/// different trials, as an example (empty when none does).
fn appendix_d_example(subjects: &[SubjectTuning]) -> String {
    subjects
        .iter()
        .find_map(|s| {
            let d = s.study.study.appendix_d.as_ref()?;
            (d.bflh.model == d.bfsh.model && d.bflh.trial != d.bfsh.trial)
                .then(|| format!(" (e.g. {}: BFLH from {}, BFSH from {}, both {:.2})", s.id, d.bflh.trial, d.bfsh.trial, d.bflh.model))
        })
        .unwrap_or_default()
}

fn markdown(r: &ReportSummary) -> String {
    let mut m = String::new();
    let n = r.subjects.len();
    let _ = writeln!(m, "# Strength tuning: legforce (gait2392) against the study (AnyBody)\n");
    let _ = writeln!(m, "Written by `legforce::tuning::report::write`. Each subject is tuned as in the study's section 4.3: every Appendix D channel's maximum-EMG trial simulated on the model scaled to the subject (segments of Table 3-4, mass of Table 3-1) with the BASELINE strengths of Table A1 and min/max recruitment; ratio = model activation / measured activation; group factors are Table 4-1's averages of the ratios (knee flexors BFLH, BFSH; knee extensors RF, VL, VM; hip abductors GMED, GMAX; hip adductors AL). Nothing here is fitted to Table 4-2.\n");
    let _ = writeln!(m, "## Conventions\n");
    let [hip_flexion, hip_adduction, hip_rotation, knee_angle, ankle_angle, subtalar_angle] = MVC_POSTURE_DEG;
    // The seatback tilts the pelvis back by its excess over upright; the thigh rises by that plus the hip flexion beyond a right angle.
    let tilt = SEATBACK_DEG - 90.0;
    let _ = writeln!(m, "- MVC tests (section 3.2.3): seated, torso on the {SEATBACK_DEG} deg seatback (pelvis_tilt {tilt:+} deg), torso-thigh {hip_flexion} deg (hip_flexion {hip_flexion}, so the thigh points about {} deg above horizontal), knee {} deg (knee_angle {knee_angle}), no splay (hip_adduction {hip_adduction}), hip_rotation {hip_rotation}; ankle neutral (ankle_angle {ankle_angle}; the study does not give it), subtalar {subtalar_angle}. Gravity on.", tilt + hip_flexion - 90.0, -knee_angle);
    let _ = writeln!(m, "- Belt force = Table 3-5 peak force, opposing the subject: knee extension -X and flexion +X on the tibia; hip extension +Y and flexion -Y on the femur; hip adduction +Z (outward) and abduction -Z (inward) on the femur. Belts at {DEFAULT_BELT_FRACTION} of the segment's joint-to-joint line from the proximal joint (tibia: knee to ankle centre; femur: hip to knee centre).");
    let _ = writeln!(m, "- Supports (free generalized reactions of the rig): knee tests hip_flexion, hip_adduction, hip_rotation; hip flexion/extension hip_adduction, hip_rotation; hip ab/adduction hip_flexion, hip_rotation. Knee, ankle and subtalar are the muscles'.");
    let _ = writeln!(m, "- Braking trials named by Appendix D (\"knee 90 Max. (one-foot)\", \"(braking)\") use the prediction conventions (`tasks::request::parse` of a one-foot braking request from the subject's Appendix C condition; default supports hip_adduction, hip_rotation).");
    let _ = writeln!(m, "- GMED and GMAX: the strength-weighted mean activation of the model's three parts (total force over total strength), as `tasks::channels` defines it. A channel is *at level* when its activation is within {AT_LEVEL_REL_TOL:e} (relative) of the trial's min/max level beta.\n");

    let _ = writeln!(m, "- The seat (REPORT.md, section 1b): the braking trials are solved with the default push-only seat under the thigh, and the hip extension test with the rig's seat (`tuning::mvc::seat`: in hip flexion the thigh lifts off it; in the other tests hip_flexion is a support already). What the seat changes, against tuning without it (`\"seat\": \"none\"`):\n");
    let _ = writeln!(m, "| group | subjects whose factor changes (more than {SEAT_CHANGE:e}) | largest change | mean factor with the seat | mean factor without | Pearson r with Table 4-2, without |\n|---|---|---|---|---|---|");
    for (g, _) in GROUP_CHANNELS.iter() {
        let with: Vec<f64> = r.subjects.iter().map(|s| s.result.factor(*g)).collect();
        let without: Vec<f64> = r.subjects.iter().map(|s| s.without_seat.iter().find(|(h, _)| h == g).map_or(f64::NAN, |x| x.1)).collect();
        let changed = with.iter().zip(&without).filter(|(a, b)| (*a - *b).abs() > SEAT_CHANGE).count();
        let largest = with.iter().zip(&without).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        let theirs: Vec<f64> = r.subjects.iter().map(|s| study_factor(&s.study, *g)).collect();
        let _ = writeln!(m, "| {} | {changed} of {n} | {largest:.3} | {:.3} | {:.3} | {:.3} |", g.name(), mean(&with), mean(&without), pearson(&without, &theirs));
    }
    let _ = writeln!(m);

    let _ = writeln!(m, "## Group factors against Table 4-2\n");
    let _ = writeln!(m, "| group | Pearson r across {n} subjects | mean factor, legforce | mean factor, Table 4-2 | legforce / study |");
    let _ = writeln!(m, "|---|---|---|---|---|");
    for ((g, rr), (_, ours, theirs)) in r.correlation.iter().zip(&r.mean_factors) {
        let _ = writeln!(m, "| {} | {:.3} | {:.3} | {:.3} | {:.2} |", g.name(), rr, ours, theirs, ours / theirs);
    }
    let _ = writeln!(m, "\n![factors vs Table 4-2](factors_vs_table_4_2.svg)\n");
    let _ = writeln!(m, "The mean knee factors are larger than the study's because gait2392's knee muscles have less moment capacity per unit activation than AnyBody's leg (see *Knee capacity* below): the same subject force needs a higher activation, so the ratio is higher. The ranking of subjects (the correlation) is what the tuning transfers. The hip groups follow Table 4-2 less closely: {}, and hip channels whose trial is a knee test or a braking trial can be idle (listed under Warnings; a group left without channels is {FALLBACK_FACTOR:.1}). The hip capacities are not analysed here.\n", hip_abduction_sentence(&r.subjects));
    let _ = writeln!(m, "| subject | knee_flexors | Table 4-2 | knee_extensors | Table 4-2 | hip_abductors | Table 4-2 | hip_adductors | Table 4-2 |");
    let _ = writeln!(m, "|---|---|---|---|---|---|---|---|---|");
    for s in &r.subjects {
        let mut row = format!("| {} ", s.id);
        for (g, _) in GROUP_CHANNELS {
            let _ = write!(row, "| {:.3} | {:.2} ", s.result.factor(g), study_factor(&s.study, g));
        }
        let _ = writeln!(m, "{row}|");
    }

    let _ = writeln!(m, "\n## Channels against Appendix D\n");
    let (ga, bf) = appendix_d_repeats(&r.subjects);
    let _ = writeln!(m, "Appendix D's Model column repeats values across channels: GMED equals AL for {ga} of {n} subjects and BFLH equals BFSH for {bf} of {n}, even where the two channels come from different trials{}. The study's model values therefore look like one number per group (or per trial level) rather than per-muscle activations; our values are per channel.\n", appendix_d_example(&r.subjects));
    let _ = writeln!(m, "| subject | channel | trial | measured | model | ratio | at level | beta | App. D model | App. D ratio |");
    let _ = writeln!(m, "|---|---|---|---|---|---|---|---|---|---|");
    for s in &r.subjects {
        let d = s.study.study.appendix_d.as_ref();
        for ch in TUNING_CHANNELS {
            let row = d.and_then(|d| d.get(channel(ch)));
            let (dm, dr) = row.map(|x| (format!("{:.2}", x.model), format!("{:.2}", x.ratio))).unwrap_or(("-".into(), "-".into()));
            match s.result.channel(ch) {
                Some(c) => {
                    let _ = writeln!(m, "| {} | {} | {} | {:.2} | {:.3} | {:.3} | {} | {:.3} | {} | {} |", s.id, ch, c.trial, c.measured_activation, c.model_activation, c.ratio, if c.at_max_level { "yes" } else { "no" }, c.beta, dm, dr);
                }
                None => {
                    let _ = writeln!(m, "| {} | {} | (not tuned) | | | | | | {} | {} |", s.id, ch, dm, dr);
                }
            }
        }
    }
    let warned: Vec<&SubjectTuning> = r.subjects.iter().filter(|s| !s.result.warnings.is_empty()).collect();
    let _ = writeln!(m, "\nWarnings: {}", if warned.is_empty() { "none." } else { "" });
    for s in warned {
        for w in &s.result.warnings {
            let _ = writeln!(m, "- {}: {}", s.id, w);
        }
    }

    let _ = writeln!(m, "\n## Belt-position sensitivity\n");
    let _ = writeln!(m, "Both belts moved together (tibia and femur fraction equal); braking trials do not depend on the belts. Mean factor over the subjects and the correlation with Table 4-2:\n");
    let _ = write!(m, "| group |");
    for f in BELT_SENSITIVITY {
        let _ = write!(m, " mean @ {f} |");
    }
    for f in BELT_SENSITIVITY {
        let _ = write!(m, " r @ {f} |");
    }
    let _ = writeln!(m, "\n|---|{}", "---|".repeat(2 * BELT_SENSITIVITY.len()));
    for ((g, means), (_, rs)) in sensitivity_means(&r.subjects).iter().zip(sensitivity_correlations(&r.subjects)) {
        let _ = write!(m, "| {} |", g.name());
        for v in means {
            let _ = write!(m, " {v:.3} |");
        }
        for v in rs {
            let _ = write!(m, " {v:.3} |");
        }
        let _ = writeln!(m);
    }
    let f0 = DEFAULT_BELT_FRACTION;
    let (lo, hi) = (BELT_SENSITIVITY[0], BELT_SENSITIVITY[BELT_SENSITIVITY.len() - 1]);
    let _ = writeln!(m, "\nThe belt acts through its lever arm: moving it from {f0:.1} to {lo:.1} ({hi:.1}) of the segment scales an MVC test's moment by about {:.2} ({:.2}) and the ratios of that test's channels nearly in proportion (gravity and the coupled knee translation aside). The correlation barely moves, since every subject's lever changes by the same fraction.\n", lo / f0, hi / f0);
    let _ = writeln!(m, "![belt sensitivity](belt_sensitivity.svg)\n");

    let _ = writeln!(m, "## Knee capacity\n");
    let _ = writeln!(m, "The largest knee moment the unscaled gait2392 leg's muscles hold at full activation with Table A1 strengths: min/max with a {UNIT_DEMAND_NM} N m demand on knee_angle alone, capacity = {UNIT_DEMAND_NM}/beta; posture as the MVC tests except the knee; the hip coordinates held by supports. *MVC*: ankle and subtalar are the muscles' with zero demand, as in the tuning's MVC tests (gastrocnemius's ankle moment must then be balanced); *ankle held*: they are supported too (the pure knee capacity).\n");
    let _ = writeln!(m, "| knee_angle (deg) | extension, MVC (N m) | flexion, MVC (N m) | extension, ankle held (N m) | flexion, ankle held (N m) |");
    let _ = writeln!(m, "|---|---|---|---|---|");
    for c in &r.capacity {
        let _ = writeln!(m, "| {:.0} | {:.1} | {:.1} | {:.1} | {:.1} |", c.knee_angle_deg, c.extension_mvc, c.flexion_mvc, c.extension_ankle_held, c.flexion_ankle_held);
    }
    let mvc_knee = MVC_POSTURE_DEG[3];
    let nan = CapacityRow { knee_angle_deg: mvc_knee, extension_ankle_held: f64::NAN, flexion_ankle_held: f64::NAN, extension_mvc: f64::NAN, flexion_mvc: f64::NAN };
    let at90 = r.capacity.iter().find(|c| c.knee_angle_deg == mvc_knee).copied().unwrap_or(nan);
    let (ie, ne, iflex, nf) = r.implied_capacity;
    let (oe, of) = (ours_implied(&r.subjects, "knee_extension"), ours_implied(&r.subjects, "knee_flexion"));
    let _ = writeln!(m, "\nAt knee {} deg, unscaled leg: **{:.0} N m extension, {:.0} N m flexion** under the MVC conditions ({:.0} and {:.0} N m with the ankle held).\n", -mvc_knee, at90.extension_mvc, at90.flexion_mvc, at90.extension_ankle_held, at90.flexion_ankle_held);
    let _ = writeln!(m, "Like for like with the study: the knee moment each subject's MVC force demands (our belt geometry on the subject-scaled leg, gravity included) per unit of model activation. For AnyBody that activation is Appendix D's model value for RF where RF's trial is knee extension ({ne} subjects) and for BFLH in knee flexion ({nf} subjects); for gait2392 it is our trial's level beta (all {n} subjects).\n");
    let _ = writeln!(m, "| | extension (N m) | flexion (N m) |");
    let _ = writeln!(m, "|---|---|---|");
    let _ = writeln!(m, "| AnyBody leg, implied by Table 3-5 and Appendix D | {ie:.0} | {iflex:.0} |");
    let _ = writeln!(m, "| gait2392, MVC trials (subject scale) | {oe:.0} | {of:.0} |");
    let _ = writeln!(m, "| ratio AnyBody / gait2392 | {:.2} | {:.2} |\n", ie / oe, iflex / of);
    let _ = writeln!(m, "These capacity ratios are what the mean knee factors inherit (legforce / study: knee extensors {:.2}, knee flexors {:.2}, see above). The tuning does not try to remove them: the belts and strengths are not adjusted to the table.\n",
        r.mean_factors.iter().find(|x| x.0 == Group::KneeExtensors).map(|x| x.1 / x.2).unwrap_or(f64::NAN),
        r.mean_factors.iter().find(|x| x.0 == Group::KneeFlexors).map(|x| x.1 / x.2).unwrap_or(f64::NAN));
    let _ = writeln!(m, "![knee capacity](knee_capacity.svg)\n");
    let _ = writeln!(m, "Files: [tuning.json](tuning.json) (all numbers), [factors_vs_table_4_2.svg](factors_vs_table_4_2.svg), [knee_capacity.svg](knee_capacity.svg), [belt_sensitivity.svg](belt_sensitivity.svg).");
    m
}

fn summary_json(r: &ReportSummary) -> Value {
    let subjects: Vec<Value> = r
        .subjects
        .iter()
        .map(|s| {
            let mut t = super::to_json(&s.result);
            t["id"] = json!(s.id);
            t["table_4_2"] = Value::Object(GROUP_CHANNELS.iter().map(|(g, _)| (g.name().to_string(), json!(study_factor(&s.study, *g)))).collect());
            t["belt_sensitivity"] = Value::Array(
                BELT_SENSITIVITY
                    .iter()
                    .zip(&s.sensitivity)
                    .map(|(f, gs)| json!({"belt_fraction": f, "group_factors": Value::Object(gs.iter().map(|(g, v)| (g.name().to_string(), json!(v))).collect())}))
                    .collect(),
            );
            t
        })
        .collect();
    json!({
        "subjects": subjects,
        "correlation": Value::Object(r.correlation.iter().map(|(g, v)| (g.name().to_string(), json!(v))).collect()),
        "mean_factors": Value::Object(r.mean_factors.iter().map(|(g, o, t)| (g.name().to_string(), json!({"legforce": o, "table_4_2": t}))).collect()),
        "knee_capacity_Nm": r.capacity.iter().map(|c| json!({"knee_angle_deg": c.knee_angle_deg, "extension_mvc": c.extension_mvc, "flexion_mvc": c.flexion_mvc, "extension_ankle_held": c.extension_ankle_held, "flexion_ankle_held": c.flexion_ankle_held})).collect::<Vec<_>>(),
        "gait2392_mvc_trials_capacity_Nm": {"extension": ours_implied(&r.subjects, "knee_extension"), "flexion": ours_implied(&r.subjects, "knee_flexion")},
        "implied_anybody_capacity_Nm": {"extension": r.implied_capacity.0, "extension_subjects": r.implied_capacity.1, "flexion": r.implied_capacity.2, "flexion_subjects": r.implied_capacity.3},
    })
}
