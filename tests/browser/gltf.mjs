// glTF answers against the Khronos glTF-Validator and three.js. Every kind of
// asset the service writes (exact CUBICSPLINE / LINEAR / STEP tracks, baked
// tracks, camera paths with and without fov keys, `bake: true`), as .gltf and
// as .glb, must validate with no error and no warning; then a Chromium page
// (on an origin of its own) fetches each one from the server, three.js's
// GLTFLoader loads it and its AnimationMixer plays it: at times on and a hair either side of every key (curves, asked for
// with `samples.t`) and at every frame (camera paths), the node's position
// and quaternion are the service's JSON answer. Run by .ci/run.
//
//   node tests/browser/gltf.mjs [path/to/inbetween]
//
// three.js interpolates in f32 (Float32Array tracks) on values of magnitude
// <= 10 here: a few f32 ulps of 10 is ~1e-6, so TOLERANCE = 1e-5 leaves a
// margin and still catches any wrong tangent scale or key. Quaternions are
// compared up to sign (q and -q are one rotation). three.js does not play
// KHR_animation_pointer channels (the yfov): the Rust tests (tests/gltf.rs)
// play those with the spec's formulas.
//
// Environment: CHROMIUM  browser binary (default /usr/bin/chromium)

import { fileURLToPath } from "node:url";
import path from "node:path";
import { chromium } from "playwright-core";
import { limit, serveThree, startServer, stopServer } from "./server.mjs";
import validator from "gltf-validator";

const binary = process.argv[2] ?? "target/debug/inbetween";
const browserPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const here = path.dirname(fileURLToPath(import.meta.url));
const TOLERANCE = 1e-5;
const EPS = 1e-4;

const KEYS = [
  { t: 0, value: [0, 0, 0] },
  { t: 1, value: [2, 1, -1] },
  { t: 2.5, value: [3, 4, 0.5] },
  { t: 4, value: [6, 2, 2] },
];
// On, and a hair either side of, every key; and between keys.
const TIMES = [0, EPS, 0.4, 1 - EPS, 1, 1 + EPS, 1.7, 2.5 - EPS, 2.5, 2.5 + EPS, 3.3, 4 - EPS, 4];

const axisAngle = ([x, y, z], angle) => {
  const s = Math.sin(angle / 2) / Math.hypot(x, y, z);
  return [x * s, y * s, z * s, Math.cos(angle / 2)];
};
// The centripetal Catmull-Rom of the camera default with linear timing (cubic pieces).
const KEYS_TIMING = { alpha: 0.5, timing: "keys" };
const CAMERA_KEYS = [
  { t: 0, position: [0, 2, 10], orientation: axisAngle([0, 1, 0], 0), fov: 50 },
  { t: 1, position: [8, 3, 6], orientation: axisAngle([0, 1, 0], 0.8), fov: 40 },
  { t: 2.5, position: [6, 1, -4], orientation: axisAngle([1, 1, 0], 2), fov: 60 },
];

// Each case: [name, endpoint, request, channel interpolations the extras report].
const CASES = [
  ["catmull_rom, exact", "/v1/sample", { method: "catmull_rom", keyframes: KEYS, samples: { t: TIMES } }, { translation: "CUBICSPLINE" }],
  ["linear, exact", "/v1/sample", { method: "linear", keyframes: KEYS, samples: { t: TIMES } }, { translation: "LINEAR" }],
  ["step, exact", "/v1/sample", { method: "step", keyframes: KEYS, samples: { t: TIMES } }, { translation: "STEP" }],
  [
    "bezier degree 3 by arc length, baked",
    "/v1/sample",
    { method: "bezier", keyframes: KEYS.map(k => ({ value: k.value })), samples: { fps: 30, duration: 2 }, parameterization: "arc_length" },
    { translation: "LINEAR" },
  ],
  [
    "camera, slerp with fov keys, exact",
    "/v1/camera-path",
    // Linear timing: cubic pieces, exact in glTF (the default, smooth timing, is of degree 9 and baked).
    { keyframes: CAMERA_KEYS, orientation: "slerp", position_method: "catmull_rom", params: KEYS_TIMING, fov_interpolation: "linear", fps: 24, gltf: { zfar: 500, aspect_ratio: 1.5 } },
    { translation: "CUBICSPLINE", rotation: "LINEAR", "/cameras/0/perspective/yfov": "LINEAR" },
  ],
  [
    // At 10000 fps, so that frames fall 1e-4 either side of every key (before the last); 21 of them are compared.
    "camera, slerp, exact, around the keys",
    "/v1/camera-path",
    { keyframes: CAMERA_KEYS, orientation: "slerp", position_method: "catmull_rom", params: KEYS_TIMING, fov_interpolation: "linear", fps: 10000 },
    { translation: "CUBICSPLINE", rotation: "LINEAR", "/cameras/0/perspective/yfov": "LINEAR" },
    [0, EPS, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1 - EPS, 1, 1 + EPS, 1.2, 1.4, 1.6, 1.8, 2, 2.2, 2.35, 2.45, 2.5 - EPS, 2.5],
  ],
  [
    "camera, squad, no fov keys, baked",
    "/v1/camera-path",
    { keyframes: CAMERA_KEYS.map(({ fov, ...k }) => k), orientation: "squad", fps: 24, params: KEYS_TIMING },
    { translation: "CUBICSPLINE", rotation: "LINEAR" },
  ],
  [
    "camera, default (smooth) timing, baked",
    "/v1/camera-path",
    { keyframes: CAMERA_KEYS.map(({ fov, ...k }) => k), orientation: "squad", fps: 24 },
    { translation: "LINEAR", rotation: "LINEAR" },
  ],
  [
    "camera, bake: true",
    "/v1/camera-path",
    { keyframes: CAMERA_KEYS, orientation: "slerp", fps: 24, gltf: { bake: true, node: "cam" } },
    { translation: "LINEAR", rotation: "LINEAR", "/cameras/0/perspective/yfov": "LINEAR" },
  ],
];


async function post(base, endpoint, body, accept) {
  const r = await fetch(`${base}${endpoint}`, {
    method: "POST",
    headers: { "content-type": "application/json", accept },
    body: JSON.stringify(body),
  });
  const bytes = new Uint8Array(await r.arrayBuffer());
  if (r.status !== 200) throw new Error(`${endpoint} ${accept}: ${r.status} ${new TextDecoder().decode(bytes)}`);
  if (r.headers.get("content-type") !== accept) throw new Error(`content-type ${r.headers.get("content-type")}`);
  return bytes;
}

// The service's own answer: [{t, position, quaternion?}].
async function expected(base, endpoint, body, pick) {
  const answer = JSON.parse(new TextDecoder().decode(await post(base, endpoint, body, "application/json")));
  if (endpoint === "/v1/sample") {
    // Shown at its frame's clock time (a grid in distance: k / fps from the start).
    const fps = body.parameterization === "arc_length" ? body.samples.fps : null;
    return answer.t.map((t, i) => ({ t: fps ? answer.domain[0] + i / fps : t, position: answer.values[i] }));
  }
  const frames = answer.frames.map(f => ({ t: f.t, position: f.position, quaternion: f.orientation }));
  if (!pick) return frames;
  // The frames at the picked times (frame k is at k / fps).
  return pick.map(t => {
    const f = frames[Math.round(t * body.fps)];
    if (!f || Math.abs(f.t - t) > 1e-9) throw new Error(`no frame at ${t}`);
    return f;
  });
}

// In the page: fetches the asset from the server (POST, CORS), loads it with
// GLTFLoader and plays it at `times`; returns [{position, quaternion}].
async function playInThree(page, base, endpoint, body, accept, times) {
  return page.evaluate(
    async ({ url, body, accept, times }) => {
      const THREE = await import("three");
      const { GLTFLoader } = await import("three/addons/loaders/GLTFLoader.js");
      const r = await fetch(url, { method: "POST", headers: { "content-type": "application/json", accept }, body: JSON.stringify(body) });
      if (r.status !== 200 || r.headers.get("content-type") !== accept) throw new Error(`page fetch: ${r.status} ${r.headers.get("content-type")}`);
      const input = accept === "model/gltf-binary" ? await r.arrayBuffer() : await r.text();
      const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(input, "", resolve, reject));
      if (gltf.animations.length !== 1) throw new Error(`${gltf.animations.length} animations`);
      const node = gltf.scene.children[0];
      const mixer = new THREE.AnimationMixer(gltf.scene);
      // Played once and held at its end (a repeating clip wraps its end to 0).
      const action = mixer.clipAction(gltf.animations[0]);
      action.setLoop(THREE.LoopOnce);
      action.clampWhenFinished = true;
      action.play();
      return times.map(t => {
        mixer.setTime(t);
        return { position: node.position.toArray(), quaternion: node.quaternion.toArray(), camera: node.isCamera === true && gltf.cameras[0] === node };
      });
    },
    { url: `${base}${endpoint}`, body, accept, times },
  );
}

function compare(name, want, got) {
  let worst = 0;
  const bad = [];
  want.forEach((w, i) => {
    const g = got[i];
    const check = (a, b, what) =>
      a.forEach((x, d) => {
        const err = Math.abs(x - b[d]);
        worst = Math.max(worst, err);
        if (!(err <= TOLERANCE)) bad.push(`t = ${w.t}: ${what} ${JSON.stringify(a)} vs service ${JSON.stringify(b)}`);
      });
    check(g.position, w.position, "position");
    if (w.quaternion) {
      const dot = g.quaternion.reduce((s, x, d) => s + x * w.quaternion[d], 0);
      check(g.quaternion, w.quaternion.map(x => x * Math.sign(dot || 1)), "quaternion");
      if (!g.camera) bad.push("the animated node is not gltf.cameras[0]");
    }
  });
  if (bad.length) throw new Error(`${name}: ${bad.length} disagreements: ${bad.slice(0, 4).join("; ")}`);
  return worst;
}

async function run() {
  const { server, address } = startServer(binary);
  let browser;
  let pageServer;
  let failed = 0;
  try {
    const base = `http://${await address}`;
    browser = await chromium.launch({
      executablePath: browserPath,
      args: ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"],
    });
    const page = await browser.newPage();
    pageServer = await serveThree(path.join(here, "node_modules"));
    await page.goto(`${pageServer.origin}/`);
    for (const [name, endpoint, body, channels, pick] of CASES) {
      try {
        const want = await expected(base, endpoint, body, pick);
        for (const [accept, glb] of [["model/gltf+json", false], ["model/gltf-binary", true]]) {
          const asset = await post(base, endpoint, body, accept);
          const report = await validator.validateBytes(asset, { maxIssues: 100 });
          const { numErrors, numWarnings } = report.issues;
          if (numErrors || numWarnings) {
            throw new Error(`${name} (${accept}): glTF-Validator: ${numErrors} errors, ${numWarnings} warnings: ${JSON.stringify(report.issues.messages.slice(0, 4))}`);
          }
          const doc = glb ? null : JSON.parse(new TextDecoder().decode(asset));
          if (doc) {
            const reported = doc.animations[0].extras.inbetween.channels;
            const interpolations = Object.fromEntries(Object.entries(reported).map(([k, v]) => [k, v.interpolation]));
            if (JSON.stringify(interpolations, Object.keys(interpolations).sort()) !== JSON.stringify(channels, Object.keys(channels).sort())) {
              throw new Error(`${name}: channels ${JSON.stringify(interpolations)}, expected ${JSON.stringify(channels)}`);
            }
          }
          const got = await playInThree(page, base, endpoint, body, accept, want.map(w => w.t));
          const worst = compare(`${name} (${accept})`, want, got);
          const infos = report.issues.messages.map(m => m.code);
          console.log(`gltf (${name}, ${glb ? "glb" : "gltf"}): valid${infos.length ? ` (info: ${[...new Set(infos)].join(", ")})` : ""}, three.js agrees at ${want.length} times, worst ${worst.toExponential(2)}`);
        }
      } catch (e) {
        failed += 1;
        console.error(`gltf (${name}): FAILED: ${e.message}`);
      }
    }
  } finally {
    if (browser) await browser.close();
    if (pageServer) pageServer.server.close();
    await stopServer(server);
  }
  return failed;
}

try {
  const failed = await Promise.race([run(), limit(180000, "glTF comparison")]);
  console.log(`gltf: ${CASES.length - failed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
} catch (e) {
  console.error(e.stack ?? String(e));
  console.log("gltf: 0 passed, 1 failed");
  process.exit(1);
}
