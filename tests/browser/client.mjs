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
import { resolve } from "node:path";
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

  const catalogue = await api.methods();
  check(catalogue.methods.some(m => m.name === "catmull_rom"), "methods: no catmull_rom");
  log.push(`methods: ${catalogue.methods.length}`);
  return log;
}

async function inNode(base) {
  const client = await import(pathToFileURL(modulePath).href);
  return checks(client, base);
}

// The page comes from a server of its own on 127.0.0.1 (another port), a
// different origin from the API's: every call is a cross-origin fetch, as from
// a front-end's dev server, so CORS and the exposed x-columns / x-count count.
async function servePage() {
  const source = await readFile(modulePath, "utf8");
  const html = `<!doctype html><title>client</title><link rel="icon" href="data:,"><script type="module">
    import * as inbetween from "./inbetween.js";
    window.inbetween = inbetween;
    document.title = "ready";
  </script>`;
  const server = createServer((req, res) => {
    const path = new URL(req.url, "http://x").pathname;
    if (path === "/client/") {
      res.writeHead(200, { "content-type": "text/html; charset=utf-8" }).end(html);
    } else if (path === "/client/inbetween.js") {
      res.writeHead(200, { "content-type": "text/javascript; charset=utf-8" }).end(source);
    } else {
      res.writeHead(404).end();
    }
  });
  await new Promise((resolve, reject) => server.once("error", reject).listen(0, "127.0.0.1", resolve));
  return { server, origin: `http://127.0.0.1:${server.address().port}` };
}

async function inBrowser(browser, base) {
  const { server, origin } = await servePage();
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
    const lines = await page.evaluate(`(${checks.toString()})(window.inbetween, ${JSON.stringify(base)})`);
    if (errors.length) throw new Error(errors.join("; "));
    return [`page at ${origin}, API at ${base}`, ...lines];
  } catch (e) {
    throw errors.length ? new Error(`${e.message}; ${errors.join("; ")}`, { cause: e }) : e;
  } finally {
    await page.close();
    server.close();
  }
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
