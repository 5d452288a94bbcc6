openapi: 3.0.3
info:
  title: stereomocap REST API
  version: 0.1.0
  description: |
    The live server's REST interface (DESIGN section 5), served by `stereomocap serve` under `/api/v1` and at
    `/api/v1/openapi.yaml`. Sessions record the live per-frame results in SQLite; `frames.csv` exports them with
    the columns of `proto/frames_csv.md`. WebSocket messages (`/ws`) are described in `proto/ws/`.

    Access: when the server listens on a loopback address no token is needed; on any other address every request
    needs the token printed at start, as `Authorization: Bearer TOKEN` or `?token=TOKEN`.

    Limits: request bodies over 64 KiB get 413, request headers over 8 KiB get 431, unknown methods 405, and
    unknown paths under `/api` a JSON 404. Every error has the body `Error`.
servers:
  - url: /api/v1
security:
  - {}
  - bearer: []
  - query_token: []
paths:
  /health:
    get:
      summary: Liveness
      operationId: getHealth
      responses:
        '200':
          description: The server is up.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Health'}
        '401': {$ref: '#/components/responses/Unauthorized'}
  /status:
    get:
      summary: Source state, frame rate, latency percentiles, dropped frames, clients, active session
      operationId: getStatus
      responses:
        '200':
          description: Current status.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Status'}
        '401': {$ref: '#/components/responses/Unauthorized'}
  /config:
    get:
      summary: The typed pipeline configuration
      operationId: getConfig
      responses:
        '200':
          description: The configuration in force (or to be applied at the next frame).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Config'}
        '401': {$ref: '#/components/responses/Unauthorized'}
    patch:
      summary: Change part of the configuration
      description: |
        The body has the shape of `Config` with any subset of sections and fields. The result is validated whole
        and applied between two frames, or refused with 400 naming the field
        (`stereo.num_disparities must be a positive multiple of 16, got 50`, `unknown field stereo.foo`).
      operationId: patchConfig
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/ConfigPatch'}
      responses:
        '200':
          description: The new configuration.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Config'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
  /sessions:
    get:
      summary: All sessions, oldest first
      operationId: listSessions
      responses:
        '200':
          description: The sessions.
          content:
            application/json:
              schema:
                type: object
                required: [sessions]
                additionalProperties: false
                properties:
                  sessions:
                    type: array
                    items: {$ref: '#/components/schemas/Session'}
        '401': {$ref: '#/components/responses/Unauthorized'}
    post:
      summary: Start recording a session
      description: Only one session records at a time; starting another while one is active answers 409.
      operationId: createSession
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/NewSession'}
      responses:
        '201':
          description: The session was created and records every frame from now on.
          headers:
            Location:
              schema: {type: string}
              description: The session's URL.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Session'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '409': {$ref: '#/components/responses/Conflict'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '503':
          description: record_raw was asked but the source delivers no frames (a camera is disconnected).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /sessions/{id}:
    parameters:
      - $ref: '#/components/parameters/SessionId'
    get:
      summary: One session with its summary statistics
      description: For an active session the summary is computed from the frames stored so far.
      operationId: getSession
      responses:
        '200':
          description: The session.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Session'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
    delete:
      summary: Delete a session and its frames
      operationId: deleteSession
      responses:
        '204':
          description: Deleted.
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
  /sessions/{id}/stop:
    parameters:
      - $ref: '#/components/parameters/SessionId'
    post:
      summary: Stop recording; computes the summary
      operationId: stopSession
      responses:
        '200':
          description: The finished session with its summary.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Session'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
  /sessions/{id}/frames.csv:
    parameters:
      - $ref: '#/components/parameters/SessionId'
    get:
      summary: The session's per-frame CSV (DESIGN section 4, proto/frames_csv.md)
      description: |
        Streamed with chunked transfer encoding; one header line, then one row per frame and person, frame and
        time counted from the session's first frame. `Content-Disposition` names the file after the session.
      operationId: getSessionCsv
      responses:
        '200':
          description: The CSV.
          headers:
            Content-Disposition:
              schema: {type: string, example: 'attachment; filename="session-3-morning-run.csv"'}
          content:
            text/csv:
              schema: {type: string}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
  /openapi.yaml:
    get:
      summary: This document
      operationId: getOpenApi
      responses:
        '200':
          description: OpenAPI 3 YAML.
          content:
            application/yaml:
              schema: {type: string}
        '401': {$ref: '#/components/responses/Unauthorized'}
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
    query_token:
      type: apiKey
      in: query
      name: token
  parameters:
    SessionId:
      name: id
      in: path
      required: true
      schema: {type: integer, minimum: 1}
  responses:
    BadRequest:
      description: Bad JSON, a wrong type or value; the message names the field.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    Unauthorized:
      description: The token is missing or wrong (only on a non-loopback listen address).
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    NotFound:
      description: No such session or endpoint.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    Conflict:
      description: Another session is active, or the session is not in a state that allows this.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    PayloadTooLarge:
      description: The request body exceeds the limit.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
  schemas:
    Error:
      type: object
      required: [error]
      additionalProperties: false
      properties:
        error:
          type: object
          required: [code, message]
          additionalProperties: false
          properties:
            code: {type: string, example: bad_request}
            message: {type: string, example: 'name must be a string, got 5'}
    Health:
      type: object
      required: [status, version]
      additionalProperties: false
      properties:
        status: {type: string, enum: [ok]}
        version: {type: string}
    Latency:
      type: object
      required: [p50_ms, p90_ms, p99_ms, max_ms, samples]
      additionalProperties: false
      properties:
        p50_ms: {type: number, minimum: 0}
        p90_ms: {type: number, minimum: 0}
        p99_ms: {type: number, minimum: 0}
        max_ms: {type: number, minimum: 0}
        samples: {type: integer, minimum: 0}
    Status:
      type: object
      required: [source, fps, latency, frames, previews_encoded, clients, connections, active_session, recorder, uptime_s]
      additionalProperties: false
      properties:
        source:
          type: object
          required: [description, state, connection, error, fps, width, height]
          additionalProperties: false
          properties:
            description: {type: string, example: 'recording:/path/to/recording'}
            state: {type: string, enum: [starting, running, finished, failed, stopped]}
            connection:
              type: object
              description: >-
                A live camera's connection (uvc, uvc-pair, v4l2). Unplugging never stops the server: the state
                becomes disconnected (also sent over the WebSocket as a `source` message) and the camera is reopened
                when it returns. Recordings and synthetic sources are always connected.
              required: [state, error, reconnects, corrupt_frames, pairing]
              additionalProperties: false
              properties:
                state: {type: string, enum: [connecting, connected, disconnected]}
                error: {type: string, nullable: true, description: the last device fault}
                reconnects: {type: integer, minimum: 0}
                corrupt_frames: {type: integer, minimum: 0, description: frames that could not be decoded, skipped}
                pairing:
                  type: object
                  nullable: true
                  description: uvc-pair only; frames of the two cameras paired by nearest capture timestamp
                  required: [pairs, dropped_left, dropped_right, mean_error_ms, max_error_ms]
                  additionalProperties: false
                  properties:
                    pairs: {type: integer, minimum: 0}
                    dropped_left: {type: integer, minimum: 0}
                    dropped_right: {type: integer, minimum: 0}
                    mean_error_ms: {type: number, minimum: 0}
                    max_error_ms: {type: number, minimum: 0}
            error: {type: string, nullable: true}
            fps: {type: number, description: native frame rate of the source}
            width: {type: integer}
            height: {type: integer}
        fps: {type: number, minimum: 0, description: processed frames per second over the last two seconds}
        latency:
          type: object
          required: [processing, capture_to_send]
          additionalProperties: false
          properties:
            processing: {$ref: '#/components/schemas/Latency'}
            capture_to_send: {$ref: '#/components/schemas/Latency'}
        frames:
          type: object
          required: [captured, processed, dropped]
          additionalProperties: false
          properties:
            captured: {type: integer, minimum: 0}
            processed: {type: integer, minimum: 0}
            dropped: {type: integer, minimum: 0, description: frames dropped because processing fell behind}
        previews_encoded:
          type: object
          required: [left, overlay, disparity, mask]
          additionalProperties: false
          properties:
            left: {type: integer, minimum: 0}
            overlay: {type: integer, minimum: 0}
            disparity: {type: integer, minimum: 0}
            mask: {type: integer, minimum: 0}
        clients: {type: integer, minimum: 0, description: WebSocket and MJPEG clients}
        connections: {type: integer, minimum: 0, description: open HTTP connections}
        active_session:
          type: object
          nullable: true
          required: [id]
          additionalProperties: false
          properties:
            id: {type: integer}
        recorder:
          type: object
          required: [frames_written, frames_dropped, batches]
          additionalProperties: false
          properties:
            frames_written: {type: integer, minimum: 0}
            frames_dropped: {type: integer, minimum: 0}
            batches: {type: integer, minimum: 0}
        uptime_s: {type: number, minimum: 0}
    ConfigValue:
      oneOf:
        - {type: number}
        - {type: boolean}
        - {type: string}
    ConfigSection:
      type: object
      additionalProperties: {$ref: '#/components/schemas/ConfigValue'}
    Config:
      type: object
      required: [stereo, segment, pose, direction, tracking, metrics]
      additionalProperties: false
      properties:
        stereo:
          allOf:
            - $ref: '#/components/schemas/ConfigSection'
            - type: object
              required: [matcher, num_disparities, block_size]
              properties:
                matcher: {type: string, enum: [bm, sgbm]}
                num_disparities: {type: integer, minimum: 16, multipleOf: 16}
                min_disparity: {type: integer}
                block_size: {type: integer, minimum: 5}
                prefilter_cap: {type: integer}
                texture_threshold: {type: integer}
                uniqueness_ratio: {type: integer}
                speckle_window_size: {type: integer}
                speckle_range: {type: integer}
                roi_radius_px: {type: integer}
                roi_max_radius_px: {type: integer}
                region_of_interest: {type: boolean}
                roi_margin_px: {type: integer, minimum: 0}
                roi_search_window: {type: boolean}
                process_width: {type: integer, minimum: 0}
                process_height: {type: integer, minimum: 0}
        segment: {$ref: '#/components/schemas/ConfigSection'}
        pose:
          allOf:
            - $ref: '#/components/schemas/ConfigSection'
            - type: object
              required: [model_level]
              properties:
                model_level: {type: integer, minimum: 0, maximum: 6, description: 0 auto, else the highest level}
                neck_ratio: {type: number}
        direction: {$ref: '#/components/schemas/ConfigSection'}
        tracking: {$ref: '#/components/schemas/ConfigSection', description: per-joint Kalman tracking (pose/joint_tracker.h)}
        metrics: {$ref: '#/components/schemas/ConfigSection'}
    ConfigPatch:
      type: object
      description: Any subset of Config's sections and fields.
      additionalProperties: {$ref: '#/components/schemas/ConfigSection'}
      example: {stereo: {num_disparities: 48}, pose: {model_level: 3}}
    NewSession:
      type: object
      required: [name]
      additionalProperties: false
      properties:
        name: {type: string, minLength: 1, maxLength: 200}
        athlete: {type: string, maxLength: 200}
        notes: {type: string, maxLength: 4000}
        record_raw:
          type: boolean
          default: false
          description: >-
            Also keep the session's raw stereo frames as a recording folder (proto/recording_format.md) under the
            data folder, at `raw_recording` in the session. The session then starts from a clean pipeline state at
            its first frame, so `stereomocap process` on the recording with the same configuration gives the same
            CSV as frames.csv. JPEG frames are stored untouched; frames the writer cannot keep up with are dropped
            and counted in the recording's recording.json (frames_dropped). Answers 503 when the source delivers
            no frames.
    Summary:
      type: object
      description: Statistics over the session's stored frames (the first person of each frame).
      required: [duration_s, frames, frames_with_person, distance_m, mean_speed_mps, max_speed_mps,
                 mean_walking_speed_mps, max_walking_speed_mps, mean_accel_mps2, steps, gait_cycles, time_per_level_s,
                 full_model_fraction]
      additionalProperties: false
      properties:
        duration_s: {type: number, minimum: 0}
        frames: {type: integer, minimum: 0}
        frames_with_person: {type: integer, minimum: 0}
        distance_m: {type: number, minimum: 0, description: "distance walked: the walking speed integrated over time, nothing while standing (below 0.15 m/s); raw centre-of-mass chords every speed window where the walking speed is unknown"}
        mean_speed_mps: {type: number, minimum: 0, description: "mean of the report's speed over 5 frames (eq. 3.11-3.14), which swings with every step; 0 when no frame has one"}
        max_speed_mps: {type: number, minimum: 0, description: "maximum of the report's speed over 5 frames, step swings included; 0 when no frame has one"}
        mean_walking_speed_mps:
          type: number
          minimum: 0
          description: >-
            Mean walking speed: the filtered speed (speed_filtered_mps of the frame CSV), the length of the tracked
            centre of mass's path over the last 1.5 s divided by its duration, so it does not swing with every step
            as mean_speed_mps (the report's 5-frame value) does. 0 when no frame has one (sessions recorded before
            the walking speed was stored).
        max_walking_speed_mps:
          type: number
          minimum: 0
          description: >-
            Maximum walking speed (see mean_walking_speed_mps); max_speed_mps stays the report's 5-frame value, whose
            maximum includes the step swings. 0 when no frame has one.
        mean_accel_mps2: {type: number, minimum: 0, description: mean acceleration magnitude}
        steps: {type: integer, minimum: 0, description: peaks of the smoothed cyclic-motion signal (report eq. 3.10)}
        gait_cycles: {type: integer, minimum: 0, description: two steps make one gait cycle}
        time_per_level_s:
          type: object
          required: ['0', '1', '2', '3', '4', '5', '6']
          additionalProperties: false
          properties:
            '0': {type: number, minimum: 0}
            '1': {type: number, minimum: 0}
            '2': {type: number, minimum: 0}
            '3': {type: number, minimum: 0}
            '4': {type: number, minimum: 0}
            '5': {type: number, minimum: 0}
            '6': {type: number, minimum: 0}
        full_model_fraction: {type: number, minimum: 0, maximum: 1, description: fraction of frames at level 5 or 6 (the report's full model)}
    Session:
      type: object
      required: [id, name, athlete, notes, source, state, started_at, ended_at, frames, rows, summary, links]
      additionalProperties: false
      properties:
        id: {type: integer, minimum: 1}
        name: {type: string}
        athlete: {type: string}
        notes: {type: string}
        source: {type: string}
        state: {type: string, enum: [active, finished, interrupted]}
        started_at: {type: string, format: date-time}
        ended_at: {type: string, format: date-time, nullable: true}
        frames: {type: integer, minimum: 0, description: stored frames, with or without people}
        rows: {type: integer, minimum: 0, description: stored CSV rows (frames x people)}
        raw_recording:
          type: string
          nullable: true
          description: The folder of the session's raw recording (record_raw), null when it has none.
        summary:
          allOf:
            - $ref: '#/components/schemas/Summary'
          nullable: true
        links:
          type: object
          required: [self, csv]
          additionalProperties: false
          properties:
            self: {type: string}
            csv: {type: string}
