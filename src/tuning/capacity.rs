//! Knee moment capacity per unit activation: the largest knee extension or
//! flexion moment the leg's muscles can hold with no activation above 1.
//!
//! Min/max recruitment is positively homogeneous: for a demand of 1 N m on
//! knee_angle alone, the optimal level beta gives the capacity 1/beta N m at
//! activation 1. The hip coordinates are always held by free supports (as the
//! MVC rig holds them). The ankle and subtalar either are held too
//! ([`AnkleIn::Held`]: the pure knee capacity, biarticular gastrocnemius free
//! to flex the knee) or are the muscles' with zero demand ([`AnkleIn::Muscles`]:
//! the MVC tests' conditions, where gastrocnemius's ankle moment must be
//! balanced by other muscles). Strengths as given (Table A1 for the baseline);
//! posture as the MVC tests except the knee angle.

use crate::geometry::{muscle_geometry, LegPosture, Workspace};
use crate::model::{Model, Side, LEG_COORDINATES, N_COORD};
use crate::recruit::{self, Criterion, RecruitSettings, RecruitmentProblem};
use nalgebra::{DMatrix, DVector};

/// Who holds the ankle and subtalar coordinates.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum AnkleIn {
    /// Free supports (nothing is asked of the muscles there).
    Held,
    /// The muscles, with zero demand (as in the MVC tests).
    Muscles,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum KneeAction {
    Extension,
    Flexion,
}

impl KneeAction {
    pub fn name(self) -> &'static str {
        match self {
            KneeAction::Extension => "extension",
            KneeAction::Flexion => "flexion",
        }
    }
    /// Sign of the knee_angle moment (OpenSim: positive = extension).
    fn sign(self) -> f64 {
        match self {
            KneeAction::Extension => 1.0,
            KneeAction::Flexion => -1.0,
        }
    }
}

/// The knee demand of a capacity solve, N m: min/max is positively homogeneous, so
/// capacity = UNIT_DEMAND_NM / beta.
pub const UNIT_DEMAND_NM: f64 = 1.0;

/// Capacity (N m at activation 1) of the right leg at `knee_angle_deg` (OpenSim sign, negative in flexion),
/// MVC posture otherwise, with `strengths` (Table A1 order, N).
pub fn knee_capacity(model: &Model, ws: &mut Workspace, knee_angle_deg: f64, action: KneeAction, ankle: AnkleIn, strengths: &[f64]) -> Result<f64, String> {
    let mut deg = super::mvc::MVC_POSTURE_DEG;
    deg[3] = knee_angle_deg;
    let q = LegPosture::from_degrees(deg);
    let g = muscle_geometry(model, ws, Side::Right, &q);
    let c = g.moment_arms.transpose();
    let mut d = DVector::zeros(N_COORD);
    d[3] = action.sign() * UNIT_DEMAND_NM;
    let others: Vec<usize> = match ankle {
        AnkleIn::Held => vec![0, 1, 2, 4, 5],
        AnkleIn::Muscles => vec![0, 1, 2],
    };
    let mut s = DMatrix::zeros(N_COORD, others.len());
    for (j, &k) in others.iter().enumerate() {
        s[(k, j)] = 1.0;
    }
    let p = RecruitmentProblem::new(c, d, DVector::from_column_slice(strengths))
        .with_criterion(Criterion::MinMax)
        .with_supports(s)
        .with_names(model.muscle_names.clone(), LEG_COORDINATES.iter().map(|c| c.to_string()).collect());
    let r = recruit::solve(&p, &RecruitSettings::default()).map_err(|e| e.to_string())?;
    if !r.status.is_solved() || r.max_activation <= 0.0 {
        return Err(format!("knee {} capacity at {knee_angle_deg} deg: {}", action.name(), r.status));
    }
    Ok(UNIT_DEMAND_NM / r.max_activation)
}

/// Baseline (Table A1) strengths of the right leg.
pub fn baseline_strengths(model: &Model) -> Vec<f64> {
    model.leg(Side::Right).muscles.iter().map(|&i| model.muscles[i].strength_n).collect()
}
