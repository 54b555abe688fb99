openapi: 3.1.0
info:
  title: inbetween
  version: 0.1.0
  summary: Keyframe interpolation service
  description: |
    Send keyframes and a method; get back the in-between frames (a sampled
    trajectory) or the polynomial pieces of the curve. All numbers are f64.

    Choices where the contract is silent:
    - A sample outside the domain with `extrapolate: "clamp"` reports the
      requested `t` (the timeline), evaluated at the clamped parameter; with
      `"periodic"` it reports the wrapped `t` it was evaluated at.
    - A `samples` object with more than one mode is a 400 (schema); a mode
      with a value out of range (count < 2, step <= 0, fps <= 0, duration < 0,
      empty t) is a 422.
    - A per-dimension keyframe field (a tangent) given as a bare number applies
      to every dimension.
    - Request time limit and load shedding answer 503 with `Retry-After: 1`.
    - Problem `type`s are `tag:inbetween,2026:problem/<slug>` URIs; the slugs are
      listed in the Problem schema.
    - Responses are compressed (gzip or br) when the request's Accept-Encoding asks.
    - Representations follow Accept (quality values honoured; absent or */*:
      JSON); one that cannot be produced is a 406. Errors are always
      problem+json. CSV rows end in CRLF; in 1-D the columns are
      t,value,dvalue,ddvalue,s. Streamed answers (CSV, NDJSON and f32 rows of
      /v1/sample and /v1/camera-path) compute their first rows before the
      status is sent; an error after that ends the stream (NDJSON: with a last
      {"error": ...} line). Their time limit counts computing, not a slow
      reader; a reader that takes nothing for a whole time limit is dropped.
  license:
    name: MIT
servers:
  - url: http://127.0.0.1:8080
paths:
  /:
    get:
      summary: The playground page
      description: A self-contained page (no external assets) that draws the curves the API returns; click to add keyframes, drag to move them.
      operationId: playground
      responses:
        "200":
          description: The page.
          content:
            text/html:
              schema:
                type: string
  /healthz:
    get:
      summary: Liveness
      operationId: healthz
      responses:
        "200":
          description: The server is up.
          content:
            application/json:
              schema:
                type: object
                required: [status]
                properties:
                  status:
                    const: ok
  /openapi.yaml:
    get:
      summary: This document, byte-identical to the repository's openapi.yaml
      operationId: openapi
      responses:
        "200":
          description: The OpenAPI 3.1 document.
          content:
            application/yaml:
              schema:
                type: string
  /metrics:
    get:
      summary: Prometheus metrics (text exposition format 0.0.4)
      description: |
        `inbetween_http_requests_total{method,route,status}` (counter),
        `inbetween_http_request_duration_seconds{route}` (histogram),
        `inbetween_http_requests_in_flight` (gauge).
      operationId: metrics
      responses:
        "200":
          description: The metrics.
          content:
            text/plain:
              schema:
                type: string
  /v1/methods:
    get:
      summary: Every method, its parameters, defaults and what it needs
      operationId: methods
      responses:
        "200":
          description: The method catalogue.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/MethodsResponse"
        "503":
          $ref: "#/components/responses/Unavailable"
  /v1/sample:
    post:
      summary: Sampled trajectory of one curve
      operationId: sample
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/SampleRequest"
            example:
              method: hermite
              keyframes:
                - { t: 0, value: 1, tangent: 0 }
                - { t: 1, value: 1, tangent: 1 }
              samples: { count: 5 }
              derivatives: 1
      responses:
        "200":
          description: The samples, in the representation Accept picks.
          headers:
            x-count:
              description: Number of samples (streamed and binary representations).
              schema:
                type: integer
            x-dimension:
              description: Numbers per value (streamed and binary representations).
              schema:
                type: integer
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/SampleResponse"
            text/csv:
              schema:
                type: string
                description: Header t,x,y[,z[,w]] (t,value in 1-D), then dx.. and ddx.. with derivatives, s with arc length; one row per sample.
            application/x-ndjson:
              schema:
                type: string
                description: 'Streamed, one object per line: {"t", "value": [..], "derivative"?, "second_derivative"?, "arc_length"?}.'
            application/octet-stream:
              schema:
                type: string
                format: binary
                description: Little-endian f32 rows t, values... (count * (dimension + 1) * 4 bytes).
            image/svg+xml:
              schema:
                type: string
                description: 2-D curves only (else 406); the curve as one path, keys as circles, control polygon dashed.
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
  /v1/coefficients:
    post:
      summary: Piecewise polynomial coefficients of one curve
      operationId: coefficients
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/CoefficientsRequest"
            example:
              method: lagrange
              keyframes:
                - { t: 1, value: 1 }
                - { t: 2, value: 0.5 }
                - { t: 3, value: 0.3333333333333333 }
              variable: global
      responses:
        "200":
          description: One entry per segment.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CoefficientsResponse"
        "400":
          $ref: "#/components/responses/BadRequest"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
  /v1/easing:
    post:
      summary: Samples of one easing function on [0, 1]
      operationId: easing
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/EasingRequest"
            example:
              easing: ease_out_bounce
              count: 60
      responses:
        "200":
          description: x evenly spaced on [0, 1] (both ends), y the eased values.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/EasingResponse"
        "400":
          $ref: "#/components/responses/BadRequest"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
  /v1/camera-path:
    post:
      summary: Camera frames (position, orientation, fov) at a frame rate
      description: |
        Positions by any curve method (default catmull_rom; with no params,
        centripetal: alpha 0.5) sampled at fps exactly as /v1/sample samples
        (parameterization and easing apply; bezier and bspline take the key
        positions as control points over [t0, tn]); orientations by slerp or
        squad along the shorter arc, evaluated at each frame's t (held past
        the last key); fov linearly or by the position's method. Output is
        ready for three.js camera.position / camera.quaternion.
      operationId: cameraPath
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/CameraRequest"
            example:
              keyframes:
                - { t: 0, position: [0, 2, 10], look_at: [0, 0, 0], fov: 50 }
                - { t: 2, position: [8, 3, 6], orientation: [0, 0.38, 0, 0.92], fov: 50 }
              orientation: squad
              fps: 24
      responses:
        "200":
          description: One frame per 1/fps, in the representation Accept picks.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CameraResponse"
            text/csv:
              schema:
                type: string
                description: Header t,x,y,z,qx,qy,qz,qw,fx,fy,fz,ux,uy,uz,fov.
            application/x-ndjson:
              schema:
                type: string
                description: One frame object per line.
            application/octet-stream:
              schema:
                type: string
                format: binary
                description: Little-endian f32 rows t, x, y, z, qx, qy, qz, qw, fov (x-dimension 8, x-count).
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
components:
  responses:
    BadRequest:
      description: Not valid JSON, or not of the request schema (unknown field or param, wrong type, a number that overflows f64).
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    TooLarge:
      description: Body larger than the limit (default 8 MiB), or too many keyframes (default 100000) or samples (default 1000000).
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    UnsupportedMediaType:
      description: The body's Content-Type is not application/json (or application/*+json).
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    Unprocessable:
      description: Valid JSON that cannot be served (t not strictly increasing or missing, mixed dimensions, too few keys, bad params, a result that is not finite in f64).
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    Unavailable:
      description: Overloaded (concurrency limit reached), past the request time limit, or shutting down. Carries Retry-After.
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    NotAcceptable:
      description: The Accept header names no representation this resource can produce (or SVG for a curve that is not 2-D).
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    NotFound:
      description: Unknown path.
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    MethodNotAllowed:
      description: Known path, wrong verb.
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
  schemas:
    Problem:
      description: RFC 9457 problem details. Every error body is one, also 404 and 405.
      type: object
      required: [type, title, status, detail]
      properties:
        type:
          type: string
          description: "tag:inbetween,2026:problem/<slug>, slug one of invalid-json, schema, too-large, unsupported-media-type, not-acceptable, unprocessable, not-found, method-not-allowed, overloaded, timeout, shutting-down, internal."
          examples: ["tag:inbetween,2026:problem/unprocessable"]
        title:
          type: string
        status:
          type: integer
        detail:
          type: string
        pointer:
          type: string
          description: JSON Pointer (RFC 6901) to the offending field, when there is one.
          examples: ["/keyframes/3/t"]
    Vector:
      description: A number (dimension 1) or an array of 1 to 4 numbers.
      oneOf:
        - type: number
        - type: array
          items:
            type: number
          minItems: 1
          maxItems: 4
    Method:
      type: string
      enum: [step, linear, lagrange, hermite, quadratic_spline, cubic_spline, monotone_cubic,
             catmull_rom, kochanek_bartels, bezier, composite_bezier, bspline]
    Keyframe:
      type: object
      additionalProperties: false
      required: [value]
      properties:
        t:
          type: number
          description: Time of the key; required and strictly increasing for the interpolating methods (missing, 422); refused (422) on the control points of bezier and bspline.
        value:
          $ref: "#/components/schemas/Vector"
        tangent:
          description: hermite and composite_bezier; dP/dt at the key (a number applies to every dimension).
          $ref: "#/components/schemas/Vector"
        in_tangent:
          description: hermite and composite_bezier; dP/dt arriving at the key (instead of tangent).
          $ref: "#/components/schemas/Vector"
        out_tangent:
          description: hermite and composite_bezier; dP/dt leaving the key.
          $ref: "#/components/schemas/Vector"
        in_handle:
          description: composite_bezier; absolute position of the handle before the key (not with in_tangent).
          $ref: "#/components/schemas/Vector"
        out_handle:
          description: composite_bezier; absolute position of the handle after the key (not with out_tangent).
          $ref: "#/components/schemas/Vector"
        tcb:
          description: kochanek_bartels; this key's [tension, continuity, bias], each in [-1, 1].
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
    Params:
      description: |
        Method-specific; unknown keys are a 400.
        - step: `position` "start" (default; hold each key's value until the next key) or "end" (take the next key's value right after a key).
        - linear, lagrange, hermite: none.
        - quadratic_spline: `start` "linear" (default; the first piece's leading coefficient is 0) or `{"slope": s}` (dP/dt at t0; a number or one per dimension).
        - cubic_spline: `bc` "not_a_knot" (default), "natural", "periodic" (the last value must repeat the first, else 422 at the last key's value) or `{"clamped": [s0, s1]}` (dP/dt at both ends; numbers or per-dimension arrays). Two and three keys behave as scipy's CubicSpline.
        - monotone_cubic: `variant` "pchip" (default; scipy's PchipInterpolator, Fritsch-Butland 1984), "fritsch_carlson" (1980), "steffen" (1990), "akima" or "makima" (scipy's Akima1DInterpolator; these may overshoot slightly).
        - catmull_rom: `alpha` (absent: knots at the keyframe times, C1 in t; 0 uniform, 0.5 centripetal, 1 chordal: knots spaced |P[i+1] - P[i]|^alpha, each segment re-timed onto [t_i, t_i+1]), `tension` in [0, 1] (tangents scaled by 1 - tension), `closed` (the last key repeats the first), `ends` "reflect" (phantom 2 P0 - P1) or "clamp" (phantom = end point).
        - kochanek_bartels: `tension`, `continuity`, `bias` in [-1, 1] (default 0); a key's `tcb` overrides them.
        - bezier: `domain` [a, b] (default [0, 1]), `split_at` u in (0, 1): the same curve as two segments. At most 1024 control points.
        - composite_bezier: `auto` "smooth" (default; C1) or "clamped" (flat at extrema, never overshooting) for the handles a key does not give. Responses carry `continuity`, one of C0/G1/C1 per interior key.
        - bspline: `degree` 1..=10 (default 3), `knots` "clamped" (default), "uniform" or the full vector (n + degree + 1 non-decreasing numbers, a value repeated at most degree + 1 times), `weights` (positive, one per point: NURBS; /v1/coefficients refuses rational curves with 422), `closed` (periodic; the first point is not repeated; uniform knots), `domain` [a, b] (default [0, 1]; with explicit knots, their own [knots[degree], knots[n]]).
      type: object
      properties:
        position:
          type: string
          enum: [start, end]
          default: start
        start:
          oneOf:
            - const: linear
            - type: object
              additionalProperties: false
              required: [slope]
              properties:
                slope:
                  $ref: "#/components/schemas/Vector"
          default: linear
        bc:
          oneOf:
            - type: string
              enum: [not_a_knot, natural, periodic]
            - type: object
              additionalProperties: false
              required: [clamped]
              properties:
                clamped:
                  type: array
                  minItems: 2
                  maxItems: 2
                  items:
                    $ref: "#/components/schemas/Vector"
          default: not_a_knot
        variant:
          type: string
          enum: [pchip, fritsch_carlson, steffen, akima, makima]
          default: pchip
        alpha:
          type: number
          minimum: 0
          maximum: 1
        tension:
          type: number
          default: 0
        continuity:
          type: number
          default: 0
        bias:
          type: number
          default: 0
        closed:
          type: boolean
          default: false
        ends:
          type: string
          enum: [reflect, clamp]
          default: reflect
        domain:
          type: array
          items:
            type: number
          minItems: 2
          maxItems: 2
          default: [0, 1]
        split_at:
          type: number
          exclusiveMinimum: 0
          exclusiveMaximum: 1
        auto:
          type: string
          enum: [smooth, clamped]
          default: smooth
        degree:
          type: integer
          minimum: 1
          maximum: 10
          default: 3
        knots:
          oneOf:
            - type: string
              enum: [clamped, uniform]
            - type: array
              items:
                type: number
          default: clamped
        weights:
          type: array
          items:
            type: number
            exclusiveMinimum: 0
    Transform:
      description: |
        An affine map of the resulting curve: the samples (and coefficients)
        equal the mapped samples of the untransformed curve. Either
        translate / rotate / scale, applied as T R S (scale first), or a
        homogeneous matrix. Arc length is measured after it; derivatives are
        mapped by its linear part.
      type: object
      additionalProperties: false
      properties:
        translate:
          $ref: "#/components/schemas/Vector"
        rotate:
          description: 2-D, an angle in radians (counter-clockwise); 3-D, a quaternion [x, y, z, w] (normalised).
          $ref: "#/components/schemas/Vector"
        scale:
          $ref: "#/components/schemas/Vector"
        matrix:
          description: dimension + 1 rows of dimension + 1 numbers; the last row is [0, ..., 0, 1].
          type: array
          items:
            type: array
            items:
              type: number
    Samples:
      description: |
        Exactly one mode (more: 400). Default `{"count": 100}`. At most the
        sample limit (default 1000000) points; more is a 413.
        - count: N >= 2 points evenly spaced over the domain, both ends included.
        - fps (default 24) with optional duration (default the domain's length):
          frames at t0 + k/fps while k/fps <= duration (1e-9 relative tolerance);
          without duration the last key's time is appended when the grid misses it.
        - step: t0, t0 + h, ... while <= end (1e-9 relative tolerance); the end is
          appended when the grid misses it.
        - t: exactly these parameters, in this order, duplicates kept; outside the
          domain follows `extrapolate`.
      type: object
      additionalProperties: false
      properties:
        count:
          type: integer
          minimum: 2
        fps:
          type: number
          exclusiveMinimum: 0
        duration:
          type: number
          minimum: 0
        step:
          type: number
          exclusiveMinimum: 0
        t:
          type: array
          items:
            type: number
          minItems: 1
    Extrapolate:
      type: string
      enum: [clamp, extend, periodic, error]
      default: clamp
      description: |
        For t outside the domain: clamp holds the end value with zero
        derivatives; extend continues the end polynomial pieces (step holds);
        periodic wraps t into the domain (and reports the wrapped t); error is
        a 422 pointing at the sample (samples.t), or at the field whose grid
        reached past the domain (duration, or easing when an overshooting
        easing did).
    SampleRequest:
      type: object
      additionalProperties: false
      required: [method, keyframes]
      properties:
        method:
          $ref: "#/components/schemas/Method"
        params:
          $ref: "#/components/schemas/Params"
        transform:
          $ref: "#/components/schemas/Transform"
        keyframes:
          type: array
          minItems: 1
          maxItems: 100000
          items:
            $ref: "#/components/schemas/Keyframe"
        samples:
          $ref: "#/components/schemas/Samples"
        derivatives:
          type: integer
          enum: [0, 1, 2]
          default: 0
          description: 1 adds first derivatives, 2 first and second, with respect to t.
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
        parameterization:
          type: string
          enum: [time, arc_length]
          default: time
          description: |
            arc_length spreads the samples evenly in distance along the curve
            (after any transform): count N points evenly in distance, step h
            a distance, fps frames covering the whole path in duration seconds
            (default the domain's length). Each sample's t is the curve
            parameter it maps to; arc_length and length are returned. Not with
            samples.t (422). A path of length 0 is sampled in time.
        easing:
          $ref: "#/components/schemas/Easing"
        include_arc_length:
          type: boolean
          default: false
          description: Adds arc_length (distance from the start at each sample) and length to a time-parameterised result.
    Easing:
      description: |
        A timing curve applied to the normalised position p of each grid point
        (its offset over the grid's span: the domain for count and step, the
        duration for fps, the length with arc_length) before it is mapped:
        offset = span * ease(p). Not with samples.t (422). With arc_length it is
        the distance-over-time curve. Eased distances outside [0, L] (back,
        elastic) are clamped to the path's ends; eased times outside the domain
        follow extrapolate.
        Names: linear, and ease_in_, ease_out_, ease_in_out_ with quad, cubic,
        quart, quint, sine, expo, circ, back, elastic, bounce (Penner: back
        s = 1.70158, x1.525 in-out; bounce 7.5625 / 2.75; elastic period 0.3).
        An unknown name or shape is a 400.
      oneOf:
        - type: string
          examples: [ease_in_out_cubic]
        - type: object
          additionalProperties: false
          required: [cubic_bezier]
          properties:
            cubic_bezier:
              description: CSS cubic-bezier(x1, y1, x2, y2); x1, x2 in [0, 1] (else 422).
              type: array
              items:
                type: number
              minItems: 4
              maxItems: 4
        - type: object
          additionalProperties: false
          required: [steps]
          properties:
            steps:
              description: CSS steps(); count >= 1 (>= 2 for none).
              type: object
              additionalProperties: false
              required: [count]
              properties:
                count:
                  type: integer
                  minimum: 1
                position:
                  type: string
                  enum: [end, start, none, both]
                  default: end
    EasingRequest:
      type: object
      additionalProperties: false
      required: [easing]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
        count:
          type: integer
          minimum: 2
          default: 100
    EasingResponse:
      type: object
      required: [easing, x, y]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
        x:
          type: array
          items:
            type: number
        y:
          type: array
          items:
            type: number
    SampleResponse:
      type: object
      required: [method, dimension, domain, count, t, values]
      properties:
        method:
          $ref: "#/components/schemas/Method"
        dimension:
          type: integer
        domain:
          type: array
          items:
            type: number
          minItems: 2
          maxItems: 2
        count:
          type: integer
        t:
          type: array
          items:
            type: number
        values:
          type: array
          description: One array of `dimension` numbers per sample, also in 1-D.
          items:
            type: array
            items:
              type: number
        derivatives:
          type: array
          description: dP/dt per sample; present when derivatives >= 1.
          items:
            type: array
            items:
              type: number
        second_derivatives:
          type: array
          description: d2P/dt2 per sample; present when derivatives = 2.
          items:
            type: array
            items:
              type: number
        continuity:
          $ref: "#/components/schemas/Continuity"
        arc_length:
          type: array
          description: Distance from the start at each sample (arc_length parameterisation or include_arc_length).
          items:
            type: number
        length:
          type: number
          description: Length of the whole curve over its domain.
    CoefficientsRequest:
      type: object
      additionalProperties: false
      required: [method, keyframes]
      properties:
        method:
          $ref: "#/components/schemas/Method"
        params:
          $ref: "#/components/schemas/Params"
        transform:
          $ref: "#/components/schemas/Transform"
        keyframes:
          type: array
          minItems: 1
          maxItems: 100000
          items:
            $ref: "#/components/schemas/Keyframe"
        variable:
          type: string
          enum: [local, shifted, global]
          default: local
          description: "local: u = (t - t0)/(t1 - t0); shifted: t - t0 (scipy PPoly); global: t."
        basis:
          type: string
          enum: [monomial, bernstein]
          default: monomial
          description: bernstein gives each segment's Bezier control values in local u (variable must be local, else 422).
    CoefficientsResponse:
      type: object
      required: [method, dimension, variable, order, segments]
      properties:
        method:
          $ref: "#/components/schemas/Method"
        dimension:
          type: integer
        variable:
          type: string
          enum: [local, shifted, global]
        order:
          type: string
          enum: [descending, control_points]
        continuity:
          $ref: "#/components/schemas/Continuity"
        segments:
          type: array
          items:
            type: object
            required: [interval, degree, coefficients]
            properties:
              interval:
                type: array
                items:
                  type: number
                minItems: 2
                maxItems: 2
              degree:
                type: integer
                description: The method's nominal degree (step 0, linear 1, quadratic_spline 2, hermite and the cubic methods 3, lagrange and bezier keys - 1, bspline its degree; one bspline segment per non-empty knot span).
              coefficients:
                type: array
                description: Per dimension; highest power first, or control points P0..Pn.
                items:
                  type: array
                  items:
                    type: number
    Continuity:
      description: composite_bezier only; how the pieces meet at each interior key.
      type: array
      items:
        type: string
        enum: [C0, G1, C1]
    CameraKeyframe:
      type: object
      additionalProperties: false
      required: [t, position]
      properties:
        t:
          type: number
        position:
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
        orientation:
          description: Unit quaternion [x, y, z, w] (normalised on input). Exactly one of orientation and look_at.
          type: array
          items:
            type: number
          minItems: 4
          maxItems: 4
        look_at:
          description: A target point; right-handed look-at, forward -Z, up as close to the request's up as possible. A target at the position, or straight along up, is a 422.
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
        fov:
          description: Vertical field of view in degrees, in (0, 180); on every key or on none (default 50).
          type: number
        roll:
          description: Radians about the camera's local z (view) axis, applied after the orientation.
          type: number
        tangent:
          description: Position dP/dt, for position methods that read it (hermite, composite_bezier).
          $ref: "#/components/schemas/Vector"
        in_tangent:
          $ref: "#/components/schemas/Vector"
        out_tangent:
          $ref: "#/components/schemas/Vector"
        in_handle:
          description: composite_bezier position handle before the key.
          $ref: "#/components/schemas/Vector"
        out_handle:
          $ref: "#/components/schemas/Vector"
        tcb:
          description: kochanek_bartels [tension, continuity, bias] of the position.
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
    CameraRequest:
      type: object
      additionalProperties: false
      required: [keyframes]
      properties:
        keyframes:
          type: array
          minItems: 1
          items:
            $ref: "#/components/schemas/CameraKeyframe"
        position_method:
          $ref: "#/components/schemas/Method"
        params:
          $ref: "#/components/schemas/Params"
        orientation:
          type: string
          enum: [slerp, squad]
          default: squad
          description: squad's key tangents account for uneven key spacing, so its angular velocity is continuous in t.
        fps:
          type: number
          exclusiveMinimum: 0
          default: 24
        duration:
          type: number
          minimum: 0
          description: Seconds of frames (default the keys' time span).
        parameterization:
          type: string
          enum: [time, arc_length]
          default: time
        easing:
          $ref: "#/components/schemas/Easing"
        up:
          type: array
          items:
            type: number
          minItems: 3
          maxItems: 3
          default: [0, 1, 0]
        fov_interpolation:
          type: string
          enum: [linear, position]
          default: linear
    CameraResponse:
      type: object
      required: [fps, count, frames]
      properties:
        fps:
          type: number
        count:
          type: integer
        frames:
          type: array
          items:
            type: object
            required: [t, position, orientation, forward, up, fov]
            properties:
              t:
                type: number
              position:
                type: array
                items:
                  type: number
              orientation:
                description: Unit quaternion [x, y, z, w].
                type: array
                items:
                  type: number
              forward:
                description: Local -Z in world space.
                type: array
                items:
                  type: number
              up:
                description: Local +Y in world space.
                type: array
                items:
                  type: number
              fov:
                type: number
    MethodsResponse:
      type: object
      required: [methods]
      properties:
        methods:
          type: array
          items:
            type: object
            required: [name, kind, continuity, degree, min_keys, needs_t, keyframe_fields, params]
            properties:
              name:
                $ref: "#/components/schemas/Method"
              kind:
                type: string
              continuity:
                type: string
              degree:
                type: string
              description:
                type: string
              min_keys:
                type: integer
              max_keys:
                type: integer
              needs_t:
                type: boolean
              keyframe_fields:
                type: array
                items:
                  type: string
              params:
                type: array
                items:
                  type: object
                  properties:
                    name:
                      type: string
                    type:
                      type: string
                    default: {}
                    description:
                      type: string
