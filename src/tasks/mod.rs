//! Predictions: a request (the study's braking/bracing task, or a generic
//! load case) becomes a scaled model and a [`LoadCase`], solved by inverse
//! statics and recruitment; the answer is a [`Prediction`], what the CLI
//! prints and the service returns.

pub mod channels;
pub mod conventions;
pub mod loadcase;
pub mod moment_arms;
pub mod request;
pub mod response;

pub use loadcase::{solve, LegCase, LegSolution, LoadCase, Solution, SolveError};
pub use request::{Anthropometry, PredictionRequest, Strength, Task};
pub use response::{muscle_mass_kg, MassBasis, Prediction, MUSCLE_DENSITY_KG_M3};

use crate::geometry::Workspace;
use crate::input::FieldError;
use crate::model::Model;
use crate::recruit::RecruitSettings;

/// A prediction request to its response. Input outside the rules is a
/// [`FieldError`] naming the field; a problem without a solution (infeasible,
/// no convergence) is `(problem)` with the reason.
pub fn predict(model: &Model, request: &PredictionRequest) -> Result<Prediction, FieldError> {
    request.validate()?;
    predict_case(model, request)
}

/// [`predict`] without the range rules of [`PredictionRequest::validate`]: for
/// studies of the model itself that load it outside the study's conventions
/// (the validation report's sign flips). The model-dependent checks still apply.
pub fn predict_case(model: &Model, request: &PredictionRequest) -> Result<Prediction, FieldError> {
    match request {
        PredictionRequest::Task(_) => model.require_study_muscles("a task request (the study's braking and bracing)").map_err(|r| FieldError::new("task", r))?,
        PredictionRequest::LoadCase(l) if l.emg.is_some() => model.require_study_muscles("emg (the study's EMG channels)").map_err(|r| FieldError::new("emg", r))?,
        PredictionRequest::LoadCase(_) => {}
    }
    let (scaled, case) = request.load_case(model)?;
    let mut ws = Workspace::new(&scaled);
    let solution = solve(&scaled, &case, &mut ws, &RecruitSettings::default()).map_err(|e| FieldError::new("(problem)", e.to_string()))?;
    Ok(Prediction::new(&scaled, request, &solution))
}
