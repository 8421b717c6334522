openapi: 3.1.0
info:
  title: swingfree maneuver service
  version: 0.1.0
  description: >
    Swing-free boom-crane maneuvers over HTTP/JSON. A maneuver request is validated, reduced to a
    canonical form (start and end quantized to 0.01 deg and 1 mm, the model resolved, defaults
    filled in) and keyed by the SHA-256 of that form plus the solver version. Cached keys are
    answered at once; misses become one persistent job per key, computed by a worker pool.
    Units: degrees, deg/s, m, m/s, s. Every error body is an Error object.
servers:
  - url: http://127.0.0.1:8080
paths:
  /v1/maneuvers:
    post:
      summary: Request a maneuver
      description: >
        Cached: 200 with the maneuver. Otherwise 202 with the job computing it (identical
        concurrent requests share one job) and a Location header. With `wait`, blocks up to that
        many seconds for the job and answers 200 if it finished in time.
      parameters:
        - name: wait
          in: query
          required: false
          schema: {type: number, minimum: 0, maximum: 60, default: 0}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/ManeuverRequest'}
      responses:
        '200':
          description: The maneuver, from the cache or computed within `wait`.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Maneuver'}
        '202':
          description: Accepted; the job computing it.
          headers:
            Location:
              schema: {type: string}
              description: /v1/jobs/{id}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '413': {$ref: '#/components/responses/TooLarge'}
        '503':
          description: The job queue is full; retry after the given seconds.
          headers:
            Retry-After:
              schema: {type: integer}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
    get:
      summary: List cached maneuvers
      description: In key order; pass `next_cursor` back as `cursor` for the next page.
      parameters:
        - name: limit
          in: query
          required: false
          schema: {type: integer, minimum: 1, maximum: 1000, default: 100}
        - name: cursor
          in: query
          required: false
          schema: {type: string}
      responses:
        '200':
          description: One page of maneuvers.
          content:
            application/json:
              schema:
                type: object
                required: [maneuvers, next_cursor]
                properties:
                  maneuvers:
                    type: array
                    items: {$ref: '#/components/schemas/ManeuverSummary'}
                  next_cursor: {type: [string, 'null']}
        '400': {$ref: '#/components/responses/BadRequest'}
  /v1/maneuvers/{key}:
    get:
      summary: Get a maneuver
      description: >
        JSON by default; with `Accept: text/csv` or `format=csv` the command history as CSV with
        the columns t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate (s, deg/s, deg/s, m/s).
      parameters:
        - name: key
          in: path
          required: true
          schema: {type: string, pattern: '^[0-9a-f]{64}$'}
        - name: format
          in: query
          required: false
          schema: {type: string, enum: [json, csv], default: json}
      responses:
        '200':
          description: The maneuver.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Maneuver'}
            text/csv:
              schema: {type: string}
        '400': {$ref: '#/components/responses/BadRequest'}
        '404': {$ref: '#/components/responses/NotFound'}
  /v1/diagnoses:
    post:
      summary: Diagnose the sim-to-real gap of measured runs
      description: >
        A job like a maneuver (same queue, same job resource, same cache by canonical key):
        where the gap between the nominal model and the runs lies, which effect of the library
        causes it, and how far it shrinks on held-out runs (docs/diagnosis.md). Cached: 200 with
        the diagnosis; otherwise 202 with its job. `wait` as for maneuvers.
      parameters:
        - name: wait
          in: query
          required: false
          schema: {type: number, minimum: 0, maximum: 60, default: 0}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/DiagnosisRequest'}
      responses:
        '200':
          description: The diagnosis, from the cache or computed within `wait`.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Diagnosis'}
        '202':
          description: Accepted; the job computing it.
          headers:
            Location:
              schema: {type: string}
              description: /v1/jobs/{id}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '413': {$ref: '#/components/responses/TooLarge'}
        '503':
          description: The job queue is full; retry after the given seconds.
          headers:
            Retry-After:
              schema: {type: integer}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /v1/diagnoses/{key}:
    get:
      summary: A finished diagnosis
      parameters:
        - name: key
          in: path
          required: true
          schema: {type: string, pattern: '^[0-9a-f]{64}$'}
      responses:
        '200':
          description: The diagnosis report.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Diagnosis'}
        '404': {$ref: '#/components/responses/NotFound'}
  /v1/jobs/{id}:
    get:
      summary: Get a job's state
      parameters:
        - {$ref: '#/components/parameters/JobId'}
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '404': {$ref: '#/components/responses/NotFound'}
    delete:
      summary: Cancel a job
      description: >
        A queued job is cancelled at once; a running one is asked to stop and the call waits for
        it (under a second with a solver that polls its stop flag as required).
      parameters:
        - {$ref: '#/components/parameters/JobId'}
      responses:
        '200':
          description: The job after cancellation.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409':
          description: The job had already ended.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /v1/simulate:
    post:
      summary: Simulate a command history on a model
      description: >
        Synchronous and bounded (duration x sample_hz <= 100000 samples). Commands come as
        command CSV text (t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate; s, deg/s, deg/s, m/s) or a
        bang-coast-bang spec. The answer is the run log: JSON with one array per run-log column,
        or with `Accept: text/csv` / `format=csv` the run-log CSV.
      parameters:
        - name: format
          in: query
          required: false
          schema: {type: string, enum: [json, csv], default: json}
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [start]
              additionalProperties: false
              properties:
                model:
                  oneOf:
                    - {type: string}
                    - {type: object}
                start: {$ref: '#/components/schemas/Configuration'}
                commands_csv: {type: string}
                bcb:
                  type: object
                  description: per axis {tp1, tp2, tf, dist} (s, s, s, deg or m)
                duration: {type: number, exclusiveMinimum: 0, description: s}
                sample_hz: {type: number, minimum: 1, maximum: 1000, default: 100}
      responses:
        '200':
          description: The run log.
          content:
            application/json:
              schema:
                type: object
                required: [status, samples, run]
                properties:
                  status: {type: string, enum: [completed, diverged]}
                  samples: {type: integer}
                  run:
                    type: object
                    description: >
                      t, cmd_slew_rate, cmd_luff_rate, cmd_hoist_rate, slew, luff, hoist,
                      swing_tangential, swing_radial; each an array (s, deg/s, deg/s, m/s, deg,
                      deg, m, deg, deg)
            text/csv:
              schema: {type: string}
        '400': {$ref: '#/components/responses/BadRequest'}
        '413': {$ref: '#/components/responses/TooLarge'}
  /v1/models:
    get:
      summary: Model presets a request may name
      responses:
        '200':
          description: The presets.
          content:
            application/json:
              schema:
                type: object
                required: [models]
                properties:
                  models:
                    type: array
                    items:
                      type: object
                      required: [name, model]
                      properties:
                        name: {type: string}
                        model: {type: object, description: the full resolved model JSON}
  /healthz:
    get:
      summary: Liveness
      responses:
        '200':
          description: The process serves HTTP.
          content:
            application/json:
              schema: {type: object, properties: {status: {const: ok}}}
  /readyz:
    get:
      summary: Readiness
      responses:
        '200':
          description: Workers running and the database answering.
          content:
            application/json:
              schema: {type: object, properties: {status: {const: ready}}}
        '503':
          description: Not ready.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /metrics:
    get:
      summary: Prometheus metrics
      description: >
        Text exposition format 0.0.4: swingfree_http_requests_total{route,status},
        swingfree_cache_hits_total, swingfree_cache_misses_total, swingfree_queue_depth,
        swingfree_jobs_running, swingfree_jobs_finished_total{state},
        swingfree_job_duration_seconds (histogram).
      responses:
        '200':
          description: The metrics.
          content:
            text/plain:
              schema: {type: string}
  /v1/openapi.yaml:
    get:
      summary: This document
      responses:
        '200':
          description: OpenAPI 3.1 YAML.
          content:
            application/yaml:
              schema: {type: string}
  /v1/sessions:
    post:
      summary: Start a live session
      description: >
        A crane driven live by a trainee: the same simulator as every run, advanced chunk by
        chunk from where it was. Sessions live in memory, end after --session-idle-timeout
        seconds unused, and are bounded by --max-sessions.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [start]
              additionalProperties: false
              properties:
                model:
                  oneOf:
                    - {type: string}
                    - {type: object}
                start: {$ref: '#/components/schemas/Configuration'}
                sample_hz: {type: number, minimum: 1, maximum: 1000, default: 100}
      responses:
        '201':
          description: The session; `Location` is its URL.
          headers:
            Location: {schema: {type: string}}
          content:
            application/json:
              schema:
                type: object
                required: [id, url, sample_hz, state]
                properties:
                  id: {type: string}
                  url: {type: string}
                  sample_hz: {type: number}
                  state: {$ref: '#/components/schemas/SessionState'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '503':
          description: Every session slot is in use; `Retry-After` says when one frees.
          headers:
            Retry-After: {schema: {type: integer}}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /v1/sessions/{id}:
    get:
      summary: A session's state and whole history
      description: >
        The history holds the samples from t = 0 up to, not including, the reached time (whose
        sample needs the next rates). With `Accept: text/csv` / `format=csv` the run-log CSV.
      parameters:
        - {$ref: '#/components/parameters/SessionId'}
        - name: format
          in: query
          required: false
          schema: {type: string, enum: [json, csv], default: json}
      responses:
        '200':
          description: The session.
          content:
            application/json:
              schema:
                type: object
                required: [id, url, model, start, sample_hz, status, state, samples, run]
                properties:
                  id: {type: string}
                  url: {type: string}
                  model: {description: the model as given at creation}
                  start: {$ref: '#/components/schemas/Configuration'}
                  sample_hz: {type: number}
                  status: {type: string, enum: [running, diverged]}
                  state: {$ref: '#/components/schemas/SessionState'}
                  samples: {type: integer}
                  run: {$ref: '#/components/schemas/RunColumns'}
            text/csv:
              schema: {type: string}
        '400': {$ref: '#/components/responses/BadRequest'}
        '404': {$ref: '#/components/responses/NotFound'}
    delete:
      summary: End a session
      parameters:
        - {$ref: '#/components/parameters/SessionId'}
      responses:
        '204': {description: Ended.}
        '404': {$ref: '#/components/responses/NotFound'}
  /v1/sessions/{id}/advance:
    post:
      summary: Hold joint rates for a while
      description: >
        The rates are held for duration_s, a whole number of sample intervals of at most 1 s; the
        crane, servos included, continues from where it was. A session driven step by step gives
        the run that /v1/simulate gives for the same piecewise-constant command history.
      parameters:
        - {$ref: '#/components/parameters/SessionId'}
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [duration_s]
              additionalProperties: false
              properties:
                duration_s: {type: number, exclusiveMinimum: 0, maximum: 1}
                slew_rate: {type: number, minimum: -360, maximum: 360, default: 0, description: deg/s}
                luff_rate: {type: number, minimum: -360, maximum: 360, default: 0, description: deg/s}
                hoist_rate: {type: number, minimum: -10, maximum: 10, default: 0, description: m/s}
      responses:
        '200':
          description: The state reached and the new samples, from the first new one.
          content:
            application/json:
              schema:
                type: object
                required: [status, state, samples, run]
                properties:
                  status: {type: string, enum: [running, diverged]}
                  state: {$ref: '#/components/schemas/SessionState'}
                  samples: {type: integer}
                  run: {$ref: '#/components/schemas/RunColumns'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '404': {$ref: '#/components/responses/NotFound'}
  /v1/sessions/{id}/score:
    post:
      summary: Score a session against a target end, beside the optimal maneuver
      description: >
        The trainee's settle time (swing and joints within the tolerances min_time uses), residual
        swing and joint error, and the same figures of the maneuver POST /v1/maneuvers gives for
        the session's start, model and this end (objective and options as there). When that
        maneuver is not computed yet, `optimal` says so with its job; score again once it is done.
      parameters:
        - {$ref: '#/components/parameters/SessionId'}
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [end]
              additionalProperties: false
              properties:
                end: {$ref: '#/components/schemas/Configuration'}
                objective: {type: string}
                options: {type: object}
      responses:
        '200':
          description: The score.
          content:
            application/json:
              schema:
                type: object
                required: [end, tolerances, trainee, optimal]
                properties:
                  end: {$ref: '#/components/schemas/Configuration'}
                  tolerances:
                    type: object
                    properties:
                      residual_pct: {type: number}
                      position_deg: {type: number}
                      cable_m: {type: number}
                  trainee: {$ref: '#/components/schemas/ScoreFigures'}
                  optimal:
                    description: >
                      ready true: ScoreFigures plus maneuver_url; ready false: job_url, job and a
                      message.
                    type: object
                    required: [ready]
                    properties:
                      ready: {type: boolean}
                      maneuver_url: {type: string}
                      job_url: {type: string}
                      job: {$ref: '#/components/schemas/Job'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '404': {$ref: '#/components/responses/NotFound'}
        '503':
          description: The optimal maneuver needs a job and the queue is full.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
components:
  parameters:
    SessionId:
      name: id
      in: path
      required: true
      schema: {type: string}
    JobId:
      name: id
      in: path
      required: true
      schema: {type: integer, minimum: 1}
  responses:
    BadRequest:
      description: >
        Invalid input: malformed JSON (code invalid_json, message with line and column), a wrong
        type, a missing or unknown field, a value out of range (NaN and Infinity are not JSON;
        numbers that overflow to infinity are out of range). `path` names the field.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    NotFound:
      description: No such maneuver, job, session or route.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    TooLarge:
      description: The body exceeds 1 MiB.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
  schemas:
    SessionState:
      type: object
      required: [t, slew, luff, hoist, swing_tangential, swing_radial]
      description: s, deg, deg, m, deg, deg (the swing as integrated, before sensor effects)
      properties:
        t: {type: number}
        slew: {type: number}
        luff: {type: number}
        hoist: {type: number}
        swing_tangential: {type: number}
        swing_radial: {type: number}
    RunColumns:
      type: object
      description: >
        t, cmd_slew_rate, cmd_luff_rate, cmd_hoist_rate, slew, luff, hoist, swing_tangential,
        swing_radial; each an array (s, deg/s, deg/s, m/s, deg, deg, m, deg, deg)
    ScoreFigures:
      type: object
      properties:
        command_end_s: {type: number, description: end of the last non-zero command}
        window_end_s: {type: number, description: end of the samples measured}
        settle_time_s: {type: [number, "null"], description: null when not settled in the window}
        residual_amplitude_tangential_deg: {type: [number, "null"]}
        residual_amplitude_radial_deg: {type: [number, "null"]}
        residual_cost_deg_s: {type: [number, "null"]}
        final_joint_error:
          type: object
          properties:
            slew_deg: {type: number}
            luff_deg: {type: number}
            hoist_m: {type: number}
    Error:
      type: object
      required: [error]
      properties:
        error:
          type: object
          required: [code, message, path]
          properties:
            code:
              type: string
              examples: [invalid_json, wrong_type, missing_field, unknown_field, out_of_range,
                         not_found, job_finished, queue_full, payload_too_large, internal]
            message: {type: string}
            path:
              type: string
              description: The offending field (e.g. start.luff, options.sample_hz); empty for the body.
    Configuration:
      type: object
      required: [slew, luff, hoist]
      additionalProperties: false
      properties:
        slew: {type: number, description: deg}
        luff: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: deg}
        hoist: {type: number, exclusiveMinimum: 0, description: cable length, m}
    ManeuverRequest:
      type: object
      required: [start, end]
      additionalProperties: false
      description: >
        An optimization request (docs/optimizer.md, docs/cli.md "Request JSON"). Every field but
        start and end is optional; defaults are the optimizer's. The server's test solver
        `simulate` (--solver simulate) takes the same start, end and model, and the options
        max_duration, sample_hz and simulated_duration.
      properties:
        start: {$ref: '#/components/schemas/Configuration'}
        end: {$ref: '#/components/schemas/Configuration'}
        model:
          description: A preset name (GET /v1/models) or a model JSON object (docs/model-json.md).
          oneOf:
            - {type: string}
            - {type: object}
        objective:
          type: string
          enum: [residual, min_time]
          default: min_time
          description: residual = minimize the residual swing with every tf <= max_duration (the
            seed paper's problem); min_time = the shortest maneuver within the tolerances.
        options:
          type: object
          properties:
            saturation: {type: string, enum: [allowed, avoid]}
            basis:
              description: "piecewise_linear or shaped_step (min_time only) or bang_coast_bang; null = the objective's own (min_time: the shortest feasible plan of its two families)"
              oneOf:
                - {type: string, enum: [bang_coast_bang, shaped_step, piecewise_linear]}
                - {type: 'null'}
            max_duration:
              description: "s; null = the optimizer's time horizon (slowest axis at its saturated speed plus six longest pendulum periods, at most 60 s)"
              oneOf:
                - {type: number, exclusiveMinimum: 0, maximum: 60}
                - {type: 'null'}
            residual_tolerance_pct: {type: number, minimum: 0, description: "% of the larger swing peak (at least 1 deg), min_time"}
            position_tolerance_deg: {type: number, minimum: 0, description: "deg, min_time"}
            cable_tolerance_m: {type: number, minimum: 0, description: "m, min_time"}
            robust_cable_length:
              description: "[lo, hi] cable lengths (m) to be robust over, or null"
              oneOf:
                - {type: array, items: {type: number}, minItems: 2, maxItems: 2}
                - {type: 'null'}
            sample_hz: {type: number, description: command history samples per second}
    DiagnosisRequest:
      type: object
      required: [model, runs]
      additionalProperties: false
      properties:
        model:
          description: The nominal model, a preset name or a model JSON object.
          oneOf:
            - {type: string}
            - {type: object}
        runs:
          type: array
          minItems: 2
          items:
            type: object
            required: [name, csv]
            additionalProperties: false
            properties:
              name: {type: string}
              csv: {type: string, description: a run-log CSV (docs/cli.md), measured or simulated}
        holdout:
          type: array
          items: {type: string}
          description: names of the runs to score on; default leave-one-run-out
        max_effects: {type: integer, minimum: 0, maximum: 14}
    Diagnosis:
      type: object
      required: [key, url, version, created_at, report]
      properties:
        key: {type: string}
        url: {type: string}
        version: {type: string}
        created_at: {type: string, format: date-time}
        report:
          type: object
          description: report.json of `swingfree diagnose` (docs/diagnosis.md)
          required: [where, localization, candidates, verdict]
    Commands:
      type: object
      required: [sample_hz, t, slew_rate, luff_rate, hoist_rate]
      properties:
        sample_hz: {type: number}
        t: {type: array, items: {type: number}, description: s}
        slew_rate: {type: array, items: {type: number}, description: deg/s}
        luff_rate: {type: array, items: {type: number}, description: deg/s}
        hoist_rate: {type: array, items: {type: number}, description: m/s}
    Maneuver:
      type: object
      required: [key, url, solver_version, created_at, request, result]
      properties:
        key: {type: string}
        url: {type: string}
        solver_version: {type: string}
        created_at: {type: string, format: date-time}
        request: {type: object, description: the canonical request}
        result:
          type: object
          required: [commands]
          properties:
            duration_s: {type: number, description: the plan's duration, s}
            duration_yardstick_s: {type: number, description: "Y = max(D + 0.75 T, 1.25 T), s (docs/optimizer.md)"}
            reference_duration_s: {type: number, description: "the speed-limited optimum of the linear pendulum, s (docs/optimizer.md)"}
            commands: {$ref: '#/components/schemas/Commands'}
    ManeuverSummary:
      type: object
      required: [key, url, solver_version, created_at]
      properties:
        key: {type: string}
        url: {type: string}
        solver_version: {type: string}
        created_at: {type: string, format: date-time}
    Job:
      type: object
      required: [id, url, key, state, progress, evaluations, created_at, started_at, finished_at]
      properties:
        id: {type: integer}
        url: {type: string}
        key: {type: string}
        state: {type: string, enum: [queued, running, done, failed, cancelled]}
        progress: {type: number, minimum: 0, maximum: 1}
        evaluations: {type: integer}
        created_at: {type: string, format: date-time}
        started_at: {type: [string, 'null'], format: date-time}
        finished_at: {type: [string, 'null'], format: date-time}
        maneuver_url: {type: string, description: present when a maneuver job is done}
        diagnosis_url: {type: string, description: present when a diagnosis job is done}
        error: {type: string, description: the reason, when failed or cancelled}
        feasible: {type: boolean, description: "a done maneuver job: whether the plan met its tolerances (the result's solver.feasible)"}
        violations: {type: array, items: {type: string}, description: "a done maneuver job: the tolerances the plan missed"}
