//! Strength tuning of stored subjects: the input rule, one subject's tune-and-store,
//! and the tuning run (the nightly job) shared by `POST /v1/tuning-runs` and `legforce retune`.
//!
//! Input rule: a subject is tuned from its anthropometry and its **newest session**
//! (the most recently stored one, i.e. the largest session id; `session_date` is
//! informational). The profile records that session's id as `session_ids` and
//! `basis_session_id`. A profile is stale when the subject has a session with a
//! larger id; a tuning run tunes exactly the stale subjects.
//!
//! Each subject's profile is committed in its own transaction, and the run's store
//! call refuses to add a profile that is no longer stale, so a run killed midway
//! keeps what it finished and a re-run does the rest without duplicates.

use crate::input::FieldError;
use crate::store::{NewProfile, ProfileRow, RunRow, RunSubject, SessionRow, Store, StoreError, SubjectRow};
use serde_json::{json, Map, Value};

/// The tuning function (tune_value with the model bound; tests substitute their own).
pub type Tuner<'a> = dyn Fn(&Value) -> Result<Value, FieldError> + Sync + 'a;

#[derive(Debug)]
pub enum TuneError {
    Store(StoreError),
    /// The subject has no session to tune from.
    NoSession { subject_id: i64 },
    /// tune_value refused the input built from this session.
    Refused { session_id: i64, error: FieldError },
    /// tune_value answered without four numeric group factors.
    BadOutput(String),
}

impl std::fmt::Display for TuneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TuneError::Store(e) => write!(f, "{e}"),
            TuneError::NoSession { subject_id } => write!(f, "subject {subject_id} has no session to tune from"),
            TuneError::Refused { session_id, error } => write!(f, "tuning refused session {session_id}: {error}"),
            TuneError::BadOutput(m) => write!(f, "tuning output: {m}"),
        }
    }
}

impl From<StoreError> for TuneError {
    fn from(e: StoreError) -> Self {
        TuneError::Store(e)
    }
}

/// tune_value's input from a subject and one of its sessions (the shape of a subjects/ file).
pub fn tune_input(subject: &SubjectRow, session: &SessionRow) -> Value {
    let a = &subject.anthropometry;
    let b = &session.body;
    let emg = b.get("emg").and_then(Value::as_object).cloned().unwrap_or_default();
    let conditions: Vec<Value> = b
        .get("trials")
        .and_then(Value::as_array)
        .map(|trials| {
            trials
                .iter()
                .map(|t| {
                    let mut c = Map::new();
                    for k in ["test", "pedal", "posture"] {
                        c.insert(k.into(), t.get(k).cloned().unwrap_or(Value::Null));
                    }
                    if let Some(e) = t.get("test").and_then(Value::as_str).and_then(|name| emg.get(name)) {
                        c.insert("emg".into(), e.clone());
                    }
                    Value::Object(c)
                })
                .collect()
        })
        .unwrap_or_default();
    json!({
        "anthropometry": {"mass_kg": a.mass_kg, "stature_cm": a.stature_cm},
        "segments": {"hip_to_hip_cm": a.hip_to_hip_cm, "femur_cm": a.femur_cm, "leg_cm": a.leg_cm},
        "mvc_forces_N": b.get("mvc_forces_N").cloned().unwrap_or(Value::Null),
        "conditions": conditions,
        "emg_max": b.get("emg_max").cloned().unwrap_or(Value::Null),
    })
}

/// The four group factors of a tune_value output.
pub fn group_factors(output: &Value) -> Result<Value, TuneError> {
    let g = output.get("group_factors").and_then(Value::as_object).ok_or_else(|| TuneError::BadOutput("no group_factors object".into()))?;
    let mut out = Map::new();
    for group in crate::model::Group::ALL {
        let x = g.get(group.name()).and_then(Value::as_f64).filter(|x| x.is_finite() && *x > 0.0);
        let x = x.ok_or_else(|| TuneError::BadOutput(format!("group_factors.{} is not a positive number", group.name())))?;
        out.insert(group.name().into(), json!(x));
    }
    Ok(Value::Object(out))
}

/// Tunes one subject from its newest session and stores a new profile version.
/// With `only_if_stale` (tuning runs), stores nothing and returns `None` when the
/// current profile already covers the newest session.
pub fn tune_subject(
    store: &dyn Store,
    tuner: &Tuner,
    subject_id: i64,
    run_id: Option<i64>,
    only_if_stale: bool,
) -> Result<Option<ProfileRow>, TuneError> {
    let subject = store.get_subject(subject_id)?;
    let session = store.newest_session(subject_id)?.ok_or(TuneError::NoSession { subject_id })?;
    if only_if_stale {
        if let Some(cur) = store.current_profile(subject_id)? {
            if cur.basis_session_id >= session.id {
                return Ok(None);
            }
        }
    }
    let output = tuner(&tune_input(&subject, &session)).map_err(|error| TuneError::Refused { session_id: session.id, error })?;
    let profile = NewProfile {
        session_ids: vec![session.id],
        basis_session_id: session.id,
        group_factors: group_factors(&output)?,
        tuning: output,
        tuning_run_id: run_id,
    };
    Ok(store.insert_profile(subject_id, &profile, only_if_stale)?)
}

/// Creates a run over the stale subjects (none: an empty, succeeded run).
pub fn start_run(store: &dyn Store) -> Result<RunRow, StoreError> {
    let subjects = store.stale_subjects()?;
    store.create_run(&subjects)
}

/// Tunes the run's pending subjects one after another, committing each outcome as it
/// comes; `progress(done, total, outcome)` after each. Returns the finished run.
pub fn execute_run(
    store: &dyn Store,
    tuner: &Tuner,
    run_id: i64,
    progress: &mut dyn FnMut(usize, usize, &RunSubject),
) -> Result<RunRow, StoreError> {
    execute_run_until(store, tuner, run_id, progress, &|| false)
}

/// [`execute_run`] that checks `stop` before each subject; when it says stop, the run
/// ends as "interrupted" (the subjects done so far keep their profiles).
pub fn execute_run_until(
    store: &dyn Store,
    tuner: &Tuner,
    run_id: i64,
    progress: &mut dyn FnMut(usize, usize, &RunSubject),
    stop: &dyn Fn() -> bool,
) -> Result<RunRow, StoreError> {
    let run = store.get_run(run_id)?;
    let total = run.subjects.len();
    let mut failed = false;
    let mut done = total - run.subjects.iter().filter(|s| s.status == "pending").count();
    for s in run.subjects.iter().filter(|s| s.status == "pending") {
        if stop() {
            store.finish_run(run_id, "interrupted")?;
            return store.get_run(run_id);
        }
        let outcome = match tune_subject(store, tuner, s.subject_id, Some(run_id), true) {
            Ok(Some(p)) => RunSubject { subject_id: s.subject_id, status: "succeeded".into(), profile_id: Some(p.id), error: None },
            Ok(None) => RunSubject { subject_id: s.subject_id, status: "skipped".into(), profile_id: None, error: None },
            // Deleted since the run started: nothing to tune.
            Err(TuneError::Store(StoreError::NotFound { .. })) => {
                RunSubject { subject_id: s.subject_id, status: "skipped".into(), profile_id: None, error: Some("subject deleted".into()) }
            }
            Err(TuneError::Store(e)) => return Err(e),
            Err(e) => {
                failed = true;
                RunSubject { subject_id: s.subject_id, status: "failed".into(), profile_id: None, error: Some(e.to_string()) }
            }
        };
        store.finish_run_subject(run_id, &outcome)?;
        done += 1;
        progress(done, total, &outcome);
    }
    store.finish_run(run_id, if failed { "failed" } else { "succeeded" })?;
    store.get_run(run_id)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::sqlite::SqliteStore;
    use crate::store::{Anthropometry, NewSubject};
    use std::sync::atomic::{AtomicUsize, Ordering};

    fn fake_tuner(input: &Value) -> Result<Value, FieldError> {
        let k = input["mvc_forces_N"]["knee_extension"].as_f64().unwrap_or(1.0) / 1000.0;
        Ok(json!({"channels": [], "warnings": [], "group_factors": {
            "knee_flexors": k, "knee_extensors": k, "hip_abductors": k, "hip_adductors": k}}))
    }

    fn setup(n: usize) -> (SqliteStore, Vec<i64>, std::path::PathBuf) {
        let mut b = [0u8; 8];
        getrandom::fill(&mut b).unwrap();
        let dir = std::env::temp_dir().join(format!("legforce-tuning-{}-{}", std::process::id(), u64::from_le_bytes(b)));
        std::fs::create_dir_all(&dir).unwrap();
        let store = SqliteStore::open(&dir.join("t.db")).unwrap();
        let mut ids = vec![];
        for _ in 0..n {
            let s = store
                .create_subject(&NewSubject {
                    name: None,
                    label: None,
                    anthropometry: Anthropometry { mass_kg: 70.0, stature_cm: 175.0, hip_to_hip_cm: 16.7, femur_cm: 42.0, leg_cm: 41.0 },
                })
                .unwrap();
            store.create_session(s.id, None, &json!({"mvc_forces_N": {"knee_extension": 500.0}, "trials": [], "emg_max": {}}), None, None).unwrap();
            ids.push(s.id);
        }
        (store, ids, dir)
    }

    #[test]
    fn a_run_that_stops_midway_is_completed_by_the_next_without_duplicates() {
        let (store, ids, _dir) = setup(6);
        // First run: the tuner "crashes" (fails hard) from the fourth subject on;
        // the run errors out of the loop the way a killed process would stop it.
        let calls = AtomicUsize::new(0);
        let crashing = |v: &Value| {
            if calls.fetch_add(1, Ordering::SeqCst) >= 3 {
                Err(FieldError::new("(crash)", "simulated"))
            } else {
                fake_tuner(v)
            }
        };
        let run = start_run(&store).unwrap();
        let first = execute_run(&store, &crashing, run.id, &mut |_, _, _| {}).unwrap();
        assert_eq!(first.status, "failed");
        assert_eq!(first.subjects.iter().filter(|s| s.status == "succeeded").count(), 3);
        // Re-run: only the three without a profile are stale and tuned.
        assert_eq!(store.stale_subjects().unwrap().len(), 3);
        let run2 = start_run(&store).unwrap();
        let second = execute_run(&store, &fake_tuner, run2.id, &mut |_, _, _| {}).unwrap();
        assert_eq!(second.status, "succeeded");
        assert_eq!(second.subjects.len(), 3);
        for id in ids {
            assert_eq!(store.list_profiles(id, 0, 10).unwrap().len(), 1, "subject {id}");
        }
        // A third run has nothing to do.
        assert!(start_run(&store).unwrap().subjects.is_empty());
    }

    #[test]
    fn a_stopped_run_ends_interrupted_and_keeps_what_it_did() {
        let (store, _ids, _dir) = setup(4);
        let run = start_run(&store).unwrap();
        let n = std::cell::Cell::new(0);
        let r = execute_run_until(&store, &fake_tuner, run.id, &mut |_, _, _| n.set(n.get() + 1), &|| n.get() >= 2).unwrap();
        assert_eq!(r.status, "interrupted");
        assert_eq!(r.subjects.iter().filter(|s| s.status == "succeeded").count(), 2);
        assert_eq!(store.stale_subjects().unwrap().len(), 2);
    }

    #[test]
    fn a_pending_run_resumed_twice_does_not_duplicate() {
        let (store, ids, _dir) = setup(3);
        let run = start_run(&store).unwrap();
        // Two processes executing the same run: the second finds nothing pending.
        execute_run(&store, &fake_tuner, run.id, &mut |_, _, _| {}).unwrap();
        let again = store.create_run(&ids).unwrap();
        let r = execute_run(&store, &fake_tuner, again.id, &mut |_, _, _| {}).unwrap();
        assert!(r.subjects.iter().all(|s| s.status == "skipped"));
        for id in ids {
            assert_eq!(store.list_profiles(id, 0, 10).unwrap().len(), 1);
        }
    }
}
