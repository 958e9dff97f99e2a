//! Algorithms on the model: forward kinematics, muscle lengths and moment
//! arms. Free functions `algo(model, workspace, inputs)`; every buffer they
//! write is in the caller's [`Workspace`], so one `Model` serves all threads.

pub mod kinematics;
pub mod muscles;
pub mod statics;
pub mod workspace;
pub mod wrap;

pub use kinematics::{forward_kinematics, LegPosture};
pub use muscles::{muscle_geometry, MuscleGeometry};
pub use workspace::Workspace;
