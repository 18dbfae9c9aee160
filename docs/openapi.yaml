openapi: 3.0.3
info:
  title: bench-dragon explorer API
  version: 0.1.0
  description: |
    The JSON API of `dragon serve`. Every `POST /api/<name>` body is a JSON object; its
    `config` holds the configuration file's tables and keys (every key optional, the contest
    values by default) and is checked by the same code as `dragon --config`. Bad input is
    answered 400 with `{"error": "<key>: <reason>"}`, the line the CLI prints; work past a
    limit of one request 413 or 422; a server too busy, or an answer past its deadline, 503.
    A duplicate key in a body is refused, and the `Host` header must name the bound address.
servers:
  - url: http://127.0.0.1:8080
paths:
  /:
    get:
      operationId: page
      summary: The explorer's page.
      responses:
        "200":
          description: The self-contained HTML page.
          content:
            text/html:
              schema:
                type: string
  /api/formation:
    post:
      operationId: formation
      summary: Formations at the requested times, with their closest pair and contacts.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [times_s]
              properties:
                config:
                  $ref: "#/components/schemas/Config"
                motion:
                  $ref: "#/components/schemas/Motion"
                times_s:
                  type: array
                  maxItems: 200
                  items:
                    type: number
                    minimum: -1000
                    maximum: 1000
      responses:
        "200":
          description: One frame per time.
          content:
            application/json:
              schema:
                type: object
                required: [frames]
                properties:
                  frames:
                    type: array
                    items:
                      type: object
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/motion:
    post:
      operationId: motion
      summary: The route to draw and the span of time to play.
      requestBody:
        $ref: "#/components/requestBodies/WithMotion"
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/first-contact:
    post:
      operationId: firstContact
      summary: The first contact of the motion, to mark on the page.
      requestBody:
        $ref: "#/components/requestBodies/WithMotion"
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/coil:
    post:
      operationId: coil
      summary: Question 1, the document of `dragon coil --json` without `files`.
      requestBody:
        $ref: "#/components/requestBodies/WithConfig"
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/collide:
    post:
      operationId: collide
      summary: Question 2, the document of `dragon collide --json`.
      requestBody:
        $ref: "#/components/requestBodies/WithConfig"
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/min-pitch:
    post:
      operationId: minPitch
      summary: Question 3, the document of `dragon min-pitch --json`; with `scan`, that of `dragon min-pitch --scan FROM:TO:STEP --json` (`radius_m`, `intervals_m`, `points`).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              properties:
                config:
                  $ref: "#/components/schemas/Config"
                scan:
                  $ref: "#/components/schemas/Scan"
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/turn:
    post:
      operationId: turn
      summary: Question 4, the document of `dragon turn --json`.
      requestBody:
        $ref: "#/components/requestBodies/WithConfig"
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/max-speed:
    post:
      operationId: maxSpeed
      summary: Question 5, the document of `dragon max-speed --json`.
      requestBody:
        $ref: "#/components/requestBodies/WithConfig"
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/perform:
    post:
      operationId: perform
      summary: The whole performance on the route in force, the document of `dragon perform --json`.
      requestBody:
        $ref: "#/components/requestBodies/WithConfig"
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/tempo:
    post:
      operationId: tempo
      summary: The fastest head-speed schedule, the document of `dragon tempo --json`; with `sections`, that of `dragon tempo --sections K --json` (the fastest of at most K constant head speeds, its `sections` and `exact_time_s`).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              properties:
                config:
                  $ref: "#/components/schemas/Config"
                sections:
                  description: At most this many constant head speeds, or `auto` (the fewest within 2 % of the exact plan, at most 12); null for the exact plan.
                  oneOf:
                    - {type: integer, minimum: 1, maximum: 12}
                    - {type: string, enum: [auto]}
                    - {type: "null"}
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/fit:
    post:
      operationId: fit
      summary: >-
        The largest size of a built-in figure, or of the route in force, that the dragon
        performs inside the configuration's hall (`[venue]`) with no contact and no chain jump,
        and where it stands: the document of `dragon fit --json` (without `files`), with the
        fitted route's `fit.toml` as text under `toml` when something fits. `route` replaces
        the configuration's `[route]`, as for /api/route. A fit performs the route dozens of
        times: a fit of the size is refused (422, key `dragon.benches`) past 5,000
        bench-metres, the benches times the hall's longer side, and any fit is stopped at the
        slow answers' deadline (503).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [config]
              properties:
                config:
                  $ref: "#/components/schemas/FitConfig"
                route:
                  $ref: "#/components/schemas/Config/properties/route"
                figure:
                  description: A built-in figure to size; absent or null for the route in force.
                  type: string
                  enum: [circle, eight, figure-eight, serpentine, coil, double-spiral]
                  nullable: true
                lanes:
                  description: The serpentine's lanes (3 unless given).
                  type: integer
                  minimum: 1
                  maximum: 20
                  nullable: true
                benches:
                  description: The benches of the dragon (`dragon.benches`), or `max` for the most that fit the route as given; absent or null for the configuration's.
                  oneOf:
                    - {type: integer, minimum: 2, maximum: 400}
                    - {type: string, enum: [max]}
                    - {type: "null"}
                rotate:
                  description: "`true` to search the rotation continuously (`dragon fit --rotate`), not in quarter turns only."
                  type: boolean
                  nullable: true
                entrance:
                  description: "`true` to bring a built-in figure in through the venue's door (`dragon fit --entrance`): a straight lead-in from the doorway, the figure turned to its heading; 400 naming `venue.entrance` without a door, `rotate` with it."
                  type: boolean
                  nullable: true
      responses:
        "200":
          description: The fit document; `fits` says whether anything fits, and `message` says it in one line.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/FitDocument"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/workbook:
    post:
      operationId: workbook
      summary: A result workbook (result1, result2 or result4).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [name]
              properties:
                config:
                  $ref: "#/components/schemas/Config"
                name:
                  type: string
                  enum: [result1, result2, result4]
      responses:
        "200":
          description: The workbook.
          content:
            application/vnd.openxmlformats-officedocument.spreadsheetml.sheet:
              schema:
                type: string
                format: binary
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/route:
    post:
      operationId: route
      summary: The route itself for a live preview (length, segments, joins, path, box); `route` replaces the configuration's `[route]`. With a `[venue]` in `config` it also carries `venue`, the check `perform` makes, and is answered in the slow class (under its deadline).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              properties:
                config:
                  $ref: "#/components/schemas/Config"
                route:
                  type: object
      responses:
        "200":
          description: The route preview.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/RoutePreview"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/floor-plan:
    post:
      operationId: floorPlan
      summary: The floor plan of the route in force as the PDF `dragon floor-plan` writes.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              properties:
                config:
                  $ref: "#/components/schemas/Config"
                paper:
                  type: string
                  enum: [a4, a3, a2, a1]
                clearance_m:
                  type: number
                format:
                  type: string
                  enum: [pdf]
      responses:
        "200":
          description: The floor plan.
          content:
            application/pdf:
              schema:
                type: string
                format: binary
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/TooMuch"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/parse-toml:
    post:
      operationId: parseToml
      summary: A configuration file's text as the JSON tables of a `config`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [toml]
              properties:
                toml:
                  type: string
                  maxLength: 4096
      responses:
        "200":
          $ref: "#/components/responses/WithConfigReply"
        "400":
          $ref: "#/components/responses/BadInput"
        "413":
          $ref: "#/components/responses/TooLarge"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/initial-config:
    post:
      operationId: initialConfig
      summary: The configuration the page starts from.
      requestBody:
        $ref: "#/components/requestBodies/Empty"
      responses:
        "200":
          $ref: "#/components/responses/WithConfigReply"
        "400":
          $ref: "#/components/responses/BadInput"
        "503":
          $ref: "#/components/responses/Unavailable"
  /api/examples:
    post:
      operationId: examples
      summary: The example routes.
      requestBody:
        $ref: "#/components/requestBodies/Empty"
      responses:
        "200":
          $ref: "#/components/responses/Object"
        "400":
          $ref: "#/components/responses/BadInput"
        "503":
          $ref: "#/components/responses/Unavailable"
components:
  requestBodies:
    WithConfig:
      required: true
      content:
        application/json:
          schema:
            type: object
            properties:
              config:
                $ref: "#/components/schemas/Config"
    WithMotion:
      required: true
      content:
        application/json:
          schema:
            type: object
            properties:
              config:
                $ref: "#/components/schemas/Config"
              motion:
                $ref: "#/components/schemas/Motion"
    Empty:
      required: true
      content:
        application/json:
          schema:
            type: object
  responses:
    Object:
      description: The answer.
      content:
        application/json:
          schema:
            type: object
    WithConfigReply:
      description: The configuration as JSON tables.
      content:
        application/json:
          schema:
            type: object
            required: [config]
            properties:
              config:
                type: object
    BadInput:
      description: Bad input; the message names the key at fault.
      content:
        application/json:
          schema:
            $ref: "#/components/schemas/Error"
    TooLarge:
      description: The body is larger than the server reads.
      content:
        application/json:
          schema:
            $ref: "#/components/schemas/Error"
    TooMuch:
      description: Valid input asking for more work than one request may.
      content:
        application/json:
          schema:
            $ref: "#/components/schemas/Error"
    Unavailable:
      description: >-
        The server is too busy, or the answer passed its deadline; try again later. A busy
        answer (the class of the request computing and queueing all it may) carries
        Retry-After, in seconds: 1 for the fast answers, 5 for the slow ones.
      headers:
        Retry-After:
          description: Seconds after which the request is worth sending again (busy answers only).
          schema:
            type: integer
            minimum: 1
      content:
        application/json:
          schema:
            $ref: "#/components/schemas/Error"
  schemas:
    RoutePreview:
      type: object
      required: [length_m, segments, joins, path, box]
      properties:
        length_m: {type: number}
        segments: {type: array, items: {type: object}}
        joins: {type: array, items: {type: object}}
        path:
          type: object
          required: [x_m, y_m]
          properties:
            x_m: {type: array, items: {type: number}}
            y_m: {type: array, items: {type: number}}
        box: {type: object}
        venue:
          $ref: "#/components/schemas/VenueCheck"
    VenueCheck:
      description: The performance checked against the configuration's `[venue]` (docs/interface.md), as `perform`, `tempo` and `floor-plan` carry it; present only with a `[venue]`.
      type: object
      required: [width_m, depth_m, clearance_m, fits, margin_m, worst, gaps, touches]
      properties:
        width_m: {type: number}
        depth_m: {type: number}
        clearance_m: {type: number}
        fits: {type: boolean}
        margin_m: {type: number}
        worst:
          type: object
          required: [bench, corner, time_s, station_m, against, distance_m]
          properties:
            bench: {type: integer, minimum: 1}
            corner: {type: integer, minimum: 0, maximum: 3}
            time_s: {type: number}
            station_m: {type: number}
            against: {type: string}
            distance_m: {type: number}
        gaps:
          type: array
          items:
            type: object
            required: [against, distance_m, time_s, bench, within_m]
            properties:
              against: {type: string}
              distance_m: {type: number}
              time_s: {type: number}
              bench: {type: integer, minimum: 1}
              within_m: {type: number}
        touches:
          type: array
          items:
            type: object
            required: [against, from_s, to_s]
            properties:
              against: {type: string}
              from_s: {type: number}
              to_s: {type: number}
    Error:
      type: object
      required: [error]
      properties:
        error:
          type: string
        key:
          type: string
    Motion:
      type: string
      enum: [coil, route]
    Scan:
      description: The pitches of a scan, every from_m, from_m + step_m, … up to to_m (metres); at most 100,000 are scanned.
      type: object
      additionalProperties: false
      required: [from_m, to_m, step_m]
      properties:
        from_m: {type: number, minimum: 0.4, maximum: 0.6}
        to_m: {type: number, minimum: 0.4, maximum: 0.6}
        step_m: {type: number, minimum: 0.02, maximum: 0.2}
    FitConfig:
      description: The configuration's tables, as Config, with the hall a fit needs.
      type: object
      additionalProperties: false
      required: [venue]
      properties:
        dragon:
          $ref: "#/components/schemas/Config/properties/dragon"
        coil:
          $ref: "#/components/schemas/Config/properties/coil"
        turn:
          $ref: "#/components/schemas/Config/properties/turn"
        route:
          $ref: "#/components/schemas/Config/properties/route"
        venue:
          $ref: "#/components/schemas/Venue"
    Venue:
      description: The hall (`[venue]`, docs/venue.md), metres, its south-west corner at the origin.
      type: object
      additionalProperties: false
      required: [width_m, depth_m]
      properties:
        width_m: {type: number, minimum: 1, maximum: 200}
        depth_m: {type: number, minimum: 1, maximum: 200}
        clearance_m: {type: number, minimum: 0, maximum: 10}
        obstacles:
          type: array
          maxItems: 4
          items:
            description: A pillar (`radius_m`) or a rectangle (`width_m`, `depth_m`, from its south-west corner at `x_m`, `y_m`).
            type: object
            additionalProperties: false
            required: [x_m, y_m]
            properties:
              x_m: {type: number, minimum: -200, maximum: 200}
              y_m: {type: number, minimum: -200, maximum: 200}
              radius_m: {type: number, minimum: 0, maximum: 200}
              width_m: {type: number, minimum: 0, maximum: 200}
              depth_m: {type: number, minimum: 0, maximum: 200}
        entrance:
          type: object
          additionalProperties: false
          required: [x_m, y_m, width_m]
          properties:
            x_m: {type: number, minimum: -200, maximum: 200}
            y_m: {type: number, minimum: -200, maximum: 200}
            width_m: {type: number, minimum: 0, maximum: 200}
    FitDocument:
      description: The document of `dragon fit --json` without `files`, and the fitted route's TOML.
      type: object
      required: [figure, fits, message, trials, alternatives, toml]
      properties:
        figure: {type: string}
        sized_by: {type: string, nullable: true}
        fits: {type: boolean}
        scale: {type: number, nullable: true}
        rotation_deg: {type: number, nullable: true}
        offset:
          type: array
          nullable: true
          minItems: 2
          maxItems: 2
          items: {type: number}
        margin_m: {type: number, nullable: true}
        benches: {type: integer, nullable: true}
        length_m: {type: number, nullable: true}
        head_speed_limit_m_s: {type: number, nullable: true}
        venue: {type: object, nullable: true}
        most_benches: {type: integer, nullable: true}
        alternatives:
          type: array
          items:
            type: object
            required: [figure, sized_by, size_m]
            properties:
              figure: {type: string}
              sized_by: {type: string}
              size_m: {type: number}
              margin_m: {type: number, nullable: true}
        message: {type: string}
        trials: {type: integer}
        toml:
          description: "`fit.toml`: the fitted `[dragon]`, `[venue]` and `[route]`, which `dragon perform --config` performs as fitted; null when nothing fits."
          type: string
          nullable: true
    Config:
      description: The configuration file's tables (docs/interface.md); every key optional.
      type: object
      additionalProperties: false
      properties:
        dragon:
          type: object
          additionalProperties: false
          properties:
            benches: {type: integer, minimum: 2, maximum: 400}
            head_length_m: {type: number, minimum: 0.5, maximum: 5}
            body_length_m: {type: number, minimum: 0.5, maximum: 5}
            width_m: {type: number, minimum: 0.05, maximum: 1}
            hole_offset_m: {type: number, minimum: 0.05, maximum: 0.24}
        coil:
          type: object
          additionalProperties: false
          properties:
            pitch_m: {type: number, minimum: 0.01, maximum: 1000}
            start_turn: {type: number, minimum: 0.01, maximum: 10000}
            head_speed_m_s: {type: number, minimum: 0.001, maximum: 1000}
            duration_s: {type: number, minimum: 0, maximum: 1000}
            step_s: {type: number, minimum: 0.1, maximum: 100}
        turn:
          type: object
          additionalProperties: false
          properties:
            radius_m: {type: number, minimum: 0.01, maximum: 1000}
            pitch_m: {type: number, minimum: 0.01, maximum: 1000}
            ratio: {type: number, minimum: 0.001, maximum: 1000}
            head_speed_m_s: {type: number, minimum: 0.001, maximum: 1000}
            from_s: {type: number, minimum: -1000, maximum: 1000}
            to_s: {type: number, minimum: -1000, maximum: 1000}
            step_s: {type: number, minimum: 0.1, maximum: 100}
            max_handle_speed_m_s: {type: number, minimum: 0.001, maximum: 1000}
        venue:
          description: The hall (docs/interface.md, "The venue"); with it `perform`, `tempo` and `route` carry `venue`.
          type: object
          additionalProperties: false
          required: [width_m, depth_m]
          properties:
            width_m: {type: number, minimum: 0.01, maximum: 1000}
            depth_m: {type: number, minimum: 0.01, maximum: 1000}
            clearance_m: {type: number, minimum: 0, maximum: 100}
            obstacles:
              type: array
              maxItems: 4
              items:
                type: object
                additionalProperties: false
                required: [x_m, y_m]
                properties:
                  x_m: {type: number, minimum: 0, maximum: 1000}
                  y_m: {type: number, minimum: 0, maximum: 1000}
                  radius_m: {type: number, minimum: 0.01, maximum: 100}
                  width_m: {type: number, minimum: 0.01, maximum: 1000}
                  depth_m: {type: number, minimum: 0.01, maximum: 1000}
            entrance:
              type: object
              additionalProperties: false
              required: [x_m, y_m, width_m]
              properties:
                x_m: {type: number, minimum: 0, maximum: 1000}
                y_m: {type: number, minimum: 0, maximum: 1000}
                width_m: {type: number, minimum: 0.01, maximum: 1000}
        route:
          type: object
          properties:
            head_speed_m_s: {type: number, minimum: 0.001, maximum: 1000}
            start:
              type: array
              minItems: 2
              maxItems: 2
              items: {type: number, minimum: -10000, maximum: 10000}
            heading_deg: {type: number, minimum: -360, maximum: 360}
            segment:
              type: array
              maxItems: 8
              items:
                type: object
                required: [kind]
                properties:
                  kind:
                    type: string
                    enum: [spiral_in, s_turn, spiral_out, line, arc]
                  length_m: {type: number, minimum: 0, maximum: 1000}
                  radius_m: {type: number, minimum: 0, maximum: 1000}
                  angle_deg: {type: number, minimum: 0, maximum: 3600}
                  pitch_m: {type: number, minimum: 0, maximum: 1000}
                  from_r_m: {type: number, minimum: 0, maximum: 1000}
                  to_r_m: {type: number, minimum: 0, maximum: 1000}
                  ratio: {type: number, minimum: 0.001, maximum: 1000}
                  turn:
                    type: string
                    enum: [left, right]
