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
servers:
- url: http://127.0.0.1:8080
  description: 'The local default: `legforce serve` listens on 127.0.0.1:8080 unless `--addr` says otherwise'
paths:
  /healthz:
    get:
      tags:
      - health
      summary: 'Liveness: the process answers'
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
      security: []
  /metrics:
    get:
      tags:
      - health
      summary: Prometheus text exposition
      description: |-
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
      summary: 'Readiness: the database answers a query'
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
      security: []
  /v1/injury-risk:
    post:
      tags:
      - injury
      summary: Injury risk of the knee
      description: |-
        Injury risk of the knee, hip and femoral shaft from peak forces and moments.

        The study's curves (section 5.2.2): knee equation 5-1, hip equation 5-2, femur
        equation 5-3, read for a population (default: midsize male, LX FE model posture).
        Stores nothing. Same as `legforce injury-risk`.
      operationId: injury_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/InjuryRiskRequest'
        required: true
      responses:
        '200':
          description: The risks, the population used, the equations
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/InjuryRiskResponse'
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
  /v1/leg-geometry:
    post:
      tags:
      - model
      summary: Where the leg's bodies and muscle paths are at a posture
      description: Where the leg's bodies and muscle paths are at a posture (pelvis frame, m), for drawing it.
      operationId: model_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/LegGeometryRequest'
        required: true
      responses:
        '200':
          description: Body origins and muscle paths
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/LegGeometry'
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
  /v1/model:
    get:
      tags:
      - model
      summary: The model's muscles, coordinates and sign conventions
      description: |-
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
      security: []
  /v1/predictions:
    post:
      tags:
      - predictions
      summary: Muscle forces for one braking or bracing posture
      description: |-
        Muscle forces for one braking or bracing posture: predict_value's request, or
        `subject_id` with `"profile": "current"` (or a version number) in place of
        `subject` and `strength`; then the answer also has
        `profile_used: {subject_id, profile_id, version}`. With `subject_id`, `session_id`
        and `trial` (and `emg_use`), the stored session's EMG for that trial is used, and
        `emg.session` says which.
        With `?fields=max_activation,muscles.force_N` (the names of a batch's `fields`,
        comma-separated), only those parts: a PredictionFields.
      operationId: predictions_post
      parameters:
      - name: fields
        in: query
        description: comma-separated parts of the answer (as a batch's `fields`), e.g. max_activation,muscles.force_N; the answer is then a PredictionFields
        required: false
        schema:
          type: string
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/PredictionRequest'
        required: true
      responses:
        '200':
          description: The prediction (a PredictionFields with `fields`)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PredictionAnswer'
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
      summary: Up to 1000 predictions in one call
      description: |-
        Up to 1000 predictions in one call. Always 200 when the envelope is valid: each
        result carries the status and body the single endpoint would have answered, in
        request order; a bad item fails only itself. With `fields`, each prediction holds
        only the parts named. The answer is streamed: results are written in order as they
        are solved, a few at a time (so a batch needs memory for a few items, not all).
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
      summary: Tunes strength from inline data and answers the result
      description: |-
        Tunes strength from inline data (a subjects/ file's shape) and answers the result;
        nothing is stored.
      operationId: strength_tune_inline
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TuningRequest'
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
      summary: Lists subjects
      description: Lists subjects by id, `limit` (default 100, at most 1000) per page.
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
      summary: Creates a subject
      description: Creates a subject. Segment lengths must be 0.5..2 times the model's baseline.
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
      summary: One subject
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
          description: No such subject, session, profile, run or token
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
      summary: Replaces the subject's name, label and anthropometry
      description: |-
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
          description: No such subject, session, profile, run or token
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
      summary: Deletes the subject with its sessions and strength profiles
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
          description: No such subject, session, profile, run or token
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
      summary: Processes raw EMG recordings into a session
      description: |-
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
          description: No such subject, session, profile, run or token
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
      summary: Lists a subject's sessions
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
          description: No such subject, session, profile, run or token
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
      summary: Stores a measurement session
      description: |-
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
          description: No such subject, session, profile, run or token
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
      summary: One session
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
          description: No such subject, session, profile, run or token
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
      summary: The subject's profile versions, oldest first
      description: The subject's profile versions, oldest first (the cursor is a version number).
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
          description: No such subject, session, profile, run or token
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
      summary: The newest profile version; 404 when the subject has none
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
          description: No such subject, session, profile, run or token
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
      summary: One profile version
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
          description: No such subject, session, profile, run or token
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
      summary: Tunes a subject's strength into a new profile version
      description: |-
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
          description: No such subject, session, profile, run or token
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
  /v1/tokens:
    get:
      tags:
      - tokens
      summary: Lists tokens (never the secret)
      description: |-
        Lists every token (revoked and expired ones included): id, scope, label, created,
        last used, expiry, revocation; never the token itself.
      operationId: tokens_list
      responses:
        '200':
          description: The tokens, by id
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TokenList'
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
    post:
      tags:
      - tokens
      summary: Creates a token and answers it, the only time it is shown
      description: Creates a token and answers it, the only time it is shown; the database keeps its SHA-256.
      operationId: tokens_create
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TokenInput'
        required: true
      responses:
        '201':
          description: Created; the token is in the body, once; Location names it
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TokenCreated'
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
        - admin
  /v1/tokens/{token_id}:
    delete:
      tags:
      - tokens
      summary: Revokes a token
      description: |-
        Revokes a token: refused (401) from its next request on. Revoking a revoked token
        changes nothing (204 again).
      operationId: tokens_revoke
      parameters:
      - name: token_id
        in: path
        required: true
        schema:
          type: integer
          format: int64
      responses:
        '204':
          description: Revoked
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
          description: No such subject, session, profile, run or token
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
  /v1/tuning-runs:
    post:
      tags:
      - tuning runs
      summary: Starts a tuning run over subjects with newer sessions
      description: |-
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
      summary: A run's status, progress and per-subject outcome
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
          description: No such subject, session, profile, run or token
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
    Anthropometry:
      type: object
      description: |-
        A subject's anthropometry, as the model scales to it: body mass, stature and
        the three distances between joint centres (the study's Table 3-4), cm. The
        segments must lie within 0.5 to 2 times the model's baseline (16.7, 39.58 and 43.0 cm).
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
          description: Hip joint centre to knee joint centre, cm (19.79 to 79.16).
          example: 42.8
          maximum: 79.16
          minimum: 19.79
        hip_to_hip_cm:
          type: number
          format: double
          description: Hip joint centre to hip joint centre (inter H-point distance), cm (8.35 to 33.4).
          example: 16.7
          maximum: 33.4
          minimum: 8.35
        leg_cm:
          type: number
          format: double
          description: Knee joint centre to ankle joint centre, cm (21.5 to 86).
          example: 41.2
          maximum: 86
          minimum: 21.5
        mass_kg:
          type: number
          format: double
          description: Body mass, kg (20 to 300).
          example: 74.4
          maximum: 300
          minimum: 20
        stature_cm:
          type: number
          format: double
          description: Standing height, cm (100 to 250).
          example: 178.4
          maximum: 250
          minimum: 100
      additionalProperties: false
    BatchBody:
      oneOf:
      - $ref: '#/components/schemas/Prediction'
      - $ref: '#/components/schemas/Problem'
      - $ref: '#/components/schemas/PredictionFields'
        description: With the envelope's `fields`.
      description: A Prediction (status 200) or a Problem (any other status).
    BatchItem:
      type: object
      description: 'One batch item: the status and body the single-request endpoint would answer.'
      required:
      - status
      - body
      properties:
        body:
          $ref: '#/components/schemas/BatchBody'
        status:
          type: integer
          format: int32
          minimum: 0
    BatchRequest:
      type: object
      required:
      - requests
      properties:
        fields:
          type:
          - array
          - 'null'
          items:
            $ref: '#/components/schemas/Field'
          description: |-
            Only these parts of each prediction (e.g. `["max_activation", "muscles.force_N"]`):
            each 200 result's body is then a PredictionFields, not a whole Prediction. For
            oracle callers; absent: whole predictions.
          minItems: 1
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
    Bounds:
      type: object
      description: Activation bounds per leg, per Table A1 muscle.
      properties:
        left:
          type:
          - object
          - 'null'
          description: 'Per Table A1 muscle: its activation bounds.'
          additionalProperties:
            type: object
            description: Activation bounds of one muscle, dimensionless (force over strength).
            properties:
              lower:
                type:
                - number
                - 'null'
                format: double
                description: 'Lower bound, 0 to 1 (default 0): a measured co-contraction, at most full activation.'
                maximum: 1
                minimum: 0
              upper:
                type:
                - number
                - 'null'
                format: double
                description: Upper bound, at least the lower (default none).
                maximum: 100
                minimum: 0
            additionalProperties: false
          propertyNames:
            type: string
            enum:
            - Soleus
            - Gastrocnemius
            - FlexorDigitorumLongus
            - FlexorHallucisLongus
            - TibialisPosterior
            - PeroneusBrevis
            - TibialisAnterior
            - ExtensorDigitorumLongus
            - ExtensorHallucisLongus
            - Sartorius
            - Gracilis
            - VastusLateralis
            - VastusMedialis
            - VastusIntermedius
            - RectusFemoris
            - Semitendinosus
            - Semimembranosus
            - BicepsFemorisCaputLongum
            - BicepsFemorisCaputBreve
            - Iliopsoas
            - AdductorLongus
            - AdductorMagnus1
            - AdductorMagnus2
            - AdductorMagnus3
            - GluteusMinimus1
            - GluteusMinimus2
            - GluteusMinimus3
            - GluteusMedius1
            - GluteusMedius2
            - GluteusMedius3
            - GluteusMaximus1
            - GluteusMaximus2
            - GluteusMaximus3
            - TensorFasciaeLatae
            - Piriformis
        right:
          type:
          - object
          - 'null'
          description: 'Per Table A1 muscle: its activation bounds.'
          additionalProperties:
            type: object
            description: Activation bounds of one muscle, dimensionless (force over strength).
            properties:
              lower:
                type:
                - number
                - 'null'
                format: double
                description: 'Lower bound, 0 to 1 (default 0): a measured co-contraction, at most full activation.'
                maximum: 1
                minimum: 0
              upper:
                type:
                - number
                - 'null'
                format: double
                description: Upper bound, at least the lower (default none).
                maximum: 100
                minimum: 0
            additionalProperties: false
          propertyNames:
            type: string
            enum:
            - Soleus
            - Gastrocnemius
            - FlexorDigitorumLongus
            - FlexorHallucisLongus
            - TibialisPosterior
            - PeroneusBrevis
            - TibialisAnterior
            - ExtensorDigitorumLongus
            - ExtensorHallucisLongus
            - Sartorius
            - Gracilis
            - VastusLateralis
            - VastusMedialis
            - VastusIntermedius
            - RectusFemoris
            - Semitendinosus
            - Semimembranosus
            - BicepsFemorisCaputLongum
            - BicepsFemorisCaputBreve
            - Iliopsoas
            - AdductorLongus
            - AdductorMagnus1
            - AdductorMagnus2
            - AdductorMagnus3
            - GluteusMinimus1
            - GluteusMinimus2
            - GluteusMinimus3
            - GluteusMedius1
            - GluteusMedius2
            - GluteusMedius3
            - GluteusMaximus1
            - GluteusMaximus2
            - GluteusMaximus3
            - TensorFasciaeLatae
            - Piriformis
      additionalProperties: false
    CaseRisk:
      type: object
      properties:
        femur:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/MomentRisk'
            description: Equation 5-3, when the case gives `femur_moment_Nm`.
        hip:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/ForceRisk'
            description: Equation 5-2, when the case gives `hip_force_kN`.
        id:
          type:
          - string
          - 'null'
        knee:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/ForceRisk'
            description: Equation 5-1, when the case gives `knee_force_kN`.
    Coordinate:
      type: string
      description: One of the six leg coordinates (OpenSim names, side suffix left off).
      enum:
      - hip_flexion
      - hip_adduction
      - hip_rotation
      - knee_angle
      - ankle_angle
      - subtalar_angle
    CoordinateValues:
      type: object
      description: A value per leg coordinate (OpenSim names and signs).
      required:
      - hip_flexion
      - hip_adduction
      - hip_rotation
      - knee_angle
      - ankle_angle
      - subtalar_angle
      properties:
        ankle_angle:
          type: number
          format: double
        hip_adduction:
          type: number
          format: double
        hip_flexion:
          type: number
          format: double
        hip_rotation:
          type: number
          format: double
        knee_angle:
          type: number
          format: double
        subtalar_angle:
          type: number
          format: double
    CriterionName:
      type: string
      description: |-
        The recruitment criterion: min/max (the study's), min/max lexicographic
        (min/max repeated on the muscles below the top level), or the sum of
        activations to the `power` (2 or 3).
      enum:
      - minmax
      - minmax_lexicographic
      - polynomial
    EmgBoundRelaxed:
      type: object
      description: A measured lower bound that had to be lowered for a solution within strength.
      required:
      - muscle
      - requested_lower
      - applied_lower
      - relaxed_by
      properties:
        applied_lower:
          type: number
          format: double
          description: 'The lower bound solved with: requested_lower - relaxed_by.'
        muscle:
          type: string
          description: Table A1 name.
        relaxed_by:
          type: number
          format: double
          description: How much it was lowered, activation (> 0).
        requested_lower:
          type: number
          format: double
          description: The lower activation bound asked for (the measurement, or the request's own bound if higher).
    EmgChannelUse:
      type: object
      description: One EMG channel of a request and what it did on one leg.
      required:
      - channel
      - measured
      - muscles
      - demand_alignment
      - opposes_demand
      - applied
      properties:
        applied:
          type: boolean
          description: |-
            Whether the measurement entered the recruitment: every channel with
            "lower_bounds" and "track", the opposing ones with "antagonist_lower_bounds".
        channel:
          type: string
          description: The study channel (MG, LG, SOL, TA, RF, VL, VM, AL, BFLH, BFSH, GMED, GMAX).
        demand_alignment:
          type: number
          format: double
          description: |-
            Cosine between the moments of the channel's muscles at full strength and the
            leg's demand, both off the supports' directions (-1 to 1): negative means
            their pull opposes what the muscles must produce (docs/recruitment.md).
        measured:
          type: number
          format: double
          description: The measured activation, fraction of the channel's maximum (0 to 1).
        muscles:
          type: array
          items:
            type: string
          description: |-
            The model muscles (Table A1 names) the channel stands for: the map strength
            tuning uses (MG and LG: Gastrocnemius; GMED, GMAX: their three parts).
        opposes_demand:
          type: boolean
          description: demand_alignment < 0.
    EmgManifestDto:
      type: object
      description: |-
        The EMG manifest (docs/emg.md): the session date, what each analog label is, and
        the recordings. Cross-field rules the schema does not state: each of the 12 EMG
        channel names is mapped by exactly one label, and exactly one label is `force`;
        a (test, repetition) pair appears once; the upload's `files` holds exactly the
        files the recordings name; every braking/bracing condition recorded has a trial.
      required:
      - session_date
      - channels
      - recordings
      properties:
        channels:
          type: object
          description: Analog label -> EMG channel name or `force`; each of the 12 channels and `force` exactly once.
          additionalProperties:
            type: string
            enum:
            - MG
            - LG
            - SOL
            - TA
            - RF
            - VL
            - VM
            - AL
            - BFLH
            - BFSH
            - GMED
            - GMAX
            - force
          propertyNames:
            type: string
            pattern: ^\S(.*\S)?$
          examples:
          - EMG1: MG
            EMG2: LG
            EMG3: SOL
            EMG4: TA
            EMG5: RF
            EMG6: VL
            EMG7: VM
            EMG8: AL
            EMG9: BFLH
            EMG10: BFSH
            EMG11: GMED
            EMG12: GMAX
            Fx: force
          maxProperties: 13
          minProperties: 13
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
    EmgMaxEntry:
      type: object
      description: 'A channel''s maximum: the trial (a test name, or the Appendix D label) and the activation.'
      properties:
        activation:
          type:
          - number
          - 'null'
          format: double
          description: |-
            Measured activation there: above 0 and at most 1 tunes the channel; another value
            is accepted and leaves the channel untuned, with a warning (as a missing entry does).
          example: 1.0
        test:
          type:
          - string
          - 'null'
          description: Test name, e.g. knee_extension or one_foot_braking_max_90; takes precedence over `trial`.
          example: knee_extension
        trial:
          type:
          - string
          - 'null'
          description: Appendix D's "Trial" label, e.g. "knee 90 Max. (one-foot)".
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
          pattern: ^(knee_extension|knee_flexion|hip_extension|hip_flexion|hip_abduction|hip_adduction|(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90))$
      additionalProperties: false
    EmgSessionUsed:
      type: object
      description: The stored session whose EMG a prediction used.
      required:
      - subject_id
      - session_id
      - trial
      properties:
        clamped_to_zero:
          type: array
          items:
            type: string
          description: Channels whose stored value was below 0 (baseline noise, down to -0.01) and was used as 0.
        session_id:
          type: integer
          format: int64
        subject_id:
          type: integer
          format: int64
        trial:
          type: string
          description: The session's trial (test name).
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
    EmgTrack:
      type: object
      description: The `"track"` stage.
      required:
      - level_minmax
      - slack
      - cap
      - distance
      properties:
        cap:
          type: number
          format: double
          description: 'The activation cap held: level_minmax x slack (plus 1e-7 relative, 1e-8 absolute).'
        distance:
          type: number
          format: double
          description: Euclidean distance between the tracked muscles' predicted and measured activations.
        level_minmax:
          type: number
          format: double
          description: The min/max level without tracking, dimensionless.
        slack:
          type: number
          format: double
          description: The factor the tracked answer may raise the level by (1.05).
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
          description: File name (as in manifest.recordings[].file) -> base64 of the raw .csv or .c3d bytes.
          additionalProperties:
            type: string
            pattern: ^([A-Za-z0-9+/]{4})*([A-Za-z0-9+/]{2}==|[A-Za-z0-9+/]{3}=)?$
            contentEncoding: base64
          examples:
          - mvc_knee_ext_1.csv: dGltZV9zLEVNRzEsRngKMC4wMDAsMC4wMTIsMC4wCg==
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
    EmgUse:
      type: string
      description: |-
        How measured activations (`emg`) enter the recruitment (docs/recruitment.md):
        `antagonist_lower_bounds`: the channels whose muscles oppose the leg's demand
        (negative alignment of their moments with it) bound their muscles' activations
        from below; `lower_bounds`: every channel given does; `track`: a second-order
        cone stage after min/max draws the given channels' muscles towards their
        measurements (least Euclidean distance) in equilibrium, the min/max level
        allowed to rise by at most 5 % (min/max criterion only). Bounds that leave no
        solution within strength are lowered by the least total amount, and the
        response says which and by how much.
      enum:
      - antagonist_lower_bounds
      - lower_bounds
      - track
    EmgUsed:
      type: object
      description: The measured activations' use in a prediction.
      required:
      - emg_use
      - legs
      properties:
        emg_use:
          $ref: '#/components/schemas/EmgUse'
        legs:
          $ref: '#/components/schemas/PerSide_EmgLeg'
        session:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/EmgSessionUsed'
            description: Present when the EMG came from a stored session.
    Equations:
      type: object
      description: Which curve each risk comes from.
      required:
      - knee
      - hip
      - femur
      properties:
        femur:
          type: string
        hip:
          type: string
        knee:
          type: string
    Field:
      type: string
      description: |-
        A part of a prediction that a caller may ask for alone (`fields`), for oracle
        callers that need a few numbers of many predictions. `muscles.*` are columns: one
        value per muscle, in the order of the full answer's `muscles` (Table A1 order per
        leg solved, right leg first), so `muscles.name` and `muscles.side` label the others.
      enum:
      - max_activation
      - within_strength
      - muscles.name
      - muscles.side
      - muscles.force_N
      - muscles.activation
      - joint_moments_Nm
      - supports_Nm
      - seat_reactions_N
      - joint_reactions_N
      - solver
      - emg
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
    FileSource:
      type: object
      description: |-
        A peak to read from what an FE run gives back (read by `legforce injury-risk --input`,
        relative to the request file's directory; `POST /v1/injury-risk` refuses it).
      required:
      - file
      - units
      properties:
        component:
          type:
          - string
          - 'null'
          description: |-
            `rcforc`/`secforc`: the value whose peak is taken: `mag` (default, the resultant), `x`,
            `y`, `z`, or a resultant in a plane `xy`, `yz`, `zx` (e.g. the two bending components).
        file:
          type: string
          description: Path of the file, relative to the request file's directory.
          example: rcforc
        format:
          type:
          - string
          - 'null'
          description: |-
            `rcforc` (LS-DYNA contact resultants), `secforc` (LS-DYNA cross-section forces and
            moments) or `curve` (two columns `time, value`); default from the file name: a name
            starting `rcforc` or `secforc` is that, anything else a curve.
        interface:
          type:
          - integer
          - 'null'
          format: int32
          description: '`rcforc` only (required there): the contact interface id.'
          minimum: 0
        section:
          type:
          - integer
          - 'null'
          format: int32
          description: '`secforc` only (required there): the cross-section id.'
          minimum: 0
        side:
          type:
          - string
          - 'null'
          description: '`rcforc` only: `master` (default) or `slave`.'
        units:
          $ref: '#/components/schemas/FileUnits'
      additionalProperties: false
    FileUnits:
      type: object
      description: The units of the file's values, declared (nothing is guessed).
      required:
      - time
      properties:
        force:
          type:
          - string
          - 'null'
          description: 'Force unit, for a force input: `kN`, `N` or `MN`.'
        moment:
          type:
          - string
          - 'null'
          description: 'Moment unit, for a moment input: `N m`, `kN mm`, `N mm` or `kN m`.'
        time:
          type: string
          description: 'Time unit: `ms`, `s` or `us` (the peak''s time is reported in ms).'
      additionalProperties: false
    ForceRisk:
      type: object
      description: A force-based risk and the force it was read at.
      required:
      - risk
      - input_kN
      properties:
        input_kN:
          type: number
          format: double
        peak:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/PeakFrom'
            description: Where the peak was read, when the case named a file.
        risk:
          type: number
          format: double
          description: Probability, 0 to 1.
    GeometryBody:
      type: object
      description: 'One body of the leg: its frame''s origin (the joint centre it hangs from).'
      required:
      - name
      - origin_m
      properties:
        name:
          type: string
          example: femur_r
        origin_m:
          type: array
          items:
            type: number
            format: double
          description: m, pelvis frame.
    GeometryMuscle:
      type: object
      description: 'One muscle: the path of each of its OpenSim elements through the points active at the posture.'
      required:
      - name
      - paths_m
      properties:
        name:
          type: string
          description: Table A1 name, as in a prediction's `muscles[].name`.
          example: Soleus
        paths_m:
          type: array
          items:
            type: array
            items:
              type: array
              items:
                type: number
                format: double
          description: Per element, its path points in order, m, pelvis frame.
    Group:
      type: string
      description: Table 4-1's strength groups.
      enum:
      - knee_flexors
      - knee_extensors
      - hip_abductors
      - hip_adductors
    GroupFactors:
      type: object
      description: |-
        Strength factors per Table 4-1 group; each multiplies the Table A1 strengths of
        its group's muscles. An absent group keeps factor 1. Above 0, at most 10.
      properties:
        hip_abductors:
          type:
          - number
          - 'null'
          format: double
          example: 0.554
          maximum: 10
          exclusiveMinimum: 0
        hip_adductors:
          type:
          - number
          - 'null'
          format: double
          example: 0.593
          maximum: 10
          exclusiveMinimum: 0
        knee_extensors:
          type:
          - number
          - 'null'
          format: double
          example: 0.561
          maximum: 10
          exclusiveMinimum: 0
        knee_flexors:
          type:
          - number
          - 'null'
          format: double
          example: 0.6225
          maximum: 10
          exclusiveMinimum: 0
      additionalProperties: false
    Health:
      type: object
      required:
      - status
      properties:
        status:
          type: string
          example: ok
    InjuryRiskRequest:
      type: object
      description: Injury risk for FE cases (`legforce injury-risk`, `POST /v1/injury-risk`).
      required:
      - cases
      properties:
        cases:
          type: array
          items:
            $ref: '#/components/schemas/RiskCase'
          maxItems: 10000
          minItems: 1
        population:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/Population'
      additionalProperties: false
    InjuryRiskResponse:
      type: object
      required:
      - cases
      - population
      - equations
      properties:
        cases:
          type: array
          items:
            $ref: '#/components/schemas/CaseRisk'
        equations:
          $ref: '#/components/schemas/Equations'
        population:
          $ref: '#/components/schemas/Population'
          description: The population values used (the request's, or the study's defaults).
    LegGeometry:
      type: object
      description: |-
        Positions in the pelvis frame (OpenSim's: x forward, y up, z to the right), m; the
        sagittal side view is (x, y).
      required:
      - side
      - bodies
      - muscles
      properties:
        bodies:
          type: array
          items:
            $ref: '#/components/schemas/GeometryBody'
          description: Pelvis first, then the leg's bodies from hip to toes.
        muscles:
          type: array
          items:
            $ref: '#/components/schemas/GeometryMuscle'
          description: The 35 muscles, Table A1 order.
        side:
          $ref: '#/components/schemas/Side'
    LegGeometryRequest:
      type: object
      description: |-
        A leg at a posture, on the model scaled to the segment lengths when given (a
        prediction's `subject.segment_lengths_m` and `model_posture_deg.<side>` draw what it solved).
      required:
      - side
      - posture_deg
      properties:
        posture_deg:
          $ref: '#/components/schemas/ModelPosture'
          description: The six coordinates, degrees, OpenSim's signs, within the model's ranges.
        segment_lengths_m:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/SegmentLengths'
            description: 'Absent: the unscaled model.'
        side:
          $ref: '#/components/schemas/Side'
      additionalProperties: false
    LoadBody:
      type: string
      description: A body of a leg that a load can act on.
      enum:
      - femur
      - tibia
      - talus
      - calcn
      - toes
    LoadCaseRequest:
      type: object
      description: |-
        A generic load case: loads at named body points of either leg, the pelvis
        upright (tilted by `pelvis_tilt_deg`), the legs given a posture or a load solved.
      required:
      - loads
      - posture
      properties:
        bounds:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/Bounds'
        criterion:
          $ref: '#/components/schemas/CriterionName'
        emg:
          type:
          - object
          - 'null'
          description: 'Per study EMG channel: the measured activation, a fraction of the channel''s maximum, 0 to 1.'
          additionalProperties:
            type: number
            format: double
            maximum: 1
            minimum: 0
          propertyNames:
            type: string
            enum:
            - MG
            - LG
            - SOL
            - TA
            - RF
            - VL
            - VM
            - AL
            - BFLH
            - BFSH
            - GMED
            - GMAX
        emg_use:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/EmgUse'
            description: 'With `emg` (or `session_id`): how the measurements enter the recruitment.'
        gravity:
          type:
          - boolean
          - 'null'
        loads:
          type: array
          items:
            $ref: '#/components/schemas/LoadInput'
          description: The external loads; may be empty (then the legs in `posture` hold their own weight).
        pelvis_tilt_deg:
          type:
          - number
          - 'null'
          format: double
          description: Pelvis tilt about world Z from upright, degrees (default 0; -90 to 90).
          maximum: 90
          minimum: -90
        posture:
          $ref: '#/components/schemas/Posture'
          description: 'The legs solved: those in a model posture and those loaded.'
        power:
          type:
          - integer
          - 'null'
          format: int32
          maximum: 3
          minimum: 2
        profile:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/ProfileSelector'
        seat:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/SeatModel'
            description: |-
              The seat pan under the thighs: "thigh" (a push-only contact under each thigh,
              solved with the muscles) or "none". Default: "none".
        seat_friction:
          type:
          - number
          - 'null'
          format: double
          description: 'With the seat: Coulomb friction coefficient at the thigh (default 0; 0 to 2).'
          maximum: 2
          minimum: 0
        seat_point_fraction:
          type:
          - number
          - 'null'
          format: double
          description: |-
            With the seat: where it pushes, as a fraction of the way from the hip centre
            to the knee centre (default 0.5, mid-thigh; 0.1 to 1).
          maximum: 1
          minimum: 0.1
        session_id:
          type:
          - integer
          - 'null'
          format: int64
          description: |-
            Service only, with `subject_id` and `trial`: a stored session of that subject
            whose EMG for `trial` stands in for `emg`.
          minimum: 1
        strength:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/Strength'
        subject:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/Anthropometry'
        subject_id:
          type:
          - integer
          - 'null'
          format: int64
          minimum: 1
        supports:
          type:
          - array
          - 'null'
          items:
            $ref: '#/components/schemas/Coordinate'
          description: Coordinates held by free reactions (default hip_adduction and hip_rotation).
          uniqueItems: true
        trial:
          type:
          - string
          - 'null'
          description: 'With `session_id`: the session''s trial (test name, e.g. one_foot_braking_max_120).'
      additionalProperties: false
    LoadInput:
      type: object
      description: |-
        An external load on a body of one leg: a force through a point of the body
        and a moment, both in the world frame (X forward, Y up, Z to the right), the
        point in the body's own frame (OpenSim's), m.
      required:
      - side
      - body
      - point_m
      properties:
        body:
          $ref: '#/components/schemas/LoadBody'
        force_N:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
            maximum: 20000
            minimum: -20000
          description: Force, world frame, N (magnitude at most 20 kN). Default zero.
          maxItems: 3
          minItems: 3
        moment_Nm:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
            maximum: 5000
            minimum: -5000
          description: Moment, world frame, N m (magnitude at most 5 kN m). Default zero.
          maxItems: 3
          minItems: 3
        point_m:
          type: array
          items:
            type: number
            format: double
            maximum: 1
            minimum: -1
          description: 'Point of application in the body frame, m: within 1 m of the body origin.'
          maxItems: 3
          minItems: 3
        side:
          $ref: '#/components/schemas/Side'
      additionalProperties: false
    ModelConvention:
      type: string
      description: The `convention` tag of a posture in the model's coordinates.
      enum:
      - model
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
    ModelPosture:
      type: object
      description: |-
        A leg's six coordinates in OpenSim's convention, degrees: hip flexion positive,
        adduction positive, knee_angle negative in flexion (0 straight), ankle_angle
        positive in dorsiflexion. Each within the model's range (GET /v1/model).
      required:
      - hip_flexion
      - hip_adduction
      - hip_rotation
      - knee_angle
      - ankle_angle
      - subtalar_angle
      properties:
        ankle_angle:
          type: number
          format: double
          example: 10.0
          maximum: 90
          minimum: -90
        hip_adduction:
          type: number
          format: double
          example: -5.0
          maximum: 120
          minimum: -120
        hip_flexion:
          type: number
          format: double
          example: 60.0
          maximum: 120
          minimum: -120
        hip_rotation:
          type: number
          format: double
          example: 0.0
          maximum: 120
          minimum: -120
        knee_angle:
          type: number
          format: double
          example: -40.0
          maximum: 10
          minimum: -120
        subtalar_angle:
          type: number
          format: double
          example: 0.0
          maximum: 90
          minimum: -90
      additionalProperties: false
    ModelPostures:
      type: object
      description: |-
        Postures in the model's coordinates, per leg: `left` may be left out to
        mirror `right` (the same coordinates), and a leg that is solved must have one.
      required:
      - convention
      properties:
        convention:
          $ref: '#/components/schemas/ModelConvention'
        left:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/ModelPosture'
        right:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/ModelPosture'
      additionalProperties: false
    MomentArmRequest:
      type: object
      description: |-
        Muscle lengths and moment arms of one leg at one or more postures,
        optionally on the model scaled to the segment lengths.
      required:
      - side
      - postures
      properties:
        postures:
          type: array
          items:
            $ref: '#/components/schemas/PostureItem'
          minItems: 1
        segment_lengths:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/SegmentLengthsInput'
            description: 'Absent: the unscaled model.'
        side:
          $ref: '#/components/schemas/Side'
      additionalProperties: false
    MomentArmResponse:
      type: object
      required:
      - muscles
      - coordinates
      - results
      properties:
        coordinates:
          type: array
          items:
            type: string
          description: The six coordinates, in order.
        muscles:
          type: array
          items:
            type: string
          description: The 35 Table A1 muscles, in order.
        results:
          type: array
          items:
            $ref: '#/components/schemas/MomentArmResult'
          description: One per posture, in the request's order.
    MomentArmResult:
      type: object
      description: One posture's geometry, muscles in Table A1 order.
      required:
      - length_m
      - moment_arm_m
      properties:
        length_m:
          type: object
          description: 'Per muscle: the muscle-tendon path length, m.'
          additionalProperties:
            type: number
            format: double
          propertyNames:
            type: string
        moment_arm_m:
          type: object
          description: 'Per muscle, per coordinate: the moment arm, m.'
          additionalProperties:
            $ref: '#/components/schemas/CoordinateValues'
          propertyNames:
            type: string
    MomentRisk:
      type: object
      description: A moment-based risk and the moment it was read at.
      required:
      - risk
      - input_Nm
      properties:
        input_Nm:
          type: number
          format: double
        peak:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/PeakFrom'
            description: Where the peak was read, when the case named a file.
        risk:
          type: number
          format: double
          description: Probability, 0 to 1.
    MuscleForce:
      type: object
      description: One muscle of one leg.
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
          description: 'Force over strength, dimensionless: within strength at 1 or below.'
        force_N:
          type: number
          format: double
          description: Muscle force, N (>= 0).
        group:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/Group'
            description: 'Table 4-1 strength group (null: Piriformis, in none).'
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
          description: Table A1 name.
          example: Soleus
        side:
          $ref: '#/components/schemas/Side'
        strength_N:
          type: number
          format: double
          description: The strength used (Table A1 times the strength factors), N.
    MvcForces:
      type: object
      description: 'Table 3-5: peak force of each isometric MVC test, N (0 to 10000).'
      required:
      - knee_flexion
      - knee_extension
      - hip_flexion
      - hip_extension
      - hip_abduction
      - hip_adduction
      properties:
        hip_abduction:
          type: number
          format: double
          example: 228.0
          maximum: 10000
          minimum: 0
        hip_adduction:
          type: number
          format: double
          example: 268.0
          maximum: 10000
          minimum: 0
        hip_extension:
          type: number
          format: double
          example: 553.0
          maximum: 10000
          minimum: 0
        hip_flexion:
          type: number
          format: double
          example: 262.0
          maximum: 10000
          minimum: 0
        knee_extension:
          type: number
          format: double
          example: 645.0
          maximum: 10000
          minimum: 0
        knee_flexion:
          type: number
          format: double
          example: 301.0
          maximum: 10000
          minimum: 0
      additionalProperties: false
    MvcForcesGiven:
      type: object
      description: MVC peak forces, N, each optional.
      properties:
        hip_abduction:
          type:
          - number
          - 'null'
          format: double
          maximum: 10000
          minimum: 0
        hip_adduction:
          type:
          - number
          - 'null'
          format: double
          maximum: 10000
          minimum: 0
        hip_extension:
          type:
          - number
          - 'null'
          format: double
          maximum: 10000
          minimum: 0
        hip_flexion:
          type:
          - number
          - 'null'
          format: double
          maximum: 10000
          minimum: 0
        knee_extension:
          type:
          - number
          - 'null'
          format: double
          maximum: 10000
          minimum: 0
        knee_flexion:
          type:
          - number
          - 'null'
          format: double
          maximum: 10000
          minimum: 0
      additionalProperties: false
    PeakFrom:
      type: object
      description: Where a peak was read (file inputs only).
      required:
      - file
      - what
      - time_ms
      properties:
        file:
          type: string
          description: The file as the request named it.
        time_ms:
          type: number
          format: double
          description: Time of the peak, ms.
        what:
          type: string
          description: 'What was read: e.g. `rcforc interface 2 master mag`, `curve`.'
    Pedal:
      type: object
      description: |-
        Footplate loads as the study reports them (Appendix C): what the subject
        exerts on the plate, X forward and Y down, N, and the torque about the
        plate's Z axis at the foot centre, N m. Both forces are non-negative in this
        convention (a subject pushes the plate; the study measured no pull), the
        torque may have either sign. Two-foot bracing values are the plate totals.
      required:
      - force_x_N
      - force_y_N
      - torque_z_Nm
      properties:
        force_x_N:
          type: number
          format: double
          description: Fore-aft force on the plate, N (0 to 10000).
          example: 603.1
          maximum: 10000
          minimum: 0
        force_y_N:
          type: number
          format: double
          description: Downward force on the plate, N (0 to 10000).
          example: 347.6
          maximum: 10000
          minimum: 0
        torque_z_Nm:
          type: number
          format: double
          description: Torque about the plate's Z axis at the foot centre, N m (-2000 to 2000).
          example: 33.6
          maximum: 2000
          minimum: -2000
      additionalProperties: false
    PerSide_BTreeMap_String_f64:
      type: object
      description: A value per leg; a leg not solved is left out.
      properties:
        left:
          type: object
          additionalProperties:
            type: number
            format: double
          propertyNames:
            type: string
        right:
          type: object
          additionalProperties:
            type: number
            format: double
          propertyNames:
            type: string
    PerSide_CoordinateValues:
      type: object
      description: A value per leg; a leg not solved is left out.
      properties:
        left:
          type: object
          description: A value per leg coordinate (OpenSim names and signs).
          required:
          - hip_flexion
          - hip_adduction
          - hip_rotation
          - knee_angle
          - ankle_angle
          - subtalar_angle
          properties:
            ankle_angle:
              type: number
              format: double
            hip_adduction:
              type: number
              format: double
            hip_flexion:
              type: number
              format: double
            hip_rotation:
              type: number
              format: double
            knee_angle:
              type: number
              format: double
            subtalar_angle:
              type: number
              format: double
        right:
          type: object
          description: A value per leg coordinate (OpenSim names and signs).
          required:
          - hip_flexion
          - hip_adduction
          - hip_rotation
          - knee_angle
          - ankle_angle
          - subtalar_angle
          properties:
            ankle_angle:
              type: number
              format: double
            hip_adduction:
              type: number
              format: double
            hip_flexion:
              type: number
              format: double
            hip_rotation:
              type: number
              format: double
            knee_angle:
              type: number
              format: double
            subtalar_angle:
              type: number
              format: double
    PerSide_EmgLeg:
      type: object
      description: A value per leg; a leg not solved is left out.
      properties:
        left:
          type: object
          description: What the measured activations did on one leg.
          required:
          - channels
          - relaxed
          - total_relaxation
          properties:
            channels:
              type: array
              items:
                $ref: '#/components/schemas/EmgChannelUse'
              description: Each channel given, its muscles, its role and whether it was applied.
            level_without_emg:
              type:
              - number
              - 'null'
              format: double
              description: 'With bounds: the min/max level of the leg without the measured bounds.'
            relaxation_cap:
              type:
              - number
              - 'null'
              format: double
              description: |-
                With bounds: the level the bounds may not push the activations beyond,
                max(1, level_without_emg); above it bounds are relaxed.
            relaxed:
              type: array
              items:
                $ref: '#/components/schemas/EmgBoundRelaxed'
              description: |-
                The bounds lowered by 1e-6 or more (empty: every bound applied holds within
                1e-6 of its measurement; smaller lowerings are the solver's tolerances, e.g. a
                bound of exactly 1 held at 1 - 1.1e-7 within strength).
            total_relaxation:
              type: number
              format: double
              description: The sum of all lowerings, listed or not, activation (the least total violation).
            track:
              oneOf:
              - type: 'null'
              - $ref: '#/components/schemas/EmgTrack'
                description: 'With "track": the tracking stage.'
        right:
          type: object
          description: What the measured activations did on one leg.
          required:
          - channels
          - relaxed
          - total_relaxation
          properties:
            channels:
              type: array
              items:
                $ref: '#/components/schemas/EmgChannelUse'
              description: Each channel given, its muscles, its role and whether it was applied.
            level_without_emg:
              type:
              - number
              - 'null'
              format: double
              description: 'With bounds: the min/max level of the leg without the measured bounds.'
            relaxation_cap:
              type:
              - number
              - 'null'
              format: double
              description: |-
                With bounds: the level the bounds may not push the activations beyond,
                max(1, level_without_emg); above it bounds are relaxed.
            relaxed:
              type: array
              items:
                $ref: '#/components/schemas/EmgBoundRelaxed'
              description: |-
                The bounds lowered by 1e-6 or more (empty: every bound applied holds within
                1e-6 of its measurement; smaller lowerings are the solver's tolerances, e.g. a
                bound of exactly 1 held at 1 - 1.1e-7 within strength).
            total_relaxation:
              type: number
              format: double
              description: The sum of all lowerings, listed or not, activation (the least total violation).
            track:
              oneOf:
              - type: 'null'
              - $ref: '#/components/schemas/EmgTrack'
                description: 'With "track": the tracking stage.'
    PerSide_JointForces:
      type: object
      description: A value per leg; a leg not solved is left out.
      properties:
        left:
          type: object
          description: Forces at the three joints of a leg, [x, y, z], N.
          required:
          - hip
          - knee
          - ankle
          properties:
            ankle:
              type: array
              items:
                type: number
                format: double
            hip:
              type: array
              items:
                type: number
                format: double
            knee:
              type: array
              items:
                type: number
                format: double
        right:
          type: object
          description: Forces at the three joints of a leg, [x, y, z], N.
          required:
          - hip
          - knee
          - ankle
          properties:
            ankle:
              type: array
              items:
                type: number
                format: double
            hip:
              type: array
              items:
                type: number
                format: double
            knee:
              type: array
              items:
                type: number
                format: double
    PerSide_ModelPosture:
      type: object
      description: A value per leg; a leg not solved is left out.
      properties:
        left:
          type: object
          description: |-
            A leg's six coordinates in OpenSim's convention, degrees: hip flexion positive,
            adduction positive, knee_angle negative in flexion (0 straight), ankle_angle
            positive in dorsiflexion. Each within the model's range (GET /v1/model).
          required:
          - hip_flexion
          - hip_adduction
          - hip_rotation
          - knee_angle
          - ankle_angle
          - subtalar_angle
          properties:
            ankle_angle:
              type: number
              format: double
              example: 10.0
              maximum: 90
              minimum: -90
            hip_adduction:
              type: number
              format: double
              example: -5.0
              maximum: 120
              minimum: -120
            hip_flexion:
              type: number
              format: double
              example: 60.0
              maximum: 120
              minimum: -120
            hip_rotation:
              type: number
              format: double
              example: 0.0
              maximum: 120
              minimum: -120
            knee_angle:
              type: number
              format: double
              example: -40.0
              maximum: 10
              minimum: -120
            subtalar_angle:
              type: number
              format: double
              example: 0.0
              maximum: 90
              minimum: -90
          additionalProperties: false
        right:
          type: object
          description: |-
            A leg's six coordinates in OpenSim's convention, degrees: hip flexion positive,
            adduction positive, knee_angle negative in flexion (0 straight), ankle_angle
            positive in dorsiflexion. Each within the model's range (GET /v1/model).
          required:
          - hip_flexion
          - hip_adduction
          - hip_rotation
          - knee_angle
          - ankle_angle
          - subtalar_angle
          properties:
            ankle_angle:
              type: number
              format: double
              example: 10.0
              maximum: 90
              minimum: -90
            hip_adduction:
              type: number
              format: double
              example: -5.0
              maximum: 120
              minimum: -120
            hip_flexion:
              type: number
              format: double
              example: 60.0
              maximum: 120
              minimum: -120
            hip_rotation:
              type: number
              format: double
              example: 0.0
              maximum: 120
              minimum: -120
            knee_angle:
              type: number
              format: double
              example: -40.0
              maximum: 10
              minimum: -120
            subtalar_angle:
              type: number
              format: double
              example: 0.0
              maximum: 90
              minimum: -90
          additionalProperties: false
    PerSide_PlateReactions:
      type: object
      description: A value per leg; a leg not solved is left out.
      properties:
        left:
          type: object
          description: The free footplate reactions of the `"cartesian"` support model.
          required:
          - force_z_N
          - moment_x_Nm
          - moment_y_Nm
          properties:
            force_z_N:
              type: number
              format: double
              description: Lateral force along world Z, N.
            moment_x_Nm:
              type: number
              format: double
              description: Moment about world X (fore-aft), N m.
            moment_y_Nm:
              type: number
              format: double
              description: Moment about world Y (vertical), N m.
        right:
          type: object
          description: The free footplate reactions of the `"cartesian"` support model.
          required:
          - force_z_N
          - moment_x_Nm
          - moment_y_Nm
          properties:
            force_z_N:
              type: number
              format: double
              description: Lateral force along world Z, N.
            moment_x_Nm:
              type: number
              format: double
              description: Moment about world X (fore-aft), N m.
            moment_y_Nm:
              type: number
              format: double
              description: Moment about world Y (vertical), N m.
    PerSide_SeatReactions:
      type: object
      description: A value per leg; a leg not solved is left out.
      properties:
        left:
          type: object
          description: 'The seat''s reaction on one thigh (the `"seat": "thigh"` contact).'
          required:
          - normal_N
          - tangential_N
          - point_femur_m
          properties:
            normal_N:
              type: number
              format: double
              description: Normal force on the thigh, up (world +Y), N, never negative.
            point_femur_m:
              type: array
              items:
                type: number
                format: double
              description: Where it acts, femur frame, m.
            tangential_N:
              type: array
              items:
                type: number
                format: double
              description: 'Friction on the thigh, [x, z] (world: forward, right), N; zero without friction.'
        right:
          type: object
          description: 'The seat''s reaction on one thigh (the `"seat": "thigh"` contact).'
          required:
          - normal_N
          - tangential_N
          - point_femur_m
          properties:
            normal_N:
              type: number
              format: double
              description: Normal force on the thigh, up (world +Y), N, never negative.
            point_femur_m:
              type: array
              items:
                type: number
                format: double
              description: Where it acts, femur frame, m.
            tangential_N:
              type: array
              items:
                type: number
                format: double
              description: 'Friction on the thigh, [x, z] (world: forward, right), N; zero without friction.'
    Population:
      type: object
      description: The population the curves are read for; absent fields take the study's values.
      properties:
        femur_area_mm2:
          type: number
          format: double
          description: Cross-sectional area of the femoral mid-shaft, mm^2 (default 467.26, a midsize male; 100 to 2000).
          example: 467.26
          maximum: 2000
          minimum: 100
        hip_abduction_deg:
          type: number
          format: double
          description: Hip abduction angle of the FE model, degrees (default 0; -50 to 50).
          example: 0.0
          maximum: 50
          minimum: -50
        hip_flexion_deg:
          type: number
          format: double
          description: Hip flexion angle of the FE model, degrees (default 15, the LX FE model's; -30 to 120).
          example: 15.0
          maximum: 120
          minimum: -30
        stature_cm:
          type: number
          format: double
          description: Stature of the target population, cm (default 178, a midsize male; 100 to 250).
          example: 178.0
          maximum: 250
          minimum: 100
      additionalProperties: false
    Posture:
      oneOf:
      - $ref: '#/components/schemas/SeedPosture'
      - $ref: '#/components/schemas/ModelPostures'
      description: |-
        A posture: the study's angles (`"convention":"seed"`, one posture for every
        leg solved) or the model's coordinates per leg (`"convention":"model"`).
    PostureItem:
      oneOf:
      - $ref: '#/components/schemas/ModelPosture'
      - $ref: '#/components/schemas/SeedPosture'
      description: |-
        A posture of the leg: the model's coordinates (no `convention`), or the
        study's angles with `"convention":"seed"`.
    Prediction:
      type: object
      description: 'A prediction: the muscle forces of each leg solved, the joint loads, and how the solve went.'
      required:
      - max_activation
      - within_strength
      - criterion
      - muscles
      - joint_moments_Nm
      - supports_Nm
      - joint_reactions_N
      - muscle_joint_forces_N
      - model_posture_deg
      - solver
      properties:
        criterion:
          $ref: '#/components/schemas/CriterionName'
          description: The criterion, as the request named it.
        emg:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/EmgUsed'
            description: Present when the request carried EMG (`emg`, or a stored session's trial).
        joint_moments_Nm:
          $ref: '#/components/schemas/PerSide_CoordinateValues'
          description: 'Per leg, per coordinate: the moment the muscles supply, N m (OpenSim''s coordinate signs).'
        joint_reactions_N:
          $ref: '#/components/schemas/PerSide_JointForces'
          description: 'Per leg: the joint reaction forces (all forces: muscles, loads, weight, seat), N.'
        max_activation:
          type: number
          format: double
          description: The largest muscle activation (the min/max criterion's level), dimensionless.
        model_posture_deg:
          $ref: '#/components/schemas/PerSide_ModelPosture'
          description: 'Per leg: the posture as the model''s coordinates, degrees.'
        muscle_joint_forces_N:
          $ref: '#/components/schemas/PerSide_JointForces'
          description: 'Per leg: the part of the joint forces that muscle tension alone produces, N.'
        muscles:
          type: array
          items:
            $ref: '#/components/schemas/MuscleForce'
          description: 35 per leg solved, in Table A1 order, right leg first.
        plate_reactions:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/PerSide_PlateReactions'
            description: 'Per leg: free footplate reactions, when `supports` is "cartesian".'
        power:
          type:
          - integer
          - 'null'
          format: int32
          description: The polynomial criterion's power.
          minimum: 0
        profile_used:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/ProfileUsed'
            description: Present when the request named `subject_id`.
        seat_reactions_N:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/PerSide_SeatReactions'
            description: 'Per leg: the seat''s push-only reaction under the thigh, when the request has a seat.'
        solver:
          $ref: '#/components/schemas/SolverInfo'
        subject:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/ScaledSubject'
            description: The subject the model was scaled to, when the request gave one.
        supports_Nm:
          $ref: '#/components/schemas/PerSide_BTreeMap_String_f64'
          description: 'Per leg: the moments carried by supports rather than muscles, per supported coordinate, N m.'
        task:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/Task'
            description: The task, for task requests.
        within_strength:
          type: boolean
          description: |-
            Whether every muscle stays within its strength (max_activation <= 1, to 1e-6):
            false means the strengths given cannot produce the loads in this posture.
    PredictionAnswer:
      oneOf:
      - $ref: '#/components/schemas/Prediction'
      - $ref: '#/components/schemas/PredictionFields'
      description: 'The answer of a single prediction: whole, or only the parts `fields` named.'
    PredictionFields:
      type: object
      description: |-
        The parts of a [`Prediction`] that `fields` named, each as in the full answer
        (muscle columns as arrays); the parts not named are absent.
      properties:
        emg:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/EmgUsed'
            description: Absent also when the request carried no EMG.
        joint_moments_Nm:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/PerSide_CoordinateValues'
        joint_reactions_N:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/PerSide_JointForces'
        max_activation:
          type:
          - number
          - 'null'
          format: double
        muscles.activation:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: Force over strength, one per muscle.
        muscles.force_N:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: N, one per muscle.
        muscles.name:
          type:
          - array
          - 'null'
          items:
            type: string
          description: Table A1 names, one per muscle of the full answer.
        muscles.side:
          type:
          - array
          - 'null'
          items:
            $ref: '#/components/schemas/Side'
        seat_reactions_N:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/PerSide_SeatReactions'
            description: Absent also when the request has no seat.
        solver:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/SolverInfo'
        supports_Nm:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/PerSide_BTreeMap_String_f64'
        within_strength:
          type:
          - boolean
          - 'null'
      additionalProperties: false
    PredictionRequest:
      oneOf:
      - $ref: '#/components/schemas/TaskRequest'
      - $ref: '#/components/schemas/LoadCaseRequest'
      description: |-
        A prediction request: a task request (`task`, with `posture` and `pedal`) or a
        generic load case (`loads`, with `posture`). Cross-field rules the schema does
        not state: `subject_id` goes with `profile` and without `subject` and
        `strength` (service only); `power` only with the polynomial criterion;
        `seat_friction` and `seat_point_fraction` only with the seat (`"seat": "thigh"`,
        the tasks' default); `emg_use` with `emg` and only with it (or, service only,
        `session_id` with `trial` and `subject_id`, in place of `emg`), `"emg_use": "track"`
        only with the minmax criterion; `bounds`
        only for legs solved, upper not below lower; a model posture for every leg
        solved; a posture within the model's coordinate ranges after mapping; load
        points, forces and moments within their magnitudes. A load that no pulling
        muscle forces can balance (at extreme postures the moment arms do not span the
        demand) or that upper activation bounds forbid answers 422 with field
        `(problem)`, naming the coordinates in conflict.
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
      - type: string
        description: The subject's newest profile version.
        enum:
        - current
      - type: integer
        format: int64
        description: A profile version number.
        maximum: 4294967295
        minimum: 1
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
    RiskCase:
      type: object
      description: One FE case's peaks; each is optional, and a risk is given for each one present.
      properties:
        femur_moment:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/FileSource'
            description: |-
              Peak mid-shaft bending moment read from an FE output file instead (CLI only; not with
              `femur_moment_Nm`).
        femur_moment_Nm:
          type:
          - number
          - 'null'
          format: double
          description: Peak femoral mid-shaft bending moment, N m, above 0.
          example: 120.0
          maximum: 100000
          exclusiveMinimum: 0
        hip_force:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/FileSource'
            description: Peak hip force read from an FE output file instead (CLI only; not with `hip_force_kN`).
        hip_force_kN:
          type:
          - number
          - 'null'
          format: double
          description: Peak force at the hip (femoral head-acetabulum contact), kN, above 0.
          example: 2.5
          maximum: 1000
          exclusiveMinimum: 0
        id:
          type:
          - string
          - 'null'
          description: The caller's name for the case, echoed.
          example: 6 MPa, 5 m/s, with muscle tension
        impact_speed_m_s:
          type:
          - number
          - 'null'
          format: double
          description: 'Impact speed of the case, m/s (0 to 100): a label for the comparison mode''s plot.'
          example: 5.0
          maximum: 100
          minimum: 0
        impactor_stiffness:
          type:
          - string
          - 'null'
          description: 'Impactor (knee bolster) stiffness of the case: a label grouping the comparison mode''s plot.'
          example: 6 MPa
        knee_force:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/FileSource'
            description: |-
              Peak knee impact force read from an FE output file instead (`legforce injury-risk` only;
              not with `knee_force_kN`).
        knee_force_kN:
          type:
          - number
          - 'null'
          format: double
          description: Peak knee impact force (impactor-knee contact), kN, above 0.
          example: 5.0
          maximum: 1000
          exclusiveMinimum: 0
      additionalProperties: false
    RunProgress:
      type: object
      required:
      - total
      - done
      - succeeded
      - failed
      - skipped
      - held
      properties:
        done:
          type: integer
          minimum: 0
        failed:
          type: integer
          minimum: 0
        held:
          type: integer
          description: Held back, not tuned (an earlier failure on unchanged data); counted in total and done.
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
        held_since:
          type:
          - string
          - 'null'
          description: 'For status held: when the failure that holds the subject back happened (RFC 3339).'
        profile_id:
          type:
          - integer
          - 'null'
          format: int64
        status:
          type: string
          description: |-
            pending, succeeded, failed, skipped or held (held back by an earlier failure on
            unchanged data; `error` is that failure's reason).
        subject_id:
          type: integer
          format: int64
    ScaledSubject:
      type: object
      description: The subject the model was scaled to.
      required:
      - mass_kg
      - stature_cm
      - segment_lengths_m
      properties:
        mass_kg:
          type: number
          format: double
        segment_lengths_m:
          $ref: '#/components/schemas/SegmentLengths'
        stature_cm:
          type: number
          format: double
    SeatModel:
      type: string
      description: |-
        The seat pan under the thighs: `"thigh"`, a push-only contact under each
        thigh solved with the muscles (the default of the braking and bracing tasks),
        or `"none"` (no seat: only the muscles hold the thigh up; the default of
        generic load cases).
      enum:
      - thigh
      - none
    SeedConvention:
      type: string
      description: The `convention` tag of a posture in the study's angles.
      enum:
      - seed
    SeedPosture:
      type: object
      description: |-
        A posture in the study's ("seed") convention, degrees as the study prints
        them (Appendix C, Table 4-3): the hip angle between thigh and torso line,
        the hip abduction angle, the included knee angle (180 = straight) and the
        included ankle angle. Ranges are the model's coordinate ranges mapped
        through the relations above (GET /v1/model).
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
          description: Included shank-foot angle, degrees (0 to 180; 90 = foot square to the shank).
          example: 88.7
          maximum: 180
          minimum: 0
        convention:
          $ref: '#/components/schemas/SeedConvention'
        hip_abduction:
          type: number
          format: double
          description: Hip abduction angle, degrees (-30 to 210; 90 = thigh straight ahead).
          example: 94.6
          maximum: 210
          minimum: -30
        hip_flexion:
          type: number
          format: double
          description: Thigh to torso line, degrees (60 to 300).
          example: 121.5
          maximum: 300
          minimum: 60
        knee:
          type: number
          format: double
          description: Included knee angle, degrees (60 to 190; 180 = straight).
          example: 144.3
          maximum: 190
          minimum: 60
      additionalProperties: false
    SegmentLengths:
      type: object
      description: |-
        Hip-joint-centre to hip-joint-centre, hip to knee centre (at knee_angle 0),
        knee to ankle centre; metres.
      required:
      - hip_to_hip_m
      - femur_m
      - leg_m
      properties:
        femur_m:
          type: number
          format: double
          description: 0.1979 to 0.7916 m.
          example: 0.3958
          maximum: 0.7916
          minimum: 0.1979
        hip_to_hip_m:
          type: number
          format: double
          description: 0.0835 to 0.334 m.
          example: 0.167
          maximum: 0.334
          minimum: 0.0835
        leg_m:
          type: number
          format: double
          description: 0.215 to 0.86 m.
          example: 0.43
          maximum: 0.86
          minimum: 0.215
      additionalProperties: false
    SegmentLengthsInput:
      oneOf:
      - $ref: '#/components/schemas/SegmentLengths'
      - $ref: '#/components/schemas/SegmentsCm'
      description: |-
        Segment lengths in metres (`hip_to_hip_m`, `femur_m`, `leg_m`) or in
        centimetres (`hip_to_hip_cm`, `femur_cm`, `leg_cm`, as a subject gives them).
    SegmentsCm:
      type: object
      description: |-
        Table 3-4: distances between joint centres, cm. Where a subject enters (a
        prediction's `subject`, moment arms, tuning) each is 0.5 to 2 times the model's
        baseline (16.7, 39.58 and 43.0 cm).
      required:
      - hip_to_hip_cm
      - femur_cm
      - leg_cm
      properties:
        femur_cm:
          type: number
          format: double
          description: Hip to knee joint centre.
          example: 42.8
          maximum: 79.16
          minimum: 19.79
        hip_to_hip_cm:
          type: number
          format: double
          description: Inter H-point (hip joint centre) distance.
          example: 16.7
          maximum: 33.4
          minimum: 8.35
        leg_cm:
          type: number
          format: double
          description: Knee to ankle joint centre.
          example: 41.2
          maximum: 86
          minimum: 21.5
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
          $ref: '#/components/schemas/MvcForces'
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
          $ref: '#/components/schemas/MvcForces'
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
    Side:
      type: string
      description: A leg.
      enum:
      - right
      - left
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
          type: integer
          format: int64
          description: Kinematics, lengths, moment arms and load Jacobians, microseconds.
          minimum: 0
        iterations:
          type: integer
          format: int32
          minimum: 0
        notes:
          type: array
          items:
            type: string
          description: Per leg, why a fallback answered (empty when every stage solved).
        solve_time_us:
          type: integer
          format: int64
          description: Recruitment time summed over the legs, microseconds.
          minimum: 0
        stages:
          type: array
          items:
            $ref: '#/components/schemas/SolverStage'
        status:
          type: string
          description: |-
            The solver outcome: "Solved", or "SolvedWithFallback" when a stage stalled and
            a fallback answered (`notes` says which stage and what stands instead).
            Problems without a solution are errors.
    SolverStage:
      type: object
      description: |-
        One stage of the recruitment: a Clarabel interior-point solve, or a certified fast
        path: the simplex of the min/max level LP (`minmax-simplex`) or the dual path of the
        min-norm stage (`min-norm-dual`).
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
          description: Interior-point iterations; for minmax-simplex the pivots, for min-norm-dual the Newton steps.
          minimum: 0
        name:
          type: string
          description: e.g. minmax-simplex, minmax-lp, min-norm-dual, min-norm-soc, lex-level-2, elastic-feasibility.
        side:
          $ref: '#/components/schemas/Side'
        status:
          type: string
          description: |-
            Clarabel's status (e.g. Solved); for minmax-simplex and min-norm-dual `Certified`
            (the answer passed the KKT checks and stands) or `NotCertified: <why>` (Clarabel's
            minmax-lp or min-norm-soc follows).
        time_us:
          type: integer
          format: int64
          description: Setup plus solve time, microseconds.
          minimum: 0
    Strength:
      type: object
      description: |-
        Strength scaling of Table A1: group factors, then per-muscle factors on top.
        Absent: Table A1 as printed (every factor 1). Which factors belong with this
        model: the ones `legforce tune` or the service's strength tuning gives for the
        subject (docs/requests.md); the study's Table 4-2 factors were tuned on AnyBody.
      properties:
        groups:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/GroupFactors'
        muscles:
          type: object
          description: 'Per Table A1 muscle: a strength factor, above 0, at most 10.'
          additionalProperties:
            type: number
            format: double
            maximum: 10
            exclusiveMinimum: 0
          propertyNames:
            type: string
            enum:
            - Soleus
            - Gastrocnemius
            - FlexorDigitorumLongus
            - FlexorHallucisLongus
            - TibialisPosterior
            - PeroneusBrevis
            - TibialisAnterior
            - ExtensorDigitorumLongus
            - ExtensorHallucisLongus
            - Sartorius
            - Gracilis
            - VastusLateralis
            - VastusMedialis
            - VastusIntermedius
            - RectusFemoris
            - Semitendinosus
            - Semimembranosus
            - BicepsFemorisCaputLongum
            - BicepsFemorisCaputBreve
            - Iliopsoas
            - AdductorLongus
            - AdductorMagnus1
            - AdductorMagnus2
            - AdductorMagnus3
            - GluteusMinimus1
            - GluteusMinimus2
            - GluteusMinimus3
            - GluteusMedius1
            - GluteusMedius2
            - GluteusMedius3
            - GluteusMaximus1
            - GluteusMaximus2
            - GluteusMaximus3
            - TensorFasciaeLatae
            - Piriformis
      additionalProperties: false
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
          $ref: '#/components/schemas/TunedGroupFactors'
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
          $ref: '#/components/schemas/Anthropometry'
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
          $ref: '#/components/schemas/Anthropometry'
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
    SupportModel:
      type: string
      description: |-
        `"cartesian"`: free footplate reactions at the foot centre (lateral force,
        moments about the fore-aft and vertical axes) in place of coordinate supports.
      enum:
      - cartesian
    Task:
      type: string
      description: Braking task of a pedal condition.
      enum:
      - one_foot_braking
      - two_foot_bracing
    TaskRequest:
      type: object
      description: |-
        The study's braking or bracing task in its conventions: the seed posture,
        the footplate loads as Appendix C prints them, the seat at 100 degrees.
      required:
      - task
      - posture
      - pedal
      properties:
        bounds:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/Bounds'
        criterion:
          $ref: '#/components/schemas/CriterionName'
        emg:
          type:
          - object
          - 'null'
          description: 'Per study EMG channel: the measured activation, a fraction of the channel''s maximum, 0 to 1.'
          additionalProperties:
            type: number
            format: double
            maximum: 1
            minimum: 0
          propertyNames:
            type: string
            enum:
            - MG
            - LG
            - SOL
            - TA
            - RF
            - VL
            - VM
            - AL
            - BFLH
            - BFSH
            - GMED
            - GMAX
        emg_use:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/EmgUse'
            description: 'With `emg` (or `session_id`): how the measurements enter the recruitment.'
        foot_centre_calcn_m:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
            maximum: 0.3
            minimum: -0.3
          description: The foot centre where the pedal load acts, in the right calcaneus frame, m (default [0.12, -0.01, 0]; the left foot's is its mirror image; within 0.3 m).
          maxItems: 3
          minItems: 3
        gravity:
          type:
          - boolean
          - 'null'
          description: Whether the leg's weight acts (default true).
        pedal:
          $ref: '#/components/schemas/Pedal'
        posture:
          $ref: '#/components/schemas/Posture'
        power:
          type:
          - integer
          - 'null'
          format: int32
          description: 'With `"criterion":"polynomial"`: 2 (default) or 3.'
          maximum: 3
          minimum: 2
        profile:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/ProfileSelector'
            description: 'With `subject_id`: "current" or a profile version.'
        seat:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/SeatModel'
            description: |-
              The seat pan under the thighs: "thigh" (a push-only contact under each thigh,
              solved with the muscles) or "none". Default: "thigh".
        seat_friction:
          type:
          - number
          - 'null'
          format: double
          description: 'With the seat: Coulomb friction coefficient at the thigh (default 0; 0 to 2).'
          maximum: 2
          minimum: 0
        seat_point_fraction:
          type:
          - number
          - 'null'
          format: double
          description: |-
            With the seat: where it pushes, as a fraction of the way from the hip centre
            to the knee centre (default 0.5, mid-thigh; 0.1 to 1).
          maximum: 1
          minimum: 0.1
        seatback_deg:
          type:
          - number
          - 'null'
          format: double
          description: Seatback angle from the horizontal seat, degrees (default 100, the study's; 60 to 150).
          maximum: 150
          minimum: 60
        session_id:
          type:
          - integer
          - 'null'
          format: int64
          description: |-
            Service only, with `subject_id` and `trial`: a stored session of that subject
            whose EMG for `trial` stands in for `emg`.
          minimum: 1
        strength:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/Strength'
            description: 'Strength factors (absent: Table A1 as printed). Leave out with `subject_id`.'
        subject:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/Anthropometry'
            description: |-
              The subject the model is scaled to (absent: the unscaled model, 75.2 kg).
              Leave out with `subject_id`.
        subject_id:
          type:
          - integer
          - 'null'
          format: int64
          description: |-
            Service only: a stored subject, whose anthropometry and strength profile
            (`profile`) stand in for `subject` and `strength`.
          minimum: 1
        supports:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/TaskSupports'
        task:
          $ref: '#/components/schemas/Task'
          description: one_foot_braking (right foot) or two_foot_bracing (both feet, the pedal values the plate totals).
        trial:
          type:
          - string
          - 'null'
          description: 'With `session_id`: the session''s trial (test name, e.g. one_foot_braking_max_120).'
      additionalProperties: false
    TaskSupports:
      oneOf:
      - $ref: '#/components/schemas/SupportModel'
      - type: array
        items:
          $ref: '#/components/schemas/Coordinate'
        uniqueItems: true
      description: |-
        What holds the leg besides the muscles: coordinates held by free reactions
        of the seat and footplate (default: hip_adduction and hip_rotation), or the
        `"cartesian"` footplate model.
    TokenCreated:
      type: object
      description: 'A created token: the only time the token is shown (the database keeps its SHA-256).'
      required:
      - token
      - id
      - scope
      - created_at
      properties:
        created_at:
          type: string
          description: UTC, RFC 3339.
        expires_at:
          type:
          - string
          - 'null'
          description: 'When it stops working (UTC, RFC 3339); null: never.'
        id:
          type: integer
          format: int64
        label:
          type:
          - string
          - 'null'
        scope:
          type: string
          pattern: ^(read|write|admin)$
        token:
          type: string
          description: '`lf_` and 64 hex digits: send as `Authorization: Bearer <token>`.'
          pattern: ^lf_[0-9a-f]{64}$
    TokenInfo:
      type: object
      description: 'A token as stored: never the token itself, which only its creator saw.'
      required:
      - id
      - scope
      - created_at
      properties:
        created_at:
          type: string
          description: UTC, RFC 3339.
        expires_at:
          type:
          - string
          - 'null'
          description: 'When it stops working (UTC, RFC 3339); null: never.'
        id:
          type: integer
          format: int64
        label:
          type:
          - string
          - 'null'
        last_used_at:
          type:
          - string
          - 'null'
          description: 'The last request it authorised, to within a minute (UTC, RFC 3339); null: never used.'
        revoked_at:
          type:
          - string
          - 'null'
          description: 'When it was revoked (UTC, RFC 3339); null: not revoked.'
        scope:
          type: string
          pattern: ^(read|write|admin)$
    TokenInput:
      type: object
      description: A token to create (admin). The token itself is in the reply, once.
      required:
      - scope
      properties:
        expires_in:
          type:
          - string
          - 'null'
          description: |-
            Lifetime: a whole number and a unit `s`, `m`, `h`, `d` or `w` (e.g. `30d`, `12h`), at most
            ten years; absent or null: the token never expires. Past it the token is refused (401).
          example: 30d
          pattern: ^[0-9]+[smhdw]$
        label:
          type:
          - string
          - 'null'
          description: A note kept with the token (who or what it is for), at most 200 bytes.
        scope:
          type: string
          description: 'What the token may do: `read` < `write` < `admin`, each including the ones before.'
          example: read
          pattern: ^(read|write|admin)$
      additionalProperties: false
    TokenList:
      type: object
      description: Every token, revoked and expired ones included, by id.
      required:
      - tokens
      properties:
        tokens:
          type: array
          items:
            $ref: '#/components/schemas/TokenInfo'
    TrialDto:
      type: object
      description: One braking/bracing trial of a session.
      required:
      - test
      - pedal
      - posture
      properties:
        pedal:
          $ref: '#/components/schemas/Pedal'
        posture:
          $ref: '#/components/schemas/SeedPosture'
        test:
          type: string
          description: 'A condition name: `{one_foot_braking,two_foot_bracing}_{max,half}_{120,105,90}`.'
          example: one_foot_braking_max_90
          pattern: ^(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90)$
      additionalProperties: false
    TunedGroupFactors:
      type: object
      description: 'The four strength factors a tuning gives, per Table 4-1 group: each multiplies the group''s Table A1 strengths.'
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
    TuningAnthropometry:
      type: object
      description: |-
        The subject's body: mass and stature as [`Anthropometry`] takes them (the same
        rule), plus the study's other measures (Table 3-1), accepted and not used.
      required:
      - mass_kg
      - stature_cm
      properties:
        age_yr:
          type:
          - number
          - 'null'
          format: double
        buttock_knee_length_cm:
          type:
          - number
          - 'null'
          format: double
        hip_breadth_cm:
          type:
          - number
          - 'null'
          format: double
        knee_height_cm:
          type:
          - number
          - 'null'
          format: double
        mass_kg:
          type: number
          format: double
          example: 73.3
          maximum: 300
          minimum: 20
        stature_cm:
          type: number
          format: double
          example: 178.2
          maximum: 250
          minimum: 100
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
          $ref: '#/components/schemas/Group'
          description: Table 4-1 group the channel tunes.
        measured_activation:
          type: number
          format: double
        model_activation:
          type: number
          format: double
        muscle_activations:
          type: object
          description: Activation of each model muscle behind the channel, dimensionless.
          additionalProperties:
            type: number
            format: double
          propertyNames:
            type: string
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
    TuningCondition:
      type: object
      description: 'One braking/bracing condition of the subject: what its simulation needs.'
      required:
      - test
      - pedal
      - posture
      properties:
        emg:
          type:
          - object
          - 'null'
          description: Measured activation per EMG channel (not used by the tuning).
          additionalProperties:
            type: number
            format: double
          propertyNames:
            type: string
        knee_target_deg:
          type:
          - number
          - 'null'
          format: double
        level:
          type:
          - string
          - 'null'
        pedal:
          $ref: '#/components/schemas/Pedal'
        posture:
          $ref: '#/components/schemas/SeedPosture'
        source:
          type:
          - string
          - 'null'
        task:
          type:
          - string
          - 'null'
        test:
          type: string
          description: A condition name, `{one_foot_braking,two_foot_bracing}_{max,half}_{120,105,90}`.
          example: one_foot_braking_max_90
          pattern: ^(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90)$
      additionalProperties: false
    TuningOptions:
      type: object
      description: Where the MVC rig's belts sit, as fractions of the segment from its proximal joint (default 0.9).
      properties:
        femur_belt_fraction:
          type:
          - number
          - 'null'
          format: double
          maximum: 1
          minimum: 0.3
        tibia_belt_fraction:
          type:
          - number
          - 'null'
          format: double
          maximum: 1
          minimum: 0.3
      additionalProperties: false
    TuningRequest:
      type: object
      description: |-
        Tuning input: the shape of a `subjects/subjectNN.json` file (subjects/README.md),
        so a study subject file tunes as it is. `id`, `source`, `study`, the study's
        extra anthropometry and each condition's `task`, `level`, `knee_target_deg`,
        `emg` and `source` are accepted and not used.
      required:
      - anthropometry
      - segments
      - mvc_forces_N
      - emg_max
      properties:
        anthropometry:
          $ref: '#/components/schemas/TuningAnthropometry'
        conditions:
          type: array
          items:
            $ref: '#/components/schemas/TuningCondition'
          description: The braking/bracing conditions a channel's maximum may have come from.
        emg_max:
          type: object
          description: |-
            Per EMG channel (the eight of Appendix D: RF, VL, VM, AL, BFLH, BFSH, GMED, GMAX):
            the trial that held its maximum EMG and the activation measured there.
            A bad or missing entry leaves its channel untuned with a warning.
          additionalProperties:
            $ref: '#/components/schemas/EmgMaxEntry'
          propertyNames:
            type: string
        id:
          type:
          - string
          - 'null'
        mvc_forces_N:
          $ref: '#/components/schemas/MvcForcesGiven'
          description: Peak force of each MVC test, N (0 to 10000); a test left out cannot tune its channels.
        segments:
          $ref: '#/components/schemas/SegmentsCm'
        source:
          type:
          - string
          - 'null'
        study:
          type:
          - object
          - 'null'
          description: The study's own results for the subject (a subjects/ file carries them; not used).
          additionalProperties: {}
          propertyNames:
            type: string
        tuning:
          oneOf:
          - type: 'null'
          - $ref: '#/components/schemas/TuningOptions'
      additionalProperties: false
    TuningResult:
      type: object
      description: 'A tuning''s answer: what `legforce tune` prints and the service stores with a profile.'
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
          $ref: '#/components/schemas/TunedGroupFactors'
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
          description: |-
            running, succeeded, failed (some subject failed in this run; held subjects do not
            count) or interrupted (the process stopped mid-run).
        subjects:
          type: array
          items:
            $ref: '#/components/schemas/RunSubjectOutcome'
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: An opaque token from `legforce token create`
