//! A processed EMG session (the `legforce emg process` output) as tuning input.
//!
//! The session gives what the EMG and force channels measured: the MVC test
//! forces (each MVC test's hold-window force) and, per channel, the test that
//! held its maximum (activation 1.0 by the session-wide normalization). The
//! subject gives the rest: anthropometry, segments, and the pedal loads and
//! postures of braking/bracing conditions (not in the EMG recordings).

use super::{EmgMaxEntry, MvcForcesGiven, TuningRequest, TUNING_CHANNELS};
use crate::emg::ProcessedSession;
use crate::study::{MvcTest, TestName};
use std::collections::BTreeMap;

/// `subject`'s tuning input with the session's MVC forces, channel maxima and
/// braking-trial activations in place of its own.
pub fn tuning_input(subject: &TuningRequest, session: &ProcessedSession) -> TuningRequest {
    let mut out = subject.clone();
    let mut forces = MvcForcesGiven::default();
    for t in &session.trials {
        match t.test {
            TestName::Mvc(m) => {
                let slot = match m {
                    MvcTest::KneeExtension => &mut forces.knee_extension,
                    MvcTest::KneeFlexion => &mut forces.knee_flexion,
                    MvcTest::HipExtension => &mut forces.hip_extension,
                    MvcTest::HipFlexion => &mut forces.hip_flexion,
                    MvcTest::HipAbduction => &mut forces.hip_abduction,
                    MvcTest::HipAdduction => &mut forces.hip_adduction,
                };
                *slot = Some(t.force_n);
            }
            TestName::Condition(_) => {
                if let Some(c) = out.conditions.iter_mut().find(|c| c.test == t.test.as_str()) {
                    // The recorded activations of the braking trial replace the subject's.
                    c.emg = Some(t.activation.iter().map(|(m, &a)| (m.as_str().to_string(), a)).collect());
                }
            }
        }
    }
    out.mvc_forces_N = forces;
    out.emg_max = session
        .channel_max
        .iter()
        .filter(|(m, _)| TUNING_CHANNELS.contains(&m.as_str()))
        .map(|(m, c)| (m.as_str().to_string(), EmgMaxEntry { test: Some(c.test.as_str().to_string()), trial: None, activation: Some(c.activation) }))
        .collect::<BTreeMap<_, _>>();
    out
}
