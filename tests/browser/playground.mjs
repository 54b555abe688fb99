// Browser tests in headless Chromium, driven by playwright-core. Run by .ci/run
// (needs /usr/bin/chromium and rsvg-convert); cargo test does not.
//
//   node tests/browser/playground.mjs [path/to/inbetween] [screenshot.png]
//
// 1. The playground page (GET /): the worked example, its timing plots, play,
//    compare, the 3-D camera view, adding / dragging / removing keys, the curl
//    line; editing an animation_curve (the key panel's menus, dragging bezier
//    handles, the curve drawn equal to /v1/sample of the request the page
//    shows); the bounds box and the point nearest the pointer equal to /v1/query
//    answers the test asks itself for the page's curve, and their toggle; any
//    console error fails. Saves a screenshot of the example paused
//    mid-path (docs/playground.png is made with PLAYGROUND_ADDR=127.0.0.1:8080),
//    and one of the edited animation_curve beside it (*-animation_curve.png).
// 2. The server's SVG of a 2-D curve draws the same curve in rsvg-convert and
//    in Chromium.
//
// Environment:
//   PLAYGROUND_ADDR  address the server listens on (default 127.0.0.1:0, any port)
//   PLAYGROUND_HTML  development aid: serve this file for GET / instead of the
//                    page built into the binary (to try a page without a rebuild)
//   RSVG_CONVERT     rsvg-convert binary (default rsvg-convert)
//   CHROMIUM         browser binary (default /usr/bin/chromium)

import { execFile } from "node:child_process";
import { mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { promisify } from "node:util";
import { chromium } from "playwright-core";
import { limit, startServer } from "./server.mjs";

const binary = process.argv[2] ?? "target/debug/inbetween";
const screenshot = process.argv[3] ?? "target/playground.png";
const animationShot = screenshot.replace(/(\.png)?$/, "-animation_curve.png");
const listenAddr = process.env.PLAYGROUND_ADDR ?? "127.0.0.1:0";
const pageOverride = process.env.PLAYGROUND_HTML;
const rsvgConvert = process.env.RSVG_CONVERT ?? "rsvg-convert";
const browserPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const COLORS = {
  curve: [0x0b, 0x63, 0xce], compare: [0x2f, 0x9e, 0x44], marker: [0xfc, 0xc4, 0x19], ink: [0x1d, 0x24, 0x33],
  handle: [0x70, 0x48, 0xe8], bounds: [0xe6, 0x49, 0x80], nearest: [0x10, 0x98, 0xad],
};

const sleep = ms => new Promise(resolve => setTimeout(resolve, ms));

function check(condition, message) {
  if (!condition) throw new Error(message);
}

// In the page: pixels of a canvas near an RGB colour, their count and centroid (CSS pixels).
function pixelsNear(page, selector, rgb, tolerance = 40) {
  return page.evaluate(([selector, rgb, tolerance]) => {
    const c = document.querySelector(selector);
    const data = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const ratio = c.width / c.clientWidth;
    let count = 0, sx = 0, sy = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] < 128) continue;
      const d = Math.hypot(data[i] - rgb[0], data[i + 1] - rgb[1], data[i + 2] - rgb[2]);
      if (d > tolerance) continue;
      const p = i / 4;
      count++; sx += p % c.width; sy += Math.floor(p / c.width);
    }
    return { count, x: count ? sx / count / ratio : NaN, y: count ? sy / count / ratio : NaN };
  }, [selector, rgb, tolerance]);
}

// In the page: a digest of a canvas's pixels, to tell whether it changed.
function canvasDigest(page, selector) {
  return page.evaluate(selector => {
    const c = document.querySelector(selector);
    const data = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < data.length; i++) h = (h * 31 + data[i]) | 0;
    return h;
  }, selector);
}

// The request of a curl line as the page shows it: `curl -s -w '\n' URL -H '...' -d '<json>'`.
function parseCurl(line) {
  const m = /^curl -s -w '\\n' (\S+) -H 'content-type: application\/json' -d '(.*)'$/.exec(line);
  check(m, `curl line not of the expected form: ${line}`);
  return { url: m[1], body: m[2].replaceAll("'\\''", "'") };
}

async function postJson(url, body) {
  const res = await fetch(url, { method: "POST", headers: { "content-type": "application/json" }, body });
  return { status: res.status, data: await res.json() };
}

const waitForSample = (page, test) =>
  page.waitForResponse(r => r.url().endsWith("/v1/sample") && r.request().method() === "POST" &&
    test(JSON.parse(r.request().postData() ?? "{}")));

const easeInOutCubic = x => (x < 0.5 ? 4 * x ** 3 : 1 - (-2 * x + 2) ** 3 / 2);

async function testPlayground(browser, addr, log) {
  const origin = `http://${addr}`;
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  page.setDefaultTimeout(30000);
  const errors = [];
  // Chromium logs every refused request; the 400s and the 502 are testFrontEndItems' own (it checks what
  // the page says of them).
  const asked = /^Failed to load resource: the server responded with a status of (400|502) /;
  page.on("console", m => { if (m.type() === "error" && !asked.test(m.text())) errors.push(`console error: ${m.text()}`); });
  page.on("pageerror", e => errors.push(`page error: ${e.message}`));
  page.on("request", r => {
    if (!r.url().startsWith(origin + "/")) errors.push(`request outside the service: ${r.url()}`);
    if (r.url().endsWith("/favicon.ico")) errors.push("the page asked for /favicon.ico");
  });
  if (pageOverride) {
    const html = await readFile(pageOverride, "utf8");
    await page.route(`${origin}/`, route => route.fulfill({ contentType: "text/html; charset=utf-8", body: html }));
  }
  try {
    await exercise(page, origin, log);
  } catch (e) {
    throw errors.length ? new Error(`${e.message}; ${errors.join("; ")}`, { cause: e }) : e;
  }
  await page.close();
  check(errors.length === 0, errors.join("; "));
}

// The page's checks, in order; the screenshot is taken in the middle, before the keys are edited.
async function exercise(page, origin, log) {
  const firstSample = waitForSample(page, () => true);
  const firstScene = page.waitForResponse(r => r.url().endsWith("/v1/animation"));
  await page.goto(`${origin}/`);

  // The worked example is drawn without any input: path, distance and speed plots.
  const example = await (await firstSample).json();
  check(example.method === "catmull_rom" && example.count > 24, `example answer: ${example.method}, ${example.count}`);
  await page.waitForFunction(n => document.querySelector("#canvas").dataset.samples === String(n), example.count);
  const drawn = {};
  for (const id of ["canvas", "distance", "speed"]) {
    drawn[id] = (await pixelsNear(page, `#${id}`, COLORS.curve)).count;
    check(drawn[id] > 150, `#${id}: only ${drawn[id]} pixels in the curve's colour`);
  }
  log(`example: ${example.count} frames; curve pixels: path ${drawn.canvas}, distance ${drawn.distance}, speed ${drawn.speed}`);

  // The icon is inline, so the browser asks for no /favicon.ico (a 404 and a console error otherwise).
  const icon = await page.locator('link[rel="icon"]').getAttribute("href");
  check(icon?.startsWith("data:image/svg+xml,"), `icon link: ${icon}`);

  // The first curl line is the example's request, and it works when pasted.
  const curl = await page.locator("#curl").textContent();
  const first = parseCurl(curl.split("\n")[0]);
  check(first.url === `${origin}/v1/sample`, `curl url ${first.url}`);
  const pasted = await postJson(first.url, first.body);
  check(pasted.status === 200, `the curl line's request answered ${pasted.status}: ${JSON.stringify(pasted.data)}`);
  const request = JSON.parse(first.body);
  check(request.params?.alpha === 0.5 && request.params?.timing === "smooth" && request.samples?.fps === 24
    && request.include_arc_length && request.derivatives === 1, `example request: ${first.body}`);
  // The plots take the window's height: the page ends within the last tenth of the window.
  const plots = await page.locator(".plots").boundingBox();
  const window = page.viewportSize();
  check(plots.y + plots.height > 0.9 * window.height && plots.y + plots.height <= window.height,
    `the plots end at ${plots.y + plots.height} px of a ${window.height} px window`);
  log(`curl: the first line answers 200 (${pasted.data.count} samples)`);

  await testQuery(page, origin, log);

  // Play: the marker moves along the path, one frame per 1/24 s (not faster).
  const before = await pixelsNear(page, "#canvas", COLORS.marker);
  const started = Date.now();
  await page.click("#play");
  await sleep(400);
  const after = await pixelsNear(page, "#canvas", COLORS.marker);
  const playedFrame = Number(await page.locator("#canvas").getAttribute("data-frame"));
  const due = Math.ceil((Date.now() - started) / 1000 * 24);
  const moved = Math.hypot(after.x - before.x, after.y - before.y);
  check(before.count > 30 && after.count > 30, `marker pixels: ${before.count}, ${after.count}`);
  check(moved > 5 && playedFrame > 0, `marker moved ${moved.toFixed(1)} px to frame ${playedFrame}`);
  check(playedFrame <= due + 1, `frame ${playedFrame} after ${due} frames' time: faster than 24 fps`);
  log(`play: marker moved ${moved.toFixed(1)} px, (${before.x.toFixed(0)}, ${before.y.toFixed(0)}) -> (${after.x.toFixed(0)}, ${after.y.toFixed(0)}), frame ${playedFrame}`);

  // Compare: a second method on the same keys, in its own colour on every plot.
  const compared = waitForSample(page, body => body.method === "bspline");
  await page.selectOption("#compare", "bspline");
  check((await compared).status() === 200, "compare request failed");
  await page.waitForFunction(() => Number(document.querySelector("#canvas").dataset.compareSamples) > 0);
  const second = {};
  for (const id of ["canvas", "distance", "speed"]) {
    second[id] = (await pixelsNear(page, `#${id}`, COLORS.compare)).count;
    check(second[id] > 150, `#${id}: only ${second[id]} pixels in the compare colour`);
  }
  log(`compare bspline: pixels path ${second.canvas}, distance ${second.distance}, speed ${second.speed}`);

  // Camera: shown from the start, the 3-D camera path draws its path and the camera's frustum, and orbits
  // with the mouse.
  check(await page.isChecked("#camera3d"), "the camera view is off at the start");
  await page.waitForFunction(() => Number(document.querySelector("#camera").dataset.frames) > 0);
  const cameraPath = (await pixelsNear(page, "#camera", COLORS.curve)).count;
  const frustum = (await pixelsNear(page, "#camera", COLORS.ink, 30)).count;
  check(cameraPath > 100 && frustum > 40, `camera view: path ${cameraPath} px, frustum ${frustum} px`);
  await pause(page);
  const unorbited = await canvasDigest(page, "#camera");
  const camBox = await page.locator("#camera").boundingBox();
  await page.mouse.move(camBox.x + camBox.width / 2, camBox.y + camBox.height / 2);
  await page.mouse.down();
  await page.mouse.move(camBox.x + camBox.width / 2 + 60, camBox.y + camBox.height / 2 + 20, { steps: 5 });
  await page.mouse.up();
  check(await canvasDigest(page, "#camera") !== unorbited, "dragging the camera view did not orbit it");
  log(`camera: path ${cameraPath} px, frustum ${frustum} px, orbits`);

  // Scene: /v1/animation flies an arrow along the same path, a position track of the chosen method at the
  // camera's keys and a squad rotation track of Euler keys heading from each key to the next, on the frames'
  // clock; drawn at the frame shown, its nose where the rotation track points it.
  const sceneAnswer = await firstScene;
  check(sceneAnswer.status() === 200, `scene: /v1/animation answered ${sceneAnswer.status()}`);
  const sceneRequest = JSON.parse(sceneAnswer.request().postData());
  const clip = await sceneAnswer.json();
  const [positionTrack, rotationTrack] = sceneRequest.tracks;
  check(positionTrack.method === "catmull_rom" && rotationTrack.rotation === "squad"
    && rotationTrack.keyframes.every(k => k.euler && k.euler.angles[0] === 0 && k.euler.angles[2] === 0),
    `scene request: ${JSON.stringify(sceneRequest).slice(0, 300)}`);
  check(clip.count === example.count && clip.tracks[1].type === "quaternion", `scene: ${clip.count} frames, sample ${example.count}`);
  // At each key's frame (t = i: frame 24 i at 24 fps) the arrow heads from the key to the next, the last from
  // the one before: squad passes through its keys, so to rounding.
  const keyValues = positionTrack.keyframes.map(k => k.value);
  let forward;
  for (let i = 0; i < keyValues.length; i++) {
    await page.locator("#time").fill(String(24 * i));
    await page.waitForFunction(n => document.querySelector("#canvas").dataset.frame === String(n), 24 * i);
    forward = JSON.parse(await page.locator("#scene").getAttribute("data-forward"));
    const [a, b] = i + 1 < keyValues.length ? [keyValues[i], keyValues[i + 1]] : [keyValues[i - 1], keyValues[i]];
    const heading = [b[0] - a[0], 0, b[2] - a[2]];
    const length = Math.hypot(...heading);
    check(forward.every((f, d) => Math.abs(f - heading[d] / length) <= 1e-12), `scene nose at key ${i}: ${forward} vs heading ${heading}`);
  }
  const scenePath = (await pixelsNear(page, "#scene", COLORS.compare)).count;
  const arrow = (await pixelsNear(page, "#scene", COLORS.ink, 30)).count;
  check(scenePath > 100 && arrow > 20, `scene view: path ${scenePath} px, arrow ${arrow} px`);
  log(`scene: ${clip.count} frames of 2 tracks; the arrow heads along the path at every key's frame; path ${scenePath} px, arrow ${arrow} px`);

  // Draw mode: a stroke drawn with the mouse (a quarter circle of radius 4 about (8, 2), 60 moves) is fitted by
  // /v1/fit within the slider's tolerance; the keys it gets back become the page's keys and are drawn.
  await page.check("#draw");
  const ch = await page.evaluate(() => {
    const c = document.querySelector("#canvas").getBoundingClientRect();
    return { x: c.x, y: c.y, w: c.width, h: c.height };
  });
  const toScreen = await page.evaluate(([wx, wy]) => {
    // pathChart's mapping, read back from the page: the pixel of world (wx, wy) and of the origin.
    const ch = pathChart();
    return [ch.point([wx, wy]), ch.point([0, 0])];
  }, [1, 1]);
  const [unitPx, originPx] = toScreen;
  const [sx, sy] = [unitPx[0] - originPx[0], unitPx[1] - originPx[1]];
  const screen = ([wx, wy]) => [ch.x + originPx[0] + wx * sx, ch.y + originPx[1] + wy * sy];
  const strokeAt = k => { const a = (Math.PI / 2) * k / 60; return [8 + 4 * Math.cos(a), 2 + 4 * Math.sin(a)]; };
  const fitted = page.waitForResponse(r => r.url().endsWith("/v1/fit"));
  const keysBefore = await page.evaluate(() => JSON.stringify(state.keys));
  let sampledWhileDrawing = 0;
  const countSamples = r => { if (r.url().endsWith("/v1/sample")) sampledWhileDrawing += 1; };
  page.on("request", countSamples);
  await page.mouse.move(...screen(strokeAt(0)));
  await page.mouse.down();
  for (let k = 1; k <= 60; k++) await page.mouse.move(...screen(strokeAt(k)));
  // Drawing neither adds nor drags a key (the draw listeners take the pointer from the key editor).
  check(await page.evaluate(() => JSON.stringify(state.keys)) === keysBefore && sampledWhileDrawing === 0,
    `draw: the keys changed while drawing (${sampledWhileDrawing} samples asked)`);
  page.off("request", countSamples);
  await page.mouse.up();
  const fitAnswer = await fitted;
  check(fitAnswer.status() === 200, `draw: /v1/fit answered ${fitAnswer.status()}`);
  const fitRequest = JSON.parse(fitAnswer.request().postData());
  const fit = await fitAnswer.json();
  check(fitRequest.points.length > 40 && fitRequest.tolerance === 0.1 && fitRequest.method === "catmull_rom",
    `draw: ${fitRequest.points.length} points at tolerance ${fitRequest.tolerance} by ${fitRequest.method}`);
  check(fit.tolerance_met && fit.max_error <= 0.1 && fit.keys >= 2 && fit.keys < fitRequest.points.length / 4,
    `draw: ${fit.keys} keys for ${fit.points} points, max error ${fit.max_error}`);
  // The stroke's points are where the mouse drew them (to a pixel).
  const pixel = Math.max(Math.abs(1 / sx), Math.abs(1 / sy));
  check(fitRequest.points.every(p => Math.abs(Math.hypot(p.value[0] - 8, p.value[1] - 2) - 4) <= 2 * pixel),
    "draw: the stroke's points are off the quarter circle drawn");
  await page.waitForFunction(n => document.querySelector("#canvas").dataset.samples > 0
    && JSON.parse(document.querySelector("#canvas").dataset.fitted || "{}").keys === n, fit.keys);
  const keysNow = await page.evaluate(() => state.keys);
  check(JSON.stringify(keysNow) === JSON.stringify(fit.keyframes.map(k => k.value)), `draw: page keys ${JSON.stringify(keysNow)}`);
  // A looser tolerance fits the same stroke again, with no more keys.
  const refitted = page.waitForResponse(r => r.url().endsWith("/v1/fit"));
  await page.locator("#tolerance").fill("0.5");
  const refit = await (await refitted).json();
  check(refit.points === fit.points && refit.keys <= fit.keys && refit.max_error <= 0.5, `draw: refit ${refit.keys} keys, max error ${refit.max_error}`);
  await page.waitForFunction(() => JSON.parse(document.querySelector("#canvas").dataset.fitted || "{}").tolerance === 0.5);
  check(await page.evaluate(() => JSON.stringify(state.keys)) === JSON.stringify(refit.keyframes.map(k => k.value)), "draw: the refit's keys are not the page's");
  // Another method: hermite's curve depends on the keys' times, so the stroke is fitted as centripetal
  // Catmull-Rom, which the page then shows (method and params).
  await page.selectOption("#method", "hermite");
  const byCatmullRom = page.waitForResponse(r => r.url().endsWith("/v1/fit"));
  await page.locator("#tolerance").fill("0.1");
  const fallback = JSON.parse((await byCatmullRom).request().postData());
  check(fallback.method === "catmull_rom" && fallback.params.alpha === 0.5, `draw from hermite: ${fallback.method} ${JSON.stringify(fallback.params)}`);
  await page.waitForFunction(() => document.querySelector("#method").value === "catmull_rom"
    && JSON.parse(document.querySelector("#params").value).alpha === 0.5);
  log(`draw: a stroke of ${fit.points} points fitted in ${fit.keys} keys within 0.1 (max error ${fit.max_error.toFixed(4)}), ${refit.keys} within 0.5`);
  await page.uncheck("#draw");
  await page.click("#example");

  // Paused mid-path for the screenshot.
  const mid = Math.floor(example.count / 2);
  await page.locator("#time").fill(String(mid));
  await page.waitForFunction(n => document.querySelector("#canvas").dataset.frame === String(n), mid);
  await page.screenshot({ path: screenshot });
  log(`screenshot at frame ${mid}: ${screenshot}`);

  // A narrow window: one column, nothing wider than the window, the plots redrawn at their new size.
  await page.setViewportSize({ width: 400, height: 900 });
  await page.waitForFunction(() => document.querySelector("#canvas").width <= 400 * devicePixelRatio);
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  const narrow = (await pixelsNear(page, "#canvas", COLORS.curve)).count;
  check(overflow <= 0 && narrow > 150, `narrow window: ${overflow} px too wide, ${narrow} curve pixels`);
  await page.setViewportSize({ width: 1280, height: 800 });
  log(`narrow window (400 px): fits, curve redrawn (${narrow} pixels)`);

  await testEditing(page, log);
  await testAnimationCurve(page, origin, log);
  await testFrontEndItems(page, log);
}

// What a front-end developer tripped over (issue 39): the slider pauses playback, params are kept per
// method (and compare uses the compared method's), a refusal is said on the canvas and once in the status,
// the fps box holds to its range, a proxy's HTML error shows its status, Copy curl says what it did, and a
// small window shows the path and the message first.
async function testFrontEndItems(page, log) {
  await page.click("#example");
  await settled(page);
  await page.click("#play");
  check((await page.locator("#play").getAttribute("aria-pressed")) === "true", "play did not start");
  await page.locator("#time").fill("3");
  check((await page.locator("#play").getAttribute("aria-pressed")) === "false", "dragging the frame slider did not pause");

  const status = () => page.locator("#status").textContent();
  await page.selectOption("#method", "cubic_spline");
  const natural = waitForSample(page, b => b.method === "cubic_spline" && b.params?.bc === "natural");
  await page.locator("#params").fill('{"bc": "natural"}');
  await natural;
  await page.selectOption("#method", "linear");
  check((await page.locator("#params").inputValue()) === "{}", "linear did not start from its own params");
  const compared = waitForSample(page, b => b.method === "cubic_spline" && b.params?.bc === "natural");
  await page.selectOption("#compare", "cubic_spline");
  await compared;
  await page.selectOption("#compare", "none");
  await page.selectOption("#method", "cubic_spline");
  check((await page.locator("#params").inputValue()) === '{"bc": "natural"}', "cubic_spline's params were not kept");
  log("params: kept per method, and compare sends the compared method's");

  await page.locator("#params").fill('{"nope": 1}');
  await page.waitForFunction(() => document.querySelector("#canvas").dataset.message.startsWith("Not drawn: 400"));
  const refused = await status();
  check(refused.split("unknown field").length === 2, `the refusal is not said once: ${refused}`);
  log(`refusal: on the canvas and once in the status (${refused.split("\n")[0].slice(0, 60)}...)`);
  await page.locator("#params").fill('{"bc": "natural"}');
  await settled(page);

  await page.locator("#fps").fill("0.5");
  await page.waitForFunction(() => document.querySelector("#status").textContent.includes("from 1 to 240"));
  await page.locator("#fps").fill("24");
  await settled(page);

  await page.route("**/v1/sample", route => route.fulfill({ status: 502, contentType: "text/html", body: "<html><body>Bad gateway</body></html>" }));
  await page.locator("#fps").fill("25");
  await page.waitForFunction(() => document.querySelector("#status").textContent.includes("502"));
  const proxied = await status();
  check(!proxied.includes("Unexpected token"), `a proxy's page: ${proxied}`);
  await page.unroute("**/v1/sample");
  await page.locator("#fps").fill("24");
  await settled(page);
  log(`a proxy's HTML 502: ${proxied.split("\n")[0].slice(0, 70)}`);

  await page.click("#copy");
  await page.waitForFunction(() => document.querySelector("#copied").textContent !== "");
  const copied = await page.locator("#copied").textContent();
  const lines = (await page.locator("#curl").textContent()).split("\n").filter(l => l.startsWith("curl "));
  check(lines.length >= 2 && lines.every(l => l.startsWith("curl -s -w '\\n' ")), `curl lines: ${lines.join(" | ")}`);
  log(`copy curl: "${copied}", ${lines.length} requests one per line, each answer ending its line`);

  // step: held values (a ring per value held, the jumps dotted), and what its length means.
  await page.click("#example");
  await settled(page);
  await page.selectOption("#method", "step");
  await page.waitForFunction(() => state.primary && state.primary.name === "step");
  const held = Number(await page.locator("#canvas").getAttribute("data-held"));
  check(held === 5, `step: ${held} held values drawn for the example's 5 keys`);
  log(`step: drawn as ${held} held values with dotted jumps`);
  check((await page.locator("label:has(#key-period)").textContent()).includes("keys' time unit"), "the period's unit is not said");

  await page.setViewportSize({ width: 800, height: 600 });
  await page.waitForFunction(() => document.querySelector("#canvas").getBoundingClientRect().top < 50);
  const [canvasBox, statusBox] = [await page.locator("#canvas").boundingBox(), await page.locator("#status").boundingBox()];
  check(canvasBox.y < 50 && statusBox.y < 600, `800 x 600: path view at ${canvasBox.y} px, status at ${statusBox.y} px`);
  await page.setViewportSize({ width: 1280, height: 800 });
  log(`800 x 600: the path view at ${Math.round(canvasBox.y)} px, the message at ${Math.round(statusBox.y)} px, in the first screen`);
  await page.click("#example");
  await settled(page);
}

// In the page: the extent of the pixels near an RGB colour (CSS pixels of the canvas), or null.
function extentNear(page, selector, rgb, tolerance = 40) {
  return page.evaluate(([selector, rgb, tolerance]) => {
    const c = document.querySelector(selector);
    const data = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const ratio = c.width / c.clientWidth;
    let left = Infinity, right = -Infinity, top = Infinity, bottom = -Infinity;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] < 128 || Math.hypot(data[i] - rgb[0], data[i + 1] - rgb[1], data[i + 2] - rgb[2]) > tolerance) continue;
      const x = (i / 4) % c.width, y = Math.floor(i / 4 / c.width);
      left = Math.min(left, x); right = Math.max(right, x + 1); top = Math.min(top, y); bottom = Math.max(bottom, y + 1);
    }
    return left > right ? null : { left: left / ratio, right: right / ratio, top: top / ratio, bottom: bottom / ratio };
  }, [selector, rgb, tolerance]);
}

// /v1/query in the path view: the bounds box of the page's curve, the point nearest the pointer, the toggle.
// The answers are the test's own, asked for the curve of the page's sample request (its first curl line).
async function testQuery(page, origin, log) {
  const body = await settled(page);
  const curve = { method: body.method, keyframes: body.keyframes };
  if (body.params) curve.params = body.params;
  const asked = await postJson(`${origin}/v1/query`, JSON.stringify({ ...curve, queries: [{ bounds: {} }] }));
  check(asked.status === 200, `bounds: ${asked.status} ${JSON.stringify(asked.data)}`);
  const want = asked.data.answers[0].bounds;
  await page.waitForFunction(k => state.bounds && state.bounds.drawn && JSON.stringify(state.bounds.curve.keyframes) === k,
    JSON.stringify(body.keyframes));
  const shown = await page.evaluate(([min, max]) => {
    const ch = pathChart();
    const [left, bottom] = ch.point(min), [right, top] = ch.point(max);
    return { min: state.bounds.min, max: state.bounds.max, drawn: state.bounds.drawn, want: { left, right, top, bottom } };
  }, [want.min, want.max]);
  // In data units: the box the page holds is the answer (1e-9: JSON both ways, nothing else in between).
  const dataError = Math.max(...[0, 1].flatMap(d => [Math.abs(shown.min[d] - want.min[d]), Math.abs(shown.max[d] - want.max[d])]));
  check(dataError <= 1e-9, `bounds box ${JSON.stringify(shown)} vs /v1/query ${JSON.stringify(want)}`);
  // In pixels: the sides it stroked, and the pixels of the box's colour, lie where the answer's corners map.
  const sides = ["left", "right", "top", "bottom"];
  const strokeError = Math.max(...sides.map(k => Math.abs(shown.drawn[k] - shown.want[k])));
  check(strokeError <= 0.5, `box drawn at ${JSON.stringify(shown.drawn)}, the answer maps to ${JSON.stringify(shown.want)}`);
  // A 1.5 px line covers 0.75 px either side of its side, and anti-aliasing one more pixel.
  const ink = await extentNear(page, "#canvas", COLORS.bounds);
  check(ink, "no pixels of the bounds box's colour");
  const inkError = Math.max(Math.abs(ink.left - shown.want.left + 0.75), Math.abs(ink.right - shown.want.right - 0.75),
    Math.abs(ink.top - shown.want.top + 0.75), Math.abs(ink.bottom - shown.want.bottom - 0.75));
  check(inkError <= 1.5, `box pixels span ${JSON.stringify(ink)}, the answer maps to ${JSON.stringify(shown.want)}`);
  log(`bounds box: data within ${dataError.toExponential(1)}, stroke within ${strokeError.toFixed(3)} px, pixels within ${inkError.toFixed(2)} px`);

  // The pointer over the path view: the nearest point is the test's own /v1/query answer for the pointer's world point.
  const box = await page.locator("#canvas").boundingBox();
  // Whole pixels: the pointer event reports them as they are.
  const mouse = [Math.round(box.x + box.width * 0.5), Math.round(box.y + box.height * 0.3)];
  const answered = page.waitForResponse(r => r.url().endsWith("/v1/query") && JSON.parse(r.request().postData() ?? "{}").queries?.[0]?.nearest);
  await page.mouse.move(mouse[0], mouse[1]);
  check((await answered).status() === 200, "nearest request failed");
  await page.waitForFunction(() => state.nearest && state.nearest.drawn);
  const point = await page.evaluate(([x, y]) => {
    const r = ui.canvas.getBoundingClientRect();
    return pathChart().data([x - r.left - ui.canvas.clientLeft, y - r.top - ui.canvas.clientTop]);
  }, mouse);
  const near = await postJson(`${origin}/v1/query`, JSON.stringify({ ...curve, queries: [{ nearest: { point } }] }));
  const wantNear = near.data.answers[0].nearest;
  const got = await page.evaluate(p => ({ point: state.nearest.point, value: state.nearest.value, drawn: state.nearest.drawn,
    want: pathChart().point(p) }), wantNear.value);
  const pointError = Math.max(...[0, 1].map(d => Math.abs(got.point[d] - point[d])));
  const valueError = Math.max(...[0, 1].map(d => Math.abs(got.value[d] - wantNear.value[d])));
  const discError = Math.hypot(got.drawn[0] - got.want[0], got.drawn[1] - got.want[1]);
  check(pointError <= 1e-9 && valueError <= 1e-9 && discError <= 0.5,
    `nearest to ${JSON.stringify(point)}: page ${JSON.stringify(got)} vs /v1/query ${JSON.stringify(wantNear)}`);
  const disc = await pixelsNear(page, "#canvas", COLORS.nearest);
  // The centroid of pixel corners (+0.5 for their centres); the disc's anti-aliased rim blends into the curve
  // under it on one side, which pulls the centroid off by up to a pixel or so: 2.5 px of a 5 px radius.
  const discInk = Math.hypot(disc.x + 0.5 - got.want[0], disc.y + 0.5 - got.want[1]);
  check(disc.count > 30 && discInk <= 2.5, `nearest disc: ${disc.count} pixels around (${disc.x}, ${disc.y}), answer at ${got.want}`);
  log(`nearest to the pointer: t ${wantNear.t.toFixed(4)}, distance ${wantNear.distance.toFixed(3)}; value within ${valueError.toExponential(1)}, disc within ${discInk.toFixed(2)} px`);

  // Leaving the view takes the nearest point away; the toggle takes the box away and brings it back.
  await page.mouse.move(box.x - 20, box.y - 20);
  await page.waitForFunction(() => !state.nearest);
  check((await pixelsNear(page, "#canvas", COLORS.nearest)).count === 0, "the nearest point stays after the pointer left");
  await page.uncheck("#query");
  await page.waitForFunction(() => !state.bounds);
  check(!(await extentNear(page, "#canvas", COLORS.bounds)), "the bounds box stays with the toggle off");
  await page.check("#query");
  await page.waitForFunction(() => state.bounds && state.bounds.drawn);
  check(await extentNear(page, "#canvas", COLORS.bounds), "the bounds box does not come back");
  log("query toggle: box and nearest point off and on");
}

async function pause(page) {
  if ((await page.locator("#play").getAttribute("aria-pressed")) === "true") await page.click("#play");
}

// Timing controls, then the keys: click to add, drag to move, shift-click to remove.
async function testEditing(page, log) {
  // Arc length with an easing: the distance travelled has the easing's shape.
  const eased = waitForSample(page, body => body.easing === "ease_in_out_cubic" && body.parameterization === "arc_length");
  await page.check("#arc");
  await page.selectOption("#easing", "ease_in_out_cubic");
  const shape = await (await eased).json();
  const worst = Math.max(...shape.arc_length.map((s, k) =>
    Math.abs(s / shape.length - easeInOutCubic(k / (shape.count - 1)))));
  check(worst < 1e-3, `eased distance is off the easing by ${worst}`);
  await page.uncheck("#arc");
  await page.selectOption("#easing", "none");
  await page.selectOption("#compare", "none");
  await page.uncheck("#camera3d");
  log(`easing: distance / length within ${worst.toExponential(1)} of ease_in_out_cubic`);

  // Params and frame rate apply as they are typed.
  const typedParams = waitForSample(page, body => body.params?.alpha === 1);
  await page.locator("#params").fill('{"alpha": 1}');
  await typedParams;
  const typedFps = waitForSample(page, body => body.samples?.fps === 12);
  await page.locator("#fps").fill("12");
  const at12 = await (await typedFps).json();
  check(at12.count === 49, `12 fps over 4 s: expected 49 frames, got ${at12.count}`);
  await page.locator("#fps").fill("24");

  // New keys by clicking.
  await page.click("#clear");
  const box = await page.locator("#canvas").boundingBox();
  const three = waitForSample(page, body => body.keyframes?.length === 3);
  for (const [fx, fy] of [[0.15, 0.7], [0.5, 0.2], [0.85, 0.6]]) {
    await page.mouse.click(box.x + fx * box.width, box.y + fy * box.height);
  }
  const response = await three;
  check(response.status() === 200, `/v1/sample answered ${response.status()}`);
  const body = await response.json();
  check(body.count === 49, `3 keys at 24 fps: expected 49 frames, got ${body.count}`);
  await page.waitForFunction(() => document.querySelector("#canvas").dataset.samples === "49");
  const clicked = JSON.parse(response.request().postData()).keyframes;

  // Drag the middle key down.
  const dragged = waitForSample(page, b => b.keyframes?.length === 3 && b.keyframes[1].value[1] < clicked[1].value[1] - 1);
  await page.mouse.move(box.x + 0.5 * box.width, box.y + 0.2 * box.height);
  await page.mouse.down();
  await page.mouse.move(box.x + 0.5 * box.width, box.y + 0.5 * box.height, { steps: 5 });
  await page.mouse.up();
  await dragged;
  const moved = JSON.parse(parseCurl((await page.locator("#curl").textContent()).split("\n")[0]).body).keyframes[1].value;
  check(moved[1] < clicked[1].value[1] - 1, `the dragged key is at ${moved}`);

  // Shift-click removes the last key.
  const removed = waitForSample(page, b => b.keyframes?.length === 2);
  await page.keyboard.down("Shift");
  await page.mouse.click(box.x + 0.85 * box.width, box.y + 0.6 * box.height);
  await page.keyboard.up("Shift");
  await removed;
  const curl = await page.locator("#curl").textContent();
  check(curl.startsWith("curl -s -w '\\n' http://") && curl.includes('"keyframes"'), `curl line: ${curl}`);
  log(`keys: 3 clicked (49 frames), middle dragged to [${moved}], one shift-clicked away`);
}

// The body of the request the page's first curl line shows, once the page draws the answer to exactly that
// request (the answer to an older one may still be in flight after a drag).
async function settled(page) {
  await page.waitForFunction(() => {
    const m = /-d '(.*)'$/.exec(document.querySelector("#curl").textContent.split("\n")[0]);
    return m && state.primary && JSON.stringify(state.primary.body) === m[1].replaceAll("'\\''", "'");
  });
  return JSON.parse(parseCurl((await page.locator("#curl").textContent()).split("\n")[0]).body);
}

// In the page: what it draws on the path view, in viewport pixels: the keys, the handles the service placed
// ({t, value, at} per side, or null) and the sampled values; `toPixel` maps a world point as the page does.
function drawnState(page) {
  return page.evaluate(() => {
    const ch = pathChart(), r = ui.canvas.getBoundingClientRect();
    const at = p => { const [x, y] = ch.point(p); return [r.left + ui.canvas.clientLeft + x, r.top + ui.canvas.clientTop + y]; };
    const side = h => h && { t: h.t, value: h.value, at: at(h.value) };
    return {
      keys: state.keys.map(at),
      handles: state.handles.map(h => ({ left: side(h.left), right: side(h.right) })),
      values: state.primary ? state.primary.values : [],
    };
  });
}

async function drag(page, [x0, y0], [x1, y1], shift = false) {
  await page.mouse.move(x0, y0);
  if (shift) await page.keyboard.down("Shift");
  await page.mouse.down();
  if (shift) await page.keyboard.up("Shift");
  await page.mouse.move(x1, y1, { steps: 6 });
  await page.mouse.up();
}

// The page's drawn samples against a direct /v1/sample of the body it shows: the largest difference.
async function drawnAgainstService(page, origin, body) {
  const direct = await postJson(`${origin}/v1/sample`, JSON.stringify(body));
  check(direct.status === 200, `/v1/sample of the page's request: ${direct.status} ${JSON.stringify(direct.data)}`);
  const { values } = await drawnState(page);
  check(values.length === direct.data.values.length, `drawn ${values.length} samples, the service ${direct.data.values.length}`);
  return Math.max(...values.map((v, k) => Math.max(...v.map((x, d) => Math.abs(x - direct.data.values[k][d])))));
}

const near = (a, b, tolerance) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= tolerance);
const interpolationName = x => x === undefined ? "bezier" : typeof x === "string" ? x : Object.keys(x)[0];

// animation_curve: the key panel's menus and dragged handles change the request the page shows, and the page
// draws what the service answers to it.
async function testAnimationCurve(page, origin, log) {
  await page.click("#example");
  const switched = waitForSample(page, b => b.method === "animation_curve");
  await page.selectOption("#method", "animation_curve");
  check((await switched).status() === 200, "the animation_curve request failed");
  let body = await settled(page);
  check(await page.locator("#keypanel").isVisible(), "no key panel for animation_curve");
  check(body.keyframes.length === 5 && body.keyframes.every(k => Object.keys(k).join() === "t,value"),
    `animation_curve keys carry fields before any edit: ${JSON.stringify(body.keyframes)}`);
  // Five keys, four bezier segments: every inner key has two handles, the ends one.
  let drawn = await drawnState(page);
  const sides = drawn.handles.map(h => `${h.left ? "L" : "-"}${h.right ? "R" : "-"}`).join(" ");
  check(sides === "-R LR LR LR L-", `handles drawn: ${sides}`);
  const handlePixels = (await pixelsNear(page, "#canvas", COLORS.handle, 30)).count;
  check(handlePixels > 100, `only ${handlePixels} pixels in the handles' colour`);
  const plain = drawn.values;

  // Drag key 2's right handle: it turns free, keeps its time, and is drawn where it was dropped.
  const before = drawn.handles[2].right;
  const drop = [before.at[0] + 50, before.at[1] - 40];
  await drag(page, before.at, drop);
  body = await settled(page);
  const k2 = body.keyframes[2];
  check(k2.right_handle_type === "free" && k2.right_handle && k2.left_handle_type === undefined,
    `key 2 after dragging its right handle: ${JSON.stringify(k2)}`);
  check(Math.abs(k2.right_handle.t - before.t) < 1e-6, `the dragged handle's time moved: ${before.t} -> ${k2.right_handle.t}`);
  drawn = await drawnState(page);
  const placed = drawn.handles[2].right;
  check(near(placed.at, drop, 1.5), `the dragged handle is drawn at ${placed.at}, dropped at ${drop}`);
  check(near(placed.value, k2.right_handle.value, 1e-9), `drawn handle ${placed.value}, sent ${k2.right_handle.value}`);
  check(await page.locator("#canvas").getAttribute("data-selected") === "2", "dragging a handle did not select its key");
  // Every drawn handle is a control point of /v1/coefficients for the body shown (all segments bezier here).
  const coefficients = await postJson(`${origin}/v1/coefficients`,
    JSON.stringify({ method: body.method, keyframes: body.keyframes, basis: "bernstein" }));
  check(coefficients.status === 200, `coefficients: ${coefficients.status} ${JSON.stringify(coefficients.data)}`);
  coefficients.data.segments.forEach((segment, i) => {
    const control = j => segment.coefficients.map(c => c[j]);
    check(near(drawn.handles[i].right.value, control(1), 1e-9) && near(drawn.handles[i + 1].left.value, control(2), 1e-9),
      `segment ${i}: drawn handles ${JSON.stringify([drawn.handles[i].right, drawn.handles[i + 1].left])}, coefficients ${JSON.stringify(segment)}`);
  });
  let worst = await drawnAgainstService(page, origin, body);
  check(worst <= 1e-9, `after the drag the drawn curve is off /v1/sample of its request by ${worst}`);
  const changed = Math.max(...drawn.values.map((v, k) => Math.hypot(v[0] - plain[k][0], v[1] - plain[k][1])));
  check(changed > 0.05, `dragging a handle moved the curve by only ${changed}`);
  log(`animation_curve: key 2's right handle dragged to [${k2.right_handle.value}] (free), drawn there; ` +
    `curve moved up to ${changed.toFixed(3)}, equal to /v1/sample within ${worst.toExponential(1)}`);

  // Shift-drag key 3's left handle: both sides aligned, the right one opposite it (smooth through the key).
  const left3 = drawn.handles[3].left, right3 = drawn.handles[3].right;
  await drag(page, left3.at, [left3.at[0] - 30, left3.at[1] + 45], true);
  body = await settled(page);
  const k3 = body.keyframes[3];
  check(k3.left_handle_type === "aligned" && k3.right_handle_type === "aligned" && k3.left_handle && k3.right_handle,
    `key 3 after a shift-drag of its left handle: ${JSON.stringify(k3)}`);
  const out = (h, key) => [h.t - key.t, ...h.value.map((v, d) => v - key.value[d])];
  const [l, r] = [out(k3.left_handle, k3), out(k3.right_handle, k3)];
  const ratio = r[0] / l[0];
  check(ratio < 0 && near(r, l.map(x => x * ratio), 1e-5), `key 3's handles are not opposite: ${l} and ${r}`);
  check(Math.abs(k3.right_handle.t - right3.t) < 1e-5, `the other aligned handle's time moved: ${right3.t} -> ${k3.right_handle.t}`);
  drawn = await drawnState(page);
  check(near(drawn.handles[3].right.value, k3.right_handle.value, 1e-9), "the aligned right handle is not drawn as sent");
  log(`animation_curve: shift-drag made key 3's handles aligned, the right one ${(-ratio).toFixed(3)} x the left`);

  // The menu: pick key 1, then every interpolation the menu offers is a request the service takes.
  await page.mouse.click(...drawn.keys[1]);
  await page.waitForFunction(() => document.querySelector("#canvas").dataset.selected === "1");
  check((await page.locator("#key-title").textContent()).startsWith("Key 1"), "the key panel does not show key 1");
  const offered = await page.locator("#key-interpolation option").evaluateAll(options => options.map(o => o.value));
  check(offered.length >= 15 && ["constant", "back", "cubic_bezier", "steps"].every(n => offered.includes(n)), `offered: ${offered}`);
  for (const name of offered) {
    const answered = waitForSample(page, b => interpolationName(b.keyframes?.[1]?.interpolation) === name);
    await page.selectOption("#key-interpolation", name);
    const res = await answered;
    check(res.status() === 200, `interpolation ${name} from the menu: ${res.status()} ${await res.text()}`);
  }

  // Key 1 as back, eased in and out, with a larger overshoot.
  await page.selectOption("#key-interpolation", "back");
  await page.selectOption("#key-easing", "in_out");
  await page.locator("#key-back").fill("3");
  body = await settled(page);
  const k1 = body.keyframes[1];
  check(k1.interpolation === "back" && k1.easing === "in_out" && k1.back === 3,
    `key 1 after the menu: ${JSON.stringify(k1)}`);
  check(body.keyframes.every((k, i) => i === 1 || k.interpolation === undefined), "the menu changed another key");
  check(body.keyframes[2].right_handle_type === "free" && body.keyframes[3].left_handle_type === "aligned",
    "the menu lost the dragged handles");
  // Segment 1 is no longer bezier: its handles are gone; the others stay where they were (handles do not
  // depend on interpolations), drawn through the page's coefficients request that asks non-bezier as linear.
  const after = await drawnState(page);
  check(after.handles.length === 5, `no handles drawn once key 1 is back: ${await page.locator("#status").textContent()}`);
  check(!after.handles[1].right && !after.handles[2].left, "segment 1 (back) still draws bezier handles");
  for (const [i, side] of [[0, "right"], [1, "left"], [2, "right"], [3, "left"], [3, "right"], [4, "left"]]) {
    check(after.handles[i][side] && near(after.handles[i][side].value, drawn.handles[i][side].value, 1e-9),
      `key ${i}'s ${side} handle moved when key 1 became back`);
  }
  worst = await drawnAgainstService(page, origin, body);
  check(worst <= 1e-9, `after the menu the drawn curve is off /v1/sample of its request by ${worst}`);
  const eased = Math.max(...after.values.map((v, k) => Math.hypot(v[0] - drawn.values[k][0], v[1] - drawn.values[k][1])));
  check(eased > 0.05, `key 1 as back moved the curve by only ${eased}`);
  // Back eased in and out overshoots: on segment 1 (frames 24..48) the path leaves the box of its two keys.
  const [a, b] = [body.keyframes[1].value, body.keyframes[2].value];
  const overshoot = Math.max(...after.values.slice(24, 49).map(([x]) => Math.max(Math.min(a[0], b[0]) - x, x - Math.max(a[0], b[0]))));
  check(overshoot > 0.1, `back eased in and out does not overshoot in x (${overshoot})`);
  log(`animation_curve: key 1 set to back in_out (back 3) from the menu, overshoot ${overshoot.toFixed(2)}; ` +
    `${offered.length} interpolations answered; curve equal to /v1/sample within ${worst.toExponential(1)}`);

  // The handle type menu: key 1's left handle as vector points a third of the way back to key 0.
  await page.selectOption("#key-left", "vector");
  body = await settled(page);
  check(body.keyframes[1].left_handle_type === "vector" && body.keyframes[1].right_handle_type === undefined,
    `key 1 after the left handle menu: ${JSON.stringify(body.keyframes[1])}`);
  const [key0, key1] = [body.keyframes[0].value, body.keyframes[1].value];
  const third = key1.map((v, d) => v + (key0[d] - v) / 3);
  const vector = (await drawnState(page)).handles[1].left;
  check(near(vector.value, third, 1e-9) && Math.abs(vector.t - 2 / 3) < 1e-9,
    `key 1's vector handle is drawn at t ${vector.t}, [${vector.value}], not a third of the way to key 0 [${third}]`);

  // Key 0 (an end key: its handles are flat, under the key) stays draggable when selected; its right handle
  // turned free from the menu starts off the key and moves with it.
  const keys = (await drawnState(page)).keys;
  await page.mouse.click(...keys[0]);
  await page.waitForFunction(() => document.querySelector("#canvas").dataset.selected === "0");
  await page.selectOption("#key-right", "free");
  body = await settled(page);
  const free0 = body.keyframes[0];
  const offset = free0.right_handle && free0.right_handle.value.map((v, d) => v - free0.value[d]);
  check(free0.right_handle_type === "free" && offset && Math.hypot(...offset) > 0.1,
    `key 0's right handle turned free: ${JSON.stringify(free0)}`);
  await drag(page, keys[0], [keys[0][0] + 40, keys[0][1] - 30]);
  body = await settled(page);
  const moved0 = body.keyframes[0];
  check(moved0.value[0] > free0.value[0] + 0.3 && moved0.value[1] > free0.value[1] + 0.3,
    `dragging selected key 0 moved it from [${free0.value}] to [${moved0.value}]`);
  check(near(moved0.right_handle.value.map((v, d) => v - moved0.value[d]), offset, 1e-6),
    `key 0's free handle did not move with it: ${JSON.stringify(moved0)}`);
  worst = Math.max(worst, await drawnAgainstService(page, origin, body));
  check(worst <= 1e-9, `after the handle menus the drawn curve is off /v1/sample of its request by ${worst}`);
  log(`animation_curve: key 1's left handle vector (drawn a third of the way to key 0), key 0's right free ` +
    `and dragged with its key`);
  await page.mouse.click(...(await drawnState(page)).keys[1]);

  // The last curl line asks for the handles; it answers as pasted.
  const curl = (await page.locator("#curl").textContent()).split("\n");
  const handlesLine = curl[curl.findIndex(line => line.startsWith("# handles")) + 1];
  const asked = parseCurl(handlesLine);
  check(asked.url === `${origin}/v1/coefficients`, `handles curl url ${asked.url}`);
  check((await postJson(asked.url, asked.body)).status === 200, "the handles curl line does not answer 200");
  // The 3-D camera path flies the same keys: their fields, and the handles at (x, height, -y).
  const flown = page.waitForResponse(r => r.url().endsWith("/v1/camera-path"));
  await page.check("#camera3d");
  const cameraResponse = await flown;
  check(cameraResponse.status() === 200, `camera-path of the edited keys: ${cameraResponse.status()}`);
  const cameraKeys = JSON.parse(cameraResponse.request().postData()).keyframes;
  const height = Number(await page.locator("#height").inputValue());
  const [hx, hy] = body.keyframes[2].right_handle.value;
  check(cameraKeys[1].interpolation === "back" && cameraKeys[2].right_handle_type === "free" &&
    near(cameraKeys[2].right_handle.value, [hx, height, -hy], 0), `camera keys: ${JSON.stringify(cameraKeys)}`);
  await page.waitForFunction(() => Number(document.querySelector("#camera").dataset.frames) > 0);
  log("animation_curve: the 3-D camera path carries the key fields, handles at (x, height, -y)");
  await page.screenshot({ path: animationShot });
  log(`screenshot of the edited animation_curve: ${animationShot}`);
}

// The curve of an SVG image: its pixels near #0b63ce, as drawn in this page at the SVG's size.
function curveMask(page, dataUrl, width, height) {
  return page.evaluate(async ([dataUrl, width, height]) => {
    const image = new Image();
    image.src = dataUrl;
    await image.decode();
    const c = document.createElement("canvas");
    c.width = width; c.height = height;
    const ctx = c.getContext("2d");
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, width, height);
    ctx.drawImage(image, 0, 0, width, height);
    const data = ctx.getImageData(0, 0, width, height).data;
    const mask = [];
    for (let i = 0; i < data.length; i += 4) {
      mask.push(Math.hypot(data[i] - 0x0b, data[i + 1] - 0x63, data[i + 2] - 0xce) < 80 ? 1 : 0);
    }
    return mask;
  }, [dataUrl, width, height]);
}

// How many of a's set pixels lie within `radius` px of a set pixel of b.
function nearCount(a, b, width, height, radius) {
  let near = 0;
  for (let i = 0; i < a.length; i++) {
    if (!a[i]) continue;
    const x = i % width, y = Math.floor(i / width);
    search: for (let dy = -radius; dy <= radius; dy++) {
      for (let dx = -radius; dx <= radius; dx++) {
        const nx = x + dx, ny = y + dy;
        if (dx * dx + dy * dy > radius * radius || nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        if (b[ny * width + nx]) { near++; break search; }
      }
    }
  }
  return near;
}

async function testSvg(browser, addr, log) {
  const request = {
    method: "catmull_rom",
    params: { alpha: 0.5 },
    keyframes: [[0, 0], [2, 3], [4, -1], [6, 4], [8, -2], [10, 2], [12, 0]].map((value, t) => ({ t, value })),
    samples: { count: 400 },
  };
  const res = await fetch(`http://${addr}/v1/sample`, {
    method: "POST",
    headers: { "content-type": "application/json", accept: "image/svg+xml" },
    body: JSON.stringify(request),
  });
  check(res.status === 200 && res.headers.get("content-type").startsWith("image/svg+xml"),
    `SVG request: ${res.status} ${res.headers.get("content-type")}`);
  const svg = await res.text();
  const viewBox = /viewBox="0 0 800 (\d+(?:\.\d+)?)"/.exec(svg);
  check(viewBox && svg.includes("#0b63ce"), "the SVG has no viewBox 0 0 800 H or no #0b63ce curve");
  const width = 800, height = Math.round(Number(viewBox[1]));

  const dir = await mkdtemp(join(tmpdir(), "inbetween-svg-"));
  try {
    const svgPath = join(dir, "curve.svg"), pngPath = join(dir, "curve.png");
    await writeFile(svgPath, svg);
    await promisify(execFile)(rsvgConvert, ["-w", "800", svgPath, "-o", pngPath]);
    const png = await readFile(pngPath);
    const page = await browser.newPage();
    const rsvg = await curveMask(page, `data:image/png;base64,${png.toString("base64")}`, width, height);
    const chrome = await curveMask(page, `data:image/svg+xml;base64,${Buffer.from(svg).toString("base64")}`, width, height);
    await page.close();
    const count = mask => mask.reduce((n, v) => n + v, 0);
    const [nRsvg, nChrome] = [count(rsvg), count(chrome)];
    const rsvgNear = nearCount(rsvg, chrome, width, height, 2) / nRsvg;
    const chromeNear = nearCount(chrome, rsvg, width, height, 2) / nChrome;
    const ratio = Math.max(nRsvg, nChrome) / Math.min(nRsvg, nChrome);
    log(`svg ${width}x${height}: curve pixels rsvg-convert ${nRsvg}, chromium ${nChrome} (ratio ${ratio.toFixed(3)}); ` +
      `within 2 px of the other: rsvg ${(100 * rsvgNear).toFixed(1)}%, chromium ${(100 * chromeNear).toFixed(1)}%`);
    check(nRsvg > 1000 && nChrome > 1000, "too few curve pixels");
    check(ratio <= 1.5, `curve pixel counts differ by ${ratio.toFixed(2)}x`);
    check(rsvgNear >= 0.9 && chromeNear >= 0.9, "the curves do not overlap");
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
}

async function run() {
  const { server, address } = startServer(binary, listenAddr);
  let browser;
  const results = [];
  try {
    const addr = await address;
    browser = await chromium.launch({
      executablePath: browserPath,
      args: [
        "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
      ],
    });
    for (const [name, test] of [["playground", testPlayground], ["svg", testSvg]]) {
      try {
        await test(browser, addr, line => console.log(`${name}: ${line}`));
        results.push(true);
      } catch (e) {
        console.error(`${name}: FAILED: ${e.stack ?? e}`);
        results.push(false);
      }
    }
  } finally {
    if (browser) await browser.close();
    server.kill("SIGTERM");
  }
  return results;
}

try {
  const results = await Promise.race([run(), limit(180000, "browser tests")]);
  const passed = results.filter(Boolean).length;
  console.log(`browser: ${passed} passed, ${results.length - passed} failed`);
  process.exit(passed === results.length ? 0 : 1);
} catch (e) {
  console.error(e.stack ?? String(e));
  console.log("browser: 0 passed, 1 failed");
  process.exit(1);
}
