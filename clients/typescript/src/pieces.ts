// A curve evaluated locally from a `/v1/coefficients` answer: fetch the
// polynomial pieces once, then evaluate at any time, as often as a page
// draws, with no request per frame. It follows `/v1/sample`'s rules: the
// piece whose interval starts at or before t (the last one at the end), the
// answer's `jumps` at breaks, a t within 4 ulp of a domain end counts as that
// end, and `extrapolate` outside the domain (clamp: the end value with zero
// derivatives; extend: the end pieces continued, or the answer's
// `end_slopes`; periodic: t wrapped into the domain; error: a RangeError).
//
// Evaluation allocates nothing when given an `out` array: Horner's rule in
// the monomial variables, de Casteljau on a preallocated scratch row in the
// Bernstein basis, and for animation_curve's Bezier segments in (time,
// value) a bracketed Newton solve of x(u) = t.

import type { components } from "./schema.js";

type CoefficientsResponse = components["schemas"]["CoefficientsResponse"];

/** How t outside the domain is read, as `/v1/sample`'s `extrapolate`. */
export type Extrapolate = "clamp" | "extend" | "periodic" | "error";

/** Segment forms, as stored. */
const MONOMIAL = 0;
const BERNSTEIN = 1;
const TIME_VALUE = 2;

const VARIABLES = { local: 0, shifted: 1, global: 2 } as const;

/** How many ulps past a domain end still count as the end (as the service). */
const END_ULPS = 4;

const F64 = new Float64Array(1);
const BITS = new Uint32Array(F64.buffer);
const LOW = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1 ? 0 : 1;

/** The float `steps` ulps from `x` (up for positive `steps`); -0 counts as 0. */
function ulpsFrom(x: number, steps: number): number {
  let y = x === 0 ? 0 : x;
  for (let k = 0; k < Math.abs(steps); k++) {
    const up = steps > 0;
    if (y === 0) {
      y = up ? Number.MIN_VALUE : -Number.MIN_VALUE;
      continue;
    }
    F64[0] = y;
    // Away from zero: the bit pattern grows; toward it: it shrinks.
    const away = (y > 0) === up;
    const lo = BITS[LOW]!;
    if (away) {
      BITS[LOW] = (lo + 1) >>> 0;
      if (lo === 0xffffffff) BITS[1 - LOW] = (BITS[1 - LOW]! + 1) >>> 0;
    } else {
      BITS[LOW] = (lo - 1) >>> 0;
      if (lo === 0) BITS[1 - LOW] = (BITS[1 - LOW]! - 1) >>> 0;
    }
    y = F64[0]!;
  }
  return y;
}

/**
 * A curve's polynomial pieces, evaluated where the page needs them.
 * Build one with `Inbetween.pieces(request)`, or from an answer fetched
 * another way with `new Pieces(answer, extrapolate)`.
 */
export class Pieces {
  readonly method: string;
  readonly dimension: number;
  /** `[start, end]` of the curve's parameter. */
  readonly domain: readonly [number, number];
  readonly extrapolate: Extrapolate;
  readonly segmentCount: number;

  readonly #starts: Float64Array;
  readonly #ends: Float64Array;
  readonly #form: Uint8Array;
  readonly #variable: number;
  readonly #degree: Int32Array;
  /** Where segment i's numbers start in #coefficients (dimension rows of degree + 1). */
  readonly #at: Int32Array;
  /** Monomial rows lowest power first, or control values. */
  readonly #coefficients: Float64Array;
  /** Control times of time-value Bezier segments (dimension rows of 4), at #at[i] / (degree + 1) * 4. */
  readonly #times: Float64Array;
  readonly #timesAt: Int32Array;
  readonly #jumpT: Float64Array;
  readonly #jumpValue: Float64Array;
  readonly #endSlopes: Float64Array | undefined;
  readonly #scratch: Float64Array;
  readonly #a: number;
  readonly #b: number;
  readonly #below: number;
  readonly #above: number;
  #cursor = 0;

  constructor(answer: CoefficientsResponse, extrapolate: Extrapolate = answer.extrapolate ?? "clamp") {
    const segments = answer.segments;
    if (segments.length === 0) throw new RangeError("a coefficients answer without segments");
    const answered = answer.extrapolate ?? "clamp";
    if (answer.method === "animation_curve" && extrapolate !== answered) {
      // Its end handles and slopes depend on the extrapolation it was asked with.
      throw new RangeError(
        `this animation_curve answer was computed for extrapolate ${JSON.stringify(answered)}: ask /v1/coefficients with extrapolate ${JSON.stringify(extrapolate)}`,
      );
    }
    this.method = answer.method;
    this.dimension = answer.dimension;
    this.extrapolate = extrapolate;
    this.segmentCount = segments.length;
    const n = segments.length;
    this.#starts = new Float64Array(n);
    this.#ends = new Float64Array(n);
    this.#form = new Uint8Array(n);
    this.#degree = new Int32Array(n);
    this.#at = new Int32Array(n + 1);
    this.#timesAt = new Int32Array(n).fill(-1);
    this.#variable = VARIABLES[answer.variable];
    const bernstein = answer.order === "control_points";
    const dim = answer.dimension;
    let size = 0;
    let timed = 0;
    let widest = 1;
    segments.forEach((s, i) => {
      this.#at[i] = size;
      size += dim * (s.degree + 1);
      if (s.times) timed += 1;
      widest = Math.max(widest, s.degree + 1);
    });
    this.#at[n] = size;
    this.#coefficients = new Float64Array(size);
    this.#times = new Float64Array(timed * dim * 4);
    this.#scratch = new Float64Array(widest);
    let nextTime = 0;
    segments.forEach((s, i) => {
      this.#starts[i] = s.interval[0]!;
      this.#ends[i] = s.interval[1]!;
      this.#degree[i] = s.degree;
      this.#form[i] = s.times ? TIME_VALUE : bernstein ? BERNSTEIN : MONOMIAL;
      const width = s.degree + 1;
      for (let d = 0; d < dim; d++) {
        const row = s.coefficients[d]!;
        for (let k = 0; k < width; k++) {
          // Monomial rows arrive highest power first; stored lowest first.
          this.#coefficients[this.#at[i]! + d * width + k] = bernstein ? row[k]! : row[width - 1 - k]!;
        }
      }
      if (s.times) {
        if (s.degree !== 3) throw new RangeError(`segment ${i}: a time-value Bezier of degree ${s.degree}`);
        this.#timesAt[i] = nextTime;
        for (let d = 0; d < dim; d++) for (let k = 0; k < 4; k++) this.#times[nextTime + 4 * d + k] = s.times[d]![k]!;
        nextTime += 4 * dim;
      }
    });
    const jumps = answer.jumps ?? [];
    this.#jumpT = new Float64Array(jumps.map((j) => j.t));
    this.#jumpValue = new Float64Array(jumps.flatMap((j) => j.value));
    const slopes = answer.end_slopes;
    this.#endSlopes = extrapolate === "extend" && slopes ? new Float64Array([...slopes[0]!, ...slopes[1]!]) : undefined;
    const a = this.#starts[0]!;
    const b = this.#ends[n - 1]!;
    this.domain = [a, b];
    this.#a = a;
    this.#b = b;
    this.#below = ulpsFrom(a, -END_ULPS);
    this.#above = ulpsFrom(b, END_ULPS);
  }

  /** The curve at `t`, into `out` (a fresh array when not given). */
  value(t: number, out: Float64Array = new Float64Array(this.dimension)): Float64Array {
    return this.#evaluate(t, 0, out);
  }

  /** The `order`-th derivative with respect to t at `t` (order >= 1), into `out`. */
  derivative(t: number, order: number, out: Float64Array = new Float64Array(this.dimension)): Float64Array {
    if (!Number.isInteger(order) || order < 0) throw new RangeError(`derivative order ${order}`);
    return this.#evaluate(t, order, out);
  }

  #evaluate(t: number, order: number, out: Float64Array): Float64Array {
    if (Number.isNaN(t)) throw new RangeError("t is NaN");
    const a = this.#a;
    const b = this.#b;
    if (t < a && t >= this.#below) t = a;
    else if (t > b && t <= this.#above) t = b;
    if (t < a || t > b) {
      switch (this.extrapolate) {
        case "clamp":
          return order === 0 ? this.#inside(t < a ? a : b, 0, out) : out.fill(0);
        case "error":
          throw new RangeError(`t = ${t} is outside the domain [${a}, ${b}]`);
        case "periodic":
          return this.#inside(wrap(t, a, b), order, out);
        case "extend":
          return this.#extended(t, order, out);
      }
    }
    return this.#inside(t, order, out);
  }

  /** Past an end: its linear extension (`end_slopes`), its jump's value held, or its piece continued. */
  #extended(t: number, order: number, out: Float64Array): Float64Array {
    const before = t < this.#a;
    const end = before ? this.#a : this.#b;
    const slopes = this.#endSlopes;
    if (slopes) {
      if (order >= 2) return out.fill(0);
      const s = before ? 0 : this.dimension;
      if (order === 1) {
        for (let d = 0; d < this.dimension; d++) out[d] = slopes[s + d]!;
        return out;
      }
      this.#inside(end, 0, out);
      for (let d = 0; d < this.dimension; d++) out[d] = out[d]! + slopes[s + d]! * (t - end);
      return out;
    }
    const jump = this.#jumpAt(end);
    if (jump >= 0) return order === 0 ? this.#jumpInto(jump, out) : out.fill(0);
    return this.#segment(before ? 0 : this.segmentCount - 1, t, order, out);
  }

  /** Inside the domain: a jump's value, or the piece that holds t. */
  #inside(t: number, order: number, out: Float64Array): Float64Array {
    if (this.#jumpT.length > 0) {
      const jump = this.#jumpAt(t);
      if (jump >= 0) return order === 0 ? this.#jumpInto(jump, out) : out.fill(0);
    }
    return this.#segment(this.#locate(t), t, order, out);
  }

  #jumpInto(jump: number, out: Float64Array): Float64Array {
    for (let d = 0; d < this.dimension; d++) out[d] = this.#jumpValue[jump * this.dimension + d]!;
    return out;
  }

  /** The index of the jump at exactly `t`, or -1. */
  #jumpAt(t: number): number {
    const times = this.#jumpT;
    let lo = 0;
    let hi = times.length;
    while (lo < hi) {
      const mid = (lo + hi) >>> 1;
      if (times[mid]! < t) lo = mid + 1;
      else hi = mid;
    }
    return lo < times.length && times[lo] === t ? lo : -1;
  }

  /** The last segment starting at or before t (0 before the first), from the last one found. */
  #locate(t: number): number {
    const starts = this.#starts;
    const last = starts.length - 1;
    const i = Math.min(this.#cursor, last);
    if (starts[i]! <= t) {
      // Time moves forward: the same segment or the next, else a search of those after.
      if (i === last || starts[i + 1]! > t) return i;
      if (i + 1 === last || starts[i + 2]! > t) return (this.#cursor = i + 1);
      return (this.#cursor = lastAtOrBelow(starts, t, i + 1, last));
    }
    return (this.#cursor = lastAtOrBelow(starts, t, 0, i));
  }

  /**
   * Segment `i` at t (which may lie outside it: its piece continued). Each
   * form has a function of its own, small enough for V8 to inline: a double
   * passed to a call it does not inline is boxed, an allocation per call.
   */
  #segment(i: number, t: number, order: number, out: Float64Array): Float64Array {
    const form = this.#form[i]!;
    if (form === MONOMIAL) return this.#monomial(i, t, order, out);
    if (form === BERNSTEIN) return this.#bernstein(i, t, order, out);
    if (order > 2) throw new RangeError(`segment ${i} is a Bezier in (time, value): derivatives up to order 2`);
    for (let d = 0; d < this.dimension; d++) this.#timeValue(i, d, t, order, out);
    return out;
  }

  /** A monomial piece: Horner's rule in its variable, with the chain rule's 1/h^order in the local one. */
  #monomial(i: number, t: number, order: number, out: Float64Array): Float64Array {
    const degree = this.#degree[i]!;
    // (Also for a one-key curve's piece, whose h = 0 would make 0 / 0.)
    if (order > degree) return out.fill(0);
    const base = this.#at[i]!;
    const t0 = this.#starts[i]!;
    const h = this.#ends[i]! - t0;
    const variable = this.#variable;
    // A piece of degree 0 is its constant (a one-key curve's has h = 0).
    const x = degree === 0 ? 0 : variable === 0 ? (t - t0) / h : variable === 1 ? t - t0 : t;
    const chain = variable === 0 && order > 0 ? 1 / h ** order : 1;
    for (let d = 0; d < this.dimension; d++) horner(this.#coefficients, base + d * (degree + 1), degree, order, x, chain, out, d);
    return out;
  }

  /** A Bernstein piece: forward differences for the derivative, then de Casteljau, in local u. */
  #bernstein(i: number, t: number, order: number, out: Float64Array): Float64Array {
    const degree = this.#degree[i]!;
    if (order > degree) return out.fill(0);
    const base = this.#at[i]!;
    const t0 = this.#starts[i]!;
    const h = this.#ends[i]! - t0;
    const u = degree === 0 ? 0 : (t - t0) / h;
    const scale = order === 0 ? 1 : falling(degree, order) / h ** order;
    for (let d = 0; d < this.dimension; d++) this.#casteljau(base + d * (degree + 1), degree, order, u, scale, out, d);
    return out;
  }

  /**
   * `out[d]` = `scale` times the `order`-th u-derivative over n!/(n-order)!
   * of the Bezier at `base`, at u: forward differences, then de Casteljau.
   * (Results go into `out`, not returned: a double returned from a call
   * that is not inlined is boxed, an allocation per call.)
   */
  #casteljau(base: number, degree: number, order: number, u: number, scale: number, out: Float64Array, d: number): void {
    const p = this.#scratch;
    for (let k = 0; k <= degree; k++) p[k] = this.#coefficients[base + k]!;
    for (let r = 0; r < order; r++) for (let k = 0; k < degree - r; k++) p[k] = p[k + 1]! - p[k]!;
    const n = degree - order;
    const v = 1 - u;
    for (let r = 0; r < n; r++) for (let k = 0; k < n - r; k++) p[k] = v * p[k]! + u * p[k + 1]!;
    out[d] = scale * p[0]!;
  }

  /** Dimension d of time-value Bezier segment i at t: x(u) = t solved for u, then y(u), y'/x' or (y''x' - y'x'')/x'^3. */
  #timeValue(i: number, d: number, t: number, order: number, out: Float64Array): void {
    const at = this.#timesAt[i]! + 4 * d;
    const x = this.#times;
    const x0 = x[at]!, x1 = x[at + 1]!, x2 = x[at + 2]!, x3 = x[at + 3]!;
    const yAt = this.#at[i]! + 4 * d;
    const c = this.#coefficients;
    const y0 = c[yAt]!, y1 = c[yAt + 1]!, y2 = c[yAt + 2]!, y3 = c[yAt + 3]!;
    const u = solveCubicBezier(x0, x1, x2, x3, t);
    const dx = bezier3Derivative(x0, x1, x2, x3, u);
    const dy = bezier3Derivative(y0, y1, y2, y3, u);
    const ddx = bezier3Second(x0, x1, x2, x3, u);
    const ddy = bezier3Second(y0, y1, y2, y3, u);
    out[d] = order === 0 ? bezier3(y0, y1, y2, y3, u) : order === 1 ? dy / dx : (ddy * dx - dy * ddx) / (dx * dx * dx);
  }
}

/** The last index in [lo, hi] whose start is at or below t (lo when none is): a binary search of sorted starts. */
function lastAtOrBelow(starts: Float64Array, t: number, lo: number, hi: number): number {
  while (lo < hi) {
    const mid = (lo + hi + 1) >>> 1;
    if (starts[mid]! <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/** n (n - 1) ... (n - k + 1). */
function falling(n: number, k: number): number {
  let f = 1;
  for (let j = 0; j < k; j++) f *= n - j;
  return f;
}

/** `out[d]` = `chain` times the `order`-th derivative of sum c_j x^j (c lowest power first at `base`), by Horner's rule. */
function horner(c: Float64Array, base: number, degree: number, order: number, x: number, chain: number, out: Float64Array, d: number): void {
  let sum = 0;
  for (let j = degree; j >= order; j--) sum = sum * x + c[base + j]! * falling(j, order);
  out[d] = chain * sum;
}

/** `t` wrapped into [a, b), as the service wraps it (`a + (t - a) mod span`, clamped). */
function wrap(t: number, a: number, b: number): number {
  const span = b - a;
  if (!(span > 0)) return a;
  let r = (t - a) % span;
  if (r < 0) r += span;
  return Math.min(Math.max(a + r, a), b);
}

function bezier3(p0: number, p1: number, p2: number, p3: number, u: number): number {
  const v = 1 - u;
  return v * v * v * p0 + 3 * v * v * u * p1 + 3 * v * u * u * p2 + u * u * u * p3;
}

function bezier3Derivative(p0: number, p1: number, p2: number, p3: number, u: number): number {
  const v = 1 - u;
  return 3 * (v * v * (p1 - p0) + 2 * v * u * (p2 - p1) + u * u * (p3 - p2));
}

function bezier3Second(p0: number, p1: number, p2: number, p3: number, u: number): number {
  return 6 * ((1 - u) * (p2 - 2 * p1 + p0) + u * (p3 - 2 * p2 + p1));
}

/** The u in [0, 1] where the rising cubic Bezier x(u) (x0 <= t <= x3) equals t: Newton's steps kept inside a shrinking bracket, bisection where a step would leave it. */
function solveCubicBezier(x0: number, x1: number, x2: number, x3: number, t: number): number {
  if (t <= x0) return 0;
  if (t >= x3) return 1;
  let lo = 0;
  let hi = 1;
  let u = (t - x0) / (x3 - x0);
  for (let k = 0; k < 100; k++) {
    const f = bezier3(x0, x1, x2, x3, u) - t;
    if (f === 0) return u;
    if (f < 0) lo = u;
    else hi = u;
    const slope = bezier3Derivative(x0, x1, x2, x3, u);
    let next = u - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next === u || hi - lo <= Number.EPSILON * Math.max(hi, 1e-300)) return next;
    u = next;
  }
  return u;
}
