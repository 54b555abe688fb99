// The TypeScript client (clients/typescript, built to one ES module) against a
// live server: the same checks in Node 20 and inside a headless Chromium page
// served from another origin (so CORS and its exposed headers count, as for a
// front-end). Run by .ci/run after `npm run build` in clients/typescript.
//
//   node tests/browser/client.mjs [path/to/inbetween] [path/to/dist/index.js]
//
// Environment: CHROMIUM  browser binary (default /usr/bin/chromium)

import { readFile } from "node:fs/promises";
import { createServer } from "node:http";
import { dirname, resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { chromium } from "playwright-core";
import { limit, startServer, stopServer } from "./server.mjs";

const binary = process.argv[2] ?? "target/debug/inbetween";
const modulePath = resolve(process.argv[3] ?? "clients/typescript/dist/index.js");
const browserPath = process.env.CHROMIUM ?? "/usr/bin/chromium";

// The checks, self-contained: they run in Node and, as source text, in the page.
// `client` is the module's namespace, `base` the server's origin; the lines
// returned are the log.
async function checks(client, base) {
  const { Inbetween, InbetweenError } = client;
  const api = new Inbetween(base);
  const log = [];
  const check = (condition, message) => {
    if (!condition) throw new Error(message);
  };
  const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

  // sample: the course's Hermite, exact.
  const hermite = await api.sample({
    method: "hermite",
    keyframes: [{ t: 0, value: 1, tangent: 0 }, { t: 1, value: 1, tangent: 1 }],
    samples: { count: 5 },
    derivatives: 1,
  });
  check(same(hermite.t, [0, 0.25, 0.5, 0.75, 1]), `hermite t ${hermite.t}`);
  check(same(hermite.values, [[1], [0.953125], [0.875], [0.859375], [1]]), `hermite values ${JSON.stringify(hermite.values)}`);
  check(same(hermite.derivatives, [[0], [-0.3125], [-0.25], [0.1875], [1]]), `hermite slopes ${JSON.stringify(hermite.derivatives)}`);
  log.push(`sample: hermite values ${JSON.stringify(hermite.values)}`);

  // coefficients: t^3 - t^2 + 1.
  const coefficients = await api.coefficients({
    method: "hermite",
    keyframes: [{ t: 0, value: 1, tangent: 0 }, { t: 1, value: 1, tangent: 1 }],
  });
  check(same(coefficients.segments[0].coefficients, [[1, -1, 0, 1]]), `coefficients ${JSON.stringify(coefficients.segments)}`);
  log.push(`coefficients: ${JSON.stringify(coefficients.segments[0].coefficients)}`);

  // easing: CSS ease, both ends fixed.
  const eased = await api.easing({ easing: { cubic_bezier: [0.25, 0.1, 0.25, 1] }, count: 5 });
  check(same(eased.x, [0, 0.25, 0.5, 0.75, 1]) && eased.y[0] === 0 && eased.y[4] === 1 && eased.y[2] > 0.75,
    `easing ${JSON.stringify(eased)}`);
  log.push(`easing: y ${eased.y.map(y => y.toFixed(4)).join(", ")}`);

  // cameraPath: 4 s at 24 fps, through the keys, unit quaternions.
  const flight = {
    keyframes: [
      { t: 0, position: [0, 2, 10], look_at: [0, 0, 0], fov: 50 },
      { t: 2, position: [8, 3, 6], orientation: [0, 0.38, 0, 0.92], fov: 40 },
      { t: 4, position: [6, 1, -4], look_at: [0, 1, 0], fov: 60 },
    ],
    fps: 24,
  };
  const camera = await api.cameraPath(flight);
  check(camera.fps === 24 && camera.count === 97 && camera.frames.length === 97, `camera: ${camera.fps} fps, ${camera.count} frames`);
  const [first, middle, last] = [camera.frames[0], camera.frames[48], camera.frames[96]];
  check(same(first.position, [0, 2, 10]) && same(middle.position, [8, 3, 6]) && same(last.position, [6, 1, -4]),
    `camera positions ${first.position} ${middle.position} ${last.position}`);
  check(first.fov === 50 && middle.fov === 40 && last.fov === 60, `camera fov ${first.fov} ${middle.fov} ${last.fov}`);
  const worstNorm = Math.max(...camera.frames.map(f => Math.abs(Math.hypot(...f.orientation) - 1)));
  check(worstNorm < 1e-9, `quaternion norm off by ${worstNorm}`);
  log.push(`cameraPath: ${camera.count} frames, quaternion norms within ${worstNorm.toExponential(1)} of 1`);

  // sampleRows: f32 rows named by x-columns, equal to the JSON answer rounded to f32.
  const curve = {
    method: "catmull_rom",
    params: { alpha: 0.5 },
    keyframes: [{ t: 0, value: [0, 0] }, { t: 1, value: [1, 2] }, { t: 2, value: [3, 1] }],
    samples: { count: 33 },
    derivatives: 1,
    include_arc_length: true,
  };
  const [rows, json] = await Promise.all([api.sampleRows(curve), api.sample(curve)]);
  check(same(rows.columns, ["t", "x", "y", "dx", "dy", "s"]), `columns ${rows.columns}`);
  check(rows.count === 33 && rows.dimension === 2 && rows.data instanceof Float32Array && rows.data.length === 33 * 6,
    `rows: count ${rows.count}, dimension ${rows.dimension}, ${rows.data.length} numbers`);
  const expected = {
    t: json.t,
    x: json.values.map(v => v[0]),
    y: json.values.map(v => v[1]),
    dx: json.derivatives.map(v => v[0]),
    dy: json.derivatives.map(v => v[1]),
    s: json.arc_length,
  };
  for (const [name, column] of Object.entries(expected)) {
    const got = rows.column(name);
    check(got.length === 33 && got.every((v, i) => v === Math.fround(column[i])), `column ${name}: ${got} vs ${column}`);
  }
  check(same(Array.from(rows.row(32)), Object.values(expected).map(c => Math.fround(c[32]))), `row 32: ${rows.row(32)}`);
  let unknown = null;
  try { rows.column("z"); } catch (e) { unknown = e; }
  check(unknown instanceof RangeError, `column("z"): ${unknown}`);
  log.push(`sampleRows: ${rows.count} rows of ${rows.columns.join(",")}, equal to the JSON in f32; length ${rows.column("s")[32]}`);

  // cameraPathRows: t,x,y,z,qx,qy,qz,qw,fov.
  const cameraRows = await api.cameraPathRows(flight);
  check(same(cameraRows.columns, ["t", "x", "y", "z", "qx", "qy", "qz", "qw", "fov"]) && cameraRows.count === 97,
    `camera rows: ${cameraRows.columns} x ${cameraRows.count}`);
  check(cameraRows.column("fov").every((v, i) => v === Math.fround(camera.frames[i].fov)) &&
    cameraRows.column("qw").every((v, i) => v === Math.fround(camera.frames[i].orientation[3])), "camera rows differ from the JSON frames");
  log.push(`cameraPathRows: ${cameraRows.count} rows of ${cameraRows.columns.join(",")}`);

  // Errors: a 422 with its pointer, a 400 for an unknown field.
  let error = null;
  try {
    await api.sample({ method: "linear", keyframes: [{ t: 0, value: 0 }, { t: 0, value: 1 }] });
  } catch (e) { error = e; }
  check(error instanceof InbetweenError && error instanceof Error, `no InbetweenError: ${error}`);
  check(error.status === 422 && error.pointer === "/keyframes/1/t" && error.type === "tag:inbetween,2026:problem/unprocessable" &&
    error.title.length > 0 && error.detail.includes("strictly increasing") && error.problem.status === 422,
    `422: ${JSON.stringify(error.problem)}`);
  log.push(`error: ${error.message}`);
  error = null;
  try {
    await api.sample({ method: "linear", keyframes: [{ t: 0, value: 0 }, { t: 1, value: 1 }], samples: { n: 5 } });
  } catch (e) { error = e; }
  check(error instanceof InbetweenError && error.status === 400 && error.type === "tag:inbetween,2026:problem/schema",
    `400: ${error && JSON.stringify(error.problem ?? String(error))}`);
  log.push(`error: ${error.message}`);

  // Every representation by its format (sampleAs, cameraPathAs), and the
  // f32 row decoder on bytes fetched another way.
  const path3 = {
    method: "catmull_rom",
    params: { alpha: 0.5 },
    keyframes: [{ t: 0, value: [0, 0, 0] }, { t: 1, value: [1, 2, 0] }, { t: 2, value: [3, 1, 1] }],
    samples: { count: 5 },
  };
  const csv = await api.sampleAs(path3, "csv");
  check(csv.startsWith("t,x,y,z\r\n0.0,0.0,0.0,0.0\r\n") && csv.trim().split("\r\n").length === 6, `csv ${JSON.stringify(csv)}`);
  const ndjson = (await api.sampleAs(path3, "ndjson")).trim().split("\n").map(l => JSON.parse(l));
  check(ndjson.length === 5 && same(ndjson[4].value, [3, 1, 1]), `ndjson ${JSON.stringify(ndjson)}`);
  const svg = await api.sampleAs({ ...path3, keyframes: path3.keyframes.map(k => ({ t: k.t, value: k.value.slice(0, 2) })) }, "svg");
  check(svg.includes("<svg") && svg.includes("</svg>"), `svg ${svg.slice(0, 80)}`);
  const gltf = await api.sampleAs(path3, "gltf");
  check(gltf.asset.version === "2.0" && Array.isArray(gltf.animations), `gltf ${JSON.stringify(gltf).slice(0, 120)}`);
  const glb = await api.sampleAs(path3, "glb");
  const magic = String.fromCharCode(...glb.subarray(0, 4));
  check(glb instanceof Uint8Array && magic === "glTF" && new DataView(glb.buffer, glb.byteOffset).getUint32(8, true) === glb.byteLength, `glb ${magic} ${glb.byteLength}`);
  const f32 = await api.sampleAs(path3, "f32");
  check(same(f32.columns, ["t", "x", "y", "z"]) && f32.count === 5, `f32 ${f32.columns} ${f32.count}`);
  const sampledJson = await api.sampleAs(path3, "json");
  check(same(sampledJson.values[4], [3, 1, 1]), `json ${JSON.stringify(sampledJson.values)}`);
  const short = { keyframes: [{ t: 0, position: [0, 2, 10], look_at: [0, 0, 0] }, { t: 1, position: [8, 3, 6], look_at: [0, 0, 0] }], fps: 4 };
  const cameraCsv = await api.cameraPathAs(short, "csv");
  check(cameraCsv.split("\r\n")[0] === "t,x,y,z,qx,qy,qz,qw,fx,fy,fz,ux,uy,uz,fov", `camera csv ${cameraCsv.slice(0, 60)}`);
  const cameraGltf = await api.cameraPathAs(short, "gltf");
  check(cameraGltf.asset.version === "2.0" && cameraGltf.cameras.length === 1, `camera gltf ${JSON.stringify(cameraGltf).slice(0, 120)}`);
  const cameraGlb = await api.cameraPathAs(short, "glb");
  check(String.fromCharCode(...cameraGlb.subarray(0, 4)) === "glTF", "camera glb magic");
  const cameraNdjson = (await api.cameraPathAs(short, "ndjson")).trim().split("\n");
  check(cameraNdjson.length === 5, `camera ndjson ${cameraNdjson.length} lines`);
  const raw = await fetch(`${base}/v1/sample`, { method: "POST", headers: { "content-type": "application/json", accept: "application/octet-stream" }, body: JSON.stringify(path3) });
  const decoded = client.decodeRows(await raw.arrayBuffer(), raw.headers.get("x-columns"), Number(raw.headers.get("x-count")));
  check(same(Array.from(decoded.row(4)), Array.from(f32.row(4))), `decodeRows ${decoded.row(4)}`);
  let refusedHeader = null;
  try { new Inbetween(base, { headers: { Accept: "text/csv" } }); } catch (e) { refusedHeader = e; }
  check(refusedHeader instanceof TypeError && refusedHeader.message.includes("sampleAs"), `accept header: ${refusedHeader}`);
  log.push(`representations: csv, ndjson, svg, gltf, glb, f32 and json of a curve; csv, ndjson, gltf and glb of a camera path; decodeRows of fetched bytes`);

  const catalogue = await api.methods();
  check(catalogue.methods.some(m => m.name === "catmull_rom"), "methods: no catmull_rom");
  check(catalogue.methods.every(m => typeof m.params.properties === "object"), "methods: a params schema without properties");
  log.push(`methods: ${catalogue.methods.length}`);

  // fit(): a parabola's 9 points need 3 cubic spline keys (the README's
  // example), and the answer posted back to sample() meets them there.
  const points = Array.from({ length: 9 }, (_, i) => ({ t: i / 10, value: [i / 10, (i / 10) ** 2] }));
  const fitted = await api.fit({ method: "cubic_spline", points, tolerance: 1e-3 });
  check(fitted.keys === 3 && fitted.tolerance_met === true && fitted.max_error <= 1e-3, `fit: ${JSON.stringify(fitted)}`);
  const back = await api.sample({ method: fitted.method, params: fitted.params, keyframes: fitted.keyframes, samples: { t: points.map(p => p.t) } });
  const worst = Math.max(...back.values.map((v, i) => Math.hypot(v[0] - points[i].value[0], v[1] - points[i].value[1])));
  check(Math.abs(worst - fitted.max_error) <= 1e-15, `fit: max_error ${fitted.max_error}, measured ${worst}`);
  log.push(`fit: ${fitted.keys} keys for ${fitted.points} points, max error ${fitted.max_error}`);

  // animation(): a curve track is /v1/sample's curve at the clock's times,
  // and a slerp track's midpoint between two keys a quarter turn apart is
  // the eighth turn (about y: [0, sin(pi/8), 0, cos(pi/8)]).
  const clip = await api.animation({
    samples: { t: [0, 0.5, 1] },
    tracks: [
      { name: "ship.position", method: "linear", keyframes: [{ t: 0, value: [0, 0, 0] }, { t: 1, value: [2, 4, 6] }] },
      { name: "ship.quaternion", rotation: "slerp", keyframes: [{ t: 0, rotation: [0, 0, 0, 1] }, { t: 1, euler: { angles: [0, Math.PI / 2, 0] } }] },
    ],
  });
  const [position, turn] = clip.tracks;
  check(clip.count === 3 && position.type === "vector" && position.values.join() === "0,0,0,1,2,3,2,4,6", `animation: ${JSON.stringify(clip)}`);
  const eighth = [0, Math.sin(Math.PI / 8), 0, Math.cos(Math.PI / 8)];
  check(turn.type === "quaternion" && turn.values.slice(4, 8).every((q, k) => Math.abs(q - eighth[k]) <= 1e-15), `animation: ${JSON.stringify(turn)}`);
  const clipCsv = await api.animationAs({ samples: { t: [0] }, tracks: [{ name: "lamp.intensity", method: "step", keyframes: [{ t: 0, value: 3 }] }] }, "csv");
  check(clipCsv === "t,lamp.intensity\r\n0.0,3.0\r\n", `animation csv: ${JSON.stringify(clipCsv)}`);
  log.push(`animation: ${clip.tracks.length} tracks of ${clip.count} samples`);
  return log;
}

// The client's local evaluator (`pieces`) against /v1/sample: every method,
// in every variable and basis the service writes, under clamp, extend and
// periodic, at 1000 times each (the breaks, the ends, and times spread
// over the domain and a quarter of it either side): values, first and
// second derivatives within 1e-12 of the curve's scale.
async function localChecks(client, base) {
  const { Inbetween, Pieces } = client;
  const api = new Inbetween(base);
  const log = [];
  const keys2 = [[0, [0, 0]], [0.7, [1, 2]], [1.5, [3, 1]], [2.25, [2.5, -1]], [4, [4, 0.5]], [5, [6, 2]]];
  const keys1 = [[0, 0], [1, 2], [1.5, 1.5], [3, 4], [3.5, -1], [5, 0]];
  const timed = (keys) => keys.map(([t, value]) => ({ t, value }));
  const curves = [
    { method: "step", keyframes: timed(keys1) },
    { method: "step", params: { hold: "next" }, keyframes: timed(keys2) },
    { method: "linear", keyframes: timed(keys2) },
    { method: "lagrange", keyframes: timed(keys1) },
    { method: "hermite", keyframes: keys1.map(([t, value], i) => i === 2 ? { t, value, in_tangent: 1, out_tangent: -2 } : { t, value, tangent: i - 2 }) },
    { method: "quadratic_spline", keyframes: timed(keys2) },
    { method: "cubic_spline", keyframes: timed(keys2) },
    { method: "cubic_spline", params: { bc: { clamped: [0, 0] } }, keyframes: timed(keys1) },
    { method: "cubic_spline", keyframes: timed(keys2), transform: { translate: [1, -2], scale: [2, 0.5] } },
    { method: "monotone_cubic", keyframes: timed(keys1) },
    { method: "catmull_rom", keyframes: timed(keys2) },
    { method: "catmull_rom", params: { alpha: 0.5, timing: "smooth" }, keyframes: timed(keys2) },
    { method: "kochanek_bartels", params: { tension: 0.3, bias: -0.2, continuity: 0.1 }, keyframes: timed(keys1) },
    { method: "bezier", keyframes: [[0, 0], [1, 3], [3, 3.5], [4, -1], [6, 2]].map(value => ({ value })) },
    { method: "composite_bezier", keyframes: timed(keys2) },
    { method: "bspline", params: { degree: 3 }, keyframes: [[0, 0], [1, 3], [3, 3.5], [4, -1], [6, 2], [7, 0], [9, 1]].map(value => ({ value })) },
    { method: "animation_curve", keyframes: [
      { t: 0, value: 0 }, { t: 1, value: 2, interpolation: "linear" }, { t: 2, value: 5, interpolation: "constant" },
      { t: 3, value: 1, handle_type: "vector" }, { t: 4.5, value: 3 }, { t: 6, value: 2, interpolation: "constant" }, { t: 7, value: -1 }] },
    { method: "animation_curve", keyframes: [
      { t: 0, value: [0, 1] }, { t: 1, value: [2, 0] }, { t: 2.5, value: [1, 3], left_handle_type: "free", left_handle: { t: 2.1, value: [1.5, 3.5] } }, { t: 4, value: [4, 2] }] },
  ];
  // /v1/sample's Lagrange second derivative (barycentric) is off by 1.4e-12
  // of its scale near t = 5: at t = 4.999933242797852 mpmath (50 digits)
  // gives 154.98370520806369, the pieces 154.98370520806372, the service
  // 154.98370520827692.
  const bound = (curve, name) => (curve.method === "lagrange" && name === "d2" ? 2e-12 : 1e-12);
  let seed = 12345;
  const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  let worst = 0;
  let compared = 0;
  for (const curve of curves) {
    const forms = curve.method === "animation_curve" ? [{ basis: "bernstein" }]
      : [{ variable: "local" }, { variable: "shifted" }, { variable: "global" }, { basis: "bernstein" }];
    for (const extrapolate of ["clamp", "extend", "periodic"]) {
      for (const form of forms) {
        const pieces = await api.pieces({ ...curve, ...form, extrapolate });
        const [a, b] = pieces.domain;
        const span = b - a;
        const times = [a, b];
        const coefficients = await api.coefficients({ ...curve, ...form, extrapolate });
        for (const s of coefficients.segments) times.push(s.interval[0], s.interval[1]);
        while (times.length < 1000) times.push(a - 0.25 * span + 1.5 * span * random());
        const ts = times;
        const sampled = await api.sample({ ...curve, samples: { t: ts }, derivatives: 2, extrapolate });
        // The bound 1e-12 of the curve's scale where evaluating the pieces
        // is that well conditioned; times the conditioning the answer
        // reports (Horner's error is within 2 n eps 10^digits_lost of the
        // curve's size), and past the ends under extend by max(1, |u|)^n,
        // which a degree-n piece continued to local u amplifies its
        // coefficients' rounding by.
        const lost = Math.max(...coefficients.segments.map(s => s.digits_lost));
        const ends = [coefficients.segments[0], coefficients.segments.at(-1)];
        const factor = t => {
          let f = 10 ** lost;
          if (extrapolate === "extend" && (t < a || t > b)) {
            const s = t < a ? ends[0] : ends[1];
            const u = (t - s.interval[0]) / (s.interval[1] - s.interval[0]);
            f *= Math.max(1, Math.abs(u), Math.abs(1 - u)) ** s.degree;
          }
          return f;
        };
        const dim = pieces.dimension;
        const out = new Float64Array(dim);
        const quantities = [["value", sampled.values, t => pieces.value(t, out)],
          ["d1", sampled.derivatives, t => pieces.derivative(t, 1, out)],
          ["d2", sampled.second_derivatives, t => pieces.derivative(t, 2, out)]];
        for (const [name, rows, local] of quantities) {
          const scale = Math.max(1e-300, ...rows.flat().map(Math.abs));
          ts.forEach((t, i) => {
            const got = local(t);
            for (let d = 0; d < dim; d++) {
              const error = Math.abs(got[d] - rows[i][d]) / scale / factor(t);
              compared += 1;
              if (!(error <= bound(curve, name))) throw new Error(`${curve.method} ${JSON.stringify(curve.params ?? {})} ${JSON.stringify(form)} ${extrapolate}: ${name} at t = ${t}: ${got[d]} locally, ${rows[i][d]} sampled (scale ${scale})`);
              worst = Math.max(worst, error);
            }
          });
        }
      }
    }
  }
  // A one-key curve (h = 0): derivatives 0, not 0 / 0.
  const one = await api.pieces({ method: "step", keyframes: [{ t: 0, value: 1 }] });
  if (one.derivative(0, 1)[0] !== 0 || one.value(3)[0] !== 1) throw new Error(`one key: ${one.derivative(0, 1)} ${one.value(3)}`);
  // An animation_curve answer read with another extrapolation than it was computed for is refused.
  const clampedAnswer = await api.coefficients({ method: "animation_curve", keyframes: [{ t: 0, value: 0 }, { t: 1, value: 1 }], basis: "bernstein" });
  let mismatch = null;
  try { new Pieces(clampedAnswer, "extend"); } catch (e) { mismatch = e; }
  if (!(mismatch instanceof RangeError)) throw new Error(`extrapolate mismatch: ${mismatch}`);
  // extrapolate "error": inside as the curve, outside a RangeError.
  const strict = await api.pieces({ method: "linear", keyframes: timed(keys1), extrapolate: "error" });
  let outside = null;
  try { strict.value(5.5); } catch (e) { outside = e; }
  if (!(outside instanceof RangeError) || strict.value(2.25)[0] !== 2.75) throw new Error(`extrapolate error: ${outside}, ${strict.value(2.25)}`);
  log.push(`pieces: ${compared} numbers of ${curves.length} curves agree with /v1/sample within ${worst.toExponential(1)} of their scale`);
  return log;
}

async function inNode(base) {
  const client = await import(pathToFileURL(modulePath).href);
  return [...await checks(client, base), ...await localChecks(client, base)];
}

// The page comes from a server of its own on 127.0.0.1 (another port), a
// different origin from the API's: every call is a cross-origin fetch, as from
// a front-end's dev server, so CORS and the exposed x-columns / x-count count.
// The client README's page snippet (the ```js block after "A page that
// fetches the pieces once"), as written but for the server's URL, in a page
// whose import map resolves "inbetween-client" to the built module.
async function readmePage(base) {
  const lines = (await readFile(resolve(dirname(modulePath), "../README.md"), "utf8")).split("\n");
  const mention = lines.findIndex(l => l.startsWith("A page that fetches the pieces once"));
  const open = lines.findIndex((l, i) => i > mention && l === "```js");
  const close = lines.findIndex((l, i) => i > open && l === "```");
  if (mention < 0 || open < 0 || close < 0) throw new Error("the client README has no page snippet after 'A page that fetches the pieces once'");
  const snippet = lines.slice(open + 1, close).join("\n");
  if (!snippet.includes("http://127.0.0.1:8080")) throw new Error("the page snippet does not use http://127.0.0.1:8080");
  return `<!doctype html><title>play</title><link rel="icon" href="data:,">
    <script type="importmap">{"imports": {"inbetween-client": "/client/index.js"}}</script>
    <div id="box" style="width: 10px; height: 10px; background: red"></div>
    <script type="module">${snippet.replaceAll("http://127.0.0.1:8080", base)}</script>`;
}

async function servePage(base) {
  const play = await readmePage(base);
  const modules = new Map();
  for (const name of ["index.js", "pieces.js"]) {
    modules.set(`/client/${name}`, await readFile(resolve(dirname(modulePath), name), "utf8"));
  }
  const html = `<!doctype html><title>client</title><link rel="icon" href="data:,"><script type="module">
    import * as inbetween from "./index.js";
    window.inbetween = inbetween;
    document.title = "ready";
  </script>`;
  const server = createServer((req, res) => {
    const path = new URL(req.url, "http://x").pathname;
    if (path === "/client/play/") {
      res.writeHead(200, { "content-type": "text/html; charset=utf-8" }).end(play);
    } else if (path === "/client/") {
      res.writeHead(200, { "content-type": "text/html; charset=utf-8" }).end(html);
    } else if (modules.has(path)) {
      res.writeHead(200, { "content-type": "text/javascript; charset=utf-8" }).end(modules.get(path));
    } else {
      res.writeHead(404).end();
    }
  });
  await new Promise((resolve, reject) => server.once("error", reject).listen(0, "127.0.0.1", resolve));
  return { server, origin: `http://127.0.0.1:${server.address().port}` };
}

async function inBrowser(browser, base) {
  const { server, origin } = await servePage(base);
  const page = await browser.newPage();
  page.setDefaultTimeout(30000);
  const errors = [];
  // Chromium logs every 4xx answer; the 422 and the 400 are the checks' own.
  const asked = /^Failed to load resource: the server responded with a status of (400|422) /;
  page.on("console", m => {
    if (m.type() === "error" && !(asked.test(m.text()) && m.location().url.startsWith(`${base}/v1/sample`))) {
      errors.push(`console error: ${m.text()} (${m.location().url})`);
    }
  });
  page.on("pageerror", e => errors.push(`page error: ${e.message}`));
  page.on("request", r => {
    if (!r.url().startsWith(`${origin}/client/`) && !r.url().startsWith(`${base}/`)) errors.push(`unexpected request: ${r.url()}`);
  });
  try {
    await page.goto(`${origin}/client/`);
    await page.waitForFunction(() => document.title === "ready");
    const lines = [
      ...await page.evaluate(`(${checks.toString()})(window.inbetween, ${JSON.stringify(base)})`),
      ...await page.evaluate(`(${localChecks.toString()})(window.inbetween, ${JSON.stringify(base)})`),
    ];
    if (errors.length) throw new Error(errors.join("; "));
    lines.push(await playsTheReadmePage(page, origin));
    if (errors.length) throw new Error(errors.join("; "));
    return [`page at ${origin}, API at ${base}`, ...lines];
  } catch (e) {
    throw errors.length ? new Error(`${e.message}; ${errors.join("; ")}`, { cause: e }) : e;
  } finally {
    await page.close();
    server.close();
  }
}

// The README's page moves its box along the curve, frame after frame: the
// translations it sets change, and stay within the keys' reach (x in
// [0, 400]; a centripetal Catmull-Rom does not overshoot these keys far).
async function playsTheReadmePage(page, origin) {
  await page.goto(`${origin}/client/play/`);
  const read = () => page.evaluate(() => document.querySelector("#box").style.transform);
  await page.waitForFunction(() => document.querySelector("#box").style.transform !== "");
  const seen = new Set();
  for (let k = 0; k < 10; k++) {
    seen.add(await read());
    await page.waitForTimeout(50);
  }
  for (const transform of seen) {
    const m = /^translate\((-?[\d.e+-]+)px, (-?[\d.e+-]+)px\)$/.exec(transform);
    if (!m || !(Number(m[1]) >= -1 && Number(m[1]) <= 401) || !(Math.abs(Number(m[2])) <= 120)) {
      throw new Error(`README page: box at ${transform}`);
    }
  }
  if (seen.size < 3) throw new Error(`README page: the box sat at ${[...seen].join(" | ")}`);
  return `README page: the box moved through ${seen.size} positions in 0.5 s`;
}

async function run() {
  const { server, address } = startServer(binary);
  let browser;
  const results = [];
  try {
    const base = `http://${await address}`;
    const tests = [
      ["node", () => inNode(base)],
      ["chromium", async () => {
        browser = await chromium.launch({
          executablePath: browserPath,
          args: [
            "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
          ],
        });
        return inBrowser(browser, base);
      }],
    ];
    for (const [name, test] of tests) {
      try {
        for (const line of await test()) console.log(`client (${name}): ${line}`);
        results.push(true);
      } catch (e) {
        console.error(`client (${name}): FAILED: ${e.stack ?? e}`);
        results.push(false);
      }
    }
  } finally {
    if (browser) await browser.close();
    await stopServer(server);
  }
  return results;
}

try {
  const results = await Promise.race([run(), limit(120000, "client tests")]);
  const passed = results.filter(Boolean).length;
  console.log(`client: ${passed} passed, ${results.length - passed} failed`);
  process.exit(passed === results.length ? 0 : 1);
} catch (e) {
  console.error(e.stack ?? String(e));
  console.log("client: 0 passed, 1 failed");
  process.exit(1);
}
