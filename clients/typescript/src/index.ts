// A small typed client for the inbetween service, on `fetch` (browsers and
// Node 20). The request and response types come from `./schema.js`, which
// openapi-typescript generates from the repository's openapi.yaml
// (`npm run generate`; .ci/run fails when the committed file is stale).
//
//   import { Inbetween } from "./dist/index.js";
//   const api = new Inbetween("http://127.0.0.1:8080");
//   const { t, values } = await api.sample({ method: "linear", keyframes: [{ t: 0, value: 0 }, { t: 1, value: 1 }] });

import type { components, operations } from "./schema.js";
import { Pieces } from "./pieces.js";

export { Pieces, type Extrapolate } from "./pieces.js";

/** Every schema of the OpenAPI document, by name. */
export type Schemas = components["schemas"];

type JsonBody<Op extends keyof operations> = operations[Op] extends {
  requestBody: { content: { "application/json": infer B } };
}
  ? B
  : never;
type JsonAnswer<Op extends keyof operations> = operations[Op] extends {
  responses: { 200: { content: { "application/json": infer R } } };
}
  ? R
  : never;

/** Body of `POST /v1/sample`: one variant per method, told apart by `method`. */
export type SampleRequest = JsonBody<"sample">;
export type SampleResponse = JsonAnswer<"sample">;
/** Body of `POST /v1/coefficients`: one variant per method. */
export type CoefficientsRequest = JsonBody<"coefficients">;
export type CoefficientsResponse = JsonAnswer<"coefficients">;
/** Body of `POST /v1/query`: one curve (one variant per method) and its `queries`. */
export type QueryRequest = JsonBody<"query">;
export type QueryResponse = JsonAnswer<"query">;
export type EasingRequest = JsonBody<"easing">;
export type EasingResponse = JsonAnswer<"easing">;
/** Body of `POST /v1/camera-path`: one variant per `position_method` (default catmull_rom). */
export type CameraPathRequest = JsonBody<"cameraPath">;
export type CameraPathResponse = JsonAnswer<"cameraPath">;
export type MethodsResponse = JsonAnswer<"methods">;
/** Body of `POST /v1/fit`: recorded points, a method that fits, a tolerance and / or `max_keys`. */
export type FitRequest = JsonBody<"fit">;
export type FitResponse = JsonAnswer<"fit">;
/** Body of `POST /v1/animation`: named tracks (curves, rotations, cameras) on one clock. */
export type AnimationRequest = JsonBody<"animation">;
/** three.js's `AnimationClip` JSON: `THREE.AnimationClip.parse(answer)` plays it. */
export type AnimationResponse = JsonAnswer<"animation">;
/**
 * What a request may be given as: the generated type, or the same read-only
 * (`as const` literals, frozen objects). The client only reads it.
 */
export type Input<T> = T extends object ? { readonly [K in keyof T]: Input<T[K]> } : T;

/** The representations an answer can be asked in, by name (`format` of a GET). */
export type Format = "json" | "csv" | "ndjson" | "f32" | "svg" | "gltf" | "glb";
/** A glTF 2.0 document (`model/gltf+json`), parsed. */
export type GltfDocument = { asset: { version: string; generator?: string }; [key: string]: unknown };
/** What each representation is read into. */
export type Answer<F extends Format, Json> = F extends "json"
  ? Json
  : F extends "f32"
    ? Rows
    : F extends "gltf"
      ? GltfDocument
      : F extends "glb"
        ? Uint8Array
        : string;

/** The media type of each representation. */
const MEDIA: Record<Format, string> = {
  json: "application/json",
  csv: "text/csv",
  ndjson: "application/x-ndjson",
  f32: "application/octet-stream",
  svg: "image/svg+xml",
  gltf: "model/gltf+json",
  glb: "model/gltf-binary",
};

/** An RFC 9457 problem document: the body of every error. */
export type Problem = Schemas["Problem"];
export type Method = Schemas["Method"];
export type Easing = Schemas["Easing"];

/**
 * An error answer of the service (or of something between it and the
 * client), with its problem document: `status`, `type`, `title`, `detail`
 * and, when the fault is in one field of the request, `pointer` (a JSON
 * Pointer such as `/keyframes/1/t`).
 */
export class InbetweenError extends Error {
  readonly problem: Problem;
  readonly status: number;
  readonly type: string;
  readonly title: string;
  readonly detail: string;
  readonly pointer: string | undefined;
  /** Seconds to wait before retrying (the `Retry-After` of a 503), when given. */
  readonly retryAfter: number | undefined;

  constructor(problem: Problem, retryAfter?: number) {
    super(
      `${problem.status} ${problem.title}: ${problem.detail}` +
        (problem.pointer !== undefined ? ` (at ${problem.pointer})` : ""),
    );
    this.name = "InbetweenError";
    this.problem = problem;
    this.status = problem.status;
    this.type = problem.type;
    this.title = problem.title;
    this.detail = problem.detail;
    this.pointer = problem.pointer;
    this.retryAfter = retryAfter;
  }
}

/**
 * f32 rows (`Accept: application/octet-stream`): `count` rows of
 * `columns.length` numbers, row after row, as the `x-columns` header names
 * them (`t,x,y,dx,dy,ddx,ddy,s` for a curve, `t,x,y,z,qx,qy,qz,qw,fov` for
 * camera frames). `data` can go straight into a WebGL buffer.
 */
export interface Rows {
  readonly columns: readonly string[];
  readonly count: number;
  /** Numbers per value (`x-dimension`), when the server says. */
  readonly dimension: number | undefined;
  /** Every number, row-major: row i, column j is `data[i * columns.length + j]`. */
  readonly data: Float32Array;
  /** One column as its own array (a copy); a RangeError for an unknown name. */
  column(name: string): Float32Array;
  /** Row i: a view into `data`, no copy. */
  row(i: number): Float32Array;
}

export interface ClientOptions {
  /** The fetch to use (default: the global one). */
  fetch?: typeof globalThis.fetch;
  /**
   * Headers sent with every request (an API key for a gateway, say). Not
   * `accept` (each method asks for its own representation; a TypeError
   * says so) or `content-type`. Across origins, a header the server does
   * not allow fails the CORS preflight: the server's `--cors-allow-headers`
   * lists the extra ones it allows.
   */
  headers?: Record<string, string>;
}

/** Per-call options. */
export interface CallOptions {
  signal?: AbortSignal;
}

/** A client of one inbetween server. */
export class Inbetween {
  readonly baseUrl: string;
  readonly #fetch: typeof globalThis.fetch;
  readonly #headers: Record<string, string>;

  /**
   * `baseUrl` is the server's origin (default the document's server,
   * `http://127.0.0.1:8080`); `""` means the page's own origin in a browser.
   */
  constructor(baseUrl = "http://127.0.0.1:8080", options: ClientOptions = {}) {
    this.baseUrl = baseUrl.replace(/\/+$/, "");
    // Called as a plain function: a browser's fetch refuses another `this`.
    const f = options.fetch;
    this.#fetch = f ?? ((input, init) => globalThis.fetch(input, init));
    this.#headers = { ...options.headers };
    for (const name of Object.keys(this.#headers)) {
      if (["accept", "content-type"].includes(name.toLowerCase())) {
        throw new TypeError(
          `the ${name} header is the client's to choose: ask for a representation with sampleAs(request, format) or cameraPathAs(request, format)`,
        );
      }
    }
  }

  /** `POST /v1/sample`: the sampled trajectory, as JSON. */
  sample(request: Input<SampleRequest>, options?: CallOptions): Promise<SampleResponse> {
    return this.#json("/v1/sample", request, options);
  }

  /**
   * `POST /v1/sample` in another representation: `csv`, `ndjson` and `svg`
   * as text, `f32` as {@link Rows}, `gltf` as the parsed document, `glb` as
   * bytes, `json` as {@link sample} gives it.
   */
  sampleAs<F extends Format>(request: Input<SampleRequest>, format: F, options?: CallOptions): Promise<Answer<F, SampleResponse>> {
    return this.#as("/v1/sample", request, format, options);
  }

  /** `POST /v1/camera-path` in another representation, as {@link sampleAs} (no `svg`). */
  cameraPathAs<F extends Exclude<Format, "svg">>(
    request: Input<CameraPathRequest>,
    format: F,
    options?: CallOptions,
  ): Promise<Answer<F, CameraPathResponse>> {
    return this.#as("/v1/camera-path", request, format, options);
  }

  /** `POST /v1/sample` as f32 rows: `t`, the values, derivatives and `s` as asked. */
  sampleRows(request: Input<SampleRequest>, options?: CallOptions): Promise<Rows> {
    return this.#rows("/v1/sample", request, options);
  }

  /** `POST /v1/coefficients`: the piecewise polynomial. */
  coefficients(request: Input<CoefficientsRequest>, options?: CallOptions): Promise<CoefficientsResponse> {
    return this.#json("/v1/coefficients", request, options);
  }

  /**
   * `POST /v1/coefficients`, for evaluating here: the curve's pieces once,
   * then `value(t)` and `derivative(t, order)` as `/v1/sample` would answer
   * them, with the request's `extrapolate` (default clamp), without a
   * request per frame.
   */
  async pieces(request: Input<CoefficientsRequest>, options?: CallOptions): Promise<Pieces> {
    return new Pieces(await this.coefficients(request, options));
  }

  /** `POST /v1/query`: bounds, extrema, nearest point, distances and hull, one answer per query. */
  query(request: Input<QueryRequest>, options?: CallOptions): Promise<QueryResponse> {
    return this.#json("/v1/query", request, options);
  }

  /**
   * `POST /v1/fit`: the fewest keys of a method within a tolerance of
   * recorded points, with that curve's errors at the points. The answer's
   * `{method, params, keyframes}` is a request for `sample()` as it is.
   */
  fit(request: Input<FitRequest>, options?: CallOptions): Promise<FitResponse> {
    return this.#json("/v1/fit", request, options);
  }

  /**
   * `POST /v1/animation`: every track sampled on one clock, as three.js's
   * `AnimationClip` JSON (`THREE.AnimationClip.parse(answer)` plays it).
   */
  animation(request: Input<AnimationRequest>, options?: CallOptions): Promise<AnimationResponse> {
    return this.#json("/v1/animation", request, options);
  }

  /**
   * `POST /v1/animation` in another representation: `csv` as text, `gltf`
   * as the parsed document, `glb` as bytes, `json` as {@link animation}.
   */
  animationAs<F extends "json" | "csv" | "gltf" | "glb">(
    request: Input<AnimationRequest>,
    format: F,
    options?: CallOptions,
  ): Promise<Answer<F, AnimationResponse>> {
    return this.#as("/v1/animation", request, format, options);
  }

  /** `POST /v1/easing`: one easing function sampled on [0, 1]. */
  easing(request: Input<EasingRequest>, options?: CallOptions): Promise<EasingResponse> {
    return this.#json("/v1/easing", request, options);
  }

  /** `POST /v1/camera-path`: camera frames, ready for three.js. */
  cameraPath(request: Input<CameraPathRequest>, options?: CallOptions): Promise<CameraPathResponse> {
    return this.#json("/v1/camera-path", request, options);
  }

  /** `POST /v1/camera-path` as f32 rows `t,x,y,z,qx,qy,qz,qw,fov`. */
  cameraPathRows(request: Input<CameraPathRequest>, options?: CallOptions): Promise<Rows> {
    return this.#rows("/v1/camera-path", request, options);
  }

  /** `GET /v1/methods`: every method, its params, defaults and needs. */
  async methods(options?: CallOptions): Promise<MethodsResponse> {
    const res = await this.#send("GET", "/v1/methods", undefined, "application/json", options);
    return (await res.json()) as MethodsResponse;
  }

  async #as<F extends Format, Json>(path: string, body: unknown, format: F, options: CallOptions | undefined): Promise<Answer<F, Json>> {
    const media = MEDIA[format];
    if (media === undefined) throw new TypeError(`unknown format ${JSON.stringify(format)}; the formats are ${Object.keys(MEDIA).join(", ")}`);
    if (format === "f32") return (await this.#rows(path, body, options)) as Answer<F, Json>;
    const res = await this.#send("POST", path, body, media, options);
    switch (format) {
      case "json":
      case "gltf":
        return (await res.json()) as Answer<F, Json>;
      case "glb":
        return new Uint8Array(await res.arrayBuffer()) as Answer<F, Json>;
      default:
        return (await res.text()) as Answer<F, Json>;
    }
  }

  async #json<T>(path: string, body: unknown, options: CallOptions | undefined): Promise<T> {
    const res = await this.#send("POST", path, body, "application/json", options);
    return (await res.json()) as T;
  }

  async #rows(path: string, body: unknown, options: CallOptions | undefined): Promise<Rows> {
    const res = await this.#send("POST", path, body, "application/octet-stream", options);
    const header = res.headers.get("x-columns");
    const countHeader = res.headers.get("x-count");
    const count = Number(countHeader);
    if (!header || countHeader === null || !Number.isInteger(count) || count < 0) {
      throw new Error(`${path}: f32 rows without x-columns / x-count headers (across origins, the server must expose them)`);
    }
    const dimension = res.headers.get("x-dimension");
    const bytes = new Uint8Array(await res.arrayBuffer());
    return decodeRows(bytes, header, count, dimension === null ? undefined : Number(dimension));
  }

  async #send(
    method: string,
    path: string,
    body: unknown,
    accept: string,
    options: CallOptions | undefined,
  ): Promise<Response> {
    const headers: Record<string, string> = { ...this.#headers, accept };
    const init: RequestInit = { method, headers };
    if (body !== undefined) {
      headers["content-type"] = "application/json";
      init.body = JSON.stringify(body);
    }
    if (options?.signal) init.signal = options.signal;
    const res = await this.#fetch(this.baseUrl + path, init);
    if (!res.ok) throw await problemOf(res);
    return res;
  }
}

/**
 * f32 rows fetched another way (a GET a cache keeps, a file): `bytes` as
 * the body came, `columns` as the `x-columns` header names them (a
 * comma-separated string or a list), `count` rows (`x-count`; default: as
 * many as the bytes hold). An Error when the bytes do not hold `count` rows
 * of the columns (an answer cut short).
 */
export function decodeRows(
  bytes: ArrayBuffer | Uint8Array,
  columns: string | readonly string[],
  count?: number,
  dimension?: number,
): Rows {
  const names = typeof columns === "string" ? columns.split(",") : [...columns];
  const view = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  const rows = count ?? Math.floor(view.byteLength / (4 * names.length));
  const expected = rows * names.length * 4;
  if (view.byteLength !== expected) {
    throw new Error(`${view.byteLength} bytes of f32 rows, ${expected} announced (the answer was cut short)`);
  }
  return makeRows(names, rows, dimension, decodeF32(view));
}

/** The InbetweenError of an error answer; a body that is no problem document gets one made up. */
async function problemOf(res: Response): Promise<InbetweenError> {
  const text = await res.text();
  const retry = res.headers.get("retry-after");
  const retryAfter = retry !== null && /^\d+$/.test(retry.trim()) ? Number(retry) : undefined;
  let problem: Problem | undefined;
  try {
    const parsed: unknown = JSON.parse(text);
    if (isProblem(parsed)) problem = parsed;
  } catch {
    // not JSON: a proxy's page, say
  }
  problem ??= {
    type: "about:blank",
    title: res.statusText || `HTTP ${res.status}`,
    status: res.status,
    detail: text.slice(0, 500),
  };
  return new InbetweenError(problem, retryAfter);
}

function isProblem(value: unknown): value is Problem {
  if (typeof value !== "object" || value === null) return false;
  const p = value as Record<string, unknown>;
  return (
    typeof p.type === "string" &&
    typeof p.title === "string" &&
    typeof p.status === "number" &&
    typeof p.detail === "string" &&
    (p.pointer === undefined || typeof p.pointer === "string")
  );
}

const LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

/** Little-endian f32s; a copy into a fresh, aligned buffer. */
function decodeF32(bytes: Uint8Array): Float32Array {
  const out = new Float32Array(bytes.byteLength / 4);
  if (LITTLE_ENDIAN) {
    new Uint8Array(out.buffer).set(bytes);
  } else {
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    for (let i = 0; i < out.length; i++) out[i] = view.getFloat32(4 * i, true);
  }
  return out;
}

function makeRows(columns: string[], count: number, dimension: number | undefined, data: Float32Array): Rows {
  const width = columns.length;
  return {
    columns,
    count,
    dimension,
    data,
    column(name: string): Float32Array {
      const j = columns.indexOf(name);
      if (j < 0) throw new RangeError(`no column ${JSON.stringify(name)}; the columns are ${columns.join(",")}`);
      const out = new Float32Array(count);
      for (let i = 0; i < count; i++) out[i] = data[i * width + j]!;
      return out;
    },
    row(i: number): Float32Array {
      if (!Number.isInteger(i) || i < 0 || i >= count) throw new RangeError(`row ${i} of ${count}`);
      return data.subarray(i * width, (i + 1) * width);
    },
  };
}
