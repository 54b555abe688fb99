// Every endpoint through the client, then an error handled on purpose; run
// against a live server it exits 0. .ci/run type-checks this file
// (`npm run check`, tsc --noEmit); the lines marked @ts-expect-error (in
// `refused`, which is type-checked but never called) must stay errors, so the
// generated types keep refusing what the server refuses.

import { Inbetween, InbetweenError, type CameraPathRequest, type SampleRequest } from "./src/index.js";

const api = new Inbetween("http://127.0.0.1:8080");

// The cubic Hermite of the course, five samples with first derivatives.
const hermite: SampleRequest = {
  method: "hermite",
  keyframes: [
    { t: 0, value: 1, tangent: 0 },
    { t: 1, value: 1, tangent: 1 },
  ],
  samples: { count: 5 },
  derivatives: 1,
};
const sampled = await api.sample(hermite);
const slopes: number[][] | undefined = sampled.derivatives;
console.log(sampled.t, sampled.values, slopes);

// Its polynomial, highest power first.
const { segments } = await api.coefficients({
  method: "hermite",
  keyframes: [
    { t: 0, value: 1, tangent: 0 },
    { t: 1, value: 1, tangent: 1 },
  ],
  variable: "global",
});
const cubic: number[] = segments[0]!.coefficients[0]!;
console.log(cubic);

// The same curve evaluated here, from its pieces, as /v1/sample would.
const local = await api.pieces({
  method: "hermite",
  keyframes: [
    { t: 0, value: 1, tangent: 0 },
    { t: 1, value: 1, tangent: 1 },
  ],
  extrapolate: "extend",
});
const at = new Float64Array(local.dimension);
console.log(local.domain, local.value(0.25, at)[0], local.derivative(0.25, 1, at)[0]);

// Questions about a curve: its box, the point nearest to the mouse, its hull.
const { answers } = await api.query({
  method: "bezier",
  keyframes: [{ value: [0, 0] }, { value: [1, 2] }, { value: [3, 1] }, { value: [2, -1] }],
  queries: [{ bounds: {} }, { nearest: { point: [1.5, 0] } }, { hull: {} }],
});
for (const answer of answers) {
  if ("bounds" in answer) console.log(answer.bounds.min, answer.bounds.max);
  if ("nearest" in answer) console.log(answer.nearest.t, answer.nearest.distance);
  if ("hull" in answer) console.log(answer.hull.vertices, answer.hull.contains_curve);
}

// An easing curve on its own.
const eased = await api.easing({ easing: { cubic_bezier: [0.25, 0.1, 0.25, 1] }, count: 5 });
console.log(eased.x, eased.y);

// A camera flight, for three.js.
const flight: CameraPathRequest = {
  keyframes: [
    { t: 0, position: [0, 2, 10], look_at: [0, 0, 0], fov: 50 },
    { t: 2, position: [8, 3, 6], orientation: [0, 0.38, 0, 0.92], fov: 40 },
    { t: 4, position: [6, 1, -4], look_at: [0, 1, 0], fov: 60 },
  ],
  fps: 24,
};
const { fps, frames } = await api.cameraPath(flight);
const first = frames[0]!;
console.log(fps, first.position, first.orientation, first.fov);

// f32 rows for a WebGL buffer: t, x, y, dx, dy, s.
const rows = await api.sampleRows({
  method: "catmull_rom",
  params: { alpha: 0.5 },
  keyframes: [
    { t: 0, value: [0, 0] },
    { t: 1, value: [1, 2] },
    { t: 2, value: [3, 1] },
  ],
  samples: { fps: 24 },
  derivatives: 1,
  include_arc_length: true,
});
const xs: Float32Array = rows.column("x");
const buffer: Float32Array = rows.data;
console.log(rows.columns.join(","), rows.count, xs, buffer.length, rows.row(0));

const cameraRows = await api.cameraPathRows(flight);
console.log(cameraRows.columns, cameraRows.column("qw"));

const catalogue = await api.methods();
console.log(catalogue.methods.map(m => `${m.name}: ${m.min_keys_rule}`));

// Errors are InbetweenError, with the problem document: here on purpose (two
// keys at the same t), caught, printed, and the example goes on to exit 0.
try {
  await api.sample({ method: "linear", keyframes: [{ t: 0, value: 0 }, { t: 0, value: 1 }] });
} catch (e) {
  if (!(e instanceof InbetweenError)) throw e;
  const where: string | undefined = e.pointer;
  console.log(e.status, e.type, e.title, e.detail, where, e.problem);
}

// What the types refuse: compile errors, never sent. The function is only
// type-checked, never called (the server would answer each with a 400 or 422).
export async function refused(api: Inbetween, flight: CameraPathRequest): Promise<void> {
  // @ts-expect-error: not a method
  await api.sample({ method: "smoothstep", keyframes: [{ t: 0, value: 0 }] });
  // @ts-expect-error: linear takes no params
  await api.sample({ method: "linear", params: { alpha: 0.5 }, keyframes: [{ t: 0, value: 0 }] });
  // @ts-expect-error: keyframes are required
  await api.coefficients({ method: "cubic_spline" });
  // @ts-expect-error: not a query
  await api.query({ method: "linear", keyframes: [{ t: 0, value: 0 }, { t: 1, value: 1 }], queries: [{ area: {} }] });
  // @ts-expect-error: a Penner name, cubic_bezier or steps
  await api.easing({ easing: "ease_in_out_wobble" });
  // @ts-expect-error: samples has no field `n`
  await api.sampleRows({ method: "linear", keyframes: [{ t: 0, value: 0 }, { t: 1, value: 1 }], samples: { n: 5 } });
  // @ts-expect-error: extrapolate is clamp, extend, periodic or error
  await api.pieces({ method: "linear", keyframes: [{ t: 0, value: 0 }, { t: 1, value: 1 }], extrapolate: "mirror" });
  // @ts-expect-error: the orientation interpolation is slerp or squad
  await api.cameraPath({ keyframes: flight.keyframes, orientation: "lerp" });
}
