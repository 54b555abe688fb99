// animation_curve against Chromium's Web Animations: the same keyframes, with
// a CSS easing per keyframe, animated by `element.animate(keyframes,
// {duration, fill: "both"})` on `left` and on a registered custom number
// property, paused at 50 times, read back with getComputedStyle; and sampled
// by the service at those times. Run by .ci/run.
//
//   node tests/browser/waapi.mjs [path/to/inbetween]
//
// The error budget: computed style prints 6 significant digits and the
// values stay below 10, so printing rounds by at most 5e-6; Chromium solves
// cubic-bezier to 1e-7 of progress, which moves a value by at most 1e-7 x
// its keyframes' span (at most 10) x the easing's slope (at most 5 in these
// cases): 5e-6 more. The two agree to that 1e-5 at every time (the worst
// seen is 5.8e-6).
//
// Environment: CHROMIUM  browser binary (default /usr/bin/chromium)

import { chromium } from "playwright-core";
import { limit, startServer, stopServer } from "./server.mjs";

const binary = process.argv[2] ?? "target/debug/inbetween";
const browserPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const TOLERANCE = 5e-6 + 1e-7 * 10 * 5;
const DURATION = 1000;

// CSS easing keywords as the cubic-bezier() they are (CSS Easing Level 1).
const KEYWORDS = {
  ease: [0.25, 0.1, 0.25, 1],
  "ease-in": [0.42, 0, 1, 1],
  "ease-out": [0, 0, 0.58, 1],
  "ease-in-out": [0.42, 0, 0.58, 1],
};

// A CSS easing string as an animation_curve interpolation.
function interpolation(easing) {
  if (easing === "linear") return "linear";
  if (KEYWORDS[easing]) return { cubic_bezier: KEYWORDS[easing] };
  if (easing === "step-start") return { steps: { count: 1, position: "start" } };
  if (easing === "step-end") return { steps: { count: 1, position: "end" } };
  let m = /^cubic-bezier\(([^)]*)\)$/.exec(easing);
  if (m) return { cubic_bezier: m[1].split(",").map(Number) };
  m = /^steps\((\d+)(?:,\s*(jump-start|jump-end|jump-none|jump-both|start|end))?\)$/.exec(easing);
  if (m) {
    const position = { start: "start", end: "end" }[m[2]] ?? (m[2] ?? "jump-end").slice(5);
    return { steps: { count: Number(m[1]), position } };
  }
  throw new Error(`no mapping for ${easing}`);
}

// Each case: keyframes as [offset, left px, --x, easing of the segment after].
const CASES = {
  "every keyword": [
    [0, 0.5, -3, "linear"], [0.15, 4, 2.5, "ease"], [0.35, 1.25, 9, "ease-in"],
    [0.5, 8, 0, "ease-out"], [0.7, 2, -6, "ease-in-out"], [1, 9.5, 4, "linear"],
  ],
  "cubic-bezier, overshooting": [
    [0, 1, 1, "cubic-bezier(0.1, -0.6, 0.7, 1.6)"], [0.4, 7, -2, "cubic-bezier(0.3, 2.2, 0.6, -1.4)"],
    [0.75, 3, 5, "cubic-bezier(0, 0, 1, 1)"], [1, 6, 0, "linear"],
  ],
  "steps, every position": [
    [0, 0, 0, "steps(3, jump-start)"], [0.2, 6, 3, "steps(4, jump-end)"], [0.45, 1, 9, "steps(2, jump-none)"],
    [0.7, 9, -4, "steps(3, jump-both)"], [0.85, 2, 5, "step-start"], [0.92, 5, 1, "step-end"], [1, 8, 2, "linear"],
  ],
};

// The times: 50 across the duration and a little past both ends (fill both
// holds the ends, as extrapolate clamp does), off every step boundary; then
// every key's own time, where a jump-start or jump-both step is already at
// its first step.
const GRID = Array.from({ length: 50 }, (_, i) => DURATION * (-0.05 + (1.1 * (i + 0.31)) / 50));
const timesOf = frames => GRID.concat(frames.map(([offset]) => offset * DURATION));

async function chromiumValues(page, frames) {
  const times = timesOf(frames);
  return page.evaluate(
    ({ frames, times, duration }) => {
      const el = document.getElementById("box");
      const keyframes = frames.map(([offset, left, x, easing]) => ({ offset, left: `${left}px`, "--x": x, easing }));
      const anim = el.animate(keyframes, { duration, fill: "both" });
      anim.pause();
      return times.map(t => {
        anim.currentTime = t;
        const style = getComputedStyle(el);
        return [style.left, style.getPropertyValue("--x")];
      });
    },
    { frames, times, duration: DURATION },
  );
}

async function serviceValues(base, frames) {
  const body = {
    method: "animation_curve",
    extrapolate: "clamp",
    keyframes: frames.map(([offset, left, x, easing]) => ({
      t: offset * DURATION,
      value: [left, x],
      interpolation: interpolation(easing),
    })),
    samples: { t: timesOf(frames) },
  };
  const r = await fetch(`${base}/v1/sample`, {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify(body),
  });
  const text = await r.text();
  if (r.status !== 200) throw new Error(`service ${r.status}: ${text}`);
  return JSON.parse(text).values;
}

async function run() {
  const { server, address } = startServer(binary);
  let browser;
  let failed = 0;
  try {
    const base = `http://${await address}`;
    browser = await chromium.launch({
      executablePath: browserPath,
      args: ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"],
    });
    const page = await browser.newPage();
    await page.setContent(`<!doctype html><div id="box" style="position:absolute"></div>`);
    await page.evaluate(() => CSS.registerProperty({ name: "--x", syntax: "<number>", inherits: false, initialValue: "0" }));
    for (const [name, frames] of Object.entries(CASES)) {
      const browserRows = await chromiumValues(page, frames);
      const serviceRows = await serviceValues(base, frames);
      let worst = 0;
      const bad = [];
      browserRows.forEach(([left, x], i) => {
        if (!left.endsWith("px")) throw new Error(`${name}: left is ${left}`);
        const want = [parseFloat(left), parseFloat(x)];
        want.forEach((w, d) => {
          const err = Math.abs(serviceRows[i][d] - w);
          worst = Math.max(worst, err);
          if (!(err <= TOLERANCE)) bad.push(`t = ${timesOf(frames)[i]}: ${["left", "--x"][d]} ${serviceRows[i][d]} vs Chromium ${w}`);
        });
      });
      if (bad.length) {
        failed += 1;
        console.error(`waapi (${name}): FAILED at ${bad.length} of ${2 * browserRows.length}: ${bad.slice(0, 5).join("; ")}`);
      } else {
        console.log(`waapi (${name}): ${2 * browserRows.length} values agree, worst ${worst.toExponential(2)}`);
      }
    }
  } finally {
    if (browser) await browser.close();
    await stopServer(server);
  }
  return failed;
}

try {
  const failed = await Promise.race([run(), limit(120000, "waapi comparison")]);
  const total = Object.keys(CASES).length;
  console.log(`waapi: ${total - failed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
} catch (e) {
  console.error(e.stack ?? String(e));
  console.log("waapi: 0 passed, 1 failed");
  process.exit(1);
}
