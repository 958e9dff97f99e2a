openapi: 3.1.0
info:
  title: legforce
  description: |-
    Lower-extremity muscle forces during emergency braking and bracing (Delp 1990 leg, min/max recruitment, per-subject strength tuning).

    Units are SI with the unit in the field name (_N, _Nm, _cm, _kg, _deg); GET /v1/model lists the sign conventions. Every error is application/problem+json (RFC 9457) with type, title, status, detail, and for invalid input `field` and `errors` naming the field at fault.

    Authentication: `Authorization: Bearer <token>`, scopes read < write < admin (each implies the ones before). Open without a token: /healthz, /readyz, GET /v1/model. A missing or unknown token is 401, a token without the scope 403, decided before the body is read.

    Limits: JSON bodies up to 2 MiB (413; POST /v1/subjects/{subject_id}/emg-sessions: 64 MiB), a per-request time limit (503), at most 1000 requests per batch.
  license:
    name: MIT
    identifier: MIT
  version: 1.0.0
paths:
  /healthz:
    get:
      tags:
      - health
      summary: 'Liveness: the process answers.'
      operationId: health_healthz
      responses:
        '200':
          description: Alive
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /metrics:
    get:
      tags:
      - health
      summary: |-
        Prometheus text exposition: `legforce_http_requests_total{method,route,status}`,
        `legforce_http_request_duration_seconds` (histogram by method and route),
        `legforce_solve_seconds` (solver time of predictions), `legforce_tuning_seconds`.
      operationId: health_metrics
      responses:
        '200':
          description: Prometheus text format 0.0.4
          content:
            text/plain; version=0.0.4:
              schema:
                type: string
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
  /readyz:
    get:
      tags:
      - health
      summary: 'Readiness: the database answers a query.'
      operationId: health_readyz
      responses:
        '200':
          description: Ready
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /v1/model:
    get:
      tags:
      - model
      summary: |-
        The model's 35 muscles (Table A1: group, strength, PCSA, pennation), its six leg
        coordinates with their ranges, and the API's units and sign conventions. Open without a token.
      operationId: model_get
      responses:
        '200':
          description: The model
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ModelInfo'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /v1/predictions:
    post:
      tags:
      - predictions
      summary: |-
        Muscle forces for one braking or bracing posture: predict_value's request, or
        `subject_id` with `"profile": "current"` (or a version number) in place of
        `subject` and `strength`; then the answer also has
        `profile_used: {subject_id, profile_id, version}`.
      operationId: predictions_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/PredictionRequest'
        required: true
      responses:
        '200':
          description: The prediction
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Prediction'
        '400':
          description: Malformed JSON (including numbers beyond f64 such as 1e309)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body over 2 MiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Content-Type is not JSON
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: A field is missing, of the wrong type or out of range; `field` names it
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
  /v1/predictions:batch:
    post:
      tags:
      - predictions
      summary: |-
        Up to 1000 predictions in one call. Always 200 when the envelope is valid: each
        result carries the status and body the single endpoint would have answered, in
        request order; a bad item fails only itself.
      operationId: predictions_batch
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/BatchRequest'
        required: true
      responses:
        '200':
          description: One result per request, in order
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/BatchResponse'
        '400':
          description: Malformed JSON (including numbers beyond f64 such as 1e309)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body over 2 MiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Content-Type is not JSON
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: A field is missing, of the wrong type or out of range; `field` names it
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
  /v1/strength-tuning:
    post:
      tags:
      - strength
      summary: |-
        Tunes strength from inline data (a subjects/ file's shape) and answers the result;
        nothing is stored.
      operationId: strength_tune_inline
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TuningInput'
        required: true
      responses:
        '200':
          description: Per-channel comparison and group factors
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TuningResult'
        '400':
          description: Malformed JSON (including numbers beyond f64 such as 1e309)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body over 2 MiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Content-Type is not JSON
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: A field is missing, of the wrong type or out of range; `field` names it
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
  /v1/subjects:
    get:
      tags:
      - subjects
      summary: Lists subjects by id, `limit` (default 100, at most 1000) per page.
      operationId: subjects_list
      parameters:
      - name: limit
        in: query
        description: page size, 1..1000, default 100
        required: false
        schema:
          type: integer
          maximum: 1000
          minimum: 1
      - name: cursor
        in: query
        description: next_cursor of the previous page
        required: false
        schema:
          type: string
          pattern: ^[0-9]+$
      responses:
        '200':
          description: A page of subjects
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SubjectPage'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Bad limit or cursor
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
    post:
      tags:
      - subjects
      summary: Creates a subject. Segment lengths must be 0.5..2 times the model's baseline.
      operationId: subjects_create
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SubjectInput'
        required: true
      responses:
        '201':
          description: Created; Location names it
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Subject'
        '400':
          description: Malformed JSON (including numbers beyond f64 such as 1e309)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body over 2 MiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Content-Type is not JSON
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: A field is missing, of the wrong type or out of range; `field` names it
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - write
  /v1/subjects/{subject_id}:
    get:
      tags:
      - subjects
      operationId: subjects_get
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      responses:
        '200':
          description: The subject
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Subject'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
    put:
      tags:
      - subjects
      summary: |-
        Replaces the subject's name, label and anthropometry. Stored sessions and
        profiles are kept; predictions use the new anthropometry from now on.
      operationId: subjects_update
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SubjectInput'
        required: true
      responses:
        '200':
          description: The updated subject
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Subject'
        '400':
          description: Malformed JSON (including numbers beyond f64 such as 1e309)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body over 2 MiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Content-Type is not JSON
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: A field is missing, of the wrong type or out of range; `field` names it
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - write
    delete:
      tags:
      - subjects
      summary: Deletes the subject with its sessions and strength profiles.
      operationId: subjects_delete
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      responses:
        '204':
          description: Deleted
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - write
  /v1/subjects/{subject_id}/emg-sessions:
    post:
      tags:
      - sessions
      summary: |-
        Processes raw EMG recordings (C3D or CSV) into a session and stores it with its
        provenance. The manifest must record all six MVC tests (a session needs every
        MVC force); each condition it records needs its entry in `trials`. The body may be
        up to 64 MiB (other routes: 2 MiB). `Idempotency-Key` works as for sessions.
      operationId: sessions_create_from_emg
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      - name: Idempotency-Key
        in: header
        description: 1..255 visible ASCII characters; makes retries safe
        required: false
        schema:
          type:
          - string
          - 'null'
          pattern: ^[!-~]{1,255}$
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/EmgUploadInput'
        required: true
      responses:
        '201':
          description: Processed and stored (or replayed); Location names the session
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Session'
        '400':
          description: Malformed JSON (including numbers beyond f64 such as 1e309)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body over 64 MiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Content-Type is not JSON
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: 'A bad field, file or recording (`field`: `files.<name>`, `manifest...` or `trials...`); nothing stored'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - write
  /v1/subjects/{subject_id}/sessions:
    get:
      tags:
      - sessions
      operationId: sessions_list
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      - name: limit
        in: query
        description: page size, 1..1000, default 100
        required: false
        schema:
          type: integer
          maximum: 1000
          minimum: 1
      - name: cursor
        in: query
        description: next_cursor of the previous page
        required: false
        schema:
          type: string
          pattern: ^[0-9]+$
      responses:
        '200':
          description: The subject's sessions, oldest first
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SessionPage'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Bad limit or cursor
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
    post:
      tags:
      - sessions
      summary: |-
        Stores a measurement session (immutable once stored). With an `Idempotency-Key`
        header, a retry with the same key and body answers the stored session again
        (201, header `Idempotent-Replayed: true`) and stores nothing new; the same key with
        a different body is refused with 422.
      operationId: sessions_create
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      - name: Idempotency-Key
        in: header
        description: 1..255 visible ASCII characters; makes retries safe
        required: false
        schema:
          type:
          - string
          - 'null'
          pattern: ^[!-~]{1,255}$
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SessionInput'
        required: true
      responses:
        '201':
          description: Created (or replayed); Location names it
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Session'
        '400':
          description: Malformed JSON (including numbers beyond f64 such as 1e309)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body over 2 MiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Content-Type is not JSON
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: A field is missing, of the wrong type or out of range; `field` names it
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - write
  /v1/subjects/{subject_id}/sessions/{session_id}:
    get:
      tags:
      - sessions
      operationId: sessions_get
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      - name: session_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      responses:
        '200':
          description: The session
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Session'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
  /v1/subjects/{subject_id}/strength-profiles:
    get:
      tags:
      - strength
      summary: The subject's profile versions, oldest first (the cursor is a version number).
      operationId: strength_list
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      - name: limit
        in: query
        description: page size, 1..1000, default 100
        required: false
        schema:
          type: integer
          maximum: 1000
          minimum: 1
      - name: cursor
        in: query
        description: next_cursor of the previous page
        required: false
        schema:
          type: string
          pattern: ^[0-9]+$
      responses:
        '200':
          description: Profile history
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ProfilePage'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Bad limit or cursor
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
  /v1/subjects/{subject_id}/strength-profiles/current:
    get:
      tags:
      - strength
      summary: The newest profile version; 404 when the subject has none.
      operationId: strength_current
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      responses:
        '200':
          description: The current profile
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/StrengthProfile'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
  /v1/subjects/{subject_id}/strength-profiles/{version}:
    get:
      tags:
      - strength
      summary: One profile version.
      operationId: strength_version
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      - name: version
        in: path
        required: true
        schema:
          type: integer
          format: int64
      responses:
        '200':
          description: The profile version
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/StrengthProfile'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
  /v1/subjects/{subject_id}/strength-tuning:
    post:
      tags:
      - strength
      summary: |-
        Tunes the subject's strength from its anthropometry and newest session (the most
        recently stored) and stores the result as a new profile version; earlier versions
        are kept. No request body. 409 when the subject has no session.
      operationId: strength_tune_subject
      parameters:
      - name: subject_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      responses:
        '201':
          description: The new profile version; Location names it
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/StrengthProfile'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '409':
          description: The subject has no session
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: tune_value refused the data of the newest session; `field` names the input field
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - write
  /v1/tuning-runs:
    post:
      tags:
      - tuning runs
      summary: |-
        Starts a tuning run over every subject with a session newer than its current
        profile; the run goes on in the background (202; poll the Location). Each subject's
        profile commits on its own.
      operationId: tuning_runs_create
      responses:
        '202':
          description: Started; Location names the run
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TuningRun'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - admin
  /v1/tuning-runs/{run_id}:
    get:
      tags:
      - tuning runs
      summary: A run's status, progress and per-subject outcome.
      operationId: tuning_runs_get
      parameters:
      - name: run_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      responses:
        '200':
          description: The run
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TuningRun'
        '401':
          description: No token, a malformed Authorization header, or an unknown token
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          description: The token lacks the scope
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No such subject, session, profile or run
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '500':
          description: Internal error (the cause is in the server log)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The request took longer than the time limit, or the database is unreachable
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
      security:
      - bearer:
        - read
components:
  schemas:
    AnthropometryDto:
      type: object
      description: |-
        Anthropometry as the model scales to it. Segment lengths are distances between
        joint centres and must be 0.5..2 times the model's baseline (16.7, 39.58, 43.0 cm).
      required:
      - mass_kg
      - stature_cm
      - hip_to_hip_cm
      - femur_cm
      - leg_cm
      properties:
        femur_cm:
          type: number
          format: double
          description: Hip to knee joint centre, cm.
          example: 42.8
          maximum: 79.16
          minimum: 19.79
        hip_to_hip_cm:
          type: number
          format: double
          description: Inter H-point (hip joint centre) distance, cm.
          example: 16.7
          maximum: 33.4
          minimum: 8.35
        leg_cm:
          type: number
          format: double
          description: Knee to ankle joint centre, cm.
          example: 41.2
          maximum: 86
          minimum: 21.5
        mass_kg:
          type: number
          format: double
          description: Body mass, kg (> 0).
          example: 74.4
          exclusiveMinimum: 0
        stature_cm:
          type: number
          format: double
          description: Standing height, cm (> 0).
          example: 178.4
          exclusiveMinimum: 0
      additionalProperties: false
    BatchItem:
      type: object
      description: 'One batch item: the status and body the single-request endpoint would answer.'
      required:
      - status
      - body
      properties:
        body:
          type: object
          description: A Prediction (status 200) or a Problem.
        status:
          type: integer
          format: int32
          minimum: 0
    BatchRequest:
      type: object
      required:
      - requests
      properties:
        requests:
          type: array
          items: {}
          description: |-
            Up to 1000 prediction requests (see PredictionRequest). Each item is validated
            on its own: an invalid item, of any JSON type, gets its own 422 result.
          maxItems: 1000
      additionalProperties: false
    BatchResponse:
      type: object
      required:
      - results
      properties:
        results:
          type: array
          items:
            $ref: '#/components/schemas/BatchItem'
    EmgManifestDto:
      type: object
      description: 'The EMG manifest (docs/emg.md): the session date, what each analog label is, and the recordings.'
      required:
      - session_date
      - channels
      - recordings
      properties:
        channels:
          type: object
          description: |-
            Analog label (C3D `ANALOG:LABELS` entry or CSV header) -> one of the 12 EMG channel
            names (MG, LG, SOL, TA, RF, VL, VM, AL, BFLH, BFSH, GMED, GMAX) or `force`.
          additionalProperties:
            type: string
          propertyNames:
            type: string
          example:
            EMG1: MG
            Fx: force
        recordings:
          type: array
          items:
            $ref: '#/components/schemas/EmgRecordingDto'
          minItems: 1
        session_date:
          type: string
          format: date
          example: 2026-01-31
          pattern: ^[0-9]{4}-[0-9]{2}-[0-9]{2}$
      additionalProperties: false
    EmgMaxDto:
      type: object
      description: Where a channel's maximum EMG was recorded, and the measured activation there (0..1].
      required:
      - test
      - activation
      properties:
        activation:
          type: number
          format: double
          example: 1.0
          maximum: 1
          exclusiveMinimum: 0
        test:
          type: string
          description: 'A test name: an MVC test or a condition.'
          example: knee_extension
          pattern: ^(knee_extension|knee_flexion|hip_extension|hip_flexion|hip_abduction|hip_adduction|(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90))$
      additionalProperties: false
    EmgProcessing:
      type: object
      description: A processed EMG session (`legforce emg process`'s output, docs/emg.md).
      required:
      - trials
      - channel_max
      - sources
      - notes
      properties:
        channel_max:
          type: object
          description: 'Per EMG channel (all 12): the test holding its maximum (activation 1.0).'
          additionalProperties:
            $ref: '#/components/schemas/EmgMaxDto'
          propertyNames:
            type: string
        notes:
          type: array
          items:
            type: string
        sources:
          type: array
          items:
            $ref: '#/components/schemas/EmgSource'
        trials:
          type: array
          items:
            $ref: '#/components/schemas/EmgTrialResult'
    EmgRecordingDto:
      type: object
      description: One recording of an EMG manifest.
      required:
      - file
      - test
      - repetition
      properties:
        file:
          type: string
          description: 'The file''s name: a key of the upload''s `files`; `.csv` or `.c3d` (any case).'
          example: mvc_knee_ext_1.csv
        repetition:
          type: integer
          format: int32
          example: 1
          minimum: 0
        test:
          type: string
          description: An MVC test or a condition name.
          example: knee_extension
      additionalProperties: false
    EmgSource:
      type: object
      description: A raw file that went into a session, with its SHA-256.
      required:
      - file
      - sha256
      properties:
        file:
          type: string
        sha256:
          type: string
          description: SHA-256 of the raw file's bytes (the decoded upload), lowercase hex.
          pattern: ^[0-9a-f]{64}$
    EmgTrialResult:
      type: object
      description: 'One test of a processed EMG session: repetitions averaged, activations normalized.'
      required:
      - test
      - repetitions
      - force_N
      - activation
      properties:
        activation:
          type: object
          description: 'Per EMG channel: the window mean of its envelope over the channel''s session maximum, 0..1.'
          additionalProperties:
            type: number
            format: double
          propertyNames:
            type: string
        force_N:
          type: number
          format: double
          description: Hold-window mean force (absolute), N, averaged over the repetitions.
        repetitions:
          type: integer
          minimum: 0
        test:
          type: string
          example: knee_extension
    EmgUploadInput:
      type: object
      description: |-
        An EMG session as raw recordings: the manifest, every file it lists (base64 of the
        raw C3D or CSV bytes, keyed by the manifest's file name), and the pedal loads and
        postures of the braking/bracing conditions (not in the EMG files). Up to 64 MiB.
      required:
      - manifest
      - files
      properties:
        files:
          type: object
          description: File name (as in `manifest.recordings[].file`) -> base64 (standard alphabet, padded) of its bytes.
          additionalProperties:
            type: string
          propertyNames:
            type: string
          example:
            mvc_knee_ext_1.csv: dGltZV9zLEVNRzEsRngK...
        manifest:
          $ref: '#/components/schemas/EmgManifestDto'
        trials:
          type: array
          items:
            $ref: '#/components/schemas/TrialDto'
          description: |-
            The session's trials (as in a session): one per condition recorded in the
            manifest, and optionally further conditions without EMG. A session holds at least one.
      additionalProperties: false
    FieldProblem:
      type: object
      required:
      - field
      - reason
      properties:
        field:
          type: string
        reason:
          type: string
    GroupFactors:
      type: object
      description: 'Strength factors per Table 4-1 group: each multiplies the group''s Table A1 strengths.'
      required:
      - knee_flexors
      - knee_extensors
      - hip_abductors
      - hip_adductors
      properties:
        hip_abductors:
          type: number
          format: double
        hip_adductors:
          type: number
          format: double
        knee_extensors:
          type: number
          format: double
        knee_flexors:
          type: number
          format: double
    Health:
      type: object
      required:
      - status
      properties:
        status:
          type: string
          example: ok
    InlinePrediction:
      type: object
      required:
      - subject
      - strength
      - task
      - posture
      - pedal
      properties:
        criterion:
          type:
          - string
          - 'null'
          description: Recruitment criterion, e.g. "minmax".
          example: minmax
        pedal:
          $ref: '#/components/schemas/PedalDto'
        posture:
          type: object
          description: '`{"convention":"seed","hip_flexion":..,"hip_abduction":..,"knee":..,"ankle":..}`, degrees.'
        strength:
          $ref: '#/components/schemas/StrengthInput'
        subject:
          $ref: '#/components/schemas/AnthropometryDto'
        task:
          type: string
          description: one_foot_braking or two_foot_bracing.
          example: one_foot_braking
    ModelCoordinate:
      type: object
      required:
      - name
      - range_deg
      properties:
        name:
          type: string
          description: OpenSim coordinate name without side suffix.
          example: knee_angle
        range_deg:
          type: array
          items:
            type: number
            format: double
          description: '[min, max], degrees, OpenSim sign.'
    ModelInfo:
      type: object
      required:
      - muscles
      - coordinates
      - conventions
      properties:
        conventions:
          type: object
          description: Units and sign conventions, one sentence per topic.
          additionalProperties:
            type: string
          propertyNames:
            type: string
        coordinates:
          type: array
          items:
            $ref: '#/components/schemas/ModelCoordinate'
        muscles:
          type: array
          items:
            $ref: '#/components/schemas/ModelMuscle'
    ModelMuscle:
      type: object
      required:
      - name
      - strength_N
      - pcsa_cm2
      - pennation_deg
      properties:
        group:
          type:
          - string
          - 'null'
          description: 'Table 4-1 strength group (null: Piriformis, in no group).'
        name:
          type: string
          description: Table A1 name, without side suffix.
          example: Soleus
        pcsa_cm2:
          type: number
          format: double
          description: Physiological cross-sectional area, cm².
        pennation_deg:
          type: number
          format: double
        strength_N:
          type: number
          format: double
          description: Table A1 strength (maximum isometric force), N.
    MuscleForce:
      type: object
      required:
      - name
      - side
      - force_N
      - activation
      - strength_N
      - length_m
      - mass_kg
      properties:
        activation:
          type: number
          format: double
          description: force / strength, 0..1 within strength.
        force_N:
          type: number
          format: double
          description: Muscle force, N (>= 0).
        group:
          type:
          - string
          - 'null'
          description: 'Table 4-1 strength group (null: Piriformis).'
        length_m:
          type: number
          format: double
          description: Muscle-tendon path length at the posture, m.
        mass_kg:
          type: number
          format: double
          description: Muscle mass at the posture, 1056 kg/m^3 x PCSA x cos(pennation) x length, kg.
        name:
          type: string
          example: Soleus
        side:
          type: string
          description: right or left.
        strength_N:
          type: number
          format: double
          description: The strength used (Table A1 times the group factor), N.
    MvcForcesDto:
      type: object
      description: Peak force of each isometric MVC test, N (>= 0).
      required:
      - knee_extension
      - knee_flexion
      - hip_extension
      - hip_flexion
      - hip_abduction
      - hip_adduction
      properties:
        hip_abduction:
          type: number
          format: double
          minimum: 0
        hip_adduction:
          type: number
          format: double
          minimum: 0
        hip_extension:
          type: number
          format: double
          minimum: 0
        hip_flexion:
          type: number
          format: double
          minimum: 0
        knee_extension:
          type: number
          format: double
          minimum: 0
        knee_flexion:
          type: number
          format: double
          minimum: 0
      additionalProperties: false
    PedalDto:
      type: object
      description: |-
        Foot-plate loads, as the study's Appendix C prints them: X force (fore-aft) and
        Y force (vertical) in N, >= 0; torque about the plate's Z axis at the foot centre,
        N·m, may be negative. Two-foot bracing values are the plate totals (both feet).
      required:
      - force_x_N
      - force_y_N
      - torque_z_Nm
      properties:
        force_x_N:
          type: number
          format: double
          minimum: 0
        force_y_N:
          type: number
          format: double
          minimum: 0
        torque_z_Nm:
          type: number
          format: double
      additionalProperties: false
    Prediction:
      type: object
      description: predict_value's response.
      required:
      - max_activation
      - within_strength
      - muscles
      - joint_moments_Nm
      - joint_reactions_N
      - supports_Nm
      - model_posture_deg
      - muscle_joint_forces_N
      - criterion
      - solver
      properties:
        criterion:
          type: string
          description: 'The recruitment criterion used: minmax, minmax_lexicographic, polynomial2 or polynomial3.'
        joint_moments_Nm:
          type: object
          description: |-
            Per side, per OpenSim coordinate (hip_flexion, hip_adduction, hip_rotation,
            knee_angle, ankle_angle, subtalar_angle): the moment the muscles must supply, N·m.
        joint_reactions_N:
          type: object
          description: 'Per side, per joint (hip, knee, ankle): reaction force [x, y, z], N.'
        max_activation:
          type: number
          format: double
          description: The largest muscle activation (the min/max criterion's beta).
        model_posture_deg:
          type: object
          description: The posture as OpenSim coordinates, degrees, per side.
        muscle_joint_forces_N:
          type: object
          description: 'Per side, per joint (hip, knee, ankle): the part of the joint force that muscle tension alone produces [x, y, z], N.'
        muscles:
          type: array
          items:
            $ref: '#/components/schemas/MuscleForce'
        plate_reactions:
          type:
          - object
          - 'null'
          description: 'Per side: free footplate reactions (force_z_N, moment_x_Nm, moment_y_Nm) when `supports` is "cartesian".'
        profile_used:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/ProfileUsed'
            description: Present when the request named `subject_id`.
        solver:
          $ref: '#/components/schemas/SolverInfo'
        subject:
          type:
          - object
          - 'null'
          description: 'The subject the model was scaled to: mass_kg, stature_cm, segment_lengths_m.'
        supports_Nm:
          type: object
          description: Moments carried by supports rather than muscles, N·m.
        task:
          type:
          - string
          - 'null'
          description: The task, for task requests.
        within_strength:
          type: boolean
          description: Whether every muscle stays within its strength (max_activation <= 1).
    PredictionRequest:
      oneOf:
      - $ref: '#/components/schemas/InlinePrediction'
      - $ref: '#/components/schemas/SubjectPrediction'
      description: |-
        A prediction request: predict_value's own request (`subject` and `strength` inline),
        or `subject_id` with `profile` in their place (the service substitutes the stored
        anthropometry and the profile's group factors). predict_value validates the rest.
    Problem:
      type: object
      description: RFC 9457 problem details (`application/problem+json`).
      required:
      - type
      - title
      - status
      - detail
      properties:
        detail:
          type: string
        errors:
          type:
          - array
          - 'null'
          items:
            $ref: '#/components/schemas/FieldProblem'
        field:
          type:
          - string
          - 'null'
          description: The field at fault (a path such as `trials[0].pedal.force_x_N`), for validation problems.
        status:
          type: integer
          format: int32
          description: The HTTP status code.
          minimum: 0
        title:
          type: string
        type:
          type: string
          description: Relative URI of the problem type, `/problems/<slug>`.
    ProfileName:
      type: string
      enum:
      - current
    ProfilePage:
      type: object
      required:
      - profiles
      properties:
        next_cursor:
          type:
          - string
          - 'null'
        profiles:
          type: array
          items:
            $ref: '#/components/schemas/StrengthProfile'
    ProfileSelector:
      oneOf:
      - $ref: '#/components/schemas/ProfileName'
      - type: integer
        format: int64
        description: A version number, 1 or more.
      description: '"current" or a profile version number (1, 2, ...).'
    ProfileUsed:
      type: object
      description: Which stored data a prediction by `subject_id` used.
      required:
      - subject_id
      - profile_id
      - version
      properties:
        profile_id:
          type: integer
          format: int64
        subject_id:
          type: integer
          format: int64
        version:
          type: integer
          format: int64
    RunProgress:
      type: object
      required:
      - total
      - done
      - succeeded
      - failed
      - skipped
      properties:
        done:
          type: integer
          minimum: 0
        failed:
          type: integer
          minimum: 0
        skipped:
          type: integer
          description: Already up to date when their turn came (another run tuned them).
          minimum: 0
        succeeded:
          type: integer
          minimum: 0
        total:
          type: integer
          minimum: 0
    RunSubjectOutcome:
      type: object
      required:
      - subject_id
      - status
      properties:
        error:
          type:
          - string
          - 'null'
        profile_id:
          type:
          - integer
          - 'null'
          format: int64
        status:
          type: string
          description: pending, succeeded, failed or skipped.
        subject_id:
          type: integer
          format: int64
    SeedPostureDto:
      type: object
      description: |-
        A posture in the study's ("seed") convention, degrees as the study prints them:
        hip flexion and abduction angles, the included knee angle (180 = straight) and the
        ankle angle.
      required:
      - convention
      - hip_flexion
      - hip_abduction
      - knee
      - ankle
      properties:
        ankle:
          type: number
          format: double
          maximum: 360
          minimum: 0
        convention:
          type: string
          description: Always "seed".
          example: seed
          pattern: ^seed$
        hip_abduction:
          type: number
          format: double
          maximum: 360
          minimum: 0
        hip_flexion:
          type: number
          format: double
          maximum: 360
          minimum: 0
        knee:
          type: number
          format: double
          maximum: 360
          minimum: 0
      additionalProperties: false
    Session:
      type: object
      required:
      - id
      - subject_id
      - created_at
      - mvc_forces_N
      - trials
      - emg
      - emg_max
      properties:
        created_at:
          type: string
        emg:
          type: object
          additionalProperties:
            type: object
            additionalProperties:
              type: number
              format: double
            propertyNames:
              type: string
          propertyNames:
            type: string
        emg_max:
          type: object
          additionalProperties:
            $ref: '#/components/schemas/EmgMaxDto'
          propertyNames:
            type: string
        emg_processing:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/EmgProcessing'
            description: |-
              Present on sessions uploaded as raw EMG (`POST .../emg-sessions`): the processed
              session they were built from, with the SHA-256 of every raw file.
        id:
          type: integer
          format: int64
        mvc_forces_N:
          $ref: '#/components/schemas/MvcForcesDto'
        session_date:
          type:
          - string
          - 'null'
        subject_id:
          type: integer
          format: int64
        trials:
          type: array
          items:
            $ref: '#/components/schemas/TrialDto'
    SessionInput:
      type: object
      description: 'A measurement session: MVC forces, trials, EMG per trial, and each channel''s maximum.'
      required:
      - mvc_forces_N
      - trials
      - emg_max
      properties:
        emg:
          type: object
          description: |-
            Per test name (a trial's or an MVC test), per EMG channel (MG, LG, SOL, TA, RF,
            VL, VM, AL, BFLH, BFSH, GMED, GMAX): activation as a fraction of the channel's
            maximum, -0.01..1.
          additionalProperties:
            type: object
            additionalProperties:
              type: number
              format: double
            propertyNames:
              type: string
          propertyNames:
            type: string
        emg_max:
          type: object
          description: 'Per EMG channel: the trial with its maximum EMG (tuning needs the channels of Appendix D).'
          additionalProperties:
            $ref: '#/components/schemas/EmgMaxDto'
          propertyNames:
            type: string
        mvc_forces_N:
          $ref: '#/components/schemas/MvcForcesDto'
        session_date:
          type:
          - string
          - 'null'
          format: date
          description: Calendar date, `YYYY-MM-DD`.
          example: 2026-01-31
          pattern: ^[0-9]{4}-[0-9]{2}-[0-9]{2}$
        trials:
          type: array
          items:
            $ref: '#/components/schemas/TrialDto'
          minItems: 1
      additionalProperties: false
    SessionPage:
      type: object
      required:
      - sessions
      properties:
        next_cursor:
          type:
          - string
          - 'null'
        sessions:
          type: array
          items:
            $ref: '#/components/schemas/Session'
    SolverInfo:
      type: object
      required:
      - status
      - iterations
      - solve_time_us
      - geometry_time_us
      - stages
      properties:
        geometry_time_us:
          type: number
          format: double
          description: Kinematics, lengths, moment arms and load Jacobians, microseconds.
        iterations:
          type: integer
          format: int32
          minimum: 0
        solve_time_us:
          type: number
          format: double
          description: Recruitment time summed over the legs, microseconds.
        stages:
          type: array
          items:
            $ref: '#/components/schemas/SolverStage'
        status:
          type: string
          description: The solver outcome, e.g. "Solved".
    SolverStage:
      type: object
      description: One interior-point solve of the recruitment.
      required:
      - side
      - name
      - status
      - iterations
      - time_us
      properties:
        iterations:
          type: integer
          format: int32
          minimum: 0
        name:
          type: string
          description: e.g. minmax-lp, min-norm-soc, lex-level-2, elastic-feasibility.
        side:
          type: string
          description: right or left.
        status:
          type: string
          description: Clarabel's status, e.g. Solved.
        time_us:
          type: number
          format: double
          description: Setup plus solve time, microseconds.
    StrengthInput:
      type: object
      description: '`{"groups": GroupFactors}`: strength factors to apply.'
      required:
      - groups
      properties:
        groups:
          $ref: '#/components/schemas/GroupFactors'
    StrengthProfile:
      type: object
      description: A stored strength profile version.
      required:
      - id
      - subject_id
      - version
      - session_ids
      - basis_session_id
      - group_factors
      - tuning
      - created_at
      properties:
        basis_session_id:
          type: integer
          format: int64
          description: The subject's newest session when computed; a newer session makes the profile stale.
        created_at:
          type: string
        group_factors:
          $ref: '#/components/schemas/GroupFactors'
        id:
          type: integer
          format: int64
        session_ids:
          type: array
          items:
            type: integer
            format: int64
          description: The sessions whose data the tuning used.
        subject_id:
          type: integer
          format: int64
        tuning:
          $ref: '#/components/schemas/TuningResult'
        tuning_run_id:
          type:
          - integer
          - 'null'
          format: int64
          description: 'The tuning run that computed it (null: POST strength-tuning).'
        version:
          type: integer
          format: int64
          description: 1, 2, ... per subject; a new tuning adds a version, none is overwritten.
    Subject:
      type: object
      required:
      - id
      - anthropometry
      - created_at
      - updated_at
      properties:
        anthropometry:
          $ref: '#/components/schemas/AnthropometryDto'
        created_at:
          type: string
          description: UTC, RFC 3339.
        id:
          type: integer
          format: int64
        label:
          type:
          - string
          - 'null'
        name:
          type:
          - string
          - 'null'
        updated_at:
          type: string
    SubjectInput:
      type: object
      description: A subject to create, or the full replacement in an update.
      required:
      - anthropometry
      properties:
        anthropometry:
          $ref: '#/components/schemas/AnthropometryDto'
        label:
          type:
          - string
          - 'null'
        name:
          type:
          - string
          - 'null'
      additionalProperties: false
    SubjectPage:
      type: object
      required:
      - subjects
      properties:
        next_cursor:
          type:
          - string
          - 'null'
          description: Pass as `cursor` for the next page; null on the last page.
        subjects:
          type: array
          items:
            $ref: '#/components/schemas/Subject'
    SubjectPrediction:
      type: object
      required:
      - subject_id
      - profile
      - task
      - posture
      - pedal
      properties:
        criterion:
          type:
          - string
          - 'null'
          example: minmax
        pedal:
          $ref: '#/components/schemas/PedalDto'
        posture:
          type: object
        profile:
          $ref: '#/components/schemas/ProfileSelector'
          description: '"current" or a profile version number.'
        subject_id:
          type: integer
          format: int64
          description: A stored subject.
          minimum: 1
        task:
          type: string
          example: one_foot_braking
    TrialDto:
      type: object
      description: One braking/bracing trial of a session.
      required:
      - test
      - pedal
      - posture
      properties:
        pedal:
          $ref: '#/components/schemas/PedalDto'
        posture:
          $ref: '#/components/schemas/SeedPostureDto'
        test:
          type: string
          description: 'A condition name: `{one_foot_braking,two_foot_bracing}_{max,half}_{120,105,90}`.'
          example: one_foot_braking_max_90
          pattern: ^(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90)$
      additionalProperties: false
    TuningChannel:
      type: object
      description: One EMG channel's comparison in the tuning.
      required:
      - channel
      - trial
      - measured_activation
      - model_activation
      - ratio
      - group
      - beta
      - at_max_level
      - used
      - muscle_activations
      properties:
        at_max_level:
          type: boolean
          description: Whether the channel's muscle sits at the min/max level (within 1e-4 relative of beta).
        beta:
          type: number
          format: double
          description: The trial's min/max level (largest activation), dimensionless; may exceed 1.
        channel:
          type: string
          example: RF
        group:
          type: string
          description: Table 4-1 group the channel tunes.
          example: knee_extensors
        measured_activation:
          type: number
          format: double
        model_activation:
          type: number
          format: double
        muscle_activations:
          type: object
          description: Activation of each model muscle behind the channel, dimensionless.
        ratio:
          type: number
          format: double
          description: model_activation / measured_activation.
        trial:
          type: string
          description: The test simulated (the channel's emg_max trial).
          example: knee_extension
        trial_label:
          type:
          - string
          - 'null'
          description: The study's own label of the trial (Appendix D), when given.
        used:
          type: boolean
          description: 'Whether the ratio enters the group factor (false: the muscle is idle in its trial).'
    TuningInput:
      type: object
      description: 'tune_value''s input: the shape of a `subjects/subjectNN.json` file (see subjects/README.md).'
      required:
      - anthropometry
      - segments
      - mvc_forces_N
      - conditions
      - emg_max
      properties:
        anthropometry:
          type: object
          description: '`{"mass_kg":..,"stature_cm":..}`'
        conditions:
          type: array
          items:
            type: object
          description: '`[{"test":..,"pedal":{..},"posture":{..},"emg":{channel: level}}]` (emg optional).'
        emg_max:
          type: object
          additionalProperties:
            $ref: '#/components/schemas/EmgMaxDto'
          propertyNames:
            type: string
        mvc_forces_N:
          $ref: '#/components/schemas/MvcForcesDto'
        segments:
          type: object
          description: '`{"hip_to_hip_cm":..,"femur_cm":..,"leg_cm":..}`'
    TuningResult:
      type: object
      description: tune_value's output.
      required:
      - channels
      - group_factors
      - warnings
      properties:
        channels:
          type: array
          items:
            $ref: '#/components/schemas/TuningChannel'
        group_factors:
          $ref: '#/components/schemas/GroupFactors'
        warnings:
          type: array
          items:
            type: string
    TuningRun:
      type: object
      required:
      - id
      - status
      - created_at
      - progress
      - subjects
      properties:
        created_at:
          type: string
        finished_at:
          type:
          - string
          - 'null'
        id:
          type: integer
          format: int64
        progress:
          $ref: '#/components/schemas/RunProgress'
        status:
          type: string
          description: running, succeeded, failed (some subject failed) or interrupted (the process stopped mid-run).
        subjects:
          type: array
          items:
            $ref: '#/components/schemas/RunSubjectOutcome'
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: An opaque token from `legforce token create`
