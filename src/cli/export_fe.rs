//! `legforce export-fe --input REQUEST_OR_PREDICTION.json --format lsdyna|json`:
//! muscle forces for the finite-element stage (study section 5.2.1).
//!
//! Per muscle and side: the force, the activation relative to the Table A1
//! strength (how the study set its FE model: force / Table A1 strength, not
//! the subject-tuned strength), and the muscle mass at the posture
//! (1056 kg/m^3 x PCSA x cos(pennation) x length, the length by `--mass-basis`).
//!
//! For LS-DYNA, a complete keyword file (`*KEYWORD` ... `*END`) that may be read
//! on its own or from a host deck through `*INCLUDE`: one `*DEFINE_CURVE_TITLE`
//! of activation per muscle (0 until `--t0`, a ramp to the target over `--ramp`,
//! 30 ms by default as Figure 5-2, held to 1 s), optionally a force curve beside
//! it (`--force-curves`), a `*MAT_MUSCLE` (`*MAT_156`) card per muscle that
//! references its activation curve and the study's Table A2 characteristic
//! curves (`--mat-muscle`), and `*ELEMENT_MASS_PART`
//! for the muscles an `--id-map` gives a host part for. Units by `--units`.
//!
//! Ids are fixed per muscle and side, whatever the list's order or filter: the
//! index k is the muscle's row in Table A1 order, right leg 1..35, left 36..70;
//! activation curve and material id = offset + k, force curve id = offset + 70 + k
//! (`--id-offset`, default 1000: curves 1001..1070 as before); with `--mat-muscle`
//! the three Table A2 curves shared by every card are offset + 141, 142, 143.
//!
//! One-foot braking solves the right leg only; the study applied the right leg's
//! forces to both legs of its FE model ("to prevent instability", section 5.2.1),
//! and so does `--legs both` (the default): the left leg gets the right leg's
//! forces, activations and masses. `--legs solved` writes the solved leg only.

use crate::input::{self, FieldError};
use crate::model::{Model, Side};
use crate::subjects::TableA2Curve;
use crate::tasks::{self, MassBasis, Prediction, PredictionRequest};
use serde::Deserialize;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// Default ramp time of the activation curve, s (Figure 5-2: 30 ms).
pub const RAMP_S: f64 = 0.030;
/// End time of the held part of the curve, s.
pub const HOLD_UNTIL_S: f64 = 1.0;
/// First curve id with the default offset (1000).
pub const FIRST_CURVE_ID: u32 = 1001;
/// Default `--id-offset`.
pub const DEFAULT_ID_OFFSET: u32 = 1000;
/// Muscles per leg in Table A1; the left leg's indices follow the right's.
pub const PER_LEG: u32 = 35;
/// Muscle density, kg/m^3 (Wickiewicz et al. 1983, section 2.2 of the study).
pub const DENSITY_KG_M3: f64 = 1056.0;

/// `*MAT_156` fields the study does not print, with their sources (docs/conventions.md).
/// SNO: initial stretch ratio, 1 (the muscle unstretched at the FE model's geometry).
pub const MAT156_SNO: f64 = 1.0;
/// SRM: maximum strain rate, 10 optimal fibre lengths per second (Delp 1990 / Zajac 1989 vmax = 10 l0/s), per s.
pub const MAT156_SRM_PER_S: f64 = 10.0;
/// SSM: strain at which the parallel element reaches the peak isometric stress, 0.6 (Thelen 2003,
/// young adults). LS-DYNA reads SSM and CER only when SSP = 0; with Table A2's passive curve as
/// SSP they are written for a reader who switches back to the exponential law.
pub const MAT156_SSM: f64 = 0.6;
/// CER: exponential shape constant of the parallel element, 5 (Thelen 2003's k_PE, young adults).
pub const MAT156_CER: f64 = 5.0;
/// The Table A2 curves follow the per-muscle ids: offset + 4 x 35 + 1, 2, 3 (SVS, SVR, SSP).
pub const TABLE_A2_FIRST: u32 = 4 * PER_LEG + 1;
/// DMP: damping constant, 0 (none; the study gives none).
pub const MAT156_DMP: f64 = 0.0;

/// What `--format` accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// `*DEFINE_CURVE` cards, one per muscle (LS-DYNA keyword format).
    Lsdyna,
    /// The same numbers as JSON.
    Json,
}

/// What `--legs` accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Legs {
    /// Both legs; a leg not solved (one-foot braking's left) mirrors the solved one, as the study did.
    #[default]
    Both,
    /// The legs the prediction solved, only.
    Solved,
}

/// What `--units` accepts: the host model's unit system.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Units {
    /// s, N, kg, m (stress Pa, density kg/m^3).
    #[default]
    #[value(name = "s-N")]
    SN,
    /// ms, kN, kg, mm (stress GPa = kN/mm^2, density kg/mm^3): THUMS, GHBMC.
    #[value(name = "mm-ms-kg-kN")]
    MmMsKgKn,
}

impl Units {
    pub fn name(self) -> &'static str {
        match self {
            Units::SN => "s-N",
            Units::MmMsKgKn => "mm-ms-kg-kN",
        }
    }
    /// Multipliers from SI: (time, force, length); mass is kg in both.
    fn factors(self) -> (f64, f64, f64) {
        match self {
            Units::SN => (1.0, 1.0, 1.0),
            Units::MmMsKgKn => (1e3, 1e-3, 1e3),
        }
    }
    pub fn time(self, s: f64) -> f64 {
        s * self.factors().0
    }
    pub fn force(self, n: f64) -> f64 {
        n * self.factors().1
    }
    pub fn length(self, m: f64) -> f64 {
        m * self.factors().2
    }
    pub fn stress(self, pa: f64) -> f64 {
        let (_, f, l) = self.factors();
        pa * f / (l * l)
    }
    pub fn density(self, kg_m3: f64) -> f64 {
        let l = self.factors().2;
        kg_m3 / (l * l * l)
    }
    /// (time, force, length, stress, density, mass) unit names.
    pub fn labels(self) -> [&'static str; 6] {
        match self {
            Units::SN => ["s", "N", "m", "Pa", "kg/m^3", "kg"],
            Units::MmMsKgKn => ["ms", "kN", "mm", "GPa (kN/mm^2)", "kg/mm^3", "kg"],
        }
    }
}

/// One muscle's entry in `--id-map`: the host model's ids.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapEntry {
    /// The host model's part of this muscle's truss/beam elements.
    pub part: Option<u64>,
}

/// `--id-map`: `{"Soleus_right": {"part": 81035}, ...}`, keys `NAME_SIDE` as the curve titles.
pub type IdMap = BTreeMap<String, MapEntry>;

/// Parse and check an `--id-map` file against the model: every key a muscle and side, every part positive and used once.
pub fn parse_id_map(model: &Model, text: &str) -> Result<IdMap, FieldError> {
    let v: Value = serde_json::from_str(text).map_err(|e| FieldError::new("--id-map", format!("not JSON: {e}")))?;
    let obj = v.as_object().ok_or_else(|| FieldError::new("--id-map", "want an object of \"NAME_SIDE\": {\"part\": ID}"))?;
    let mut map = IdMap::new();
    let mut seen: BTreeMap<u64, String> = BTreeMap::new();
    for (key, entry) in obj {
        let field = format!("--id-map.{key}");
        let (name, side) = key.rsplit_once('_').ok_or_else(|| FieldError::new(&field, "want NAME_right or NAME_left"))?;
        let side = match side {
            "right" => Side::Right,
            "left" => Side::Left,
            _ => return Err(FieldError::new(&field, "want NAME_right or NAME_left")),
        };
        if model.muscle_index(side, name).is_none() {
            return Err(FieldError::new(&field, format!("no muscle {name} in the model")));
        }
        let e: MapEntry = serde_json::from_value(entry.clone()).map_err(|e| FieldError::new(&field, e.to_string()))?;
        if let Some(p) = e.part {
            if p == 0 || p > 99_999_999 {
                return Err(FieldError::new(format!("{field}.part"), "want a part id 1..99999999"));
            }
            if let Some(other) = seen.insert(p, key.clone()) {
                return Err(FieldError::new(format!("{field}.part"), format!("part {p} is also {other}'s")));
            }
        }
        map.insert(key.clone(), e);
    }
    Ok(map)
}

/// The export's choices.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    pub legs: Legs,
    pub mass_basis: MassBasis,
    pub units: Units,
    pub id_offset: u32,
    /// Activation start (pre-activation before impact), ms.
    pub t0_ms: f64,
    /// Ramp duration, ms.
    pub ramp_ms: f64,
    /// A `*MAT_MUSCLE` card per muscle.
    pub mat_muscle: bool,
    /// A force curve beside each activation curve.
    pub force_curves: bool,
    pub id_map: Option<IdMap>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            legs: Legs::Both,
            mass_basis: MassBasis::Path,
            units: Units::SN,
            id_offset: DEFAULT_ID_OFFSET,
            t0_ms: 0.0,
            ramp_ms: RAMP_S * 1e3,
            mat_muscle: false,
            force_curves: false,
            id_map: None,
        }
    }
}

impl Options {
    /// The flags' ranges and combinations.
    pub fn check(&self) -> Result<(), FieldError> {
        let end_ms = HOLD_UNTIL_S * 1e3;
        if !self.t0_ms.is_finite() || self.t0_ms < 0.0 {
            return Err(FieldError::new("--t0", "want a time >= 0 ms"));
        }
        if !self.ramp_ms.is_finite() || self.ramp_ms <= 0.0 {
            return Err(FieldError::new("--ramp", "want a duration > 0 ms (a step would give two points at one time)"));
        }
        if self.t0_ms + self.ramp_ms >= end_ms {
            return Err(FieldError::new("--t0", format!("t0 + ramp must end before the curve's end, {end_ms} ms")));
        }
        if self.id_offset > 99_999_999 - (TABLE_A2_FIRST + 2) {
            return Err(FieldError::new("--id-offset", "ids must stay below 100000000 (8 digits)"));
        }
        if self.mat_muscle && self.force_curves {
            return Err(FieldError::new("--force-curves", "not with --mat-muscle: *MAT_156 references the activation curves and nothing would reference the force curves"));
        }
        Ok(())
    }
    fn t0_s(&self) -> f64 {
        self.t0_ms * 1e-3
    }
    fn ramp_s(&self) -> f64 {
        self.ramp_ms * 1e-3
    }
}

pub struct FeMuscle {
    pub name: String,
    pub side: String,
    pub force_n: f64,
    pub table_a1_activation: f64,
    pub mass_kg: f64,
    /// Fixed index: the Table A1 row, right leg 1..35, left 36..70.
    pub index: u32,
    pub curve_id: u32,
    pub force_curve_id: u32,
    pub material_id: u32,
    /// Table A1 strength, N, and PCSA, cm^2 (for `*MAT_156`'s PIS).
    pub strength_n: f64,
    pub pcsa_cm2: f64,
    /// Copied from the other leg (`--legs both` with one leg solved).
    pub mirrored: bool,
}

/// A prediction response (it has `muscles` and `max_activation`), or a request, predicted first.
pub fn prediction(model: &Model, v: Value) -> Result<Prediction, FieldError> {
    if v.get("muscles").is_some() && v.get("max_activation").is_some() {
        input::from_value(v)
    } else {
        tasks::predict(model, &input::from_value::<PredictionRequest>(v)?)
    }
}

/// Per side, per muscle (Table A1 order): the path length at the default pose of the
/// model scaled to the prediction's subject over the unscaled model's (1 without a subject).
fn length_scales(model: &Model, prediction: &Prediction) -> Result<[Vec<f64>; 2], FieldError> {
    let Some(subject) = &prediction.subject else { return Ok([vec![1.0; 35], vec![1.0; 35]]) };
    let scaled = model.scaled(&subject.segment_lengths_m, Some(subject.mass_kg)).map_err(|e| FieldError::new("subject", FieldError::from(e).to_string()))?;
    let zero = crate::geometry::LegPosture([0.0; crate::model::N_COORD]);
    let lengths = |m: &Model, side: Side| {
        let mut ws = crate::geometry::Workspace::new(m);
        crate::geometry::muscles::muscle_geometry(m, &mut ws, side, &zero).lengths.to_vec()
    };
    let ratio = |side: Side| lengths(&scaled, side).iter().zip(lengths(model, side)).map(|(a, b)| a / b).collect::<Vec<f64>>();
    Ok([ratio(Side::Right), ratio(Side::Left)])
}

/// The fixed index of a muscle and side: its Table A1 row (1-based), left after right.
fn fixed_index(model: &Model, side: Side, name: &str) -> Option<u32> {
    let idx = model.muscle_index(side, name)?;
    let row = model.leg(side).muscles.iter().position(|&j| j == idx)? as u32 + 1;
    Some(match side {
        Side::Right => row,
        Side::Left => PER_LEG + row,
    })
}

fn side_of(name: &str) -> Side {
    if name == "left" {
        Side::Left
    } else {
        Side::Right
    }
}

pub fn muscles(model: &Model, prediction: &Prediction, options: &Options) -> Result<Vec<FeMuscle>, FieldError> {
    options.check()?;
    let scales = length_scales(model, prediction)?;
    let mut out: Vec<FeMuscle> = Vec::with_capacity(70);
    for (i, m) in prediction.muscles.iter().enumerate() {
        let field = format!("muscles[{i}]");
        let idx = model.muscle_index(m.side, &m.name).ok_or_else(|| FieldError::new(format!("{field}.name"), format!("unknown muscle {}", m.name)))?;
        let muscle = &model.muscles[idx];
        for (k, x) in [("force_N", m.force_n), ("length_m", m.length_m)] {
            input::check_range(&format!("{field}.{k}"), x, (0.0, f64::MAX), if k == "force_N" { "N" } else { "m" })?;
        }
        let row = model.leg(m.side).muscles.iter().position(|&j| j == idx).expect("a leg's muscle");
        if out.iter().any(|o| o.name == m.name && o.side == m.side.name()) {
            return Err(FieldError::new(format!("{field}.name"), format!("{} {} is listed twice", m.name, m.side.name())));
        }
        let length = options
            .mass_basis
            .length_m(muscle, m.length_m, scales[m.side.index()][row])
            .ok_or_else(|| FieldError::new("mass_basis", format!("the model has no {} length for {}", options.mass_basis.name(), m.name)))?;
        out.push(FeMuscle {
            name: m.name.clone(),
            side: m.side.name().into(),
            force_n: m.force_n,
            table_a1_activation: m.force_n / muscle.strength_n,
            mass_kg: tasks::muscle_mass_kg(muscle, length),
            index: 0,
            curve_id: 0,
            force_curve_id: 0,
            material_id: 0,
            strength_n: muscle.strength_n,
            pcsa_cm2: muscle.pcsa_cm2,
            mirrored: false,
        });
    }
    let sides: Vec<&str> = ["right", "left"].into_iter().filter(|s| out.iter().any(|m| m.side == *s)).collect();
    if options.legs == Legs::Both && sides.len() == 1 {
        let other = if sides[0] == "right" { "left" } else { "right" };
        let copies: Vec<FeMuscle> = out.iter().map(|m| FeMuscle { name: m.name.clone(), side: other.into(), mirrored: true, ..*m }).collect();
        out.extend(copies);
    }
    for m in out.iter_mut() {
        let k = fixed_index(model, side_of(&m.side), &m.name).ok_or_else(|| FieldError::new("muscles", format!("no {} {} in the model", m.name, m.side)))?;
        m.index = k;
        m.curve_id = options.id_offset + k;
        m.material_id = options.id_offset + k;
        m.force_curve_id = options.id_offset + 2 * PER_LEG + k;
    }
    Ok(out)
}

pub fn to_json(ms: &[FeMuscle], options: &Options) -> Value {
    let mut v = json!({
        "ramp_s": options.ramp_s(),
        "t0_s": options.t0_s(),
        "mass_basis": options.mass_basis.name(),
        "muscles": ms.iter().map(|m| {
            let mut v = json!({"name": m.name, "side": m.side, "force_N": m.force_n, "activation_table_a1": m.table_a1_activation, "mass_kg": m.mass_kg, "curve_id": m.curve_id});
            if options.force_curves {
                v["force_curve_id"] = json!(m.force_curve_id);
            }
            if options.mat_muscle {
                v["material_id"] = json!(m.material_id);
            }
            if m.mirrored {
                v["mirrored"] = json!(true);
            }
            v
        }).collect::<Vec<_>>(),
        "total_mass_kg": ms.iter().map(|m| m.mass_kg).sum::<f64>(),
    });
    if options.mat_muscle {
        v["table_a2_curve_ids"] = Value::Object(table_a2_curves(options).iter().map(|(id, name, _)| (name.to_string(), json!(id))).collect());
    }
    v
}

/// A real in a fixed 10-character field (LS-DYNA's default format), at most 9
/// characters right-aligned so that fields never touch: six significant digits
/// where they fit in plain notation, else E notation (five or more significant digits).
pub fn f10(x: f64) -> String {
    fixed(x, 10)
}

/// A real right-aligned in a field of `width`, at most `width - 1` characters.
fn fixed(x: f64, width: usize) -> String {
    let room = width - 1;
    let s = if x == 0.0 {
        "0".to_string()
    } else {
        let mag = x.abs().log10().floor() as i32;
        let p = (5 - mag).max(0) as usize;
        let plain = format!("{x:.p$}");
        let plain = if plain.contains('.') { plain.trim_end_matches('0').trim_end_matches('.').to_string() } else { plain };
        if plain.len() <= room && mag >= -3 {
            plain
        } else {
            (0..=5).rev().map(|p| format!("{x:.p$e}")).find(|s| s.len() <= room).unwrap_or_else(|| format!("{x:.0e}"))
        }
    };
    format!("{s:>width$}")
}

/// A real in a 20-character curve-point field.
fn f20(x: f64) -> String {
    let plain = format!("{x:.9}");
    let s = if plain.len() <= 20 { plain } else { format!("{x:.12e}") };
    format!("{s:>20}")
}

fn curve(s: &mut String, id: u32, title: &str, header: &str, points: &[(f64, f64)]) {
    writeln!(s, "*DEFINE_CURVE_TITLE\n{title}").unwrap();
    writeln!(s, "$#    lcid      sidr       sfa       sfo      offa      offo    dattyp").unwrap();
    writeln!(s, "{:>10}{:>10}{}{}{}{}{:>10}", id, 0, f10(1.0), f10(1.0), f10(0.0), f10(0.0), 0).unwrap();
    writeln!(s, "{header}").unwrap();
    for &(t, v) in points {
        writeln!(s, "{}{}", f20(t), f20(v)).unwrap();
    }
}

/// The profile of Figure 5-2 in the chosen units: 0 until t0, a ramp to `target`, held to the end.
fn profile(options: &Options, target: f64) -> Vec<(f64, f64)> {
    let u = options.units;
    let (t0, t1, end) = (options.t0_s(), options.t0_s() + options.ramp_s(), HOLD_UNTIL_S);
    let mut pts = vec![(0.0, 0.0)];
    if t0 > 0.0 {
        pts.push((u.time(t0), 0.0));
    }
    pts.push((u.time(t1), target));
    pts.push((u.time(end), target));
    pts
}

/// Table A2's curves with their deck ids, in card order SVS, SVR, SSP. The ordinates are
/// force over strength and the abscissae dimensionless, so no unit system changes them.
fn table_a2_curves(options: &Options) -> [(u32, &'static str, &'static TableA2Curve); 3] {
    let c = &crate::subjects::embedded_study_tables().table_a2.curves;
    let id = |i: u32| options.id_offset + TABLE_A2_FIRST + i;
    [(id(0), "active_force_length", &c.active_force_length), (id(1), "active_force_velocity", &c.active_force_velocity), (id(2), "passive_force_length", &c.passive_force_length)]
}

/// The LS-DYNA keyword file.
///
/// `*MAT_MUSCLE` (`*MAT_156`), truss elements only; cards as in the LS-DYNA Keyword
/// User's Manual, Volume II (material models), *MAT_MUSCLE:
///   card 1: MID RO SNO SRM PIS SSM CER DMP
///   card 2: ALM SFR SVS SVR SSP
/// ALM, SFR, SVS, SVR, SSP: < 0 the absolute value is a curve id, > 0 a constant
/// (SSP = 0: the exponential passive law with CER and SSM). The same layout and
/// sign convention are in Altair's LS-DYNA input reader reference for *MAT_156
/// (help.altair.com, "mat_156_muscle_lsdyna_r": mat_ID, rho, SR_MAX, STS_MAX, STR,
/// CER, DAMP / FUNCT_1..4, FUNCT_1 < 0 the activation-versus-time curve).
pub fn to_lsdyna(ms: &[FeMuscle], options: &Options) -> String {
    let u = options.units;
    let [lt, lf, ll, ls, ld, lm] = u.labels();
    let mut s = String::new();
    writeln!(s, "*KEYWORD").unwrap();
    writeln!(s, "$ legforce export-fe: muscle activation curves for the FE stage (study section 5.2.1)").unwrap();
    writeln!(s, "$ a complete keyword file: read it on its own, or from a host deck with").unwrap();
    writeln!(s, "$   *INCLUDE").unwrap();
    writeln!(s, "$   this_file.k").unwrap();
    writeln!(s, "$ (*END below ends this file only; the host deck reads on after the *INCLUDE)").unwrap();
    writeln!(s, "$ units {}: time {lt}, force {lf}, length {ll}, stress {ls}, density {ld}, mass {lm}", u.name()).unwrap();
    writeln!(s, "$ ids: index k = Table A1 row, right leg 1..35, left 36..70; offset {}", options.id_offset).unwrap();
    writeln!(s, "$   activation curve = {0} + k, force curve = {0} + 70 + k, *MAT_156 id = {0} + k", options.id_offset).unwrap();
    writeln!(s, "$ mass basis: {} (1056 kg/m^3 x PCSA x cos(pennation) x length)", options.mass_basis.name()).unwrap();
    if ms.iter().any(|m| m.mirrored) {
        writeln!(s, "$ one leg solved: the other leg carries the same forces (the study's FE set-up, section 5.2.1)").unwrap();
    }
    writeln!(
        s,
        "$ activation = force / Table A1 strength; 0 until t0 = {} {lt}, ramp to the target over {} {lt}, held to {} {lt} (Figure 5-2)",
        u.time(options.t0_s()),
        u.time(options.ramp_s()),
        u.time(HOLD_UNTIL_S)
    )
    .unwrap();
    for m in ms {
        writeln!(
            s,
            "$ muscle {} {}: curve {}, force {:.6} {lf}, activation {:.6}, mass {:.5} {lm}{}",
            m.name,
            m.side,
            m.curve_id,
            u.force(m.force_n),
            m.table_a1_activation,
            m.mass_kg,
            if m.mirrored { " (mirrored)" } else { "" }
        )
        .unwrap();
        let title = format!("{}_{}", m.name, m.side);
        curve(&mut s, m.curve_id, &title, "$#                a1                  o1", &profile(options, m.table_a1_activation));
        if options.force_curves {
            curve(&mut s, m.force_curve_id, &format!("{title}_force"), &format!("$#          time {lt:>3}           force {lf:>3}"), &profile(options, u.force(m.force_n)));
        }
    }
    if options.mat_muscle {
        writeln!(s, "$ *MAT_MUSCLE (*MAT_156), one per muscle, for the host model's truss elements of that muscle.").unwrap();
        writeln!(s, "$ PIS = Table A1 strength / PCSA: give the truss the PCSA as its area (*SECTION_BEAM, ELFORM 3)").unwrap();
        writeln!(s, "$ and the full activation gives the Table A1 strength. RO 1056 kg/m^3 (Wickiewicz et al. 1983).").unwrap();
        writeln!(s, "$ SNO 1 (unstretched), SRM 10 l0/s (Delp 1990), SSM 0.6 and CER 5 (Thelen 2003), DMP 0;").unwrap();
        let a2 = table_a2_curves(options);
        writeln!(s, "$ SFR constant 1; SVS, SVR and SSP the study's Table A2 curves (after Delp 1990), shared by every card:").unwrap();
        for (id, name, c) in &a2 {
            writeln!(s, "$   {id} {name}: force / strength against {}", c.x).unwrap();
        }
        writeln!(s, "$ (Table A2's caption calls the abscissae strain; its numbers are stretch ratios, zero active force").unwrap();
        writeln!(s, "$ below 0.4 and the peak at 1.0, which is what SVS and SSP take). SSM and CER apply only when SSP = 0.").unwrap();
        writeln!(s, "$ ALM = -(activation curve id): the curve above.").unwrap();
        for (id, name, c) in &a2 {
            let pts: Vec<(f64, f64)> = c.points.iter().map(|p| (p[0], p[1])).collect();
            curve(&mut s, *id, &format!("TableA2_{name}"), "$#                a1                  o1", &pts);
        }
        let [svs, svr, ssp] = [a2[0].0, a2[1].0, a2[2].0].map(|id| -(id as f64));
        for m in ms {
            let pis_pa = m.strength_n / (m.pcsa_cm2 * 1e-4);
            writeln!(s, "*MAT_MUSCLE_TITLE\n{}_{}", m.name, m.side).unwrap();
            // An area converts as a length squared.
            writeln!(s, "$ PCSA {} {ll}^2, Table A1 strength {} {lf}", fixed(u.length(u.length(m.pcsa_cm2 * 1e-4)), 14).trim(), fixed(u.force(m.strength_n), 14).trim()).unwrap();
            writeln!(s, "$#     mid        ro       sno       srm       pis       ssm       cer       dmp").unwrap();
            writeln!(
                s,
                "{:>10}{}{}{}{}{}{}{}",
                m.material_id,
                f10(u.density(DENSITY_KG_M3)),
                f10(MAT156_SNO),
                f10(MAT156_SRM_PER_S / u.time(1.0)),
                f10(u.stress(pis_pa)),
                f10(MAT156_SSM),
                f10(MAT156_CER),
                f10(MAT156_DMP)
            )
            .unwrap();
            writeln!(s, "$#     alm       sfr       svs       svr       ssp").unwrap();
            writeln!(s, "{}{}{}{}{}", f10(-(m.curve_id as f64)), f10(1.0), f10(svs), f10(svr), f10(ssp)).unwrap();
        }
    }
    if let Some(map) = &options.id_map {
        let parts: Vec<(&FeMuscle, u64)> = ms.iter().filter_map(|m| map.get(&format!("{}_{}", m.name, m.side)).and_then(|e| e.part).map(|p| (m, p))).collect();
        if !parts.is_empty() {
            writeln!(s, "$ muscle masses on the host model's parts (--id-map): FINMASS = the part's final mass, {lm}").unwrap();
            // *ELEMENT_MASS_PART card: PID I8, ADDMASS F16, FINMASS F16 (the *ELEMENT
            // keywords' 8/16 layout, not 10-wide; as the dynars reader's schema has it).
            writeln!(s, "*ELEMENT_MASS_PART").unwrap();
            writeln!(s, "$#   pid         addmass         finmass").unwrap();
            for (m, p) in parts {
                writeln!(s, "$ {}_{}", m.name, m.side).unwrap();
                writeln!(s, "{:>8}{}{}", p, fixed(0.0, 16), fixed(m.mass_kg, 16)).unwrap();
            }
        }
    }
    writeln!(s, "*END").unwrap();
    s
}

pub fn run(model: &Model, text: &str, format: Format, options: &Options) -> Result<String, FieldError> {
    options.check()?;
    let p = prediction(model, input::parse(text)?)?;
    let ms = muscles(model, &p, options)?;
    Ok(match format {
        Format::Lsdyna => to_lsdyna(&ms, options),
        Format::Json => super::pretty(&to_json(&ms, options)),
    })
}
