#!/usr/bin/env python3
"""The README's flow through the generated client, against a live `legforce serve`:
create a subject, post a session, tune it, predict with its current profile, and a
batch of two predictions (the profile's and the README's inline request).

    python3 clients/python/tests/readme_flow.py --base-url http://127.0.0.1:8080 \
        --write-token W --read-token R --session session.json --request request.json

--session: a session body (as POST /v1/subjects/{id}/sessions takes it);
--request: the README's prediction request. Prints one JSON object with what the
client returned (ids, versions, max_activation, the muscle forces), so that the caller
can compare it with the server's own answer; exits 1 on an unexpected status.
Needs the client's dependencies (httpx, attrs); run with clients/python on PYTHONPATH
or the package installed (pip install clients/python).
"""
import argparse
import json
import sys

from legforce_client import AuthenticatedClient
from legforce_client.api.predictions import predictions_batch, predictions_post
from legforce_client.api.sessions import sessions_create
from legforce_client.api.strength import strength_current, strength_tune_subject
from legforce_client.api.subjects import subjects_create
from legforce_client.models import BatchRequest, Prediction, SessionInput, SubjectInput, TaskRequest


def expect(what, response, status):
    if response.status_code != status or response.parsed is None:
        sys.exit(f"{what}: HTTP {int(response.status_code)}, expected {status}: {response.content[:300]!r}")
    return response.parsed


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--base-url", required=True)
    ap.add_argument("--write-token", required=True)
    ap.add_argument("--read-token", required=True)
    ap.add_argument("--session", required=True)
    ap.add_argument("--request", required=True)
    a = ap.parse_args()
    with open(a.session) as f:
        session = json.load(f)
    with open(a.request) as f:
        request = json.load(f)

    writer = AuthenticatedClient(base_url=a.base_url, token=a.write_token, raise_on_unexpected_status=True)
    reader = AuthenticatedClient(base_url=a.base_url, token=a.read_token, raise_on_unexpected_status=True)
    with writer, reader:
        subject = expect("create subject", subjects_create.sync_detailed(client=writer, body=SubjectInput.from_dict({"name": "client-flow", "anthropometry": request["subject"]})), 201)
        stored = expect("post session", sessions_create.sync_detailed(subject.id, client=writer, body=SessionInput.from_dict(session), idempotency_key="client-flow-1"), 201)
        replay = sessions_create.sync_detailed(subject.id, client=writer, body=SessionInput.from_dict(session), idempotency_key="client-flow-1")
        # A replay answers the stored session again: 201 with Idempotent-Replayed: true.
        if int(replay.status_code) != 201 or replay.headers.get("idempotent-replayed") != "true" or replay.parsed.id != stored.id:
            sys.exit(f"idempotent replay: HTTP {int(replay.status_code)}, session {getattr(replay.parsed, 'id', None)} (stored {stored.id}), headers {dict(replay.headers)}")
        profile = expect("tune", strength_tune_subject.sync_detailed(subject.id, client=writer), 201)
        current = expect("current profile", strength_current.sync_detailed(subject.id, client=reader), 200)
        by_profile = dict(request)
        by_profile.pop("subject")
        by_profile.pop("strength")
        by_profile.update({"subject_id": subject.id, "profile": "current"})
        one = expect("predict", predictions_post.sync_detailed(client=reader, body=TaskRequest.from_dict(by_profile)), 200)
        batch = expect("batch", predictions_batch.sync_detailed(client=reader, body=BatchRequest.from_dict({"requests": [by_profile, request]})), 200)
        items = []
        for k, item in enumerate(batch.results):
            if item.status != 200 or not isinstance(item.body, Prediction):
                sys.exit(f"batch item {k}: status {item.status}")
            items.append(item.body)

    def summary(p):
        d = p.to_dict()
        return {"max_activation": d["max_activation"], "within_strength": d["within_strength"],
                "muscles": [{"name": m["name"], "side": m["side"], "force_N": m["force_N"]} for m in d["muscles"]]}

    print(json.dumps({
        "subject_id": subject.id,
        "session_id": stored.id,
        "profile_version": profile.version,
        "current_version": current.version,
        "group_factors": profile.group_factors.to_dict(),
        "prediction": summary(one),
        "profile_used": one.profile_used.to_dict() if one.profile_used else None,
        "batch": [summary(p) for p in items],
    }))


if __name__ == "__main__":
    main()
