//! Solver settings: interior-point tolerances and the recruitment-specific
//! tolerances of the staged formulations.

use super::problem::ProblemError;
use clarabel::solver::DefaultSettings;

/// Settings for [`solve`](super::solve). Plain data; `Default` gives the tested values.
#[derive(Debug, Clone, PartialEq)]
pub struct RecruitSettings {
    /// Iteration cap per interior-point solve (count).
    pub max_iter: u32,
    /// Wall-clock cap per interior-point solve, seconds (`INFINITY` = none; a finite cap makes results timing-dependent).
    pub time_limit_s: f64,
    /// Absolute duality-gap tolerance (objective units: activation, or activation^3 for power 3).
    pub tol_gap_abs: f64,
    /// Relative duality-gap tolerance (dimensionless).
    pub tol_gap_rel: f64,
    /// Primal/dual feasibility tolerance on the row-scaled problem (dimensionless).
    pub tol_feas: f64,
    /// Infeasibility-certificate tolerance, absolute and relative (dimensionless).
    pub tol_infeas: f64,
    /// Relative slack on a min/max level when later stages hold it (dimensionless):
    /// later stages require `a_i <= level * (1 + level_rel_tol) + level_abs_tol`.
    pub level_rel_tol: f64,
    /// Absolute slack on a held level (activation).
    pub level_abs_tol: f64,
    /// Lexicographic: a muscle is at the level when dual/normalized-slack ratio of its
    /// `a_i <= beta` row exceeds this, not when below its inverse; in between a
    /// verification LP decides (dimensionless, > 1).
    pub tight_ratio: f64,
    /// Lexicographic: a level at or below this fraction of the first level holds all
    /// remaining muscles in one last group (dimensionless).
    pub lex_floor_rel: f64,
    /// Lexicographic verification: a borderline muscle is at the level when its least
    /// activation over the optimal set is >= level * (1 - verify_rel_tol) (dimensionless).
    pub verify_rel_tol: f64,
    /// Fast path for the strictly convex stages: an interior-point guess at `guess_tol`
    /// (on a slab `guess_level_rel_tol` thick for min/max), polished exactly; the
    /// full-accuracy solve runs only if polishing fails (bool).
    pub fast_polish: bool,
    /// Certified fast path of the min/max criterion's min-norm stage: semismooth Newton
    /// on its dual, accepted only with a KKT certificate (`dual.rs`); Clarabel solves the
    /// stage when it is off or cannot certify (bool).
    pub dual_fast_path: bool,
    /// Certified fast path of the min/max level LP (stage 1): a bounded-variable simplex on
    /// the small equality basis, accepted only with a KKT certificate (`simplex.rs`);
    /// Clarabel solves the stage when it is off or cannot certify (bool).
    pub lp_fast_path: bool,
    /// Gap and feasibility tolerance of the guess (dimensionless).
    pub guess_tol: f64,
    /// Relative thickness of the level slab for the min/max guess (dimensionless);
    /// the polished answer uses the true cap (`level_rel_tol`).
    pub guess_level_rel_tol: f64,
    /// Accept a solution only if `||C f + S s - d|| <= max_residual_rel * ||d|| + max_residual_abs`
    /// (dimensionless); otherwise the status is `NumericalError`.
    pub max_residual_rel: f64,
    /// Absolute part of the residual acceptance (N·m).
    pub max_residual_abs: f64,
    /// `within_strength` is `max_activation <= 1 + strength_tol` (dimensionless).
    pub strength_tol: f64,
    /// Clarabel Ruiz equilibration on (bool).
    pub equilibrate: bool,
    /// Clarabel presolve (drops infinite bound rows; none are generated) on (bool).
    pub presolve: bool,
    /// Clarabel iterative refinement of KKT solves on (bool).
    pub iterative_refinement: bool,
    /// Clarabel static KKT regularization on (bool).
    pub static_regularization: bool,
    /// Clarabel direct KKT solver (`"qdldl"` or `"auto"`).
    pub direct_solve_method: String,
}

impl Default for RecruitSettings {
    fn default() -> Self {
        Self {
            max_iter: 100,
            time_limit_s: f64::INFINITY,
            tol_gap_abs: 1e-9,
            tol_gap_rel: 1e-9,
            tol_feas: 1e-9,
            tol_infeas: 1e-8,
            level_rel_tol: 1e-7,
            level_abs_tol: 1e-8,
            tight_ratio: 1e2,
            verify_rel_tol: 1e-6,
            lex_floor_rel: 1e-4,
            fast_polish: false,
            dual_fast_path: true,
            lp_fast_path: true,
            guess_tol: 1e-7,
            guess_level_rel_tol: 1e-5,
            max_residual_rel: 1e-6,
            max_residual_abs: 1e-6,
            strength_tol: 1e-9,
            equilibrate: true,
            presolve: true,
            iterative_refinement: true,
            static_regularization: true,
            direct_solve_method: "qdldl".to_string(),
        }
    }
}

impl RecruitSettings {
    /// Check ranges.
    pub fn validate(&self) -> Result<(), ProblemError> {
        let pos = |name: &'static str, v: f64| {
            if v > 0.0 && !v.is_nan() {
                Ok(())
            } else {
                Err(ProblemError::InvalidSetting { name, value: v, why: "must be > 0" })
            }
        };
        let nonneg = |name: &'static str, v: f64| {
            if v >= 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(ProblemError::InvalidSetting { name, value: v, why: "must be finite and >= 0" })
            }
        };
        if self.max_iter == 0 {
            return Err(ProblemError::InvalidSetting { name: "max_iter", value: 0.0, why: "must be >= 1" });
        }
        pos("time_limit_s", self.time_limit_s)?;
        pos("tol_gap_abs", self.tol_gap_abs)?;
        pos("tol_gap_rel", self.tol_gap_rel)?;
        pos("tol_feas", self.tol_feas)?;
        pos("tol_infeas", self.tol_infeas)?;
        nonneg("level_rel_tol", self.level_rel_tol)?;
        nonneg("level_abs_tol", self.level_abs_tol)?;
        if !(self.tight_ratio > 1.0 && self.tight_ratio.is_finite()) {
            return Err(ProblemError::InvalidSetting { name: "tight_ratio", value: self.tight_ratio, why: "must be finite and > 1" });
        }
        nonneg("verify_rel_tol", self.verify_rel_tol)?;
        nonneg("lex_floor_rel", self.lex_floor_rel)?;
        pos("guess_tol", self.guess_tol)?;
        nonneg("guess_level_rel_tol", self.guess_level_rel_tol)?;
        nonneg("max_residual_rel", self.max_residual_rel)?;
        nonneg("max_residual_abs", self.max_residual_abs)?;
        nonneg("strength_tol", self.strength_tol)?;
        if !matches!(self.direct_solve_method.as_str(), "qdldl" | "auto") {
            return Err(ProblemError::InvalidSetting {
                name: "direct_solve_method",
                value: f64::NAN,
                why: "must be \"qdldl\" or \"auto\"",
            });
        }
        Ok(())
    }

    /// The Clarabel settings these map to (never verbose).
    pub(crate) fn clarabel(&self) -> DefaultSettings<f64> {
        DefaultSettings {
            verbose: false,
            max_iter: self.max_iter,
            time_limit: self.time_limit_s,
            tol_gap_abs: self.tol_gap_abs,
            tol_gap_rel: self.tol_gap_rel,
            tol_feas: self.tol_feas,
            tol_infeas_abs: self.tol_infeas,
            tol_infeas_rel: self.tol_infeas,
            equilibrate_enable: self.equilibrate,
            presolve_enable: self.presolve,
            iterative_refinement_enable: self.iterative_refinement,
            static_regularization_enable: self.static_regularization,
            direct_solve_method: self.direct_solve_method.clone(),
            max_threads: 1,
            ..DefaultSettings::default()
        }
    }
}
