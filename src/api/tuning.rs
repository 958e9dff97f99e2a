//! Strength tuning of stored subjects: the input rule, one subject's tune-and-store,
//! and the tuning run (the nightly job) shared by `POST /v1/tuning-runs` and `legforce retune`.
//!
//! Input rule: a subject is tuned from its anthropometry and its **newest session**
//! (the most recently stored one, i.e. the largest session id; `session_date` is
//! informational). The profile records that session's id as `session_ids` and
//! `basis_session_id`. A profile is stale when the subject has a session with a
//! larger id; a tuning run tunes exactly the stale subjects not held back (below).
//!
//! Each subject's profile is committed in its own transaction, and the run's store
//! call refuses to add a profile that is no longer stale, so a run killed midway
//! keeps what it finished and a re-run does the rest without duplicates.
//!
//! Holds: a subject that fails in a run is recorded with the reason and a stamp of
//! the data it failed on (its `updated_at`, anthropometry and newest session id), and
//! later runs list it as "held" instead of tuning it, until a PUT or a new session
//! changes that data (or a profile is stored for it). Tuning is deterministic in its
//! input, so retrying the same data could only fail the same way, every night.

use crate::input::FieldError;
use crate::store::{Claim, DataStamp, NewHold, NewProfile, ProfileRow, RunRow, RunSubject, SessionRow, Store, StoreError, SubjectRow};
use crate::tasks::conventions::{Pedal, SeedPosture};
use crate::tuning::{EmgMaxEntry, MvcForcesGiven, TuningAnthropometry, TuningCondition, TuningReport, TuningRequest};
use serde::Deserialize;
use serde_json::Value;
use std::collections::BTreeMap;

/// The tuning function (`tuning::tune_request` with the model bound; tests substitute their own).
pub type Tuner<'a> = dyn Fn(&TuningRequest) -> Result<TuningReport, FieldError> + Sync + 'a;

#[derive(Debug)]
pub enum TuneError {
    Store(StoreError),
    /// The subject has no session to tune from.
    NoSession { subject_id: i64 },
    /// The tuning refused the input built from this session.
    Refused { session_id: i64, error: FieldError },
    /// The tuning answered group factors that are not positive numbers.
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

/// What tuning reads of a stored session body (the sessions endpoint validated it
/// when it was stored; a body written by an older version may no longer parse).
#[derive(Deserialize)]
#[allow(non_snake_case)]
struct StoredSession {
    #[serde(default)]
    mvc_forces_N: MvcForcesGiven,
    #[serde(default)]
    trials: Vec<StoredTrial>,
    #[serde(default)]
    emg: BTreeMap<String, BTreeMap<String, f64>>,
    #[serde(default)]
    emg_max: BTreeMap<String, EmgMaxEntry>,
}

#[derive(Deserialize)]
struct StoredTrial {
    test: String,
    pedal: Pedal,
    posture: SeedPosture,
}

/// The tuning input from a subject and one of its sessions (the shape of a subjects/ file).
pub fn tune_input(subject: &SubjectRow, session: &SessionRow) -> Result<TuningRequest, FieldError> {
    let a = &subject.anthropometry;
    let b: StoredSession = crate::input::from_value(session.body.clone()).map_err(|e| FieldError::new(format!("session {}: {}", session.id, e.field), e.reason))?;
    let conditions = b
        .trials
        .into_iter()
        .map(|t| TuningCondition { emg: b.emg.get(&t.test).cloned(), test: t.test, pedal: t.pedal, posture: t.posture, task: None, level: None, knee_target_deg: None, source: None })
        .collect();
    Ok(TuningRequest {
        id: None,
        source: None,
        study: None,
        anthropometry: TuningAnthropometry { mass_kg: a.mass_kg, stature_cm: a.stature_cm, age_yr: None, knee_height_cm: None, buttock_knee_length_cm: None, hip_breadth_cm: None },
        segments: crate::subjects::Segments { hip_to_hip_cm: a.hip_to_hip_cm, femur_cm: a.femur_cm, leg_cm: a.leg_cm },
        mvc_forces_N: b.mvc_forces_N,
        conditions,
        emg_max: b.emg_max,
        tuning: None,
    })
}

/// The four group factors of a tuning report, checked: each a positive number.
pub fn group_factors(output: &TuningReport) -> Result<Value, TuneError> {
    let g = &output.group_factors;
    for (name, x) in [("knee_flexors", g.knee_flexors), ("knee_extensors", g.knee_extensors), ("hip_abductors", g.hip_abductors), ("hip_adductors", g.hip_adductors)] {
        if !(x.is_finite() && x > 0.0) {
            return Err(TuneError::BadOutput(format!("group_factors.{name} is not a positive number: {x}")));
        }
    }
    Ok(serde_json::to_value(g).expect("group factors serialise"))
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
    let session = store.newest_session(subject_id)?;
    tune_loaded(store, tuner, &subject, session.as_ref(), run_id, only_if_stale)
}

/// [`tune_subject`] on the rows already read, so that a failure can be held against
/// exactly the data that were tuned.
fn tune_loaded(
    store: &dyn Store,
    tuner: &Tuner,
    subject: &SubjectRow,
    session: Option<&SessionRow>,
    run_id: Option<i64>,
    only_if_stale: bool,
) -> Result<Option<ProfileRow>, TuneError> {
    let subject_id = subject.id;
    let session = session.ok_or(TuneError::NoSession { subject_id })?;
    if only_if_stale {
        if let Some(cur) = store.current_profile(subject_id)? {
            if cur.basis_session_id >= session.id {
                return Ok(None);
            }
        }
    }
    let refused = |error| TuneError::Refused { session_id: session.id, error };
    let output = tuner(&tune_input(subject, session).map_err(refused)?).map_err(refused)?;
    let profile = NewProfile {
        session_ids: vec![session.id],
        basis_session_id: session.id,
        group_factors: group_factors(&output)?,
        tuning: serde_json::to_value(&output).expect("a tuning report serialises"),
        tuning_run_id: run_id,
    };
    Ok(store.insert_profile(subject_id, &profile, only_if_stale)?)
}

/// Creates a run over the stale subjects, listing the held-back ones as "held".
pub fn start_run(store: &dyn Store) -> Result<RunRow, StoreError> {
    store.create_run_for_stale()
}

/// Tunes the run's pending subjects one after another, committing each outcome as it
/// comes; `progress(done, total, outcome)` after each, counting only the subjects the
/// run tunes (not the held ones). A subject that fails is held back from later runs
/// (see the module doc). Returns the finished run.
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
    work_run(store, tuner, run_id, &Worker::new(DEFAULT_LEASE_S), progress, stop)
}

/// How long a claimed subject stays its worker's, seconds, unless `--lease-secs` says
/// otherwise: far above one subject's tuning (well under a second with the engine),
/// so a live worker never loses a subject, and short enough that a crashed worker's
/// subject waits minutes, not a night, for another worker.
pub const DEFAULT_LEASE_S: f64 = 120.0;

/// How often a worker with nothing to claim looks again (the others' leases may expire).
const WAIT_POLL: std::time::Duration = std::time::Duration::from_millis(500);

/// One worker of a tuning run: its name in the run's claims and its lease.
#[derive(Clone, Debug)]
pub struct Worker {
    /// Host, process id and a random part: unique across replicas and restarts.
    pub id: String,
    pub lease_s: f64,
}

impl Worker {
    pub fn new(lease_s: f64) -> Worker {
        let mut b = [0u8; 4];
        let _ = getrandom::fill(&mut b);
        Worker { id: format!("{}:{}:{}", hostname(), std::process::id(), crate::util::hex(&b)), lease_s }
    }
}

fn hostname() -> String {
    let mut buf = [0u8; 256];
    // SAFETY: the buffer is valid for its length; gethostname NUL-terminates within it
    // when the name fits (and we cut at the first NUL or the end either way).
    let ok = unsafe { libc::gethostname(buf.as_mut_ptr().cast(), buf.len()) } == 0;
    let end = buf.iter().position(|&b| b == 0).unwrap_or(buf.len());
    if ok { String::from_utf8_lossy(&buf[..end]).into_owned() } else { "unknown-host".into() }
}

/// Works on a run beside any number of other workers (processes or replicas on the
/// same store): claims one pending subject at a time with a lease, tunes it and
/// commits its outcome, until nothing is pending; waits while the pending subjects
/// are all leased by others (a dead worker's lease expires and its subject is taken
/// over). `progress(done, total, outcome)` counts every worker's results, as stored.
/// A subject is tuned by the worker holding its lease; should a lease expire under a
/// live worker, the profile is still stored once (`insert_profile` with
/// `only_if_stale`) and the outcome recorded once (`finish_run_subject` only changes
/// a pending subject).
pub fn work_run(
    store: &dyn Store,
    tuner: &Tuner,
    run_id: i64,
    worker: &Worker,
    progress: &mut dyn FnMut(usize, usize, &RunSubject),
    stop: &dyn Fn() -> bool,
) -> Result<RunRow, StoreError> {
    loop {
        if stop() {
            store.finish_run(run_id, "interrupted")?;
            return store.get_run(run_id);
        }
        match store.claim_run_subject(run_id, &worker.id, worker.lease_s)? {
            Claim::Subject(subject_id) => {
                let outcome = run_one(store, tuner, run_id, subject_id)?;
                store.finish_run_subject(run_id, &outcome)?;
                let (done, total) = store.run_progress(run_id)?;
                progress(done, total, &outcome);
            }
            Claim::Wait => std::thread::sleep(WAIT_POLL),
            Claim::Done => return store.get_run(run_id),
        }
    }
}

/// One pending subject of a run. A failure is held against the rows this call read,
/// not re-read afterwards, so that an edit made while it was tuning voids the hold.
fn run_one(store: &dyn Store, tuner: &Tuner, run_id: i64, subject_id: i64) -> Result<RunSubject, StoreError> {
    let outcome = |status: &str, profile_id, error| RunSubject { subject_id, status: status.into(), profile_id, error, held_since: None };
    // Deleted since the run started: nothing to tune.
    let deleted = || outcome("skipped", None, Some("subject deleted".into()));
    let read = store.get_subject(subject_id).and_then(|subject| Ok((subject, store.newest_session(subject_id)?)));
    let (subject, session) = match read {
        Ok(rows) => rows,
        Err(StoreError::NotFound { .. }) => return Ok(deleted()),
        Err(e) => return Err(e),
    };
    let e = match tune_loaded(store, tuner, &subject, session.as_ref(), Some(run_id), true) {
        Ok(Some(p)) => return Ok(outcome("succeeded", Some(p.id), None)),
        // Up to date. If this run made the current profile, a worker stored it and
        // died (or lost its lease) before recording the outcome: the subject was tuned
        // by this run, once, and that is its outcome.
        Ok(None) => {
            let by_this_run = store.current_profile(subject_id)?.filter(|p| p.tuning_run_id == Some(run_id));
            return Ok(match by_this_run {
                Some(p) => outcome("succeeded", Some(p.id), None),
                None => outcome("skipped", None, None),
            });
        }
        Err(TuneError::Store(StoreError::NotFound { .. })) => return Ok(deleted()),
        // Not the data's fault: no hold; the run stops and ends interrupted.
        Err(TuneError::Store(e)) => return Err(e),
        Err(e) => e,
    };
    let reason = e.to_string();
    let stamp = DataStamp { subject_updated_at: subject.updated_at, anthropometry: subject.anthropometry, session_id: session.map(|x| x.id) };
    match store.hold_subject(&NewHold { subject_id, reason: reason.clone(), run_id: Some(run_id), stamp }) {
        Ok(_) => Ok(outcome("failed", None, Some(reason))),
        Err(StoreError::NotFound { .. }) => Ok(deleted()),
        Err(e) => Err(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::sqlite::SqliteStore;
    use serde_json::json;
    use crate::store::{Anthropometry, NewSubject};
    use std::sync::atomic::{AtomicUsize, Ordering};

    fn fake_tuner(input: &TuningRequest) -> Result<TuningReport, FieldError> {
        let k = input.mvc_forces_N.knee_extension.unwrap_or(1.0) / 1000.0;
        let group_factors = crate::tuning::TunedGroupFactors { knee_flexors: k, knee_extensors: k, hip_abductors: k, hip_adductors: k };
        Ok(TuningReport { channels: vec![], group_factors, warnings: vec![] })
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
        // First run: the process dies at the fourth subject (a panic here, SIGKILL in
        // tests/service_cli.rs); nothing is recorded for the subjects it did not finish.
        let calls = AtomicUsize::new(0);
        let crashing = |v: &TuningRequest| {
            if calls.fetch_add(1, Ordering::SeqCst) >= 3 {
                panic!("simulated crash");
            }
            fake_tuner(v)
        };
        let run = start_run(&store).unwrap();
        let died = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| execute_run(&store, &crashing, run.id, &mut |_, _, _| {})));
        assert!(died.is_err());
        let first = store.get_run(run.id).unwrap();
        assert_eq!(first.subjects.iter().filter(|s| s.status == "succeeded").count(), 3);
        assert!(store.held_subjects().unwrap().is_empty(), "a crash is not the data's fault");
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

    /// The tuning rule the real engine applies to mass, enough to fail one subject.
    fn mass_checking_tuner(input: &TuningRequest) -> Result<TuningReport, FieldError> {
        let m = input.anthropometry.mass_kg;
        if !(20.0..=300.0).contains(&m) {
            return Err(FieldError::new("anthropometry.mass_kg", format!("{m} kg is outside 20 to 300 kg")));
        }
        fake_tuner(input)
    }

    fn statuses(r: &RunRow) -> Vec<(i64, &str)> {
        r.subjects.iter().map(|s| (s.subject_id, s.status.as_str())).collect()
    }

    #[test]
    fn a_subject_that_fails_is_held_back_by_later_runs_until_its_data_change() {
        let (store, ids, _dir) = setup(3);
        let bad = ids[1];
        let mut a = store.get_subject(bad).unwrap();
        a.anthropometry.mass_kg = 10.0;
        store.update_subject(bad, &NewSubject { name: None, label: None, anthropometry: a.anthropometry.clone() }).unwrap();
        let run = |store: &SqliteStore| {
            let r = start_run(store).unwrap();
            let mut totals = vec![];
            let done = execute_run(store, &mass_checking_tuner, r.id, &mut |_, total, _| totals.push(total)).unwrap();
            (r, done, totals)
        };

        let (_, first, _) = run(&store);
        assert_eq!(first.status, "failed");
        assert_eq!(statuses(&first), vec![(ids[0], "succeeded"), (bad, "failed"), (ids[2], "succeeded")]);
        let reason = first.subjects[1].error.clone().unwrap();
        assert!(reason.contains("anthropometry.mass_kg: 10 kg is outside 20 to 300 kg"), "{reason}");
        let holds = store.held_subjects().unwrap();
        assert_eq!(holds.len(), 1);
        assert_eq!((holds[0].subject_id, holds[0].reason.as_str(), holds[0].run_id), (bad, reason.as_str(), Some(first.id)));

        // Unchanged data: listed as held with the reason and time, not tuned, not a failure.
        let (started, second, totals) = run(&store);
        assert_eq!(statuses(&started), vec![(bad, "held")]);
        assert_eq!(second.status, "succeeded");
        let held = &second.subjects[0];
        assert_eq!((held.error.as_deref(), held.held_since.as_deref()), (Some(reason.as_str()), Some(holds[0].failed_at.as_str())));
        assert!(totals.is_empty(), "a held subject is not tuned");

        // A new session: tried again (and fails again, a new failure on new data).
        store.create_session(bad, None, &json!({"mvc_forces_N": {"knee_extension": 600.0}, "trials": [], "emg_max": {}}), None, None).unwrap();
        let (started, third, _) = run(&store);
        assert_eq!(statuses(&started), vec![(bad, "pending")]);
        assert_eq!(statuses(&third), vec![(bad, "failed")]);
        assert_eq!(third.status, "failed");

        // An edit that fixes the mass: tuned, and the hold is gone for good.
        a.anthropometry.mass_kg = 70.0;
        store.update_subject(bad, &NewSubject { name: None, label: None, anthropometry: a.anthropometry }).unwrap();
        let (_, fourth, _) = run(&store);
        assert_eq!(statuses(&fourth), vec![(bad, "succeeded")]);
        assert!(store.held_subjects().unwrap().is_empty());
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
    fn a_subject_whose_worker_died_after_storing_its_profile_is_recorded_as_tuned_by_the_run() {
        let (store, ids, _dir) = setup(2);
        let run = start_run(&store).unwrap();
        // Worker A claims a subject, stores its profile and dies before recording the
        // outcome (SIGKILL in tests/retune_workers.rs hits this window by chance).
        let Claim::Subject(s) = store.claim_run_subject(run.id, "a", 0.05).unwrap() else { panic!("nothing to claim") };
        let stored = tune_loaded(&store, &fake_tuner, &store.get_subject(s).unwrap(), store.newest_session(s).unwrap().as_ref(), Some(run.id), true)
            .unwrap()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(100));
        // Worker B takes the expired lease over: the subject is the run's success, with
        // A's profile, not "skipped", and no second profile.
        let r = work_run(&store, &fake_tuner, run.id, &Worker::new(60.0), &mut |_, _, _| {}, &|| false).unwrap();
        assert_eq!(r.status, "succeeded");
        let took_over = r.subjects.iter().find(|x| x.subject_id == s).unwrap();
        assert_eq!((took_over.status.as_str(), took_over.profile_id), ("succeeded", Some(stored.id)));
        for id in ids {
            assert_eq!(store.list_profiles(id, 0, 10).unwrap().len(), 1, "subject {id}");
        }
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
