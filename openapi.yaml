openapi: 3.1.0
info:
  title: inbetween
  version: 0.1.0
  summary: Keyframe interpolation service
  description: |
    Send keyframes and a method; get back the in-between frames (a sampled
    trajectory) or the polynomial pieces of the curve. All numbers are f64.

    Serving: HTTP/1.1 and HTTP/2 (prior knowledge, h2c) on the same port.
    Every answer carries `x-request-id`: the request's own when it is 1 to
    128 URI-unreserved characters, else one the server makes; the log line
    and a problem's `instance` carry it too.

    Choices where the contract is silent:
    - A sample outside the domain with `extrapolate: "clamp"` or
      `"periodic"` reports the requested `t` (the client's clock), evaluated
      at the clamped or wrapped parameter (the contract). A `t` within 4 ulp
      of a domain end is evaluated at that end, as inside the domain.
    - A `samples` object with more than one mode is a 400 (schema); a mode
      with a value out of range (count < 2, step <= 0, fps <= 0, duration < 0,
      empty t) is a 422.
    - A per-dimension keyframe field (a tangent) given as a bare number applies
      to every dimension.
    - Catmull-Rom with `alpha` guards coincident points relative to the data,
      not by three.js's absolute 1e-4: a knot spacing at most 1e-4 of the
      largest in its segment's window borrows the segment's spacing, and a
      segment whose own spacing is that small is the straight line between
      its keys. Scaling every value by s then scales the curve by s (data in
      degrees, kilometres or at 1e-150 keep their shape), and a short segment
      stays on its keys where three.js gives it a spacing of 1 and throws it
      off them. Where no guard fires the curve is three.js's.
    - Catmull-Rom with `alpha` takes `timing`: `keys` (the default of
      /v1/sample, three.js's parameterization) runs each segment linearly on
      its keys' times, which keeps the shape's tangent at a key but not the
      speed (7.5% jumps on the README's flight); `smooth` (the default of
      /v1/camera-path, where a speed step at every key is the first thing a
      viewer sees) warps each segment by a monotone cubic so that the
      velocity is continuous at every key, with the same shape, every key at
      its own time and no stop or reversal: pieces of degree 9.
    - /v1/coefficients reports per segment how many digits evaluating its
      coefficients loses (`digits_lost`), and a `warnings` entry when some
      lose more than half of f64's: global coefficients are exact to the
      last bit far from t = 0 and still useless there.
    - animation_curve reproduces every key at its own time, except a key
      whose `steps` position is `start` or `both`: CSS Easing Level 1 jumps
      at progress 0, so at the key's time the value is the first step.
    - A request body may be compressed (`Content-Encoding` gzip, deflate,
      br or zstd): it is decoded as it arrives and `--max-body-bytes` counts
      decoded bytes (413 past it). Any other coding is a 415 whose
      `Accept-Encoding` names those. The body's one `Content-Type` is JSON
      in UTF-8: another charset is a 415, two Content-Type headers a 400.
    - Requests as RFC 9112 has them: an HTTP/1.1 request needs one Host
      that is a host[:port] (400 otherwise); the only transfer coding is
      chunked, once (501 for another, 400 for chunked twice); a header
      block over `--max-header-bytes` (16 KiB) is a 431 over HTTP/1 and
      HTTP/2 alike (h2c advertises it as SETTINGS_MAX_HEADER_LIST_SIZE);
      a request target over `--max-target-bytes` (32 KiB) is a 414 that says to POST instead. Requests the HTTP parser itself
      refuses (not HTTP, or past its own 64 KiB target or 400 KiB head) get
      its bodiless 400, 414 or 431 and are counted in
      `inbetween_http_rejected_total` by reason, with a warning line at most
      once a second.
    - Every answer carries `X-Content-Type-Options: nosniff`; the API's
      `Vary: Accept`. The playground, this document and `/v1/methods` carry
      a strong `ETag` and `Cache-Control: no-cache`, and answer a matching
      `If-None-Match` with 304. Answers under 512 bytes go out
      uncompressed. CORS preflights carry `Access-Control-Max-Age`; OPTIONS
      on a path that is no route is a 404.
    - /v1/animation: the clock spans every track (earliest start to latest
      end); given clock times (`samples.t`) must not decrease (a player's
      times go forward: 422 at the first that does), and a clock whose times
      are not finite in f64 (tracks at -1e308 and 1e308) is a 422. A curve
      track retimed by `arc_length` or an `easing` maps each clock time as
      its own /v1/sample grid over its domain would, holds its ends, and
      carries `t` (the curve parameter of each time, which its derivatives
      are with respect to). A rotation track's `extrapolate` is `clamp`
      (default: its end keys held), `periodic` (looped) or `error`
      (a clock past its keys is a 422); `extend` is a 422 (it continues a
      curve's end pieces). A clock time within 4 ulp of an end key is that
      key. Camera tracks take no `fps`, `duration` or `gltf` (the clock
      and the animation's `gltf` decide them); one retimed by `easing` or
      `arc_length` flies on its own clock over its keys' span, as
      /v1/camera-path shows it, and is sampled at the animation's. Curve and
      rotation track names are `object.property` (the object without
      three.js's reserved `[ ] : /`); a camera track's name has no `.`.
      The clip's `duration` is the clock's last time. In glTF a channel is
      exact only when its keys lie within the clock's span (else it is
      baked at the clock), positions and scales are 3-D (else 422), and a
      clip with no channel is a 422.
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
    identifier: MIT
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
        "304":
          description: Not modified (If-None-Match names this answer's ETag).
  /favicon.ico:
    get:
      summary: The playground's icon
      description: A 16-pixel SVG curve in the playground's colours (browsers ask for it on every page of the service), cacheable for a day.
      operationId: favicon
      responses:
        "200":
          description: The icon.
          content:
            image/svg+xml:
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
  /readyz:
    get:
      summary: Readiness
      description: 200 while the server takes requests; 503 from the moment it starts draining (SIGTERM), while /healthz stays 200, so that a load balancer stops sending before the listener closes.
      operationId: readyz
      responses:
        "200":
          description: Ready.
          content:
            application/json:
              schema:
                type: object
                required: [status]
                properties:
                  status:
                    const: ready
        "503":
          description: Draining (after SIGTERM, through the drain window and the drain).
          content:
            application/json:
              schema:
                type: object
                required: [status]
                properties:
                  status:
                    const: draining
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
                description: This document.
                type: object
                required: [openapi, info, paths, components]
        "304":
          description: Not modified (If-None-Match names this answer's ETag).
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
        "304":
          description: Not modified (If-None-Match names this answer's ETag).
        "406":
          $ref: "#/components/responses/NotAcceptable"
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
            x-columns:
              description: The columns of an f32 row, comma-separated (application/octet-stream), e.g. t,x,y,dx,dy,ddx,ddy,s (time after t when the grid is re-timed).
              schema:
                type: string
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/SampleResponse"
            text/csv:
              schema:
                type: string
                description: Header t[,time],x,y[,z[,w]] (t,value in 1-D; time when arc length or an easing re-times the grid), then dx.. and ddx.. with derivatives, s with arc length; one row per sample.
            application/x-ndjson:
              schema:
                type: string
                description: 'Streamed, one object per line: {"t", "value": [..], "derivative"?, "second_derivative"?, "arc_length"?}.'
            application/octet-stream:
              schema:
                type: string
                format: binary
                description: Little-endian f32 rows with the columns named in x-columns, the same as the CSV header, t, time when re-timed, the values, dx.. and ddx.. when derivatives are asked, s with arc length (count * columns * 4 bytes).
            image/svg+xml:
              schema:
                type: string
                description: 2-D curves only (else 406); the curve as one path, keys as circles, control polygon dashed.
            model/gltf+json:
              schema:
                type: object
                description: >-
                  3-D curves only (else 406). A glTF 2.0 document, its buffer a base64 data URI, animating one node's translation; exact CUBICSPLINE, LINEAR or STEP keys at the curve's own keys where the curve is such a spline and is sampled in time, else LINEAR keys baked at every sample's clock time (and always with gltf.bake). animations[0].extras.inbetween says which (exact, channels, fps when baked). Times start at 0 and must be distinct in f32 (else 422).
            model/gltf-binary:
              schema:
                type: string
                format: binary
                description: >-
                  The same glTF 2.0 document as a GLB file (JSON chunk, then the buffer as the BIN chunk).
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
    get:
      summary: "Sampled trajectory of one curve, as a cacheable GET"
      description: >-
        The answer of the POST of `request`, byte for byte, for links, `<img src>` and caches:
        a strong ETag from what decides the answer (computed without computing it),
        `Cache-Control: public, max-age` (`--cache-max-age-s`), and 304 to a matching
        If-None-Match, before any compute slot is taken. Errors are `no-store`.
      operationId: sampleGet
      parameters:
        - name: request
          in: query
          required: true
          description: The request's JSON, URL-encoded (`curl -G --data-urlencode request@body.json`).
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/SampleRequest"
        - name: format
          in: query
          required: false
          description: The representation, over Accept.
          schema:
            type: string
            enum: [json, csv, ndjson, f32, svg, gltf, glb]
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
            x-columns:
              description: The columns of an f32 row, comma-separated (application/octet-stream), e.g. t,x,y,dx,dy,ddx,ddy,s (time after t when the grid is re-timed).
              schema:
                type: string
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/SampleResponse"
            text/csv:
              schema:
                type: string
                description: Header t[,time],x,y[,z[,w]] (t,value in 1-D; time when arc length or an easing re-times the grid), then dx.. and ddx.. with derivatives, s with arc length; one row per sample.
            application/x-ndjson:
              schema:
                type: string
                description: 'Streamed, one object per line: {"t", "value": [..], "derivative"?, "second_derivative"?, "arc_length"?}.'
            application/octet-stream:
              schema:
                type: string
                format: binary
                description: Little-endian f32 rows with the columns named in x-columns, the same as the CSV header, t, time when re-timed, the values, dx.. and ddx.. when derivatives are asked, s with arc length (count * columns * 4 bytes).
            image/svg+xml:
              schema:
                type: string
                description: 2-D curves only (else 406); the curve as one path, keys as circles, control polygon dashed.
            model/gltf+json:
              schema:
                type: object
                description: >-
                  3-D curves only (else 406). A glTF 2.0 document, its buffer a base64 data URI, animating one node's translation; exact CUBICSPLINE, LINEAR or STEP keys at the curve's own keys where the curve is such a spline and is sampled in time, else LINEAR keys baked at every sample's clock time (and always with gltf.bake). animations[0].extras.inbetween says which (exact, channels, fps when baked). Times start at 0 and must be distinct in f32 (else 422).
            model/gltf-binary:
              schema:
                type: string
                format: binary
                description: >-
                  The same glTF 2.0 document as a GLB file (JSON chunk, then the buffer as the BIN chunk).
        "304":
          description: Not modified (If-None-Match names this answer's ETag); no body, nothing computed.
        "414":
          $ref: "#/components/responses/UriTooLong"
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
  /v1/coefficients:
    post:
      summary: Piecewise polynomial coefficients of one curve
      description: |
        The curve's pieces, as /v1/sample draws it, and what it takes to
        evaluate them as /v1/sample does (the TypeScript client's `pieces`
        does): at t, the piece whose interval starts at or before t (the
        last one at the end), except at a `jumps` entry's t; a t within 4
        ulp of a domain end counts as that end. Outside the domain, the
        request's `extrapolate` (default clamp, echoed when it is not):
        clamp holds the end value (a jump's, where the end has one) with
        zero derivatives; periodic wraps t into the domain as
        `a + (t - a) mod (b - a)`; extend continues the end pieces, holds an
        end's jump value, or with `end_slopes` (animation_curve) continues
        the end value linearly; error refuses.
        Lagrange's coefficients, in every variable and as control values,
        are each the f64 nearest to the exact coefficient of the polynomial
        through the keys as given (every f64 is an exact rational; they are
        computed in big integers and rounded once), not an f64 expansion,
        which lost up to 30 digits at 64 keys.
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
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
    get:
      summary: "Piecewise polynomial coefficients of one curve, as a cacheable GET"
      description: >-
        The answer of the POST of `request`, byte for byte, for links, `<img src>` and caches:
        a strong ETag from what decides the answer (computed without computing it),
        `Cache-Control: public, max-age` (`--cache-max-age-s`), and 304 to a matching
        If-None-Match, before any compute slot is taken. Errors are `no-store`.
      operationId: coefficientsGet
      parameters:
        - name: request
          in: query
          required: true
          description: The request's JSON, URL-encoded (`curl -G --data-urlencode request@body.json`).
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CoefficientsRequest"
        - name: format
          in: query
          required: false
          description: The representation, over Accept.
          schema:
            type: string
            enum: [json]
      responses:
        "200":
          description: One entry per segment.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CoefficientsResponse"
        "304":
          description: Not modified (If-None-Match names this answer's ETag); no body, nothing computed.
        "414":
          $ref: "#/components/responses/UriTooLong"
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
  /v1/query:
    post:
      summary: "Ask a curve questions: bounds, extrema, nearest point, distance and hull"
      description: |
        The same curve description as /v1/sample (method, params, keyframes,
        transform) and 1 to 1000 `queries`, each answered in order in
        `answers` under its own key. Every answer is exact to rounding, not
        sampled: each segment's derivative is written in the Bernstein basis
        and its roots isolated by subdivision (Descartes' rule of signs for
        the Bernstein basis), then polished by bracketed Newton; weighted
        (NURBS) curves by the numerator of their derivative. The curve is the
        one /v1/sample draws with the default `extrapolate` (clamp; only
        animation_curve's end handles depend on it). animation_curve's
        Bezier segments in (time, value) are answered in their own variable,
        whose time rises with it; its eased segments (Blender's easings, CSS
        cubic_bezier and steps) are no polynomials: `bounds`, `extrema` and
        `nearest` of such a curve are a 422 that names the segment, `length`
        and `at_length` are served.
        - `bounds` (optionally `t: [t0, t1]` inside the domain): the tight
          axis-aligned box, per dimension `min`/`max` and where each is
          reached (`t_min`/`t_max`, the smaller t on a tie), from the values
          at the range's ends, at every piece's ends and at every root of a
          piece's derivative.
        - `extrema`: per dimension, the interior local minima and maxima
          `{t, value, kind}` in t order: where the derivative turns from one
          sign to the other, at a root of a piece's derivative or at a join
          (linear keys, a C0 corner). The domain's ends are not listed (the
          box has them). A stretch constant to working precision between a
          rise and a fall is one extremum, at its start; `step` has none.
        - `nearest: {point}`: the global nearest point `{t, value,
          distance}` (branch and bound on the control points' bounding
          boxes, a piece settled when (C - p) . C' changes sign at most once
          on it; ties go to the smaller t).
        - `at_length: {s: [...]}`: `t` and `values` at each distance from
          the start (distances outside [0, length] are clamped to the ends,
          as `parameterization: arc_length` does), and `length`. Arc length
          is measured after the transform, as /v1/sample measures it.
        - `length` (optionally `t: [t0, t1]`): the arc length between two times.
        - `hull`: the convex hull of the control points, for `bezier` and
          `bspline` (the keys) and `composite_bezier` (every piece's four
          Bezier points), in 1 to 3 dimensions (4-D, or another method: 422;
          more than 200000 points in 3-D: 413). 1-D: the two ends; 2-D: the
          polygon's vertices counter-clockwise from the lowest x (then y);
          3-D: the vertices (in input order) and triangular `faces` of
          indices into them, counter-clockwise seen from outside. `rank` is
          the points' affine dimension: collinear points give the two ends of
          their segment (rank 1, no faces), one repeated point rank 0, and
          coplanar 3-D points their polygon in order with a fan of triangles
          as faces (rank 2). `contains_curve` says whether every one of
          `checked_samples` samples of the curve (evenly in t; 1025, fewer
          for hulls of over 20000 faces) lies inside, within 1e-10 of the
          points' largest coordinate (it must).
        Errors point at the query (`/queries/2/nearest/point`); a request
        whose answers need more work than a few seconds of one core is a 413
        at the query that ran out, past the time limit a 503.
      operationId: query
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/QueryRequest"
            example:
              method: bezier
              keyframes:
                - { value: [0, 0] }
                - { value: [1, 2] }
                - { value: [3, 1] }
                - { value: [2, -1] }
              queries:
                - { bounds: {} }
                - { nearest: { point: [1.5, 0] } }
                - { hull: {} }
      responses:
        "200":
          description: One answer per query, in order.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/QueryResponse"
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
    get:
      summary: "Ask a curve questions: bounds, extrema, nearest point, distance and hull, as a cacheable GET"
      description: >-
        The answer of the POST of `request`, byte for byte, for links, `<img src>` and caches:
        a strong ETag from what decides the answer (computed without computing it),
        `Cache-Control: public, max-age` (`--cache-max-age-s`), and 304 to a matching
        If-None-Match, before any compute slot is taken. Errors are `no-store`.
      operationId: queryGet
      parameters:
        - name: request
          in: query
          required: true
          description: The request's JSON, URL-encoded (`curl -G --data-urlencode request@body.json`).
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/QueryRequest"
        - name: format
          in: query
          required: false
          description: The representation, over Accept.
          schema:
            type: string
            enum: [json]
      responses:
        "200":
          description: One answer per query, in order.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/QueryResponse"
        "304":
          description: Not modified (If-None-Match names this answer's ETag); no body, nothing computed.
        "414":
          $ref: "#/components/responses/UriTooLong"
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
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
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
    get:
      summary: "Samples of one easing function on [0, 1], as a cacheable GET"
      description: >-
        The answer of the POST of `request`, byte for byte, for links, `<img src>` and caches:
        a strong ETag from what decides the answer (computed without computing it),
        `Cache-Control: public, max-age` (`--cache-max-age-s`), and 304 to a matching
        If-None-Match, before any compute slot is taken. Errors are `no-store`.
      operationId: easingGet
      parameters:
        - name: request
          in: query
          required: true
          description: The request's JSON, URL-encoded (`curl -G --data-urlencode request@body.json`).
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/EasingRequest"
        - name: format
          in: query
          required: false
          description: The representation, over Accept.
          schema:
            type: string
            enum: [json]
      responses:
        "200":
          description: x evenly spaced on [0, 1] (both ends), y the eased values.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/EasingResponse"
        "304":
          description: Not modified (If-None-Match names this answer's ETag); no body, nothing computed.
        "414":
          $ref: "#/components/responses/UriTooLong"
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
  /v1/camera-path:
    post:
      summary: Camera frames (position, orientation, fov) at a frame rate
      description: |
        Positions by any curve method (default catmull_rom; with no params,
        centripetal: alpha 0.5; its timing `smooth` unless the params name
        one, so that the speed is continuous at the keys) sampled at fps
        exactly as /v1/sample samples
        (parameterization and easing apply; bezier and bspline take the key
        positions as control points over [t0, tn]); orientations by slerp or
        squad of the keys' along the shorter arc, evaluated at each frame's t
        (held past the last key); or by a rig: `follow` looks along the path
        with a rotation-minimizing frame (double reflection, Wang et al. 2008)
        seeded by `up`, optionally aimed `look_ahead` seconds ahead on the
        frames' clock (held at the end, wrapped on a closed path; before
        this release it was in the curve's t), banked into turns by `bank`
        (share of atan(lateral acceleration / gravity), the acceleration of
        the motion as shown, after parameterization and easing, at most
        `max_bank`), reporting
        `twist_at_seam` on a closed path and spreading it with `close_twist`;
        where the path is at rest (an eased start or end, a zero tangent, a
        held key) `follow` looks along the limit of the tangent (where only
        the velocity vanishes, the acceleration's direction), through a pause
        along the direction it had (at the start, the one it is about to
        have), and only a path that never moves is a 422;
        `target` aims at the keys' `look_at` interpolated by `target_method`
        (default the position method). Key roll applies on top of a rig,
        linear between keys. fov linearly or by the position's method. Output
        is ready for three.js camera.position / camera.quaternion.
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
          headers:
            x-columns:
              description: The columns of an f32 row (application/octet-stream), t,x,y,z,qx,qy,qz,qw,fov (t,time,x,... when arc length or an easing re-times the flight).
              schema:
                type: string
            x-twist-at-seam:
              description: orientation follow on a closed path, the frame's twist at the seam (radians; see CameraResponse).
              schema:
                type: number
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CameraResponse"
            text/csv:
              schema:
                type: string
                description: Header t,x,y,z,qx,qy,qz,qw,fx,fy,fz,ux,uy,uz,fov (t,time,x,... when arc length or an easing re-times the flight).
            application/x-ndjson:
              schema:
                type: string
                description: One frame object per line.
            application/octet-stream:
              schema:
                type: string
                format: binary
                description: Little-endian f32 rows t, x, y, z, qx, qy, qz, qw, fov (x-dimension 8, x-count).
            model/gltf+json:
              schema:
                type: object
                description: >-
                  A glTF 2.0 document, its buffer a base64 data URI: one node with a perspective camera (yfov of the first frame, gltf.znear default 0.1, gltf.zfar, gltf.aspect_ratio), translation and rotation channels, and the fov keys (radians) on /cameras/0/perspective/yfov through KHR_animation_pointer. Exact keys where they exist (a cubic or linear position method in time; slerp orientations as LINEAR rotation keys), else LINEAR keys baked at every frame, consecutive quaternions in one hemisphere; always baked with gltf.bake. animations[0].extras.inbetween says which.
            model/gltf-binary:
              schema:
                type: string
                format: binary
                description: >-
                  The same glTF 2.0 document as a GLB file (JSON chunk, then the buffer as the BIN chunk).
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
    get:
      summary: "Camera frames (position, orientation, fov) at a frame rate, as a cacheable GET"
      description: >-
        The answer of the POST of `request`, byte for byte, for links, `<img src>` and caches:
        a strong ETag from what decides the answer (computed without computing it),
        `Cache-Control: public, max-age` (`--cache-max-age-s`), and 304 to a matching
        If-None-Match, before any compute slot is taken. Errors are `no-store`.
      operationId: cameraPathGet
      parameters:
        - name: request
          in: query
          required: true
          description: The request's JSON, URL-encoded (`curl -G --data-urlencode request@body.json`).
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CameraRequest"
        - name: format
          in: query
          required: false
          description: The representation, over Accept.
          schema:
            type: string
            enum: [json, csv, ndjson, f32, gltf, glb]
      responses:
        "200":
          description: One frame per 1/fps, in the representation Accept picks.
          headers:
            x-columns:
              description: The columns of an f32 row (application/octet-stream), t,x,y,z,qx,qy,qz,qw,fov (t,time,x,... when arc length or an easing re-times the flight).
              schema:
                type: string
            x-twist-at-seam:
              description: orientation follow on a closed path, the frame's twist at the seam (radians; see CameraResponse).
              schema:
                type: number
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CameraResponse"
            text/csv:
              schema:
                type: string
                description: Header t,x,y,z,qx,qy,qz,qw,fx,fy,fz,ux,uy,uz,fov (t,time,x,... when arc length or an easing re-times the flight).
            application/x-ndjson:
              schema:
                type: string
                description: One frame object per line.
            application/octet-stream:
              schema:
                type: string
                format: binary
                description: Little-endian f32 rows t, x, y, z, qx, qy, qz, qw, fov (x-dimension 8, x-count).
            model/gltf+json:
              schema:
                type: object
                description: >-
                  A glTF 2.0 document, its buffer a base64 data URI: one node with a perspective camera (yfov of the first frame, gltf.znear default 0.1, gltf.zfar, gltf.aspect_ratio), translation and rotation channels, and the fov keys (radians) on /cameras/0/perspective/yfov through KHR_animation_pointer. Exact keys where they exist (a cubic or linear position method in time; slerp orientations as LINEAR rotation keys), else LINEAR keys baked at every frame, consecutive quaternions in one hemisphere; always baked with gltf.bake. animations[0].extras.inbetween says which.
            model/gltf-binary:
              schema:
                type: string
                format: binary
                description: >-
                  The same glTF 2.0 document as a GLB file (JSON chunk, then the buffer as the BIN chunk).
        "304":
          description: Not modified (If-None-Match names this answer's ETag); no body, nothing computed.
        "414":
          $ref: "#/components/responses/UriTooLong"
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
  /v1/fit:
    post:
      summary: "The fewest keys of a method within a tolerance of recorded points"
      description: |
        The inverse of sampling: dense or noisy points (a recorded camera
        move, a motion-capture channel, a stroke drawn with a mouse, a baked
        animation) in; the fewest keys of `method` whose curve stays within
        `tolerance` of every point out, ready to post to /v1/sample as
        `{method, params, keyframes}`. The methods that fit are those
        GET /v1/methods marks `fits`: linear, cubic_spline, catmull_rom,
        hermite, composite_bezier, animation_curve and bspline. The keys are points of the recording
        (their t and values): linear's are the fewest such keys (a shortest
        path over the segments within the tolerance, up to 10000 points;
        by distance, never more than Ramer–Douglas–Peucker's). Fitted by
        distance (the shape alone), hermite and composite_bezier keys are
        G1, as Schneider's algorithm fits a stroke: each segment's handle
        lengths along the points' directions by least squares with the
        points' parameters moved to their nearest, each segment alone, the
        keys a shortest path over the segments within the tolerance (where
        affordable; else each reaching as far as it can); they carry
        `in_tangent` / `out_tangent`, one direction, two lengths.
        composite_bezier fitted at time: each segment alone, its handles at
        the thirds of its time with values by least squares, the keys a
        shortest path over the segments within the tolerance; each key's
        `in_tangent` and `out_tangent` its own (a composite Bezier sampled
        densely gives its keys back).
        animation_curve keys are Blender F-curve keys with free handles
        (`handle_type: "free"`, `left_handle` / `right_handle` as `{t,
        value}`): each segment a Bezier in (t, value) fitted alone (its
        handle times by a search and Levenberg-Marquardt, its handle values
        by least squares at the points' times), the keys a shortest path
        over the segments within the tolerance; a curve baked from such keys
        gives its keys back. The others,
        and hermite fitted at time (C1 `tangent`s by
        least squares over all the points): the worst point of each
        interval still over made a key until none is, then each key removed
        whose removal keeps every point within (cubic_spline and
        catmull_rom start from the points beside the breaks of a piecewise
        cubic when the points have few, so a cubic spline sampled densely
        gives its keys back). bspline's keys are its
        control points, by least squares on clamped knots at points' times,
        each interval still over halved by a knot; `params` then holds the
        `degree` and the `knots` (in t, so `/v1/sample` evaluates the curve
        at the points' times); a bspline fit takes `degree` alone.
        - `smoothing` (5 or more points): `"auto"` or `{"lambda": x}`; each
          coordinate's cubic smoothing spline in t, as scipy's
          `make_smoothing_spline` makes it (lambda by generalised
          cross-validation, on scipy's scale), and the keys fitted to its
          values at the points within `tolerance`. The errors are then
          against the smoothed values, and `smoothing` in the answer gives
          each coordinate's lambda and the errors against the points as
          recorded.
        - `corners` (`{"angle": degrees}`, hermite, composite_bezier and
          animation_curve, by distance or at time): where the points turn by
          more than the angle within a stretch of twice the tolerance, the
          point is a key whose `in_tangent` and `out_tangent` (an F-curve
          key's handles) follow the stroke in and out (a broken tangent);
          the stretches between are fitted each alone.
        - `points`: 2 up to the keyframe limit, of one dimension (1 to 4).
          Every point has `t` (strictly increasing) or none has: then
          `parameterize` (chord, the default; centripetal; uniform) gives
          them t over [0, 1].
        - `tolerance` (> 0) and / or `max_keys` (>= 2): with tolerance, the
          keys whose curve is within it at every point (`tolerance_met:
          true`), unless that needs more than `max_keys`: then `max_keys`
          keys and `tolerance_met: false`. With max_keys alone, the keys
          found within that many (no `tolerance_met`). Neither: 422.
        - `error`: `at_time` (default with t) measures |C(t_i) - P_i|;
          `distance` (default without t) the distance from P_i to the
          nearest point of the curve (as /v1/query `nearest` finds it).
        The errors reported (`max_error`, the point where it is,
        `rms_error`) are those of the answer's own curve, evaluated as
        /v1/sample evaluates it from the keys as written, at every point.
        Bad points (t not increasing, mixed dimensions, some with t and
        some without, a point that repeats the one before it without t) are
        422 with the point's pointer; more points than the keyframe limit
        413 at `/points`; a fit that passes the time limit 503.
      operationId: fit
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/FitRequest"
            example:
              method: composite_bezier
              points:
                - { t: 0, value: [0, 0] }
                - { t: 0.5, value: [0.4, 0.3] }
                - { t: 1, value: [1, 0.2] }
                - { t: 1.5, value: [1.4, 0.9] }
              tolerance: 0.01
      responses:
        "200":
          description: The keys, and that curve's errors at the points.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/FitResponse"
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
    get:
      summary: "The fewest keys of a method within a tolerance of recorded points, as a cacheable GET"
      description: >-
        The answer of the POST of `request`, byte for byte, for links and caches:
        a strong ETag from what decides the answer (computed without computing it),
        `Cache-Control: public, max-age` (`--cache-max-age-s`), and 304 to a matching
        If-None-Match, before any compute slot is taken. Errors are `no-store`.
      operationId: fitGet
      parameters:
        - name: request
          in: query
          required: true
          description: The request's JSON, URL-encoded (`curl -G --data-urlencode request@body.json`).
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/FitRequest"
        - name: format
          in: query
          required: false
          description: The representation, over Accept.
          schema:
            type: string
            enum: [json]
      responses:
        "200":
          description: The keys, and that curve's errors at the points.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/FitResponse"
        "304":
          description: Not modified (If-None-Match names this answer's ETag); no body, nothing computed.
        "414":
          $ref: "#/components/responses/UriTooLong"
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
  /v1/animation:
    post:
      summary: "Many named tracks (curves, rotations, cameras) on one clock"
      description: |
        A scene's tracks in one request, their samples on one clock in one
        answer, in the shape `THREE.AnimationClip.parse` reads (flat `times`
        and `values` per track, three.js's track `type`).
        - `tracks` (1 to `--max-tracks`, default 1000; more: 413), each with a
          unique `name`, told apart by their fields:
          - a curve track (`method`) is a /v1/sample curve without samples
            (`method`, `params`, `keyframes`, `transform`, `extrapolate`,
            `parameterization`, `easing`); its values are /v1/sample's for
            the same curve at the clock's times, bit for bit. A track
            retimed by `arc_length` or an `easing` maps each clock time as
            its own /v1/sample grid over its domain would, held at its ends;
          - a rotation track (`rotation`: `slerp`, piecewise shortest arc;
            `squad`, C1, the camera path's; `spline`, C2, scipy's
            `RotationSpline` construction) has keys with `rotation`
            `[x, y, z, w]` (normalised; zero is a 422) or `euler`
            `{"angles": [x, y, z], "order": "XYZ"}` (radians, three.js's
            `Euler`, any of its six orders); its values are unit quaternions,
            each on the side of the sphere of the frame before;
          - a camera track (`camera`: a /v1/camera-path request without
            `fps`, `duration`, `gltf`, `easing` or `arc_length`; `name`
            without a `.`) gives `NAME.position`, `NAME.quaternion` and
            `NAME.fov`, /v1/camera-path's frames at the clock's times.
          Curve and rotation track names are `object.property`.
        - `gltf` (for the glTF answers): `animation` (default the clip's
          name), the cameras' `znear`, `zfar`, `aspect_ratio`, and `bake`.
        - `samples`: the clock, `{"fps": F}` (default 24, optional `duration`)
          from the earliest track start to the latest track end, `{"count": N}`
          or `{"step": h}` over that span, or `{"t": [..]}` (non-decreasing).
          Outside its domain a curve track follows its `extrapolate` (default
          clamp), as a rotation track does (clamp, periodic or error); cameras hold their end keys. The sample
          limit counts every track's samples (413 at `/samples`).
        - `derivatives`: 0, 1 or 2: a curve track's, as /v1/sample's; a
          rotation track's are its angular velocity and acceleration in the
          world frame (3 numbers a sample); camera tracks carry none.
        A bad track is a 422 (or 400) whose pointer names the track and its
        field (`/tracks/3/keyframes/2/rotation`).
      operationId: animation
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/AnimationRequest"
            example:
              name: flyby
              samples: { fps: 30 }
              tracks:
                - name: ship.position
                  method: catmull_rom
                  params: { alpha: 0.5 }
                  keyframes:
                    - { t: 0, value: [0, 0, 0] }
                    - { t: 2, value: [4, 1, 0] }
                    - { t: 4, value: [6, 0, 3] }
                - name: ship.quaternion
                  rotation: squad
                  keyframes:
                    - { t: 0, rotation: [0, 0, 0, 1] }
                    - { t: 4, euler: { angles: [0, 1.5708, 0], order: XYZ } }
      responses:
        "200":
          description: Every track on the clock (three.js's AnimationClip JSON, or CSV).
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/AnimationResponse"
            text/csv:
              schema:
                type: string
                description: "One `t` column, then each track's: `object.property.x` .. `.w` (a number's, the track name alone), then `.dx` .. and `.ddx` .. with derivatives (a number's `.dvalue`)."
            model/gltf+json:
              schema:
                type: object
                description: "One animation; one node per object name (a camera track's node has a perspective camera); position, quaternion (rotation tracks) and scale tracks as translation, rotation and scale channels, exact (CUBICSPLINE, LINEAR, STEP; slerp keys as LINEAR rotation) where the track allows, baked at the clock otherwise; a camera's fov on /cameras/N/perspective/yfov (KHR_animation_pointer); every other track named and sampled in animations[0].extras.inbetween.properties. Times start at 0 (a negative clock time is a 422); 3-D positions and scales only (else 422); a clip without such a track is a 422."
            model/gltf-binary:
              schema:
                type: string
                format: binary
        "400":
          $ref: "#/components/responses/BadRequest"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
        "422":
          $ref: "#/components/responses/Unprocessable"
        "503":
          $ref: "#/components/responses/Unavailable"
    get:
      summary: "Many named tracks on one clock, as a cacheable GET"
      description: >-
        The answer of the POST of `request`, byte for byte, for links and caches:
        a strong ETag from what decides the answer (computed without computing it),
        `Cache-Control: public, max-age` (`--cache-max-age-s`), and 304 to a matching
        If-None-Match, before any compute slot is taken. Errors are `no-store`.
      operationId: animationGet
      parameters:
        - name: request
          in: query
          required: true
          description: The request's JSON, URL-encoded (`curl -G --data-urlencode request@body.json`).
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/AnimationRequest"
        - name: format
          in: query
          required: false
          description: The representation, over Accept.
          schema:
            type: string
            enum: [json, csv, gltf, glb]
      responses:
        "200":
          description: Every track on the clock (three.js's AnimationClip JSON, or CSV).
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/AnimationResponse"
            text/csv:
              schema:
                type: string
                description: "One `t` column, then each track's: `object.property.x` .. `.w` (a number's, the track name alone), then `.dx` .. and `.ddx` .. with derivatives (a number's `.dvalue`)."
            model/gltf+json:
              schema:
                type: object
                description: "One animation; one node per object name (a camera track's node has a perspective camera); position, quaternion (rotation tracks) and scale tracks as translation, rotation and scale channels, exact (CUBICSPLINE, LINEAR, STEP; slerp keys as LINEAR rotation) where the track allows, baked at the clock otherwise; a camera's fov on /cameras/N/perspective/yfov (KHR_animation_pointer); every other track named and sampled in animations[0].extras.inbetween.properties. Times start at 0 (a negative clock time is a 422); 3-D positions and scales only (else 422); a clip without such a track is a 422."
            model/gltf-binary:
              schema:
                type: string
                format: binary
        "304":
          description: Not modified (If-None-Match names this answer's ETag); no body, nothing computed.
        "414":
          $ref: "#/components/responses/UriTooLong"
        "400":
          $ref: "#/components/responses/BadRequest"
        "406":
          $ref: "#/components/responses/NotAcceptable"
        "408":
          $ref: "#/components/responses/BodyTimeout"
        "413":
          $ref: "#/components/responses/TooLarge"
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
      description: Body larger than the limit (default 16 MiB, which fits 100000 4-D keys at full precision), or too many keyframes (default 100000) or samples (default 1000000, counted on the grid that is produced).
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
    BodyTimeout:
      description: The request body did not arrive within the body read timeout (default 10 s); the connection closes.
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    Unavailable:
      description: Overloaded (every compute slot busy and the wait queue full, or no slot within the queue's wait limit; or the memory budget spent by answers in progress), past the request time limit, or draining. Carries Retry-After.
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    UriTooLong:
      description: The request target is over `--max-target-bytes`; POST the request instead.
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
    NotAcceptable:
      description: The Accept header names no representation this resource can produce (or SVG for a curve that is not 2-D). Every endpoint negotiates the same way; `application/ndjson` names NDJSON as `application/x-ndjson` does.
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
    JsonSchema:
      description: A JSON Schema (2020-12) as the catalogue writes them; the keywords it uses are typed, any other is allowed.
      type: object
      additionalProperties: true
      properties:
        type:
          oneOf:
            - type: string
            - type: array
              items:
                type: string
        title:
          type: string
        description:
          type: string
        default: {}
        const: {}
        enum:
          type: array
          items: {}
        properties:
          type: object
          additionalProperties:
            $ref: "#/components/schemas/JsonSchemaOrBoolean"
        required:
          type: array
          items:
            type: string
        additionalProperties:
          $ref: "#/components/schemas/JsonSchemaOrBoolean"
        items:
          $ref: "#/components/schemas/JsonSchemaOrBoolean"
        prefixItems:
          type: array
          items:
            $ref: "#/components/schemas/JsonSchemaOrBoolean"
        oneOf:
          type: array
          items:
            $ref: "#/components/schemas/JsonSchemaOrBoolean"
        anyOf:
          type: array
          items:
            $ref: "#/components/schemas/JsonSchemaOrBoolean"
        not:
          $ref: "#/components/schemas/JsonSchemaOrBoolean"
        minimum:
          type: number
        maximum:
          type: number
        exclusiveMinimum:
          type: number
        exclusiveMaximum:
          type: number
        minItems:
          type: integer
        maxItems:
          type: integer
        minProperties:
          type: integer
    JsonSchemaOrBoolean:
      description: "A subschema: an object, or true (anything) or false (nothing: a property that must be absent)."
      oneOf:
        - type: boolean
        - $ref: "#/components/schemas/JsonSchema"
    Problem:
      description: RFC 9457 problem details. Every error body is one, also 404 and 405.
      type: object
      required: [type, title, status, detail]
      properties:
        type:
          type: string
          description: "tag:inbetween,2026:problem/<slug>, slug one of invalid-json, schema, too-large, unsupported-media-type, not-acceptable, unprocessable, not-found, method-not-allowed, overloaded, body-timeout, timeout, shutting-down, internal."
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
        instance:
          type: string
          description: urn:x-request-id:<id>, the request's id (its x-request-id header and log line).
          examples: ["urn:x-request-id:trace-42"]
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
          description: The curve parameter of each sample (derivatives are with respect to it).
          items:
            type: number
        time:
          type: array
          description: When each sample is shown (the client's clock), where that is not `t`; present when arc_length parameterisation or an easing re-times the grid.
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
        extrapolate:
          type: string
          enum: [extend, periodic, error]
          description: The request's `extrapolate`, when it is not the default (clamp).
        jumps:
          type: array
          description: "Where the curve's value at a break is not its piece's (present only then): a piece holds its value over [start, end) (the last over [start, end]), and a constant piece's curve may take another value at a break itself: step's last key (hold previous), every key but the last (hold next), an animation_curve key after a constant segment. The curve at t is the piece whose interval starts at or before t (the last one at the end), except at a jump's t."
          items:
            type: object
            required: [t, value]
            properties:
              t:
                type: number
              value:
                type: array
                items:
                  type: number
        end_slopes:
          type: array
          description: "With extrapolate extend, for a curve that extends linearly from its end values rather than by its end pieces (animation_curve, Blender's linear extrapolation): dP/dt before the start and after the end, per dimension. Other curves under extend continue their end pieces."
          minItems: 2
          maxItems: 2
          items:
            type: array
            items:
              type: number
        warnings:
          type: array
          description: "Present when some segment's coefficients lose more than 8 of f64's 16 digits in the variable asked for (code ill_conditioned_variable: far from t = 0 in global, say); the detail names the variable (or basis) to ask for instead. Local answers carry one only where the coefficients themselves near f64's limits; Bernstein answers never (no form does better)."
          items:
            type: object
            required: [code, detail, segments]
            properties:
              code:
                type: string
                enum: [ill_conditioned_variable]
              detail:
                type: string
              segments:
                type: array
                items:
                  type: integer
        segments:
          type: array
          items:
            type: object
            required: [interval, degree, coefficients, digits_lost]
            properties:
              digits_lost:
                type: number
                minimum: 0
                description: "Decimal digits that evaluating this segment's coefficients in f64 can lose anywhere on it, relative to the curve's largest value: log10(max over dimensions of sum_k |c_k| |x|^k at the segment's farther end in the variable, over the dimension's largest value), or with basis bernstein of the largest |P_k|; at least 0, to one decimal. Horner's error is then within 2 n eps 10^digits_lost of the curve's size."

              interval:
                type: array
                items:
                  type: number
                minItems: 2
                maxItems: 2
              degree:
                type: integer
                description: The segment's degree (step 0, linear 1, quadratic_spline 2, hermite and the cubic methods 3, lagrange and bezier keys - 1, bspline its degree, one bspline segment per non-empty knot span; animation_curve 0 for constant, 1 for linear and 3 for bezier segments).
              coefficients:
                type: array
                description: Per dimension; highest power first, or control points P0..Pn.
                items:
                  type: array
                  items:
                    type: number
              times:
                type: array
                description: "animation_curve bezier segments (basis bernstein only): the control points' times, per dimension; control point j of dimension d is (times[d][j], coefficients[d][j])."
                items:
                  type: array
                  items:
                    type: number
                  minItems: 4
                  maxItems: 4
    Continuity:
      description: composite_bezier only; how the pieces meet at each interior key.
      type: array
      items:
        type: string
        enum: [C0, G1, C1]
    CameraResponse:
      type: object
      required: [fps, count, frames]
      properties:
        fps:
          type: number
        count:
          type: integer
        twist_at_seam:
          type: number
          description: >-
            orientation follow on a closed path (the last key's position and
            direction of travel those of the first): the rotation-minimizing
            frame's twist at the seam, radians about the direction of travel,
            from the end frame to the start frame (before close_twist). Also
            the x-twist-at-seam header, in every representation.
        frames:
          type: array
          items:
            type: object
            required: [t, position, orientation, forward, up, fov]
            properties:
              t:
                type: number
                description: The curve parameter of the frame.
              time:
                type: number
                description: When the frame is shown, where that is not `t`; present when arc_length parameterisation or an easing re-times the flight.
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
      required: [methods, sample_options, camera_path_options, animation_options]
      properties:
        methods:
          type: array
          items:
            type: object
            required: [name, kind, continuity, degree, description, min_keys, min_keys_rule, needs_t, keyframe_fields, fits, params]
            properties:
              name:
                $ref: "#/components/schemas/Method"
              kind:
                type: string
                enum: [interpolating, approximating]
              continuity:
                type: string
              degree:
                description: 'The nominal degree of each segment: an integer, {"keys_minus": 1} (keys - 1), {"param": name} (the value of that param) or {"param": name, "values": {value: degree}} (by the value of that param).'
                oneOf:
                  - type: integer
                  - type: object
                    additionalProperties: false
                    required: [keys_minus]
                    properties:
                      keys_minus:
                        type: integer
                  - type: object
                    additionalProperties: false
                    required: [param]
                    properties:
                      param:
                        type: string
                  - type: object
                    additionalProperties: false
                    required: [param, values]
                    properties:
                      param:
                        type: string
                      values:
                        type: object
                        additionalProperties:
                          type: integer
              description:
                type: string
              min_keys:
                type: integer
                description: The least number of keys with the default params.
              min_keys_rule:
                type: string
                description: 'The least number of keys as a formula over the params, e.g. "degree + 1" or "2 (closed: 3)".'
              max_keys:
                type: integer
              needs_t:
                type: boolean
              fits:
                type: boolean
                description: Whether /v1/fit fits this method's keys to points.
              keyframe_fields:
                type: array
                description: The keyframe fields the method reads; any other is a 422.
                items:
                  type: string
              params:
                description: "The JSON Schema (2020-12) of the method's params, derived from the same type the server parses; the same schema as the document's <Method>Params, with `properties` always present (`{}` for a method without params)."
                allOf:
                  - $ref: "#/components/schemas/JsonSchema"
                  - type: object
                    required: [type, properties]
                    properties:
                      type:
                        const: object
                      properties:
                        type: object
                        additionalProperties:
                          $ref: "#/components/schemas/JsonSchema"
        sample_options:
          type: object
          description: The request-level options of /v1/sample, as JSON Schemas (samples, extrapolate, parameterization) and the easing names.
          required: [default_samples, easing_names, extrapolate, max_derivatives, parameterization, samples]
          properties:
            default_samples:
              type: object
              additionalProperties: true
            easing_names:
              type: array
              items:
                type: string
            extrapolate:
              $ref: "#/components/schemas/JsonSchema"
            max_derivatives:
              type: integer
            parameterization:
              $ref: "#/components/schemas/JsonSchema"
            samples:
              $ref: "#/components/schemas/JsonSchema"
        camera_path_options:
          type: object
          description: The options of /v1/camera-path (position methods, their default, orientation and fov interpolation schemas, default fps and fov).
          required: [approximating_methods_span_the_key_times, default_fov, default_fps, default_position_method, default_position_params, fov_interpolation, orientation, position_methods]
          properties:
            approximating_methods_span_the_key_times:
              type: array
              items:
                $ref: "#/components/schemas/Method"
            default_fov:
              type: number
            default_fps:
              type: number
            default_position_method:
              $ref: "#/components/schemas/Method"
            default_position_params:
              type: object
              additionalProperties: true
            fov_interpolation:
              $ref: "#/components/schemas/JsonSchema"
            orientation:
              $ref: "#/components/schemas/JsonSchema"
            position_methods:
              type: array
              items:
                $ref: "#/components/schemas/Method"
        animation_options:
          type: object
          description: The options of /v1/animation (its track kinds, the rotation interpolations' schema, the Euler orders, the clock's default fps).
          required: [track_kinds, rotation_interpolations, euler_orders, default_fps]
          properties:
            track_kinds:
              type: array
              items:
                type: string
                enum: [curve, rotation, camera]
            rotation_interpolations:
              $ref: "#/components/schemas/JsonSchema"
            euler_orders:
              type: array
              items:
                type: string
            default_fps:
              type: number
    FitResponse:
      type: object
      required: [method, params, dimension, keyframes, keys, points, error, max_error, max_error_index, rms_error]
      additionalProperties: false
      properties:
        method:
          $ref: "#/components/schemas/FitMethod"
        params:
          type: object
          description: The request's params (what /v1/sample is to be given with the keys).
        dimension:
          type: integer
        keyframes:
          type: array
          description: The keys, as /v1/sample reads them; each is a point of the recording.
          items:
            type: object
            required: [value]
            additionalProperties: false
            properties:
              t:
                type: number
                description: The key's time (absent on a bspline's control points).
              value:
                $ref: "#/components/schemas/Vector"
              tangent:
                description: dP/dt at the key (hermite, composite_bezier fitted at time).
                $ref: "#/components/schemas/Vector"
              in_tangent:
                description: dP/dt arriving at the key (hermite, composite_bezier fitted by distance; the direction of out_tangent).
                $ref: "#/components/schemas/Vector"
              out_tangent:
                description: dP/dt leaving the key (hermite, composite_bezier fitted by distance).
                $ref: "#/components/schemas/Vector"
        keys:
          type: integer
          description: How many keyframes.
        points:
          type: integer
          description: How many points were fitted.
        error:
          type: string
          enum: [at_time, distance]
          description: How each point's error was measured.
        max_error:
          type: number
          description: The largest error of the curve at a point.
        max_error_index:
          type: integer
          description: The point where it is (the first, on a tie).
        rms_error:
          type: number
          description: The root mean square of the points' errors.
        tolerance_met:
          type: boolean
          description: Whether every point is within the tolerance (absent without one).
        smoothing:
          type: object
          description: With smoothing, each coordinate's lambda and the errors against the points as recorded (the others are against the smoothed values).
          required: [lambda, max_error, max_error_index, rms_error]
          additionalProperties: false
          properties:
            lambda:
              type: array
              items:
                type: number
            max_error:
              type: number
            max_error_index:
              type: integer
            rms_error:
              type: number
    QueryResponse:
      type: object
      required: [method, dimension, domain, answers]
      additionalProperties: false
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
        answers:
          type: array
          description: One per query, in order, under the query's own key.
          items:
            $ref: "#/components/schemas/Answer"
    Answer:
      oneOf:
        - type: object
          required: [bounds]
          additionalProperties: false
          properties:
            bounds:
              type: object
              required: [t, min, max, t_min, t_max]
              additionalProperties: false
              properties:
                t:
                  description: The range the box is of.
                  type: array
                  items:
                    type: number
                  minItems: 2
                  maxItems: 2
                min:
                  $ref: "#/components/schemas/Numbers"
                max:
                  $ref: "#/components/schemas/Numbers"
                t_min:
                  description: Per dimension, where the minimum is reached (the smaller t on a tie).
                  $ref: "#/components/schemas/Numbers"
                t_max:
                  description: Per dimension, where the maximum is reached.
                  $ref: "#/components/schemas/Numbers"
        - type: object
          required: [extrema]
          additionalProperties: false
          properties:
            extrema:
              type: object
              required: [dimensions]
              additionalProperties: false
              properties:
                dimensions:
                  type: array
                  description: Per dimension, its interior local extrema in t order.
                  items:
                    type: array
                    items:
                      type: object
                      required: [t, value, kind]
                      additionalProperties: false
                      properties:
                        t:
                          type: number
                        value:
                          type: number
                          description: The coordinate's value there.
                        kind:
                          type: string
                          enum: [min, max]
        - type: object
          required: [nearest]
          additionalProperties: false
          properties:
            nearest:
              type: object
              required: [t, value, distance]
              additionalProperties: false
              properties:
                t:
                  type: number
                value:
                  $ref: "#/components/schemas/Numbers"
                distance:
                  type: number
        - type: object
          required: [at_length]
          additionalProperties: false
          properties:
            at_length:
              type: object
              required: [length, t, values]
              additionalProperties: false
              properties:
                length:
                  type: number
                  description: The length of the whole curve.
                t:
                  $ref: "#/components/schemas/Numbers"
                values:
                  type: array
                  items:
                    $ref: "#/components/schemas/Numbers"
        - type: object
          required: [length]
          additionalProperties: false
          properties:
            length:
              type: object
              required: [t, length]
              additionalProperties: false
              properties:
                t:
                  type: array
                  items:
                    type: number
                  minItems: 2
                  maxItems: 2
                length:
                  type: number
        - type: object
          required: [hull]
          additionalProperties: false
          properties:
            hull:
              type: object
              required: [rank, vertices, contains_curve, checked_samples]
              additionalProperties: false
              properties:
                rank:
                  type: integer
                  minimum: 0
                  maximum: 3
                  description: "The points' affine dimension: 0 one point, 1 a segment, 2 a polygon, 3 a solid."
                vertices:
                  type: array
                  items:
                    $ref: "#/components/schemas/Numbers"
                faces:
                  type: array
                  description: 3-D only; triangles of indices into vertices, counter-clockwise seen from outside.
                  items:
                    type: array
                    items:
                      type: integer
                      minimum: 0
                    minItems: 3
                    maxItems: 3
                contains_curve:
                  type: boolean
                checked_samples:
                  type: integer
    Numbers:
      type: array
      items:
        type: number
    # Generated from the types by `cargo run --example openapi`; do not edit below.
    AnimationCurveCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        amplitude:
          type: number
          description: "`animation_curve`, `elastic`: the amplitude, >= 0 (default\n0.8; below the change, or 0, the oscillation is scaled down)."
          minimum: 0
        back:
          type: number
          description: "`animation_curve`, `back`: the overshoot (default 1.70158)."
        easing:
          $ref: "#/components/schemas/KeyEasing"
          description: "`animation_curve`, Penner interpolations: which end eases."
        fov:
          type: number
          description: Vertical field of view, degrees.
        handle_type:
          $ref: "#/components/schemas/KeyHandleType"
          description: "`animation_curve`: the type of both handles (default auto_clamped)."
        interpolation:
          $ref: "#/components/schemas/KeyInterpolation"
          description: "`animation_curve`: how the segment leaving this key moves."
        left_handle:
          $ref: "#/components/schemas/KeyHandle"
          description: "`animation_curve`: the handle before the key, `{t, value}`\n(needed when free or aligned; recomputed otherwise)."
        left_handle_type:
          $ref: "#/components/schemas/KeyHandleType"
          description: "`animation_curve`: the left handle's type (over handle_type)."
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        period:
          type: number
          description: "`animation_curve`, `elastic`: the period in time units, >= 0\n(default 4.1; 0 is 0.3 of the segment, 0.45 in-out)."
          minimum: 0
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        right_handle:
          $ref: "#/components/schemas/KeyHandle"
          description: "`animation_curve`: the handle after the key, `{t, value}`."
        right_handle_type:
          $ref: "#/components/schemas/KeyHandleType"
          description: "`animation_curve`: the right handle's type (over handle_type)."
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    AnimationCurveCameraRequest:
      title: CameraRequest with position_method animation_curve
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/AnimationCurveCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        position_method:
          const: animation_curve
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    AnimationCurveCoefficientsRequest:
      title: CoefficientsRequest with method animation_curve
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/AnimationCurveKeyframe"
          minItems: 1
        method:
          const: animation_curve
        params:
          $ref: "#/components/schemas/NoParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    AnimationCurveCurveTrack:
      title: CurveTrack with method animation_curve
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/AnimationCurveKeyframe"
          minItems: 1
        method:
          const: animation_curve
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    AnimationCurveFitRequest:
      title: FitRequest with method animation_curve
      type: object
      required: [method, points]
      properties:
        corners:
          $ref: "#/components/schemas/Corners"
          description: "hermite and composite_bezier fitted by distance (the shape of a\nstroke): where the points turn by more than this within a short\nstretch, a key breaks its tangent. Absent: no broken tangents."
        error:
          $ref: "#/components/schemas/ErrorMeasure"
          description: "How a point's error is measured (default at_time with t, distance\nwithout)."
        max_keys:
          type: integer
          description: "The most keys the answer may have, >= 2 (with tolerance: a fit that\nneeds more answers with these many and `tolerance_met: false`)."
          minimum: 2
        method:
          const: animation_curve
        parameterize:
          $ref: "#/components/schemas/Parameterize"
          description: "Points without t: how t is assigned over [0, 1] (not with t)."
        params:
          $ref: "#/components/schemas/NoParams"
        points:
          type: array
          description: "2 or more points of one dimension (1 to 4), at most the keyframe limit."
          items:
            $ref: "#/components/schemas/FitPoint"
          minItems: 2
        smoothing:
          $ref: "#/components/schemas/Smoothing"
          description: "For noisy points (5 or more): the keys are fitted to the cubic\nsmoothing spline of the points (each coordinate in t), within\n`tolerance` of it; the errors are reported against both."
        tolerance:
          type: number
          description: "The largest error allowed at any point, > 0, in the values' units."
          exclusiveMinimum: 0
      additionalProperties: false
    AnimationCurveKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        amplitude:
          type: number
          description: "`animation_curve`, `elastic`: the amplitude, >= 0 (default\n0.8; below the change, or 0, the oscillation is scaled down)."
          minimum: 0
        back:
          type: number
          description: "`animation_curve`, `back`: the overshoot (default 1.70158)."
        easing:
          $ref: "#/components/schemas/KeyEasing"
          description: "`animation_curve`, Penner interpolations: which end eases."
        handle_type:
          $ref: "#/components/schemas/KeyHandleType"
          description: "`animation_curve`: the type of both handles (default auto_clamped)."
        interpolation:
          $ref: "#/components/schemas/KeyInterpolation"
          description: "`animation_curve`: how the segment leaving this key moves."
        left_handle:
          $ref: "#/components/schemas/KeyHandle"
          description: "`animation_curve`: the handle before the key, `{t, value}`\n(needed when free or aligned; recomputed otherwise)."
        left_handle_type:
          $ref: "#/components/schemas/KeyHandleType"
          description: "`animation_curve`: the left handle's type (over handle_type)."
        period:
          type: number
          description: "`animation_curve`, `elastic`: the period in time units, >= 0\n(default 4.1; 0 is 0.3 of the segment, 0.45 in-out)."
          minimum: 0
        right_handle:
          $ref: "#/components/schemas/KeyHandle"
          description: "`animation_curve`: the handle after the key, `{t, value}`."
        right_handle_type:
          $ref: "#/components/schemas/KeyHandleType"
          description: "`animation_curve`: the right handle's type (over handle_type)."
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    AnimationCurveQueryRequest:
      title: QueryRequest with method animation_curve
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/AnimationCurveKeyframe"
          minItems: 1
        method:
          const: animation_curve
        params:
          $ref: "#/components/schemas/NoParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    AnimationCurveSampleRequest:
      title: SampleRequest with method animation_curve
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/AnimationCurveKeyframe"
          minItems: 1
        method:
          const: animation_curve
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    AnimationRequest:
      type: object
      description: "Body of `POST /v1/animation`."
      required: [tracks]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 or 2, as `/v1/sample`'s, per curve track; a rotation track's\nare its world-frame angular velocity and acceleration (radians per\nsecond, and per second squared). Camera tracks carry none."
          default: 0
          maximum: 255
          minimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's animation name (default the clip's), its cameras'\n`znear`, `zfar` and `aspect_ratio`, and `bake` (every channel\nsampled at the clock); the nodes are named by the tracks (`node` is\nrefused)."
        name:
          type: string
          description: "The clip's name (default `animation`)."
          maxLength: 256
        samples:
          $ref: "#/components/schemas/Samples"
          description: "The one clock of every track: `{\"fps\": F}` (default 24, with an\noptional duration) from the earliest track start to the latest track\nend, `{\"count\": N}` or `{\"step\": h}` over that span, or `{\"t\": [..]}`\n(non-decreasing). The sample limit counts every track's samples."
        tracks:
          type: array
          description: "1 to 1000 tracks (a configurable limit), names unique."
          items:
            $ref: "#/components/schemas/Track"
          minItems: 1
      additionalProperties: false
    AnimationResponse:
      type: object
      description: "The answer of `POST /v1/animation` (`application/json`):\n`THREE.AnimationClip.parse` plays it as it is."
      required: [name, duration, count, tracks]
      properties:
        count:
          type: integer
          description: Samples per track.
          minimum: 0
        duration:
          type: number
          description: "The clock's last time (three.js's clip duration)."
        name:
          type: string
        tracks:
          type: array
          items:
            $ref: "#/components/schemas/ClipTrackResponse"
    AtLengthQuery:
      type: object
      description: "`at_length`: at these distances from the start."
      required: [s]
      properties:
        s:
          type: array
          description: "Distances along the curve (after any transform) from its start;\noutside `[0, length]` they are clamped to the ends."
          items:
            type: number
          minItems: 1
      additionalProperties: false
    AutoHandles:
      description: How missing handles are chosen.
      oneOf:
        - type: string
          const: smooth
          description: "C1, Catmull-Rom-like: dP/dt = (P_{i+1} - P_{i-1}) / (t_{i+1} - t_{i-1})."
        - type: string
          const: clamped
          description: "Per dimension: flat at local extrema, and elsewhere the smooth slope\nlimited so that both handles stay between the neighbouring keys'\nvalues: the control polygon, so the curve, never overshoots (the aim\nof Blender's auto-clamped handles, by a simpler rule: animation_curve\ncomputes Blender's own)."
    Basis:
      description: "`basis` of `/v1/coefficients`."
      oneOf:
        - type: string
          const: monomial
          description: Powers of the variable, highest first.
        - type: string
          const: bernstein
          description: Bezier control values P0..Pn in local u.
    BezierCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    BezierCameraRequest:
      title: CameraRequest with position_method bezier
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BezierCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/BezierParams"
        position_method:
          const: bezier
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    BezierCoefficientsRequest:
      title: CoefficientsRequest with method bezier
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BezierKeyframe"
          maxItems: 1024
          minItems: 2
        method:
          const: bezier
        params:
          $ref: "#/components/schemas/BezierParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    BezierCurveTrack:
      title: CurveTrack with method bezier
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BezierKeyframe"
          maxItems: 1024
          minItems: 2
        method:
          const: bezier
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/BezierParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    BezierKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [value]
      properties:
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    BezierParams:
      type: object
      description: "Params of `bezier`."
      properties:
        domain:
          type: array
          description: "The parameter range the curve is drawn over (default [0, 1])."
          items: false
          maxItems: 2
          minItems: 2
          prefixItems:
            - type: number
            - type: number
        split_at:
          type: number
          description: "Split the curve at this local parameter into two segments (their\ncontrol points from /v1/coefficients with basis bernstein)."
          exclusiveMaximum: 1
          exclusiveMinimum: 0
      additionalProperties: false
    BezierQueryRequest:
      title: QueryRequest with method bezier
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BezierKeyframe"
          maxItems: 1024
          minItems: 2
        method:
          const: bezier
        params:
          $ref: "#/components/schemas/BezierParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    BezierSampleRequest:
      title: SampleRequest with method bezier
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BezierKeyframe"
          maxItems: 1024
          minItems: 2
        method:
          const: bezier
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/BezierParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    BoundaryCondition:
      description: "The end conditions of the spline. (The slopes of `Clamped` are points\nhere; on the wire each is a number or one number per dimension.)"
      oneOf:
        - type: string
          const: not_a_knot
          description: The first two and the last two pieces are one cubic each.
        - type: string
          const: natural
          description: Zero second derivative at both ends.
        - type: string
          const: periodic
          description: C2 across the join of the last key to the first (which must repeat it).
        - type: object
          description: Given first derivatives (dP/dt) at the start and at the end.
          required: [clamped]
          properties:
            clamped:
              type: array
              maxItems: 2
              minItems: 2
              prefixItems:
                - $ref: "#/components/schemas/Vector"
                - $ref: "#/components/schemas/Vector"
          additionalProperties: false
    BoundsQuery:
      type: object
      description: "`bounds`: over the domain, or over `t`."
      properties:
        t:
          type: array
          description: "`[t0, t1]` inside the domain, `t0 <= t1` (default: the whole domain)."
          items: false
          maxItems: 2
          minItems: 2
          prefixItems:
            - type: number
            - type: number
      additionalProperties: false
    BsplineCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    BsplineCameraRequest:
      title: CameraRequest with position_method bspline
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BsplineCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/BsplineParams"
        position_method:
          const: bspline
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    BsplineCoefficientsRequest:
      title: CoefficientsRequest with method bspline
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BsplineKeyframe"
          minItems: 4
        method:
          const: bspline
        params:
          $ref: "#/components/schemas/BsplineParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    BsplineCurveTrack:
      title: CurveTrack with method bspline
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BsplineKeyframe"
          minItems: 4
        method:
          const: bspline
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/BsplineParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    BsplineFitParams:
      type: object
      description: "Params of a `bspline` fit: the degree only (the fit chooses clamped knots at the points' times, unweighted and open)."
      properties:
        degree:
          type: integer
          description: "Polynomial degree; needs degree + 1 control points."
          default: 3
          maximum: 10
          minimum: 1
      additionalProperties: false
    BsplineFitRequest:
      title: FitRequest with method bspline
      type: object
      required: [method, points]
      properties:
        error:
          $ref: "#/components/schemas/ErrorMeasure"
          description: "How a point's error is measured (default at_time with t, distance\nwithout)."
        max_keys:
          type: integer
          description: "The most keys the answer may have, >= 2 (with tolerance: a fit that\nneeds more answers with these many and `tolerance_met: false`)."
          minimum: 2
        method:
          const: bspline
        parameterize:
          $ref: "#/components/schemas/Parameterize"
          description: "Points without t: how t is assigned over [0, 1] (not with t)."
        params:
          $ref: "#/components/schemas/BsplineFitParams"
        points:
          type: array
          description: "2 or more points of one dimension (1 to 4), at most the keyframe limit."
          items:
            $ref: "#/components/schemas/FitPoint"
          minItems: 2
        smoothing:
          $ref: "#/components/schemas/Smoothing"
          description: "For noisy points (5 or more): the keys are fitted to the cubic\nsmoothing spline of the points (each coordinate in t), within\n`tolerance` of it; the errors are reported against both."
        tolerance:
          type: number
          description: "The largest error allowed at any point, > 0, in the values' units."
          exclusiveMinimum: 0
      additionalProperties: false
    BsplineKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [value]
      properties:
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    BsplineParams:
      type: object
      description: "Params of `bspline`."
      properties:
        closed:
          type: boolean
          description: "Periodic: the control polygon wraps around (uniform knots). As for\nevery closed curve, the keys go once around and end where they\nstarted; the repeated point is dropped before the polygon wraps."
          default: false
        degree:
          type: integer
          description: "Polynomial degree; needs degree + 1 control points."
          default: 3
          maximum: 10
          minimum: 1
        domain:
          type: array
          description: "The parameter range the knot domain maps onto (default [0, 1]; with\nexplicit knots, their own [knots[degree], knots[n]])."
          items: false
          maxItems: 2
          minItems: 2
          prefixItems:
            - type: number
            - type: number
        knots:
          $ref: "#/components/schemas/Knots"
          description: "The knot vector (default \"clamped\"; not with closed)."
          default: clamped
        weights:
          type: array
          description: "One positive weight per control point: a rational (NURBS) curve."
          items:
            type: number
            exclusiveMinimum: 0
      additionalProperties: false
    BsplineQueryRequest:
      title: QueryRequest with method bspline
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BsplineKeyframe"
          minItems: 4
        method:
          const: bspline
        params:
          $ref: "#/components/schemas/BsplineParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    BsplineSampleRequest:
      title: SampleRequest with method bspline
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/BsplineKeyframe"
          minItems: 4
        method:
          const: bspline
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/BsplineParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    CameraOrientation:
      description: "`orientation` of `/v1/camera-path`: how the camera is aimed."
      oneOf:
        - type: string
          const: slerp
          description: "Spherical linear interpolation of the keys' orientations (C0)."
        - type: string
          const: squad
          description: "Shoemake's squad of the keys' orientations (C1 in t)."
        - type: string
          const: follow
          description: "Along the direction of travel, up carried by a rotation-minimizing\nframe seeded by `up`; keys carry no orientation or look_at. At rest,\nthe limit of the direction of travel (in a pause, the one it had)."
        - type: string
          const: target
          description: "At the keys' `look_at` points, interpolated as a curve of their own."
    CameraRequest:
      description: "Body of `POST /v1/camera-path`."
      oneOf:
        - $ref: "#/components/schemas/StepCameraRequest"
        - $ref: "#/components/schemas/LinearCameraRequest"
        - $ref: "#/components/schemas/LagrangeCameraRequest"
        - $ref: "#/components/schemas/HermiteCameraRequest"
        - $ref: "#/components/schemas/QuadraticSplineCameraRequest"
        - $ref: "#/components/schemas/CubicSplineCameraRequest"
        - $ref: "#/components/schemas/MonotoneCubicCameraRequest"
        - $ref: "#/components/schemas/CatmullRomCameraRequest"
        - $ref: "#/components/schemas/KochanekBartelsCameraRequest"
        - $ref: "#/components/schemas/BezierCameraRequest"
        - $ref: "#/components/schemas/CompositeBezierCameraRequest"
        - $ref: "#/components/schemas/BsplineCameraRequest"
        - $ref: "#/components/schemas/AnimationCurveCameraRequest"
    CameraTrack:
      type: object
      description: "A camera track: a `/v1/camera-path` request without `fps` or\n`duration`, sampled on the animation's clock; it gives the tracks\n`NAME.position`, `NAME.quaternion` and `NAME.fov`."
      required: [name, camera]
      properties:
        camera:
          $ref: "#/components/schemas/CameraTrackCamera"
        name:
          type: string
          description: "The camera object's name (no `.`)."
      additionalProperties: false
    CameraTrackCamera:
      description: "A /v1/camera-path request without fps, duration, gltf, easing or arc_length: its frames fall on the animation's clock."
      allOf:
        - $ref: "#/components/schemas/CameraRequest"
    CatmullRomCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    CatmullRomCameraRequest:
      title: CameraRequest with position_method catmull_rom
      type: object
      required: [keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CatmullRomCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/CatmullRomParams"
        position_method:
          const: catmull_rom
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    CatmullRomCoefficientsRequest:
      title: CoefficientsRequest with method catmull_rom
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CatmullRomKeyframe"
          minItems: 2
        method:
          const: catmull_rom
        params:
          $ref: "#/components/schemas/CatmullRomParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    CatmullRomCurveTrack:
      title: CurveTrack with method catmull_rom
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CatmullRomKeyframe"
          minItems: 2
        method:
          const: catmull_rom
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/CatmullRomParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    CatmullRomEnds:
      description: How the open ends get their outer neighbours.
      oneOf:
        - type: string
          const: reflect
          description: "Phantom points `P_{-1} = 2 P_0 - P_1`, `P_n = 2 P_{n-1} - P_{n-2}`."
        - type: string
          const: clamp
          description: Phantom points equal to the end points.
    CatmullRomFitRequest:
      title: FitRequest with method catmull_rom
      type: object
      required: [method, points]
      properties:
        error:
          $ref: "#/components/schemas/ErrorMeasure"
          description: "How a point's error is measured (default at_time with t, distance\nwithout)."
        max_keys:
          type: integer
          description: "The most keys the answer may have, >= 2 (with tolerance: a fit that\nneeds more answers with these many and `tolerance_met: false`)."
          minimum: 2
        method:
          const: catmull_rom
        parameterize:
          $ref: "#/components/schemas/Parameterize"
          description: "Points without t: how t is assigned over [0, 1] (not with t)."
        params:
          $ref: "#/components/schemas/CatmullRomParams"
        points:
          type: array
          description: "2 or more points of one dimension (1 to 4), at most the keyframe limit."
          items:
            $ref: "#/components/schemas/FitPoint"
          minItems: 2
        smoothing:
          $ref: "#/components/schemas/Smoothing"
          description: "For noisy points (5 or more): the keys are fitted to the cubic\nsmoothing spline of the points (each coordinate in t), within\n`tolerance` of it; the errors are reported against both."
        tolerance:
          type: number
          description: "The largest error allowed at any point, > 0, in the values' units."
          exclusiveMinimum: 0
      additionalProperties: false
    CatmullRomKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    CatmullRomParams:
      type: object
      description: "Params of `catmull_rom`."
      properties:
        alpha:
          type: number
          description: "Absent: knots at the keyframe times (C1 in t). A number: knots spaced\n|P[i+1] - P[i]|^alpha (0 uniform, 0.5 centripetal, 1 chordal), each\nsegment re-timed onto its keys' times."
          maximum: 1
          minimum: 0
        closed:
          type: boolean
          description: "The last key repeats the first; the curve is C1 across the join."
          default: false
        ends:
          $ref: "#/components/schemas/CatmullRomEnds"
          description: The phantom points beyond the open ends.
          default: reflect
        tension:
          type: number
          description: Scales every tangent by (1 - tension).
          default: 0.0
          maximum: 1
          minimum: 0
        timing:
          $ref: "#/components/schemas/Timing"
          description: "With alpha, how each segment runs in time: `keys` (default in\n/v1/sample; three.js's) linear on its keys' times, the speed jumping\nat keys; `smooth` (default in /v1/camera-path) warped by a monotone\ncubic so that the velocity is continuous at every key, the shape and\nthe key times unchanged (pieces of degree 9). Without alpha the\ncurve is C1 in time already and both are the same."
      additionalProperties: false
    CatmullRomQueryRequest:
      title: QueryRequest with method catmull_rom
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CatmullRomKeyframe"
          minItems: 2
        method:
          const: catmull_rom
        params:
          $ref: "#/components/schemas/CatmullRomParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    CatmullRomSampleRequest:
      title: SampleRequest with method catmull_rom
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CatmullRomKeyframe"
          minItems: 2
        method:
          const: catmull_rom
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/CatmullRomParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    ClipTrackResponse:
      type: object
      description: "One track of the answer (documentation of the JSON written by hand in\nthe HTTP face, for the OpenAPI document)."
      required: [name, type, dimension, times, values]
      properties:
        type:
          $ref: "#/components/schemas/TrackType"
        derivatives:
          type: array
          description: "With `derivatives` >= 1 (not on camera tracks): `count * dimension`\nnumbers (a rotation's: 3 per sample, its angular velocity)."
          items:
            type: number
        dimension:
          type: integer
          minimum: 0
        name:
          type: string
        second_derivatives:
          type: array
          description: "With `derivatives` 2, likewise."
          items:
            type: number
        t:
          type: array
          description: "A curve track retimed by arc length or an easing: the curve\nparameter each clock time maps to (its derivatives are with respect\nto it, as `/v1/sample`'s are)."
          items:
            type: number
        times:
          type: array
          description: "The clock's times."
          items:
            type: number
        values:
          type: array
          description: "`count * dimension` numbers, sample after sample."
          items:
            type: number
    CoefficientsRequest:
      description: "Body of `POST /v1/coefficients`."
      discriminator:
        mapping:
          animation_curve: "#/components/schemas/AnimationCurveCoefficientsRequest"
          bezier: "#/components/schemas/BezierCoefficientsRequest"
          bspline: "#/components/schemas/BsplineCoefficientsRequest"
          catmull_rom: "#/components/schemas/CatmullRomCoefficientsRequest"
          composite_bezier: "#/components/schemas/CompositeBezierCoefficientsRequest"
          cubic_spline: "#/components/schemas/CubicSplineCoefficientsRequest"
          hermite: "#/components/schemas/HermiteCoefficientsRequest"
          kochanek_bartels: "#/components/schemas/KochanekBartelsCoefficientsRequest"
          lagrange: "#/components/schemas/LagrangeCoefficientsRequest"
          linear: "#/components/schemas/LinearCoefficientsRequest"
          monotone_cubic: "#/components/schemas/MonotoneCubicCoefficientsRequest"
          quadratic_spline: "#/components/schemas/QuadraticSplineCoefficientsRequest"
          step: "#/components/schemas/StepCoefficientsRequest"
        propertyName: method
      oneOf:
        - $ref: "#/components/schemas/StepCoefficientsRequest"
        - $ref: "#/components/schemas/LinearCoefficientsRequest"
        - $ref: "#/components/schemas/LagrangeCoefficientsRequest"
        - $ref: "#/components/schemas/HermiteCoefficientsRequest"
        - $ref: "#/components/schemas/QuadraticSplineCoefficientsRequest"
        - $ref: "#/components/schemas/CubicSplineCoefficientsRequest"
        - $ref: "#/components/schemas/MonotoneCubicCoefficientsRequest"
        - $ref: "#/components/schemas/CatmullRomCoefficientsRequest"
        - $ref: "#/components/schemas/KochanekBartelsCoefficientsRequest"
        - $ref: "#/components/schemas/BezierCoefficientsRequest"
        - $ref: "#/components/schemas/CompositeBezierCoefficientsRequest"
        - $ref: "#/components/schemas/BsplineCoefficientsRequest"
        - $ref: "#/components/schemas/AnimationCurveCoefficientsRequest"
    CompositeBezierCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        in_handle:
          $ref: "#/components/schemas/Vector"
          description: The absolute position of the handle before the key (Blender / SVG style).
        in_tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt arriving at the key, where the tangent breaks.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        out_handle:
          $ref: "#/components/schemas/Vector"
          description: The absolute position of the handle after the key.
        out_tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt leaving the key, where the tangent breaks.
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
        tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt at the key, arriving and leaving (a number applies to every dimension).
      additionalProperties: false
    CompositeBezierCameraRequest:
      title: CameraRequest with position_method composite_bezier
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CompositeBezierCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/CompositeBezierParams"
        position_method:
          const: composite_bezier
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    CompositeBezierCoefficientsRequest:
      title: CoefficientsRequest with method composite_bezier
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CompositeBezierKeyframe"
          minItems: 2
        method:
          const: composite_bezier
        params:
          $ref: "#/components/schemas/CompositeBezierParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    CompositeBezierCurveTrack:
      title: CurveTrack with method composite_bezier
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CompositeBezierKeyframe"
          minItems: 2
        method:
          const: composite_bezier
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/CompositeBezierParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    CompositeBezierFitRequest:
      title: FitRequest with method composite_bezier
      type: object
      required: [method, points]
      properties:
        corners:
          $ref: "#/components/schemas/Corners"
          description: "hermite and composite_bezier fitted by distance (the shape of a\nstroke): where the points turn by more than this within a short\nstretch, a key breaks its tangent. Absent: no broken tangents."
        error:
          $ref: "#/components/schemas/ErrorMeasure"
          description: "How a point's error is measured (default at_time with t, distance\nwithout)."
        max_keys:
          type: integer
          description: "The most keys the answer may have, >= 2 (with tolerance: a fit that\nneeds more answers with these many and `tolerance_met: false`)."
          minimum: 2
        method:
          const: composite_bezier
        parameterize:
          $ref: "#/components/schemas/Parameterize"
          description: "Points without t: how t is assigned over [0, 1] (not with t)."
        params:
          $ref: "#/components/schemas/CompositeBezierParams"
        points:
          type: array
          description: "2 or more points of one dimension (1 to 4), at most the keyframe limit."
          items:
            $ref: "#/components/schemas/FitPoint"
          minItems: 2
        smoothing:
          $ref: "#/components/schemas/Smoothing"
          description: "For noisy points (5 or more): the keys are fitted to the cubic\nsmoothing spline of the points (each coordinate in t), within\n`tolerance` of it; the errors are reported against both."
        tolerance:
          type: number
          description: "The largest error allowed at any point, > 0, in the values' units."
          exclusiveMinimum: 0
      additionalProperties: false
    CompositeBezierKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        in_handle:
          $ref: "#/components/schemas/Vector"
          description: The absolute position of the handle before the key (Blender / SVG style).
        in_tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt arriving at the key, where the tangent breaks.
        out_handle:
          $ref: "#/components/schemas/Vector"
          description: The absolute position of the handle after the key.
        out_tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt leaving the key, where the tangent breaks.
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt at the key, arriving and leaving (a number applies to every dimension).
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    CompositeBezierParams:
      type: object
      description: "Params of `composite_bezier`."
      properties:
        auto:
          $ref: "#/components/schemas/AutoHandles"
          description: How the handles a key does not give are chosen.
          default: smooth
      additionalProperties: false
    CompositeBezierQueryRequest:
      title: QueryRequest with method composite_bezier
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CompositeBezierKeyframe"
          minItems: 2
        method:
          const: composite_bezier
        params:
          $ref: "#/components/schemas/CompositeBezierParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    CompositeBezierSampleRequest:
      title: SampleRequest with method composite_bezier
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CompositeBezierKeyframe"
          minItems: 2
        method:
          const: composite_bezier
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/CompositeBezierParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    Corners:
      type: object
      description: "`corners`: the turn that makes a corner."
      required: [angle]
      properties:
        angle:
          type: number
          description: "Degrees, in (0, 180): a turn sharper than this within the stretch\nof twice the tolerance (1% of the points' extent without one)."
          exclusiveMaximum: 180
          exclusiveMinimum: 0
      additionalProperties: false
    CubicSplineCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    CubicSplineCameraRequest:
      title: CameraRequest with position_method cubic_spline
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CubicSplineCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/CubicSplineParams"
        position_method:
          const: cubic_spline
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    CubicSplineCoefficientsRequest:
      title: CoefficientsRequest with method cubic_spline
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CubicSplineKeyframe"
          minItems: 2
        method:
          const: cubic_spline
        params:
          $ref: "#/components/schemas/CubicSplineParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    CubicSplineCurveTrack:
      title: CurveTrack with method cubic_spline
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CubicSplineKeyframe"
          minItems: 2
        method:
          const: cubic_spline
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/CubicSplineParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    CubicSplineFitRequest:
      title: FitRequest with method cubic_spline
      type: object
      required: [method, points]
      properties:
        error:
          $ref: "#/components/schemas/ErrorMeasure"
          description: "How a point's error is measured (default at_time with t, distance\nwithout)."
        max_keys:
          type: integer
          description: "The most keys the answer may have, >= 2 (with tolerance: a fit that\nneeds more answers with these many and `tolerance_met: false`)."
          minimum: 2
        method:
          const: cubic_spline
        parameterize:
          $ref: "#/components/schemas/Parameterize"
          description: "Points without t: how t is assigned over [0, 1] (not with t)."
        params:
          $ref: "#/components/schemas/CubicSplineParams"
        points:
          type: array
          description: "2 or more points of one dimension (1 to 4), at most the keyframe limit."
          items:
            $ref: "#/components/schemas/FitPoint"
          minItems: 2
        smoothing:
          $ref: "#/components/schemas/Smoothing"
          description: "For noisy points (5 or more): the keys are fitted to the cubic\nsmoothing spline of the points (each coordinate in t), within\n`tolerance` of it; the errors are reported against both."
        tolerance:
          type: number
          description: "The largest error allowed at any point, > 0, in the values' units."
          exclusiveMinimum: 0
      additionalProperties: false
    CubicSplineKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    CubicSplineParams:
      type: object
      description: "Params of `cubic_spline`."
      properties:
        bc:
          $ref: "#/components/schemas/BoundaryCondition"
          description: "End conditions: `periodic` needs the last value to repeat the first;\n`{\"clamped\": [s0, s1]}` gives dP/dt at both ends."
          default: not_a_knot
      additionalProperties: false
    CubicSplineQueryRequest:
      title: QueryRequest with method cubic_spline
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CubicSplineKeyframe"
          minItems: 2
        method:
          const: cubic_spline
        params:
          $ref: "#/components/schemas/CubicSplineParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    CubicSplineSampleRequest:
      title: SampleRequest with method cubic_spline
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/CubicSplineKeyframe"
          minItems: 2
        method:
          const: cubic_spline
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/CubicSplineParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    CurveTrack:
      description: "A curve track of `POST /v1/animation`: a `/v1/sample` curve without\nsamples, sampled on the animation's clock."
      discriminator:
        mapping:
          animation_curve: "#/components/schemas/AnimationCurveCurveTrack"
          bezier: "#/components/schemas/BezierCurveTrack"
          bspline: "#/components/schemas/BsplineCurveTrack"
          catmull_rom: "#/components/schemas/CatmullRomCurveTrack"
          composite_bezier: "#/components/schemas/CompositeBezierCurveTrack"
          cubic_spline: "#/components/schemas/CubicSplineCurveTrack"
          hermite: "#/components/schemas/HermiteCurveTrack"
          kochanek_bartels: "#/components/schemas/KochanekBartelsCurveTrack"
          lagrange: "#/components/schemas/LagrangeCurveTrack"
          linear: "#/components/schemas/LinearCurveTrack"
          monotone_cubic: "#/components/schemas/MonotoneCubicCurveTrack"
          quadratic_spline: "#/components/schemas/QuadraticSplineCurveTrack"
          step: "#/components/schemas/StepCurveTrack"
        propertyName: method
      oneOf:
        - $ref: "#/components/schemas/StepCurveTrack"
        - $ref: "#/components/schemas/LinearCurveTrack"
        - $ref: "#/components/schemas/LagrangeCurveTrack"
        - $ref: "#/components/schemas/HermiteCurveTrack"
        - $ref: "#/components/schemas/QuadraticSplineCurveTrack"
        - $ref: "#/components/schemas/CubicSplineCurveTrack"
        - $ref: "#/components/schemas/MonotoneCubicCurveTrack"
        - $ref: "#/components/schemas/CatmullRomCurveTrack"
        - $ref: "#/components/schemas/KochanekBartelsCurveTrack"
        - $ref: "#/components/schemas/BezierCurveTrack"
        - $ref: "#/components/schemas/CompositeBezierCurveTrack"
        - $ref: "#/components/schemas/BsplineCurveTrack"
        - $ref: "#/components/schemas/AnimationCurveCurveTrack"
    Easing:
      description: "A timing curve on [0, 1]: a Penner name (Penner: back s = 1.70158, x1.525 in-out; bounce 7.5625 / 2.75; elastic period 0.3), CSS cubic-bezier(x1, y1, x2, y2) with x1, x2 in [0, 1] (x is time, solved for y), or CSS steps() with each jump position. An unknown name or shape is a 400."
      oneOf:
        - type: string
          enum: [linear, ease_in_quad, ease_out_quad, ease_in_out_quad, ease_in_cubic, ease_out_cubic, ease_in_out_cubic, ease_in_quart, ease_out_quart, ease_in_out_quart, ease_in_quint, ease_out_quint, ease_in_out_quint, ease_in_sine, ease_out_sine, ease_in_out_sine, ease_in_expo, ease_out_expo, ease_in_out_expo, ease_in_circ, ease_out_circ, ease_in_out_circ, ease_in_back, ease_out_back, ease_in_out_back, ease_in_elastic, ease_out_elastic, ease_in_out_elastic, ease_in_bounce, ease_out_bounce, ease_in_out_bounce, ease, ease-in, ease-out, ease-in-out, step-start, step-end]
        - type: object
          required: [cubic_bezier]
          properties:
            cubic_bezier:
              type: array
              items: false
              maxItems: 4
              minItems: 4
              prefixItems:
                - type: number
                  maximum: 1
                  minimum: 0
                - type: number
                - type: number
                  maximum: 1
                  minimum: 0
                - type: number
          additionalProperties: false
        - type: object
          required: [steps]
          properties:
            steps:
              type: object
              required: [count]
              properties:
                count:
                  type: integer
                  description: At least 2 with position none.
                  maximum: 4294967295
                  minimum: 1
                position:
                  type: string
                  enum: [end, start, none, both]
                  default: end
              additionalProperties: false
          additionalProperties: false
    EasingRequest:
      type: object
      description: "Body of `POST /v1/easing`."
      required: [easing]
      properties:
        count:
          type: integer
          description: "Points evenly spaced on [0, 1] (default 100)."
          minimum: 2
        easing:
          $ref: "#/components/schemas/Easing"
      additionalProperties: false
    ErrorMeasure:
      description: "How one point's error is measured."
      oneOf:
        - type: string
          const: at_time
          description: "`|C(t_i) - P_i|`: the curve is where the recording was when it was\nthere (the default when the points have t)."
        - type: string
          const: distance
          description: "The distance from `P_i` to the nearest point of the curve, the shape\nalone (the default without t)."
    Euler:
      type: object
      description: "Euler angles in radians about intrinsic axes, three.js's `Euler`."
      required: [angles]
      properties:
        angles:
          type: array
          description: "`[x, y, z]`, radians."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        order:
          type: string
          enum: [XYZ, YXZ, ZXY, ZYX, YZX, XZY]
          description: "`XYZ` (default), `YXZ`, `ZXY`, `ZYX`, `YZX` or `XZY`."
      additionalProperties: false
    Extrapolate:
      description: "What to do with a parameter outside the curve's domain."
      oneOf:
        - type: string
          const: clamp
          description: "Hold the end value; derivatives are 0."
        - type: string
          const: extend
          description: Continue the end polynomial pieces.
        - type: string
          const: periodic
          description: Wrap the parameter into the domain (a looping animation).
        - type: string
          const: error
          description: Refuse the sample.
    ExtremaQuery:
      type: object
      description: "`extrema`: no options."
      additionalProperties: false
    FitMethod:
      type: string
      enum: [linear, hermite, cubic_spline, catmull_rom, composite_bezier, bspline, animation_curve]
      description: "A method whose keys /v1/fit fits (GET /v1/methods marks them `fits`)."
    FitPoint:
      type: object
      description: "One recorded point: a value, and its time when the recording has times."
      required: [value]
      properties:
        t:
          type: number
          description: "When the point was recorded: on every point (strictly increasing) or\non none (then `parameterize` assigns t over [0, 1])."
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    FitRequest:
      description: "Body of `POST /v1/fit`."
      discriminator:
        mapping:
          animation_curve: "#/components/schemas/AnimationCurveFitRequest"
          bspline: "#/components/schemas/BsplineFitRequest"
          catmull_rom: "#/components/schemas/CatmullRomFitRequest"
          composite_bezier: "#/components/schemas/CompositeBezierFitRequest"
          cubic_spline: "#/components/schemas/CubicSplineFitRequest"
          hermite: "#/components/schemas/HermiteFitRequest"
          linear: "#/components/schemas/LinearFitRequest"
        propertyName: method
      oneOf:
        - $ref: "#/components/schemas/LinearFitRequest"
        - $ref: "#/components/schemas/HermiteFitRequest"
        - $ref: "#/components/schemas/CubicSplineFitRequest"
        - $ref: "#/components/schemas/CatmullRomFitRequest"
        - $ref: "#/components/schemas/CompositeBezierFitRequest"
        - $ref: "#/components/schemas/BsplineFitRequest"
        - $ref: "#/components/schemas/AnimationCurveFitRequest"
    FovInterpolation:
      description: "`fov_interpolation` of `/v1/camera-path`."
      oneOf:
        - type: string
          const: linear
          description: Straight between keys.
        - type: string
          const: position
          description: "By the position's method."
    GltfOptions:
      type: object
      description: "How a glTF answer (`Accept: model/gltf+json` or `model/gltf-binary`) is\nmade. The curve animates one node: a `translation` channel (and on\n`/v1/camera-path` a `rotation` channel, a perspective camera and its\n`yfov` through `KHR_animation_pointer`)."
      properties:
        animation:
          type: string
          description: "The animation's name (default `inbetween`)."
          maxLength: 256
        aspect_ratio:
          type: number
          description: "Camera paths: the perspective camera's aspect ratio (width / height;\nabsent: the viewport's)."
          exclusiveMinimum: 0
        bake:
          type: boolean
          description: "Bake every channel at the samples (`LINEAR`), even where an exact\nsampler exists: for importers that ignore `CUBICSPLINE` tangents\n(Blender 3.4's)."
          default: false
        node:
          type: string
          description: "The node's name (default `curve`, or `camera` for a camera path)."
          maxLength: 256
        zfar:
          type: number
          description: "Camera paths: the far plane distance, > znear (absent: infinite)."
          exclusiveMinimum: 0
        znear:
          type: number
          description: "Camera paths: the near plane distance (default 0.1)."
          exclusiveMinimum: 0
      additionalProperties: false
    HermiteCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        in_tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt arriving at the key, where the tangent breaks.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        out_tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt leaving the key, where the tangent breaks.
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
        tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt at the key, arriving and leaving (a number applies to every dimension).
      additionalProperties: false
      oneOf:
        - type: object
          required: [tangent]
          properties:
            in_tangent: false
            out_tangent: false
            tangent:
              $ref: "#/components/schemas/Vector"
              description: dP/dt at the key, arriving and leaving (a number applies to every dimension).
        - type: object
          required: [out_tangent]
          properties:
            out_tangent:
              $ref: "#/components/schemas/Vector"
              description: dP/dt leaving the key, where the tangent breaks.
            tangent: false
        - type: object
          required: [in_tangent]
          properties:
            in_tangent:
              $ref: "#/components/schemas/Vector"
              description: dP/dt arriving at the key, where the tangent breaks.
            out_tangent: false
            tangent: false
    HermiteCameraRequest:
      title: CameraRequest with position_method hermite
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/HermiteCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        position_method:
          const: hermite
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    HermiteCoefficientsRequest:
      title: CoefficientsRequest with method hermite
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/HermiteKeyframe"
          minItems: 2
        method:
          const: hermite
        params:
          $ref: "#/components/schemas/NoParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    HermiteCurveTrack:
      title: CurveTrack with method hermite
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/HermiteKeyframe"
          minItems: 2
        method:
          const: hermite
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    HermiteFitRequest:
      title: FitRequest with method hermite
      type: object
      required: [method, points]
      properties:
        corners:
          $ref: "#/components/schemas/Corners"
          description: "hermite and composite_bezier fitted by distance (the shape of a\nstroke): where the points turn by more than this within a short\nstretch, a key breaks its tangent. Absent: no broken tangents."
        error:
          $ref: "#/components/schemas/ErrorMeasure"
          description: "How a point's error is measured (default at_time with t, distance\nwithout)."
        max_keys:
          type: integer
          description: "The most keys the answer may have, >= 2 (with tolerance: a fit that\nneeds more answers with these many and `tolerance_met: false`)."
          minimum: 2
        method:
          const: hermite
        parameterize:
          $ref: "#/components/schemas/Parameterize"
          description: "Points without t: how t is assigned over [0, 1] (not with t)."
        params:
          $ref: "#/components/schemas/NoParams"
        points:
          type: array
          description: "2 or more points of one dimension (1 to 4), at most the keyframe limit."
          items:
            $ref: "#/components/schemas/FitPoint"
          minItems: 2
        smoothing:
          $ref: "#/components/schemas/Smoothing"
          description: "For noisy points (5 or more): the keys are fitted to the cubic\nsmoothing spline of the points (each coordinate in t), within\n`tolerance` of it; the errors are reported against both."
        tolerance:
          type: number
          description: "The largest error allowed at any point, > 0, in the values' units."
          exclusiveMinimum: 0
      additionalProperties: false
    HermiteKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        in_tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt arriving at the key, where the tangent breaks.
        out_tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt leaving the key, where the tangent breaks.
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        tangent:
          $ref: "#/components/schemas/Vector"
          description: dP/dt at the key, arriving and leaving (a number applies to every dimension).
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
      oneOf:
        - type: object
          required: [tangent]
          properties:
            in_tangent: false
            out_tangent: false
            tangent:
              $ref: "#/components/schemas/Vector"
              description: dP/dt at the key, arriving and leaving (a number applies to every dimension).
        - type: object
          required: [out_tangent]
          properties:
            out_tangent:
              $ref: "#/components/schemas/Vector"
              description: dP/dt leaving the key, where the tangent breaks.
            tangent: false
        - type: object
          required: [in_tangent]
          properties:
            in_tangent:
              $ref: "#/components/schemas/Vector"
              description: dP/dt arriving at the key, where the tangent breaks.
            out_tangent: false
            tangent: false
    HermiteQueryRequest:
      title: QueryRequest with method hermite
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/HermiteKeyframe"
          minItems: 2
        method:
          const: hermite
        params:
          $ref: "#/components/schemas/NoParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    HermiteSampleRequest:
      title: SampleRequest with method hermite
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/HermiteKeyframe"
          minItems: 2
        method:
          const: hermite
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    HullQuery:
      type: object
      description: "`hull`: no options."
      additionalProperties: false
    KeyEasing:
      type: string
      enum: [auto, in, out, in_out]
      description: "Which end a Penner easing eases: `auto` is Blender's choice (out for\nback, bounce and elastic, in for the others)."
    KeyHandle:
      type: object
      description: "A handle in (time, value) space: absolute time, one value per dimension."
      required: [t, value]
      properties:
        t:
          type: number
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    KeyHandleType:
      description: "How a handle is made (Blender's handle types)."
      oneOf:
        - type: string
          const: free
          description: As given.
        - type: string
          const: aligned
          description: As given in length, turned opposite the other handle.
        - type: string
          const: vector
          description: A third of the way to the neighbouring key.
        - type: string
          const: auto
          description: "Blender's automatic handle."
        - type: string
          const: auto_clamped
          description: "Automatic, flat at extremes, never past a neighbouring key's value."
    KeyInterpolation:
      description: "How the segment that leaves the key moves (after the last key: how the\ncurve extends under `extrapolate: \"extend\"`). Default `bezier`."
      oneOf:
        - type: string
          enum: [sine, quad, cubic, quart, quint, expo, circ, back, bounce, elastic]
        - type: string
          const: constant
          description: "Hold the key's value until the next key."
        - type: string
          const: linear
          description: Straight to the next key.
        - type: string
          const: bezier
          description: "A cubic Bezier in (time, value) through the key's right handle and\nthe next key's left handle."
        - type: object
          description: "CSS `cubic-bezier(x1, y1, x2, y2)` on the segment's progress; x1 and\nx2 in [0, 1]."
          required: [cubic_bezier]
          properties:
            cubic_bezier:
              type: array
              items: false
              maxItems: 4
              minItems: 4
              prefixItems:
                - type: number
                  maximum: 1
                  minimum: 0
                - type: number
                - type: number
                  maximum: 1
                  minimum: 0
                - type: number
          additionalProperties: false
        - type: object
          description: "CSS `steps(count, position)` on the segment's progress."
          required: [steps]
          properties:
            steps:
              $ref: "#/components/schemas/KeySteps"
          additionalProperties: false
    KeySteps:
      type: object
      description: "CSS `steps()`: `count` levels, jumping at `position`."
      required: [count]
      properties:
        count:
          type: integer
          description: At least 1 (2 with position none).
          maximum: 4294967295
          minimum: 1
        position:
          $ref: "#/components/schemas/StepPosition"
      additionalProperties: false
    KnotRule:
      description: "A named knot vector: clamped or uniform."
      oneOf:
        - type: string
          const: clamped
          description: "p + 1 equal knots at each end: the curve starts and ends at the end points."
        - type: string
          const: uniform
          description: "Evenly spaced knots; the curve lives on their inner span."
    Knots:
      description: "`params.knots`: a named rule or the full knot vector."
      anyOf:
        - $ref: "#/components/schemas/KnotRule"
        - type: array
          description: n + degree + 1 non-decreasing numbers, none repeated more than degree + 1 times.
          items:
            type: number
    KochanekBartelsCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
        tcb:
          type: array
          description: "This key's `[tension, continuity, bias]`, each in [-1, 1]."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    KochanekBartelsCameraRequest:
      title: CameraRequest with position_method kochanek_bartels
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/KochanekBartelsCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/KochanekBartelsParams"
        position_method:
          const: kochanek_bartels
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    KochanekBartelsCoefficientsRequest:
      title: CoefficientsRequest with method kochanek_bartels
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/KochanekBartelsKeyframe"
          minItems: 2
        method:
          const: kochanek_bartels
        params:
          $ref: "#/components/schemas/KochanekBartelsParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    KochanekBartelsCurveTrack:
      title: CurveTrack with method kochanek_bartels
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/KochanekBartelsKeyframe"
          minItems: 2
        method:
          const: kochanek_bartels
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/KochanekBartelsParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    KochanekBartelsKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        tcb:
          type: array
          description: "This key's `[tension, continuity, bias]`, each in [-1, 1]."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    KochanekBartelsParams:
      type: object
      description: "Params of `kochanek_bartels` (a key's `tcb` overrides them)."
      properties:
        bias:
          type: number
          description: Overshoot (1) or undershoot (-1) the key.
          default: 0.0
          maximum: 1
          minimum: -1
        continuity:
          type: number
          description: "0 keeps C1; -1 makes box corners (each segment leaves and reaches\nits keys along its own chord), 1 inverted corners (along the\nneighbouring chords), as Kochanek and Bartels (1984) define it."
          default: 0.0
          maximum: 1
          minimum: -1
        tension:
          type: number
          description: Tighter (1) or rounder (-1) turns.
          default: 0.0
          maximum: 1
          minimum: -1
      additionalProperties: false
    KochanekBartelsQueryRequest:
      title: QueryRequest with method kochanek_bartels
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/KochanekBartelsKeyframe"
          minItems: 2
        method:
          const: kochanek_bartels
        params:
          $ref: "#/components/schemas/KochanekBartelsParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    KochanekBartelsSampleRequest:
      title: SampleRequest with method kochanek_bartels
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/KochanekBartelsKeyframe"
          minItems: 2
        method:
          const: kochanek_bartels
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/KochanekBartelsParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    LagrangeCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    LagrangeCameraRequest:
      title: CameraRequest with position_method lagrange
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LagrangeCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        position_method:
          const: lagrange
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    LagrangeCoefficientsRequest:
      title: CoefficientsRequest with method lagrange
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LagrangeKeyframe"
          maxItems: 64
          minItems: 1
        method:
          const: lagrange
        params:
          $ref: "#/components/schemas/NoParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    LagrangeCurveTrack:
      title: CurveTrack with method lagrange
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LagrangeKeyframe"
          maxItems: 64
          minItems: 1
        method:
          const: lagrange
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    LagrangeKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    LagrangeQueryRequest:
      title: QueryRequest with method lagrange
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LagrangeKeyframe"
          maxItems: 64
          minItems: 1
        method:
          const: lagrange
        params:
          $ref: "#/components/schemas/NoParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    LagrangeSampleRequest:
      title: SampleRequest with method lagrange
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LagrangeKeyframe"
          maxItems: 64
          minItems: 1
        method:
          const: lagrange
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    LengthQuery:
      type: object
      description: "`length`: over the domain, or between two times."
      properties:
        t:
          type: array
          description: "`[t0, t1]` inside the domain, `t0 <= t1` (default: the whole domain)."
          items: false
          maxItems: 2
          minItems: 2
          prefixItems:
            - type: number
            - type: number
      additionalProperties: false
    LinearCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    LinearCameraRequest:
      title: CameraRequest with position_method linear
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LinearCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        position_method:
          const: linear
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    LinearCoefficientsRequest:
      title: CoefficientsRequest with method linear
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LinearKeyframe"
          minItems: 2
        method:
          const: linear
        params:
          $ref: "#/components/schemas/NoParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    LinearCurveTrack:
      title: CurveTrack with method linear
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LinearKeyframe"
          minItems: 2
        method:
          const: linear
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    LinearFitRequest:
      title: FitRequest with method linear
      type: object
      required: [method, points]
      properties:
        error:
          $ref: "#/components/schemas/ErrorMeasure"
          description: "How a point's error is measured (default at_time with t, distance\nwithout)."
        max_keys:
          type: integer
          description: "The most keys the answer may have, >= 2 (with tolerance: a fit that\nneeds more answers with these many and `tolerance_met: false`)."
          minimum: 2
        method:
          const: linear
        parameterize:
          $ref: "#/components/schemas/Parameterize"
          description: "Points without t: how t is assigned over [0, 1] (not with t)."
        params:
          $ref: "#/components/schemas/NoParams"
        points:
          type: array
          description: "2 or more points of one dimension (1 to 4), at most the keyframe limit."
          items:
            $ref: "#/components/schemas/FitPoint"
          minItems: 2
        smoothing:
          $ref: "#/components/schemas/Smoothing"
          description: "For noisy points (5 or more): the keys are fitted to the cubic\nsmoothing spline of the points (each coordinate in t), within\n`tolerance` of it; the errors are reported against both."
        tolerance:
          type: number
          description: "The largest error allowed at any point, > 0, in the values' units."
          exclusiveMinimum: 0
      additionalProperties: false
    LinearKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    LinearQueryRequest:
      title: QueryRequest with method linear
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LinearKeyframe"
          minItems: 2
        method:
          const: linear
        params:
          $ref: "#/components/schemas/NoParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    LinearSampleRequest:
      title: SampleRequest with method linear
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/LinearKeyframe"
          minItems: 2
        method:
          const: linear
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/NoParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    Method:
      type: string
      enum: [step, linear, lagrange, hermite, quadratic_spline, cubic_spline, monotone_cubic, catmull_rom, kochanek_bartels, bezier, composite_bezier, bspline, animation_curve]
      description: "An interpolation method; GET /v1/methods describes each."
    MonotoneCubicCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    MonotoneCubicCameraRequest:
      title: CameraRequest with position_method monotone_cubic
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/MonotoneCubicCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/MonotoneCubicParams"
        position_method:
          const: monotone_cubic
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    MonotoneCubicCoefficientsRequest:
      title: CoefficientsRequest with method monotone_cubic
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/MonotoneCubicKeyframe"
          minItems: 2
        method:
          const: monotone_cubic
        params:
          $ref: "#/components/schemas/MonotoneCubicParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    MonotoneCubicCurveTrack:
      title: CurveTrack with method monotone_cubic
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/MonotoneCubicKeyframe"
          minItems: 2
        method:
          const: monotone_cubic
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/MonotoneCubicParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    MonotoneCubicKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    MonotoneCubicParams:
      type: object
      description: "Params of `monotone_cubic`."
      properties:
        variant:
          $ref: "#/components/schemas/MonotoneVariant"
          description: The rule that picks the slopes.
          default: pchip
      additionalProperties: false
    MonotoneCubicQueryRequest:
      title: QueryRequest with method monotone_cubic
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/MonotoneCubicKeyframe"
          minItems: 2
        method:
          const: monotone_cubic
        params:
          $ref: "#/components/schemas/MonotoneCubicParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    MonotoneCubicSampleRequest:
      title: SampleRequest with method monotone_cubic
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/MonotoneCubicKeyframe"
          minItems: 2
        method:
          const: monotone_cubic
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/MonotoneCubicParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    MonotoneVariant:
      description: Which rule picks the slopes.
      oneOf:
        - type: string
          const: pchip
          description: "scipy's PchipInterpolator (Fritsch–Butland 1984 weighted harmonic mean, one-sided shape-preserving ends)."
        - type: string
          const: fritsch_carlson
          description: "Fritsch–Carlson (1980)."
        - type: string
          const: steffen
          description: Steffen (1990).
        - type: string
          const: akima
          description: "scipy's Akima1DInterpolator (may overshoot slightly)."
        - type: string
          const: makima
          description: "scipy's Akima1DInterpolator with method \"makima\" (may overshoot slightly)."
    NearestQuery:
      type: object
      description: "`nearest`: to this point."
      required: [point]
      properties:
        point:
          $ref: "#/components/schemas/Vector"
          description: "A point of the curve's dimension (a number in 1-D)."
      additionalProperties: false
    NoParams:
      type: object
      description: "Params of a method that takes none: only `{}` is accepted."
      properties: {}
      additionalProperties: false
    Parameterization:
      description: "`parameterization` of `/v1/sample` and `/v1/camera-path`."
      oneOf:
        - type: string
          const: time
          description: The grid is in time.
        - type: string
          const: arc_length
          description: The grid is in distance along the curve (constant speed).
    Parameterize:
      description: "How points without t are given t over [0, 1]."
      oneOf:
        - type: string
          const: chord
          description: In proportion to the distance between consecutive points.
        - type: string
          const: centripetal
          description: In proportion to the square root of that distance.
        - type: string
          const: uniform
          description: Evenly, whatever the distances.
    QuadraticSplineCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    QuadraticSplineCameraRequest:
      title: CameraRequest with position_method quadratic_spline
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/QuadraticSplineCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/QuadraticSplineParams"
        position_method:
          const: quadratic_spline
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    QuadraticSplineCoefficientsRequest:
      title: CoefficientsRequest with method quadratic_spline
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/QuadraticSplineKeyframe"
          minItems: 2
        method:
          const: quadratic_spline
        params:
          $ref: "#/components/schemas/QuadraticSplineParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    QuadraticSplineCurveTrack:
      title: CurveTrack with method quadratic_spline
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/QuadraticSplineKeyframe"
          minItems: 2
        method:
          const: quadratic_spline
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/QuadraticSplineParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    QuadraticSplineKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    QuadraticSplineParams:
      type: object
      description: "Params of `quadratic_spline`."
      properties:
        start:
          $ref: "#/components/schemas/QuadraticStart"
          description: "`\"linear\"`: the first piece's leading coefficient is 0;\n`{\"slope\": s}`: the first piece's dP/dt at t0 (a number or one per dimension)."
          default: linear
      additionalProperties: false
    QuadraticSplineQueryRequest:
      title: QueryRequest with method quadratic_spline
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/QuadraticSplineKeyframe"
          minItems: 2
        method:
          const: quadratic_spline
        params:
          $ref: "#/components/schemas/QuadraticSplineParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    QuadraticSplineSampleRequest:
      title: SampleRequest with method quadratic_spline
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/QuadraticSplineKeyframe"
          minItems: 2
        method:
          const: quadratic_spline
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/QuadraticSplineParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    QuadraticStart:
      description: "How the first piece starts. (The slope is a point here; on the wire a\nnumber or one number per dimension.)"
      oneOf:
        - type: string
          const: linear
          description: The first piece is the straight line through the first two keys.
        - type: object
          description: "The first piece leaves `t0` with these slopes (dP/dt, per dimension)."
          required: [slope]
          properties:
            slope:
              $ref: "#/components/schemas/Vector"
          additionalProperties: false
    Query:
      description: "One question about the curve: an object with exactly one of these keys."
      oneOf:
        - type: object
          description: "The tight axis-aligned box of the curve, from the roots of each\npiece's derivative."
          required: [bounds]
          properties:
            bounds:
              $ref: "#/components/schemas/BoundsQuery"
          additionalProperties: false
        - type: object
          description: Per dimension, the local minima and maxima, in t order.
          required: [extrema]
          properties:
            extrema:
              $ref: "#/components/schemas/ExtremaQuery"
          additionalProperties: false
        - type: object
          description: The point of the curve nearest to a point (the global minimum).
          required: [nearest]
          properties:
            nearest:
              $ref: "#/components/schemas/NearestQuery"
          additionalProperties: false
        - type: object
          description: The parameter and value at distances along the curve from its start.
          required: [at_length]
          properties:
            at_length:
              $ref: "#/components/schemas/AtLengthQuery"
          additionalProperties: false
        - type: object
          description: The arc length between two times.
          required: [length]
          properties:
            length:
              $ref: "#/components/schemas/LengthQuery"
          additionalProperties: false
        - type: object
          description: "The convex hull of the control points (bezier, bspline,\ncomposite_bezier), which the curve stays inside."
          required: [hull]
          properties:
            hull:
              $ref: "#/components/schemas/HullQuery"
          additionalProperties: false
    QueryRequest:
      description: "Body of `POST /v1/query`: questions about one curve, answered in\norder."
      discriminator:
        mapping:
          animation_curve: "#/components/schemas/AnimationCurveQueryRequest"
          bezier: "#/components/schemas/BezierQueryRequest"
          bspline: "#/components/schemas/BsplineQueryRequest"
          catmull_rom: "#/components/schemas/CatmullRomQueryRequest"
          composite_bezier: "#/components/schemas/CompositeBezierQueryRequest"
          cubic_spline: "#/components/schemas/CubicSplineQueryRequest"
          hermite: "#/components/schemas/HermiteQueryRequest"
          kochanek_bartels: "#/components/schemas/KochanekBartelsQueryRequest"
          lagrange: "#/components/schemas/LagrangeQueryRequest"
          linear: "#/components/schemas/LinearQueryRequest"
          monotone_cubic: "#/components/schemas/MonotoneCubicQueryRequest"
          quadratic_spline: "#/components/schemas/QuadraticSplineQueryRequest"
          step: "#/components/schemas/StepQueryRequest"
        propertyName: method
      oneOf:
        - $ref: "#/components/schemas/StepQueryRequest"
        - $ref: "#/components/schemas/LinearQueryRequest"
        - $ref: "#/components/schemas/LagrangeQueryRequest"
        - $ref: "#/components/schemas/HermiteQueryRequest"
        - $ref: "#/components/schemas/QuadraticSplineQueryRequest"
        - $ref: "#/components/schemas/CubicSplineQueryRequest"
        - $ref: "#/components/schemas/MonotoneCubicQueryRequest"
        - $ref: "#/components/schemas/CatmullRomQueryRequest"
        - $ref: "#/components/schemas/KochanekBartelsQueryRequest"
        - $ref: "#/components/schemas/BezierQueryRequest"
        - $ref: "#/components/schemas/CompositeBezierQueryRequest"
        - $ref: "#/components/schemas/BsplineQueryRequest"
        - $ref: "#/components/schemas/AnimationCurveQueryRequest"
    RotationKey:
      type: object
      description: "One orientation key: a quaternion or Euler angles."
      properties:
        euler:
          $ref: "#/components/schemas/Euler"
          description: "Euler angles, converted as three.js's `Quaternion.setFromEuler`."
        rotation:
          type: array
          description: "A quaternion `[x, y, z, w]` (normalised on input; zero is a 422)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    RotationMethod:
      description: How orientations are interpolated.
      oneOf:
        - type: string
          const: slerp
          description: Spherical linear interpolation between consecutive keys (C0).
        - type: string
          const: squad
          description: "Shoemake's squad with tangents for uneven key spacing (C1 in t)."
        - type: string
          const: spline
          description: "A C2 cubic in the rotation vector, as scipy's `RotationSpline`."
    RotationTrack:
      type: object
      description: "A rotation track: orientation keys blended by `rotation`."
      required: [name, rotation, keyframes]
      properties:
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the keys: `clamp` (default) holds the end keys, `periodic`\nloops them, `error` refuses a clock that runs past them (422);\n`extend` is a curve's (422 here)."
          default: clamp
        keyframes:
          type: array
          description: At least one key, times strictly increasing.
          items:
            $ref: "#/components/schemas/RotationKey"
          minItems: 1
        name:
          type: string
          description: "`object.property`, usually `object.quaternion`."
        rotation:
          $ref: "#/components/schemas/RotationMethod"
          description: "`slerp` (piecewise shortest arc, C0), `squad` (C1, as\n`/v1/camera-path`) or `spline` (C2, as scipy's `RotationSpline`)."
      additionalProperties: false
    SampleRequest:
      description: "Body of `POST /v1/sample`."
      discriminator:
        mapping:
          animation_curve: "#/components/schemas/AnimationCurveSampleRequest"
          bezier: "#/components/schemas/BezierSampleRequest"
          bspline: "#/components/schemas/BsplineSampleRequest"
          catmull_rom: "#/components/schemas/CatmullRomSampleRequest"
          composite_bezier: "#/components/schemas/CompositeBezierSampleRequest"
          cubic_spline: "#/components/schemas/CubicSplineSampleRequest"
          hermite: "#/components/schemas/HermiteSampleRequest"
          kochanek_bartels: "#/components/schemas/KochanekBartelsSampleRequest"
          lagrange: "#/components/schemas/LagrangeSampleRequest"
          linear: "#/components/schemas/LinearSampleRequest"
          monotone_cubic: "#/components/schemas/MonotoneCubicSampleRequest"
          quadratic_spline: "#/components/schemas/QuadraticSplineSampleRequest"
          step: "#/components/schemas/StepSampleRequest"
        propertyName: method
      oneOf:
        - $ref: "#/components/schemas/StepSampleRequest"
        - $ref: "#/components/schemas/LinearSampleRequest"
        - $ref: "#/components/schemas/LagrangeSampleRequest"
        - $ref: "#/components/schemas/HermiteSampleRequest"
        - $ref: "#/components/schemas/QuadraticSplineSampleRequest"
        - $ref: "#/components/schemas/CubicSplineSampleRequest"
        - $ref: "#/components/schemas/MonotoneCubicSampleRequest"
        - $ref: "#/components/schemas/CatmullRomSampleRequest"
        - $ref: "#/components/schemas/KochanekBartelsSampleRequest"
        - $ref: "#/components/schemas/BezierSampleRequest"
        - $ref: "#/components/schemas/CompositeBezierSampleRequest"
        - $ref: "#/components/schemas/BsplineSampleRequest"
        - $ref: "#/components/schemas/AnimationCurveSampleRequest"
    Samples:
      type: object
      description: "Exactly one mode (more: 400). Default `{\"count\": 100}`. At most the\nsample limit (default 1000000) points; more is a 413.\n- count: N >= 2 points evenly spaced over the domain, both ends included.\n- fps (default 24) with optional duration (default the domain's length):\n  frames at t0 + k/fps while k/fps <= duration (1e-9 relative tolerance);\n  without duration the last key's time is appended when the grid misses it.\n- step: t0, t0 + h, ... while <= end (1e-9 relative tolerance); the end is\n  appended when the grid misses it.\n- t: exactly these parameters, in this order, duplicates kept; outside the\n  domain follows `extrapolate`."
      properties:
        count:
          type: integer
          description: N points evenly spaced over the domain, both ends included.
          minimum: 2
        duration:
          type: number
          description: "Seconds of frames (default the domain's length)."
          minimum: 0
        fps:
          type: number
          description: Frames per second (default 24 when only duration is given).
          exclusiveMinimum: 0
        step:
          type: number
          description: Spacing of the points (a distance with arc_length).
          exclusiveMinimum: 0
        t:
          type: array
          description: Exactly these parameter values, in this order.
          items:
            type: number
          minItems: 1
      additionalProperties: false
      minProperties: 1
      oneOf:
        - type: object
          required: [count]
          properties:
            count:
              type: integer
              minimum: 2
            duration: false
            fps: false
            step: false
            t: false
        - type: object
          properties:
            count: false
            step: false
            t: false
        - type: object
          required: [step]
          properties:
            count: false
            duration: false
            fps: false
            step:
              type: number
              exclusiveMinimum: 0
            t: false
        - type: object
          required: [t]
          properties:
            count: false
            duration: false
            fps: false
            step: false
            t:
              type: array
              items:
                type: number
              minItems: 1
    Smoothing:
      description: "`smoothing`: lambda chosen by generalised cross-validation, or given."
      anyOf:
        - $ref: "#/components/schemas/SmoothingAuto"
          description: "`\"auto\"`: each coordinate's lambda by GCV, as scipy's\n`make_smoothing_spline(x, y)` chooses it."
        - $ref: "#/components/schemas/SmoothingLambda"
          description: "`{\"lambda\": x}`: this lambda (scipy's scale) for every coordinate."
    SmoothingAuto:
      type: string
      enum: [auto]
      description: "The word `\"auto\"`."
    SmoothingLambda:
      type: object
      description: A given lambda.
      required: [lambda]
      properties:
        lambda:
          type: number
          description: ">= 0; 0 interpolates the points."
          minimum: 0
      additionalProperties: false
    StepCameraKeyframe:
      type: object
      description: "One camera keyframe: a position, an orientation (quaternion or\ntarget), and the position's tangents and handles for the methods that\nread them."
      required: [t, position]
      properties:
        fov:
          type: number
          description: Vertical field of view, degrees.
        look_at:
          type: array
          description: A point to look at (right-handed, forward -Z).
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        orientation:
          type: array
          description: "Unit quaternion `[x, y, z, w]` (normalised on input)."
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
        position:
          type: array
          description: "`[x, y, z]`."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        roll:
          type: number
          description: "Radians about the camera's local z (view) axis."
        t:
          type: number
          description: "Time of the key, strictly increasing (missing: 422 with its pointer)."
      additionalProperties: false
    StepCameraRequest:
      title: CameraRequest with position_method step
      type: object
      required: [position_method, keyframes]
      properties:
        bank:
          type: number
          description: "`follow`: roll into turns by this share (0 to 1, default 0) of a\ncoordinated turn's bank, `atan(lateral acceleration / gravity)`, the\nacceleration of the motion as shown (after parameterization and easing)."
          maximum: 1
          minimum: 0
        close_twist:
          type: boolean
          description: "`follow` on a closed path: spread the frame's twist at the seam\n(`twist_at_seam` in the answer) evenly along the loop."
          default: false
        duration:
          type: number
          description: "Seconds of frames (default the keys' time span)."
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
        fov_interpolation:
          $ref: "#/components/schemas/FovInterpolation"
          default: linear
        fps:
          type: number
          description: Frames per second (default 24).
          exclusiveMinimum: 0
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names, camera and baking (`Accept:\nmodel/gltf+json` or `model/gltf-binary`)."
        gravity:
          type: number
          description: "`follow`: the gravity a coordinated turn banks against, scene units\nper second squared (default 9.81)."
          exclusiveMinimum: 0
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/StepCameraKeyframe"
          minItems: 1
        look_ahead:
          type: number
          description: "`follow`: aim at where the camera is this many seconds after the\nframe is shown (held at the end, wrapped on a closed path) instead\nof along the tangent (default 0)."
          minimum: 0
        max_bank:
          type: number
          description: "`follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4)."
          exclusiveMinimum: 0
          maximum: 1.5707963267948966
        orientation:
          $ref: "#/components/schemas/CameraOrientation"
          default: squad
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          default: time
        params:
          $ref: "#/components/schemas/StepParams"
        position_method:
          const: step
        target_method:
          $ref: "#/components/schemas/Method"
          description: "`target`: the method of the look-at curve through the keys' `look_at`\n(default the position method, with its params)."
        target_params:
          type: object
          description: "`target`: the look-at method's params (as that method's `params`\nin `/v1/methods`)."
          additionalProperties: true
        up:
          type: array
          description: "The world's up, `[x, y, z]` (default +Y)."
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
      additionalProperties: false
    StepCoefficientsRequest:
      title: CoefficientsRequest with method step
      type: object
      required: [method, keyframes]
      properties:
        basis:
          $ref: "#/components/schemas/Basis"
          default: monomial
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "The extrapolation the pieces are to be read with, as /v1/sample's\n(default clamp). It decides animation_curve's end handles; with\nextend, a curve that extends linearly rather than by its end\npieces (animation_curve) reports its `end_slopes`."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/StepKeyframe"
          minItems: 1
        method:
          const: step
        params:
          $ref: "#/components/schemas/StepParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
        variable:
          $ref: "#/components/schemas/Variable"
          default: local
      additionalProperties: false
    StepCurveTrack:
      title: CurveTrack with method step
      type: object
      required: [method, keyframes, name]
      properties:
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve over the track's domain (with arc_length, over\nits length), as `/v1/sample`'s; held at its ends."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "Beyond the track's own domain, as `/v1/sample`'s (default clamp)."
          default: clamp
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/StepKeyframe"
          minItems: 1
        method:
          const: step
        name:
          type: string
          description: "`object.property`, as three.js names tracks (`ship.position`)."
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length: the track travels its path at constant speed over\nits domain's time (each clock time mapped to the parameter at\nthat share of the length); held at its ends."
          default: time
        params:
          $ref: "#/components/schemas/StepParams"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    StepHold:
      description: "Which key's value a segment holds between two keys."
      oneOf:
        - type: string
          const: previous
          description: "Hold each key's value until the next key (glTF STEP, scipy kind=\"previous\")."
        - type: string
          const: next
          description: "Take the next key's value right after a key (scipy kind=\"next\")."
    StepKeyframe:
      type: object
      description: One keyframe (or control point) of a curve.
      required: [t, value]
      properties:
        t:
          type: number
          description: "Time of the key: required and strictly increasing for the\ninterpolating methods, refused on control points."
        value:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    StepParams:
      type: object
      description: "Params of `step`."
      properties:
        hold:
          $ref: "#/components/schemas/StepHold"
          description: "Which key's value the curve holds between two keys."
          default: previous
      additionalProperties: false
    StepPosition:
      type: string
      enum: [end, start, none, both]
      description: "CSS `steps()` jump positions (`jump-end` is `end`, ...)."
    StepQueryRequest:
      title: QueryRequest with method step
      type: object
      required: [method, keyframes, queries]
      properties:
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/StepKeyframe"
          minItems: 1
        method:
          const: step
        params:
          $ref: "#/components/schemas/StepParams"
        queries:
          type: array
          description: "At least 1 query, at most `--max-queries` (1000 by default):\nmore is a 413, a limit like the body's size and the keyframes'\n(so not a schema bound)."
          items:
            $ref: "#/components/schemas/Query"
          minItems: 1
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    StepSampleRequest:
      title: SampleRequest with method step
      type: object
      required: [method, keyframes]
      properties:
        derivatives:
          type: integer
          enum: [0, 1, 2]
          description: "0, 1 (first) or 2 (first and second), with respect to t."
          default: 0
          maximum: 255
          minimum: 0
        easing:
          $ref: "#/components/schemas/Easing"
          description: "A timing curve applied to the normalised position p of each grid\npoint (its offset over the grid's span: the domain for count and\nstep, the duration for fps, the length with arc_length) before it\nis mapped: offset = span * ease(p). Not with samples.t (422). With\narc_length it is the distance-over-time curve. Eased distances\noutside [0, L] (back, elastic) are clamped to the path's ends;\neased times outside the domain follow extrapolate."
        extrapolate:
          $ref: "#/components/schemas/Extrapolate"
          description: "For t outside the domain: clamp holds the end value with zero\nderivatives; extend continues the end polynomial pieces (step\nholds); periodic wraps t into the domain (a loop); error is a 422\npointing at the sample (samples.t), or at the field whose grid\nreached past the domain (duration, or easing when an overshooting\neasing did). Under clamp and periodic the answer's t is the time\nthat was asked for. A t within 4 ulp of a domain end counts as\nthat end."
          default: clamp
        gltf:
          $ref: "#/components/schemas/GltfOptions"
          description: "The glTF answer's names and baking (`Accept: model/gltf+json` or\n`model/gltf-binary`, 3-D curves)."
        include_arc_length:
          type: boolean
          description: "Adds `arc_length` and `length` to a time-parameterised result."
          default: false
        keyframes:
          type: array
          items:
            $ref: "#/components/schemas/StepKeyframe"
          minItems: 1
        method:
          const: step
        parameterization:
          $ref: "#/components/schemas/Parameterization"
          description: "arc_length spreads the samples evenly in distance along the curve\n(after any transform): count N points evenly in distance, step h a\ndistance, fps frames covering the whole path in duration seconds\n(default the domain's length). Each sample's t is the curve\nparameter it maps to; arc_length and length are returned. Not with\nsamples.t (422). A path of length 0 is sampled in time."
          default: time
        params:
          $ref: "#/components/schemas/StepParams"
        samples:
          $ref: "#/components/schemas/Samples"
        transform:
          $ref: "#/components/schemas/Transform"
          description: An affine map of the resulting curve.
      additionalProperties: false
    Timing:
      description: "How each segment's parameter runs in time when the knots are spaced by\ndistance (`alpha`); knots at the key times are already C1 in time."
      oneOf:
        - type: string
          const: keys
          description: "Linear on each segment's keys' times (three.js's): the speed jumps\nat keys."
        - type: string
          const: smooth
          description: "Warped by a monotone cubic per segment: the velocity is continuous\nat every key (pieces of degree 9)."
    Track:
      description: "A curve track (`method`), a rotation track (`rotation`) or a camera track (`camera`)."
      oneOf:
        - $ref: "#/components/schemas/CurveTrack"
        - $ref: "#/components/schemas/RotationTrack"
        - $ref: "#/components/schemas/CameraTrack"
    TrackType:
      description: "three.js's track types (`KeyframeTrack.ValueTypeName`)."
      oneOf:
        - type: string
          const: number
          description: One number per sample.
        - type: string
          const: vector
          description: "2 to 4 numbers per sample, interpolated component by component."
        - type: string
          const: quaternion
          description: "A unit quaternion `[x, y, z, w]` per sample, slerped."
    Transform:
      type: object
      description: "An affine map of the resulting curve: the samples (and coefficients)\nequal the mapped samples of the untransformed curve. Either translate /\nrotate / scale, applied as T R S (scale first), or a homogeneous matrix.\nArc length is measured after it; derivatives are mapped by its linear part."
      properties:
        matrix:
          type: array
          description: "Homogeneous affine matrix: `dimension + 1` rows of `dimension + 1`\nnumbers, the last row `[0, ..., 0, 1]`."
          items:
            type: array
            items:
              type: number
        rotate:
          $ref: "#/components/schemas/Vector"
          description: "2-D: an angle in radians (counter-clockwise); 3-D: a quaternion `[x, y, z, w]`."
        scale:
          $ref: "#/components/schemas/Vector"
        translate:
          $ref: "#/components/schemas/Vector"
      additionalProperties: false
    Variable:
      description: "The variable in which a segment's polynomial is written."
      oneOf:
        - type: string
          const: local
          description: "`u = (t - t0) / (t1 - t0)`, in [0, 1] on the segment."
        - type: string
          const: shifted
          description: "`x = t - t0` (scipy's `PPoly` convention)."
        - type: string
          const: global
          description: "`t` itself (textbook worked examples)."
    Vector:
      description: A number (dimension 1, or the same number for every dimension) or an array of 1 to 4 numbers.
      oneOf:
        - type: number
        - type: array
          items: false
          maxItems: 1
          minItems: 1
          prefixItems:
            - type: number
        - type: array
          items: false
          maxItems: 2
          minItems: 2
          prefixItems:
            - type: number
            - type: number
        - type: array
          items: false
          maxItems: 3
          minItems: 3
          prefixItems:
            - type: number
            - type: number
            - type: number
        - type: array
          items: false
          maxItems: 4
          minItems: 4
          prefixItems:
            - type: number
            - type: number
            - type: number
            - type: number
