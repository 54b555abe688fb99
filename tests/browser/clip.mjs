// /v1/animation's JSON answer as three.js plays it: a Chromium page (on an
// origin of its own, so the fetch is cross-origin as from a front-end)
// fetches a clip of curve, rotation and camera tracks, reads it with
// THREE.AnimationClip.parse as it is, plays it with an AnimationMixer on a
// scene of named objects, and at 20 of the clip's times the objects'
// positions, quaternions, scales and custom properties (a light's
// intensity, a camera's fov, a number of an object's own) are the JSON's.
// Then the same clip as glTF (.gltf and .glb): the Khronos glTF-Validator
// finds no error and no warning, and three.js's GLTFLoader and
// AnimationMixer play its nodes' translations, rotations and scales to
// within 1e-5 of the JSON at those times (exact CUBICSPLINE and baked
// channels alike, in f32; three.js does not play KHR_animation_pointer, so
// the camera's yfov is checked by tests/animation.rs). Run by .ci/run.
//
//   node tests/browser/clip.mjs [path/to/inbetween]
//
// three.js keeps tracks in Float32Array: a value of magnitude m comes back
// within about 6e-8 m, so TOLERANCE = 1e-6 of max(1, m) leaves a margin and
// still catches a wrong track, time or binding. Quaternions are compared up
// to sign.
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
const TOLERANCE = 1e-6;
const GLTF_TOLERANCE = 1e-5;

const REQUEST = {
  name: "flyby",
  samples: { fps: 30 },
  tracks: [
    { name: "ship.position", method: "catmull_rom", params: { alpha: 0.5 },
      keyframes: [{ t: 0, value: [0, 0, 0] }, { t: 2, value: [4, 1, 0] }, { t: 4, value: [6, 0, 3] }] },
    { name: "ship.quaternion", rotation: "spline",
      keyframes: [{ t: 0, rotation: [0, 0, 0, 1] }, { t: 1.5, euler: { angles: [0.3, 1.2, -0.4], order: "YXZ" } },
                  { t: 4, euler: { angles: [0, 2.8, 0.5] } }] },
    { name: "ship.scale", method: "cubic_spline", keyframes: [{ t: 0, value: [1, 1, 1] }, { t: 2, value: [2, 1.5, 1] }, { t: 3, value: [1, 1, 2] }] },
    { name: "ship.weight", method: "animation_curve", keyframes: [{ t: 0.5, value: 0 }, { t: 3.5, value: 7 }] },
    { name: "lamp.intensity", method: "monotone_cubic", keyframes: [{ t: 0, value: 0 }, { t: 1, value: 5 }, { t: 4, value: 2 }] },
    { name: "cam", camera: { orientation: "squad", keyframes: [
      { t: 0, position: [0, 2, 10], look_at: [0, 0, 0], fov: 50 },
      { t: 2, position: [6, 3, 6], look_at: [4, 1, 0], fov: 35 },
      { t: 4, position: [8, 3, -2], look_at: [6, 0, 3], fov: 45 }] } },
  ],
};


// In the page: the clip fetched and played at 20 of its times; returns the
// answer and, per time, every animated property as three.js left it.
async function playInThree(page, url, body) {
  return page.evaluate(
    async ({ url, body }) => {
      const THREE = await import("three");
      const r = await fetch(url, { method: "POST", headers: { "content-type": "application/json" }, body: JSON.stringify(body) });
      if (r.status !== 200) throw new Error(`page fetch: ${r.status} ${await r.text()}`);
      const answer = await r.json();
      const clip = THREE.AnimationClip.parse(answer);
      const scene = new THREE.Scene();
      const ship = new THREE.Object3D();
      ship.name = "ship";
      ship.weight = 0;
      const lamp = new THREE.PointLight();
      lamp.name = "lamp";
      const cam = new THREE.PerspectiveCamera();
      cam.name = "cam";
      scene.add(ship, lamp, cam);
      const mixer = new THREE.AnimationMixer(scene);
      const action = mixer.clipAction(clip);
      action.setLoop(THREE.LoopOnce);
      action.clampWhenFinished = true;
      action.play();
      const count = answer.count;
      const picks = Array.from({ length: 20 }, (_, i) => Math.round((i * (count - 1)) / 19));
      const played = picks.map(k => {
        const t = answer.tracks[0].times[k];
        mixer.setTime(t);
        return {
          k,
          t,
          "ship.position": ship.position.toArray(),
          "ship.quaternion": ship.quaternion.toArray(),
          "ship.scale": ship.scale.toArray(),
          "ship.weight": [ship.weight],
          "lamp.intensity": [lamp.intensity],
          "cam.position": cam.position.toArray(),
          "cam.quaternion": cam.quaternion.toArray(),
          "cam.fov": [cam.fov],
        };
      });
      return { answer, duration: clip.duration, tracks: clip.tracks.length, played };
    },
    { url, body },
  );
}

// In the page: the clip as a glTF asset (`accept`), loaded by GLTFLoader
// and played at the JSON's times `times`; per time, each animated node's
// translation, rotation and scale by the names of the JSON's tracks.
async function playGltfInThree(page, url, body, accept, times) {
  return page.evaluate(
    async ({ url, body, accept, times }) => {
      const THREE = await import("three");
      const { GLTFLoader } = await import("three/addons/loaders/GLTFLoader.js");
      const r = await fetch(url, { method: "POST", headers: { "content-type": "application/json", accept }, body: JSON.stringify(body) });
      if (r.status !== 200 || r.headers.get("content-type") !== accept) throw new Error(`page fetch: ${r.status} ${r.headers.get("content-type")}`);
      const input = accept === "model/gltf-binary" ? await r.arrayBuffer() : await r.text();
      const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(input, "", resolve, reject));
      if (gltf.animations.length !== 1) throw new Error(`${gltf.animations.length} animations`);
      const mixer = new THREE.AnimationMixer(gltf.scene);
      const action = mixer.clipAction(gltf.animations[0]);
      action.setLoop(THREE.LoopOnce);
      action.clampWhenFinished = true;
      action.play();
      const ship = gltf.scene.getObjectByName("ship");
      const cam = gltf.scene.getObjectByName("cam");
      if (!ship || !cam || !gltf.cameras.includes(cam)) throw new Error("the nodes ship and cam (a camera) are not in the scene");
      return times.map(({ k, t }) => {
        mixer.setTime(t);
        return {
          k,
          t,
          "ship.position": ship.position.toArray(),
          "ship.quaternion": ship.quaternion.toArray(),
          "ship.scale": ship.scale.toArray(),
          "cam.position": cam.position.toArray(),
          "cam.quaternion": cam.quaternion.toArray(),
        };
      });
    },
    { url, body, accept, times },
  );
}

// The played values against the JSON's, relative to max(1, |value|);
// `gltf`: only the tracks glTF plays (no custom properties, no fov).
function compare(answer, played, tolerance, gltf = false) {
  let worst = 0;
  const bad = [];
  for (const frame of played) {
    for (const track of answer.tracks) {
      const d = track.dimension;
      let want = track.values.slice(frame.k * d, (frame.k + 1) * d);
      const got = frame[track.name];
      if (!got) {
        if (gltf) continue;
        throw new Error(`no played value for ${track.name}`);
      }
      if (track.type === "quaternion") {
        const dot = got.reduce((s, x, i) => s + x * want[i], 0);
        want = want.map(x => x * Math.sign(dot || 1));
      }
      want.forEach((w, i) => {
        const err = Math.abs(got[i] - w) / Math.max(1, Math.abs(w));
        worst = Math.max(worst, err);
        if (!(err <= tolerance)) bad.push(`t = ${frame.t}: ${track.name} ${JSON.stringify(got)} vs ${JSON.stringify(want)}`);
      });
    }
  }
  if (bad.length) throw new Error(`${bad.length} disagreements: ${bad.slice(0, 4).join("; ")}`);
  return worst;
}

async function run() {
  const { server, address } = startServer(binary);
  let browser;
  let pageServer;
  try {
    const base = `http://${await address}`;
    browser = await chromium.launch({
      executablePath: browserPath,
      args: ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"],
    });
    const page = await browser.newPage();
    pageServer = await serveThree(path.join(here, "node_modules"));
    await page.goto(`${pageServer.origin}/`);
    const result = await playInThree(page, `${base}/v1/animation`, REQUEST);
    const { answer } = result;
    if (result.duration !== answer.duration) throw new Error(`clip duration ${result.duration}, answer ${answer.duration}`);
    if (result.tracks !== answer.tracks.length) throw new Error(`${result.tracks} tracks parsed of ${answer.tracks.length}`);
    const worst = compare(answer, result.played, TOLERANCE);
    console.log(
      `clip: AnimationClip.parse read ${result.tracks} tracks of ${answer.count} samples; the mixer agrees with the JSON at ${result.played.length} times, worst ${worst.toExponential(2)} of the value`,
    );
    const times = result.played.map(({ k, t }) => ({ k, t }));
    for (const accept of ["model/gltf+json", "model/gltf-binary"]) {
      const r = await fetch(`${base}/v1/animation`, { method: "POST", headers: { "content-type": "application/json", accept }, body: JSON.stringify(REQUEST) });
      const asset = new Uint8Array(await r.arrayBuffer());
      if (r.status !== 200) throw new Error(`${accept}: ${r.status} ${new TextDecoder().decode(asset)}`);
      const report = await validator.validateBytes(asset, { maxIssues: 100 });
      const { numErrors, numWarnings } = report.issues;
      if (numErrors || numWarnings) {
        throw new Error(`${accept}: glTF-Validator: ${numErrors} errors, ${numWarnings} warnings: ${JSON.stringify(report.issues.messages.slice(0, 4))}`);
      }
      const played = await playGltfInThree(page, `${base}/v1/animation`, REQUEST, accept, times);
      const worstGltf = compare(answer, played, GLTF_TOLERANCE, true);
      console.log(`clip (${accept}): valid, GLTFLoader plays its nodes to the JSON at ${played.length} times, worst ${worstGltf.toExponential(2)}`);
    }
  } finally {
    if (browser) await browser.close();
    if (pageServer) pageServer.server.close();
    await stopServer(server);
  }
}

try {
  await Promise.race([run(), limit(120000, "clip playback")]);
  process.exit(0);
} catch (e) {
  console.error(`clip: FAILED: ${e.message}`);
  process.exit(1);
}
