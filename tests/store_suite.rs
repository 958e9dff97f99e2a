//! The `Store` contract, one suite run on both backends: every test below runs as
//! `sqlite::NAME` and `postgres::NAME`, each on a fresh database (tests/store_common).
//! The PostgreSQL runs need `LEGFORCE_TEST_PG` (set by .ci/run, which starts a server).

mod store_common;

use legforce::store::*;
use serde_json::json;
use std::collections::BTreeSet;
use std::sync::{Arc, Barrier};
use store_common::Db;

both_backends!(
    subjects_page_by_cursor_and_update_and_delete,
    sessions_come_back_as_stored_and_page_by_cursor,
    idempotency_key_replays_and_refuses_a_different_body,
    one_idempotency_key_from_many_writers_stores_one_session,
    profiles_version_up_and_stale_insert_is_skipped,
    concurrent_profile_writers_get_consecutive_versions_and_one_stale_insert,
    a_hold_lasts_exactly_while_the_data_it_failed_on_are_unchanged,
    tokens_are_stored_hashed_and_expire_and_revoke,
    concurrent_seeders_store_the_set_once,
    runs_record_subjects_and_outcomes,
    claims_give_each_subject_to_one_worker_and_finish_the_run,
    an_expired_lease_is_taken_over_and_a_late_outcome_changes_nothing,
    workers_joining_at_once_share_one_run,
    concurrent_openers_migrate_once,
);

fn subject(mass_kg: f64) -> NewSubject {
    NewSubject {
        name: Some("a".into()),
        label: None,
        anthropometry: Anthropometry { mass_kg, stature_cm: 175.0, hip_to_hip_cm: 16.7, femur_cm: 42.0, leg_cm: 41.0 },
    }
}

fn profile(session_id: i64) -> NewProfile {
    NewProfile { session_ids: vec![session_id], basis_session_id: session_id, group_factors: json!({"knee_flexors": 0.5}), tuning: json!({}), tuning_run_id: None }
}

fn subjects_page_by_cursor_and_update_and_delete(db: &Db) {
    let s = &db.store;
    let ids: Vec<i64> = (0..5).map(|i| s.create_subject(&subject(60.0 + i as f64)).unwrap().id).collect();
    assert!(ids.windows(2).all(|w| w[0] < w[1]), "ids ascend: {ids:?}");
    let page1: Vec<i64> = s.list_subjects(0, 2).unwrap().iter().map(|r| r.id).collect();
    let page2: Vec<i64> = s.list_subjects(page1[1], 2).unwrap().iter().map(|r| r.id).collect();
    let page3: Vec<i64> = s.list_subjects(page2[1], 2).unwrap().iter().map(|r| r.id).collect();
    assert_eq!([page1, page2, page3].concat(), ids);
    assert!(s.list_subjects(ids[4], 2).unwrap().is_empty());
    assert_eq!(s.count_subjects().unwrap(), 5);

    let before = s.get_subject(ids[0]).unwrap();
    assert_eq!(before.anthropometry.mass_kg, 60.0);
    assert_eq!(before.created_at.len(), "2026-01-01T00:00:00.000Z".len(), "RFC 3339 with milliseconds: {}", before.created_at);
    std::thread::sleep(std::time::Duration::from_millis(5));
    let after = s.update_subject(ids[0], &NewSubject { label: Some("edited".into()), ..subject(61.5) }).unwrap();
    assert_eq!((after.anthropometry.mass_kg, after.label.as_deref(), &after.created_at), (61.5, Some("edited"), &before.created_at));
    assert!(after.updated_at > before.updated_at);
    assert_eq!(s.get_subject(ids[0]).unwrap(), after);

    s.delete_subject(ids[0]).unwrap();
    assert!(matches!(s.get_subject(ids[0]), Err(StoreError::NotFound { what: "subject", .. })));
    assert!(matches!(s.delete_subject(ids[0]), Err(StoreError::NotFound { .. })));
    assert!(matches!(s.update_subject(ids[0], &subject(70.0)), Err(StoreError::NotFound { .. })));
    assert_eq!(s.count_subjects().unwrap(), 4);
    // Ids are never reused, so a cursor never skips a new row.
    assert!(s.create_subject(&subject(70.0)).unwrap().id > ids[4]);
}

fn sessions_come_back_as_stored_and_page_by_cursor(db: &Db) {
    let s = &db.store;
    let a = s.create_subject(&subject(70.0)).unwrap().id;
    let b = s.create_subject(&subject(70.0)).unwrap().id;
    // Key order and number forms as sent (serde_json keeps order; the store must too).
    let body = json!({"z": 1, "a": [1.5, 2, -0.0001], "m": {"y": true, "b": null}});
    let emg = json!({"sources": [{"sha256": "ab"}], "notes": []});
    let (s1, replay) = s.create_session(a, Some("2026-01-02"), &body, Some(&emg), None).unwrap();
    assert!(!replay);
    assert_eq!(serde_json::to_string(&s1.body).unwrap(), serde_json::to_string(&body).unwrap());
    assert_eq!(s1.emg_processing.as_ref(), Some(&emg));
    let got = s.get_session(a, s1.id).unwrap();
    assert_eq!(got, s1);
    assert_eq!(serde_json::to_string(&got.body).unwrap(), serde_json::to_string(&body).unwrap());
    let more: Vec<i64> = (0..4).map(|i| s.create_session(a, None, &json!({"i": i}), None, None).unwrap().0.id).collect();
    assert_eq!(s.newest_session(a).unwrap().unwrap().id, more[3]);
    assert_eq!(s.newest_session(b).unwrap(), None);
    let p1: Vec<i64> = s.list_sessions(a, 0, 3).unwrap().iter().map(|r| r.id).collect();
    let p2: Vec<i64> = s.list_sessions(a, p1[2], 3).unwrap().iter().map(|r| r.id).collect();
    assert_eq!([p1, p2].concat(), [vec![s1.id], more].concat());
    assert!(s.list_sessions(a, 0, 10).unwrap()[1].emg_processing.is_none());
    // Another subject's session is not found under this one.
    assert!(matches!(s.get_session(b, s1.id), Err(StoreError::NotFound { what: "session", .. })));
    assert!(matches!(s.create_session(999_999, None, &body, None, None), Err(StoreError::NotFound { what: "subject", .. })));
    assert!(matches!(s.list_sessions(999_999, 0, 10), Err(StoreError::NotFound { .. })));
    s.delete_subject(a).unwrap();
    assert!(matches!(s.get_session(a, s1.id), Err(StoreError::NotFound { .. })));
}

fn idempotency_key_replays_and_refuses_a_different_body(db: &Db) {
    let s = &db.store;
    let sub = s.create_subject(&subject(70.0)).unwrap();
    let k = Idempotency { scope: "x".into(), key: "k1".into(), request_hash: "h1".into() };
    let (a, replay_a) = s.create_session(sub.id, None, &json!({"a":1}), None, Some(&k)).unwrap();
    let (b, replay_b) = s.create_session(sub.id, None, &json!({"a":1}), None, Some(&k)).unwrap();
    assert!(!replay_a && replay_b);
    assert_eq!(a, b);
    let k2 = Idempotency { request_hash: "h2".into(), ..k.clone() };
    assert!(matches!(s.create_session(sub.id, None, &json!({"a":2}), None, Some(&k2)), Err(StoreError::IdempotencyMismatch { .. })));
    assert_eq!(s.list_sessions(sub.id, 0, 10).unwrap().len(), 1);
    // The same key in another scope is another key.
    let other = Idempotency { scope: "y".into(), ..k.clone() };
    assert!(!s.create_session(sub.id, None, &json!({"a":1}), None, Some(&other)).unwrap().1);
    // Deleting the subject frees its keys.
    s.delete_subject(sub.id).unwrap();
    let again = s.create_subject(&subject(70.0)).unwrap();
    assert!(!s.create_session(again.id, None, &json!({"a":1}), None, Some(&k)).unwrap().1);
}

fn one_idempotency_key_from_many_writers_stores_one_session(db: &Db) {
    let sub = db.store.create_subject(&subject(70.0)).unwrap().id;
    let n = 6;
    // Separate stores: separate pools (PostgreSQL) or connections (SQLite), as replicas.
    let stores: Vec<Arc<dyn Store>> = (0..n).map(|_| db.reopen()).collect();
    let barrier = Arc::new(Barrier::new(n));
    let handles: Vec<_> = stores
        .into_iter()
        .map(|st| {
            let barrier = barrier.clone();
            std::thread::spawn(move || {
                let k = Idempotency { scope: "sessions".into(), key: "same".into(), request_hash: "h".into() };
                barrier.wait();
                st.create_session(sub, None, &json!({"x": 1}), None, Some(&k)).unwrap()
            })
        })
        .collect();
    let results: Vec<(SessionRow, bool)> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    assert_eq!(results.iter().filter(|(_, replay)| !replay).count(), 1, "exactly one writer stores");
    assert!(results.iter().all(|(r, _)| r.id == results[0].0.id));
    assert_eq!(db.store.list_sessions(sub, 0, 100).unwrap().len(), 1);
}

fn profiles_version_up_and_stale_insert_is_skipped(db: &Db) {
    let s = &db.store;
    let sub = s.create_subject(&subject(70.0)).unwrap();
    let (sess, _) = s.create_session(sub.id, None, &json!({}), None, None).unwrap();
    assert_eq!(s.stale_subjects().unwrap(), vec![sub.id]);
    assert_eq!(s.current_profile(sub.id).unwrap(), None);
    let p = profile(sess.id);
    let v1 = s.insert_profile(sub.id, &p, true).unwrap().unwrap();
    assert_eq!((v1.version, &v1.session_ids, &v1.group_factors), (1, &vec![sess.id], &json!({"knee_flexors": 0.5})));
    assert!(s.insert_profile(sub.id, &p, true).unwrap().is_none());
    assert!(s.stale_subjects().unwrap().is_empty());
    assert_eq!(s.insert_profile(sub.id, &p, false).unwrap().unwrap().version, 2);
    assert_eq!(s.current_profile(sub.id).unwrap().unwrap().version, 2);
    // Never overwritten: version 1 is as it was stored.
    assert_eq!(s.get_profile_version(sub.id, 1).unwrap(), v1);
    assert!(matches!(s.get_profile_version(sub.id, 3), Err(StoreError::NotFound { .. })));
    let page: Vec<i64> = s.list_profiles(sub.id, 1, 10).unwrap().iter().map(|p| p.version).collect();
    assert_eq!(page, vec![2]);
    // A new session makes it stale again.
    s.create_session(sub.id, None, &json!({}), None, None).unwrap();
    assert_eq!(s.stale_subjects().unwrap(), vec![sub.id]);
    assert!(matches!(s.insert_profile(999_999, &p, false), Err(StoreError::NotFound { .. })));
}

fn concurrent_profile_writers_get_consecutive_versions_and_one_stale_insert(db: &Db) {
    let sub = db.store.create_subject(&subject(70.0)).unwrap().id;
    let sess = db.store.create_session(sub, None, &json!({}), None, None).unwrap().0.id;
    let (writers, each) = (4, 5);
    let barrier = Arc::new(Barrier::new(writers));
    let handles: Vec<_> = (0..writers)
        .map(|_| {
            let (st, barrier) = (db.reopen(), barrier.clone());
            std::thread::spawn(move || {
                barrier.wait();
                (0..each).map(|_| st.insert_profile(sub, &profile(sess), false).unwrap().unwrap().version).collect::<Vec<_>>()
            })
        })
        .collect();
    let versions: BTreeSet<i64> = handles.into_iter().flat_map(|h| h.join().unwrap()).collect();
    assert_eq!(versions, (1..=(writers * each) as i64).collect::<BTreeSet<_>>(), "each version once, none skipped");

    // only_if_stale from many writers at once: one of them stores the profile.
    let sess2 = db.store.create_session(sub, None, &json!({}), None, None).unwrap().0.id;
    let barrier = Arc::new(Barrier::new(writers));
    let handles: Vec<_> = (0..writers)
        .map(|_| {
            let (st, barrier) = (db.reopen(), barrier.clone());
            std::thread::spawn(move || {
                barrier.wait();
                st.insert_profile(sub, &profile(sess2), true).unwrap().is_some()
            })
        })
        .collect();
    assert_eq!(handles.into_iter().map(|h| h.join().unwrap()).filter(|stored| *stored).count(), 1);
}

fn hold_on_current_data(s: &dyn Store, subject_id: i64, reason: &str) -> TuningHold {
    let sub = s.get_subject(subject_id).unwrap();
    let session_id = s.newest_session(subject_id).unwrap().map(|x| x.id);
    let stamp = DataStamp { subject_updated_at: sub.updated_at, anthropometry: sub.anthropometry, session_id };
    s.hold_subject(&NewHold { subject_id, reason: reason.into(), run_id: None, stamp }).unwrap()
}

fn held_ids(s: &dyn Store) -> Vec<i64> {
    s.held_subjects().unwrap().iter().map(|h| h.subject_id).collect()
}

fn a_hold_lasts_exactly_while_the_data_it_failed_on_are_unchanged(db: &Db) {
    let s = db.store.as_ref();
    let sub = s.create_subject(&subject(70.0)).unwrap();
    let other = s.create_subject(&subject(70.0)).unwrap();
    let (sess, _) = s.create_session(sub.id, None, &json!({}), None, None).unwrap();
    s.create_session(other.id, None, &json!({}), None, None).unwrap();

    let h = hold_on_current_data(s, sub.id, "mass_kg: 10 kg is outside 20 to 300 kg");
    assert_eq!(h.stamp.session_id, Some(sess.id));
    assert_eq!(held_ids(s), vec![sub.id]);
    assert_eq!(s.stale_subjects().unwrap(), vec![other.id], "a held subject is not stale for runs");
    let run = s.create_run_for_stale().unwrap();
    let rows: Vec<_> = run.subjects.iter().map(|r| (r.subject_id, r.status.as_str(), r.error.as_deref(), r.held_since.as_deref())).collect();
    assert_eq!(rows, vec![(sub.id, "held", Some(h.reason.as_str()), Some(h.failed_at.as_str())), (other.id, "pending", None, None)]);

    // A new session voids it.
    s.create_session(sub.id, None, &json!({}), None, None).unwrap();
    assert!(held_ids(s).is_empty());
    assert_eq!(s.stale_subjects().unwrap(), vec![sub.id, other.id]);

    // A PUT voids it, even one that leaves the values as they were (a later millisecond).
    hold_on_current_data(s, sub.id, "again");
    assert_eq!(held_ids(s), vec![sub.id]);
    std::thread::sleep(std::time::Duration::from_millis(5));
    s.update_subject(sub.id, &subject(70.0)).unwrap();
    assert!(held_ids(s).is_empty());

    // An edit by SQL that does not touch updated_at voids it too.
    hold_on_current_data(s, sub.id, "again");
    db.exec(&format!("UPDATE subjects SET mass_kg = 71 WHERE id = {}", sub.id));
    assert!(held_ids(s).is_empty());

    // A stored profile deletes it, whatever it was stamped with; so does deleting the subject.
    hold_on_current_data(s, sub.id, "again");
    let newest = s.newest_session(sub.id).unwrap().unwrap().id;
    s.insert_profile(sub.id, &profile(newest), false).unwrap();
    assert_eq!(db.query_i64("SELECT count(*) FROM tuning_holds"), 0);
    hold_on_current_data(s, other.id, "x");
    s.delete_subject(other.id).unwrap();
    assert_eq!(db.query_i64("SELECT count(*) FROM tuning_holds"), 0);
    let stamp = DataStamp { subject_updated_at: String::new(), anthropometry: subject(70.0).anthropometry, session_id: None };
    assert!(matches!(s.hold_subject(&NewHold { subject_id: other.id, reason: "x".into(), run_id: None, stamp }), Err(StoreError::NotFound { .. })));
}

fn tokens_are_stored_hashed_and_expire_and_revoke(db: &Db) {
    let s = &db.store;
    let hash = |c: char| std::iter::repeat_n(c, 64).collect::<String>();
    let id = s.create_token(&hash('a'), Scope::Write, Some("lab")).unwrap();
    assert_eq!(s.token_scope(&hash('a')).unwrap(), Some(Scope::Write));
    assert_eq!(s.token_scope(&hash('b')).unwrap(), None);
    assert_eq!(db.query_i64(&format!("SELECT count(*) FROM tokens WHERE sha256 = '{}'", hash('a'))), 1);
    // A hash is unique: the same one again is refused, not a second row.
    assert!(s.create_token(&hash('a'), Scope::Read, None).is_err());

    assert_eq!(s.list_tokens().unwrap()[0].last_used_at, None);
    assert_eq!(s.authenticate(&hash('a')).unwrap(), TokenCheck::Valid { id, scope: Scope::Write });
    let used = s.list_tokens().unwrap()[0].last_used_at.clone().expect("first use recorded");
    // Within the resolution no second write.
    s.authenticate(&hash('a')).unwrap();
    assert_eq!(s.list_tokens().unwrap()[0].last_used_at.as_deref(), Some(used.as_str()));
    assert_eq!(s.authenticate(&hash('z')).unwrap(), TokenCheck::Unknown);

    let short = s.create_token_with(&hash('c'), Scope::Admin, None, Some(1)).unwrap();
    assert!(short.expires_at.as_deref().unwrap() > short.created_at.as_str());
    assert!(matches!(s.authenticate(&hash('c')).unwrap(), TokenCheck::Valid { scope: Scope::Admin, .. }));
    std::thread::sleep(std::time::Duration::from_millis(1100));
    assert_eq!(s.authenticate(&hash('c')).unwrap(), TokenCheck::Expired);
    assert_eq!(s.token_scope(&hash('c')).unwrap(), None);

    let r1 = s.revoke_token(id).unwrap();
    assert_eq!(s.authenticate(&hash('a')).unwrap(), TokenCheck::Revoked);
    std::thread::sleep(std::time::Duration::from_millis(5));
    assert_eq!(s.revoke_token(id).unwrap().revoked_at, r1.revoked_at, "the first revocation time is kept");
    assert!(matches!(s.revoke_token(999_999), Err(StoreError::NotFound { what: "token", .. })));
    let ids: Vec<i64> = s.list_tokens().unwrap().iter().map(|t| t.id).collect();
    assert_eq!(ids, vec![id, short.id]);
}

fn concurrent_seeders_store_the_set_once(db: &Db) {
    let set: Vec<(NewSubject, serde_json::Value)> = (0..12).map(|i| (subject(60.0 + i as f64), json!({"i": i}))).collect();
    let set = Arc::new(set);
    let n = 4;
    let barrier = Arc::new(Barrier::new(n));
    let handles: Vec<_> = (0..n)
        .map(|_| {
            let (st, barrier, set) = (db.reopen(), barrier.clone(), set.clone());
            std::thread::spawn(move || {
                barrier.wait();
                st.seed_if_empty(&set).unwrap()
            })
        })
        .collect();
    let outcomes: Vec<SeedOutcome> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    assert_eq!(outcomes.iter().filter(|o| **o == SeedOutcome::Seeded(12)).count(), 1, "{outcomes:?}");
    assert_eq!(outcomes.iter().filter(|o| **o == SeedOutcome::AlreadyHas(12)).count(), n - 1, "{outcomes:?}");
    assert_eq!(db.store.count_subjects().unwrap(), 12);
    assert_eq!(db.query_i64("SELECT count(*) FROM sessions"), 12);
}

fn runs_record_subjects_and_outcomes(db: &Db) {
    let s = &db.store;
    let a = s.create_subject(&subject(70.0)).unwrap().id;
    let b = s.create_subject(&subject(70.0)).unwrap().id;
    let run = s.create_run(&[a, b]).unwrap();
    assert_eq!(run.status, "running");
    assert_eq!(run.finished_at, None);
    assert_eq!(run.subjects.iter().map(|x| (x.subject_id, x.status.as_str())).collect::<Vec<_>>(), vec![(a, "pending"), (b, "pending")]);
    let done = RunSubject { subject_id: a, status: "failed".into(), profile_id: None, error: Some("why".into()), held_since: None };
    s.finish_run_subject(run.id, &done).unwrap();
    assert_eq!(s.get_run(run.id).unwrap().subjects[0], done);
    assert_eq!(s.interrupt_stale_runs().unwrap(), 1);
    let r = s.get_run(run.id).unwrap();
    assert_eq!(r.status, "interrupted");
    assert!(r.finished_at.is_some());
    assert_eq!(s.interrupt_stale_runs().unwrap(), 0);
    assert!(matches!(s.get_run(999_999), Err(StoreError::NotFound { what: "tuning run", .. })));
    // A run over no stale subject is empty, not refused.
    assert!(s.create_run_for_stale().unwrap().subjects.is_empty());
}

/// A run over `n` subjects, each with one session.
fn run_of(db: &Db, n: usize) -> RunRow {
    for _ in 0..n {
        let id = db.store.create_subject(&subject(70.0)).unwrap().id;
        db.store.create_session(id, None, &json!({}), None, None).unwrap();
    }
    let run = db.store.create_run_for_stale().unwrap();
    assert_eq!(run.subjects.len(), n);
    run
}

fn claims_give_each_subject_to_one_worker_and_finish_the_run(db: &Db) {
    let run = run_of(db, 60).id;
    let workers = 4;
    let barrier = Arc::new(Barrier::new(workers));
    let handles: Vec<_> = (0..workers)
        .map(|w| {
            let (st, barrier) = (db.reopen(), barrier.clone());
            std::thread::spawn(move || {
                barrier.wait();
                let mut mine = vec![];
                loop {
                    match st.claim_run_subject(run, &format!("w{w}"), 60.0).unwrap() {
                        Claim::Subject(id) => {
                            mine.push(id);
                            st.finish_run_subject(run, &RunSubject { subject_id: id, status: "succeeded".into(), profile_id: None, error: None, held_since: None })
                                .unwrap();
                        }
                        Claim::Wait => std::thread::sleep(std::time::Duration::from_millis(5)),
                        Claim::Done => return mine,
                    }
                }
            })
        })
        .collect();
    let mut all: Vec<i64> = handles.into_iter().flat_map(|h| h.join().unwrap()).collect();
    all.sort();
    let expected: Vec<i64> = db.store.get_run(run).unwrap().subjects.iter().map(|s| s.subject_id).collect();
    assert_eq!(all, expected, "every subject claimed exactly once");
    let r = db.store.get_run(run).unwrap();
    assert_eq!(r.status, "succeeded");
    assert!(r.subjects.iter().all(|s| s.status == "succeeded"));
    assert_eq!(db.store.claim_run_subject(run, "late", 60.0).unwrap(), Claim::Done);
}

fn an_expired_lease_is_taken_over_and_a_late_outcome_changes_nothing(db: &Db) {
    let run = run_of(db, 2);
    let (a, b) = (run.subjects[0].subject_id, run.subjects[1].subject_id);
    let s = &db.store;
    // Worker 1 takes both with a short lease, then "dies".
    assert_eq!(s.claim_run_subject(run.id, "w1", 0.3).unwrap(), Claim::Subject(a));
    assert_eq!(s.claim_run_subject(run.id, "w1", 0.3).unwrap(), Claim::Subject(b));
    assert_eq!(s.claim_run_subject(run.id, "w2", 60.0).unwrap(), Claim::Wait, "leased subjects are not given out");
    std::thread::sleep(std::time::Duration::from_millis(400));
    assert_eq!(s.claim_run_subject(run.id, "w2", 60.0).unwrap(), Claim::Subject(a));
    let ok = |id, status: &str| RunSubject { subject_id: id, status: status.into(), profile_id: None, error: None, held_since: None };
    s.finish_run_subject(run.id, &ok(a, "succeeded")).unwrap();
    // Worker 1 was only slow: its outcome for a, now finished, is not recorded.
    s.finish_run_subject(run.id, &ok(a, "failed")).unwrap();
    assert_eq!(s.get_run(run.id).unwrap().subjects[0].status, "succeeded");
    assert_eq!(s.claim_run_subject(run.id, "w2", 60.0).unwrap(), Claim::Subject(b));
    assert_eq!(s.claim_run_subject(run.id, "w3", 60.0).unwrap(), Claim::Wait);
    s.finish_run_subject(run.id, &ok(b, "failed")).unwrap();
    assert_eq!(s.claim_run_subject(run.id, "w3", 60.0).unwrap(), Claim::Done);
    assert_eq!(s.get_run(run.id).unwrap().status, "failed", "a failed subject fails the run");
    // An interrupted run gives out nothing.
    let other = s.create_run(&[a]).unwrap();
    s.finish_run(other.id, "interrupted").unwrap();
    assert_eq!(s.claim_run_subject(other.id, "w", 60.0).unwrap(), Claim::Done);
    assert_eq!(s.get_run(other.id).unwrap().status, "interrupted");
}

fn workers_joining_at_once_share_one_run(db: &Db) {
    for _ in 0..3 {
        let id = db.store.create_subject(&subject(70.0)).unwrap().id;
        db.store.create_session(id, None, &json!({}), None, None).unwrap();
    }
    let n = 4;
    let barrier = Arc::new(Barrier::new(n));
    let handles: Vec<_> = (0..n)
        .map(|_| {
            let (st, barrier) = (db.reopen(), barrier.clone());
            std::thread::spawn(move || {
                barrier.wait();
                st.join_or_create_run().unwrap()
            })
        })
        .collect();
    let runs: Vec<RunRow> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    assert!(runs.iter().all(|r| r.id == runs[0].id), "one run: {:?}", runs.iter().map(|r| r.id).collect::<Vec<_>>());
    assert_eq!(runs[0].subjects.len(), 3);
    assert_eq!(db.query_i64("SELECT count(*) FROM tuning_runs"), 1);
    db.store.finish_run(runs[0].id, "interrupted").unwrap();
    assert_ne!(db.store.join_or_create_run().unwrap().id, runs[0].id, "a run no longer running is not joined");
}

fn concurrent_openers_migrate_once(db: &Db) {
    // `db` is migrated; the openers below get a new, empty database each time.
    let (fresh, _dropped) = match &db.kind {
        store_common::Kind::Sqlite(p) => (p.with_file_name("fresh.db").display().to_string(), None),
        store_common::Kind::Postgres { admin_url, .. } => {
            let (url, name) = store_common::pg_database(admin_url);
            (url, Some(store_common::PgDrop { admin_url: admin_url.clone(), name }))
        }
    };
    let n = 4;
    let barrier = Arc::new(Barrier::new(n));
    let handles: Vec<_> = (0..n)
        .map(|_| {
            let (spec, barrier) = (fresh.clone(), barrier.clone());
            std::thread::spawn(move || {
                barrier.wait();
                open(std::path::Path::new(&spec)).map(|_| ()).map_err(|e| e.to_string())
            })
        })
        .collect();
    for h in handles {
        h.join().unwrap().unwrap();
    }
    let again = open(std::path::Path::new(&fresh)).unwrap();
    assert_eq!(again.count_subjects().unwrap(), 0);
    if db.is_postgres() {
        let mut c = ::postgres::Client::connect(&fresh, ::postgres::NoTls).unwrap();
        let versions: Vec<i32> = c.query("SELECT version FROM legforce_schema ORDER BY version", &[]).unwrap().iter().map(|r| r.get(0)).collect();
        assert_eq!(versions, vec![1, 2, 3, 4, 5], "each migration recorded once");
    } else {
        let c = rusqlite::Connection::open(&fresh).unwrap();
        assert_eq!(c.query_row("PRAGMA user_version", [], |r| r.get::<_, i64>(0)).unwrap(), 5);
    }
}

/// PostgreSQL only: a server that is not there is Unavailable (the API's 503), within
/// the connect wait, never a hang; a store whose connections the server dropped
/// recovers by itself.
#[test]
fn postgres_unreachable_is_unavailable_and_dropped_connections_recover() {
    let t = std::time::Instant::now();
    // Port 1 on loopback: nothing listens (refused at once).
    match legforce::store::postgres::PostgresStore::connect("postgres://nobody@127.0.0.1:1/none") {
        Err(StoreError::Unavailable(m)) => assert!(!m.contains("password"), "{m}"),
        Err(e) => panic!("expected Unavailable, got {e}"),
        Ok(_) => panic!("connected to nothing"),
    }
    assert!(t.elapsed() < std::time::Duration::from_secs(5), "{:?}", t.elapsed());
    let Some(db) = store_common::postgres() else { return };
    db.store.create_subject(&subject(70.0)).unwrap();
    let name = match &db.kind {
        store_common::Kind::Postgres { name, .. } => name.clone(),
        _ => unreachable!(),
    };
    // As a server restart would: every connection of the store is closed under it.
    let admin = match &db.kind {
        store_common::Kind::Postgres { admin_url, .. } => admin_url.clone(),
        _ => unreachable!(),
    };
    let mut a = ::postgres::Client::connect(&admin, ::postgres::NoTls).unwrap();
    let killed: i64 = a
        .query_one(&format!("SELECT count(pg_terminate_backend(pid)) FROM pg_stat_activity WHERE datname = '{name}' AND pid <> pg_backend_pid()"), &[])
        .unwrap()
        .get(0);
    assert!(killed >= 1);
    assert_eq!(db.store.count_subjects().unwrap(), 1, "the pool replaces a dropped connection at checkout");
    db.store.ping().unwrap();
}
