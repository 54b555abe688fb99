// Browser test of the playground page (GET /) in headless Chromium, driven by
// playwright-core: load the page, add three keyframes by clicking the canvas,
// and find a successful /v1/sample call and the drawn curve. Saves a
// screenshot. Run by .ci/run (needs /usr/bin/chromium); cargo test does not.
//
//   node tests/browser/playground.mjs [path/to/inbetween] [screenshot.png]

import { spawn } from "node:child_process";
import { createInterface } from "node:readline";
import { chromium } from "playwright-core";

const binary = process.argv[2] ?? "target/debug/inbetween";
const screenshot = process.argv[3] ?? "target/playground.png";
const browserPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
// A rejection after `ms`; unref'd, so a pending limit never keeps node alive.
const limit = (ms, what) =>
  new Promise((_, reject) => setTimeout(() => reject(new Error(`timed out: ${what}`)), ms).unref());

function startServer() {
  const server = spawn(binary, ["--addr", "127.0.0.1:0", "--log-format", "json"], {
    stdio: ["ignore", "pipe", "inherit"],
  });
  const address = new Promise((resolve, reject) => {
    server.on("error", reject);
    server.on("exit", code => reject(new Error(`server exited with ${code}`)));
    createInterface({ input: server.stdout }).on("line", line => {
      try {
        const entry = JSON.parse(line);
        if (entry.fields?.message === "inbetween listening") resolve(entry.fields.addr);
      } catch {
        // not a log line of ours
      }
    });
  });
  return { server, address: Promise.race([address, limit(30000, "server start")]) };
}

async function run() {
  const { server, address } = startServer();
  let browser;
  try {
    const addr = await address;
    browser = await chromium.launch({
      executablePath: browserPath,
      args: [
        "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
      ],
    });
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    page.setDefaultTimeout(30000);
    const failures = [];
    page.on("pageerror", e => failures.push(`page error: ${e.message}`));
    await page.goto(`http://${addr}/`);
    await page.waitForFunction(() => document.querySelectorAll("#method option").length >= 10);
    const box = await page.locator("#canvas").boundingBox();
    const sampleCall = page.waitForResponse(
      r => r.url().endsWith("/v1/sample") && r.request().method() === "POST" &&
        JSON.parse(r.request().postData() ?? "{}").keyframes?.length === 3,
    );
    for (const [fx, fy] of [[0.15, 0.7], [0.5, 0.2], [0.85, 0.6]]) {
      await page.mouse.click(box.x + fx * box.width, box.y + fy * box.height);
    }
    const response = await sampleCall;
    if (response.status() !== 200) failures.push(`/v1/sample answered ${response.status()}`);
    const body = await response.json();
    if (body.count !== 200) failures.push(`expected 200 samples, got ${body.count}`);
    await page.waitForFunction(() => document.querySelector("#canvas").dataset.samples === "200");
    // The curve is drawn: count pixels in its colour (#0b63ce).
    const curvePixels = await page.evaluate(() => {
      const c = document.querySelector("#canvas");
      const data = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (Math.abs(data[i] - 0x0b) < 24 && Math.abs(data[i + 1] - 0x63) < 24 && Math.abs(data[i + 2] - 0xce) < 24) n++;
      }
      return n;
    });
    if (curvePixels < 500) failures.push(`only ${curvePixels} curve pixels drawn`);
    const curl = await page.locator("#curl").textContent();
    if (!curl.startsWith("curl -s http://") || !curl.includes('"keyframes"')) failures.push(`curl line: ${curl}`);
    await page.screenshot({ path: screenshot });
    if (failures.length) throw new Error(failures.join("; "));
    console.log(`playground: curve drawn (${curvePixels} pixels), screenshot at ${screenshot}`);
  } finally {
    if (browser) await browser.close();
    server.kill("SIGTERM");
  }
}

try {
  await Promise.race([run(), limit(120000, "browser test")]);
  console.log("browser: 1 passed, 0 failed");
  process.exit(0);
} catch (e) {
  console.error(e.stack ?? String(e));
  console.log("browser: 0 passed, 1 failed");
  process.exit(1);
}
