// Runs the Node snippet of README.md as written: the first ```js (or
// ```javascript) block after a line that mentions `try.mjs`, with only the
// server's URL and the import of "inbetween-client" rewritten (to BASE_URL and
// to this directory's dist/index.js). Fails when the snippet exits nonzero or
// prints nothing. Needs `npm run build` first; test-readme.sh starts a server.
//
//   node test-readme.mjs BASE_URL      (e.g. http://127.0.0.1:8080)

import { spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const base = process.argv[2];
const fail = message => {
  console.error(`test-readme: ${message}`);
  process.exit(1);
};
if (!base) fail("usage: node test-readme.mjs BASE_URL");

const modulePath = join(here, "dist", "index.js");
if (!existsSync(modulePath)) fail(`${modulePath} is missing: run 'npm run build' first`);

// The block: first fence opening with js/javascript after a `try.mjs` line.
const lines = readFileSync(join(here, "README.md"), "utf8").split("\n");
const mention = lines.findIndex(line => line.includes("try.mjs"));
if (mention < 0) fail("README.md has no line mentioning try.mjs");
const open = lines.findIndex((line, i) => i > mention && /^```(js|javascript)\s*$/.test(line));
if (open < 0) fail("README.md has no ```js block after its try.mjs line");
const close = lines.findIndex((line, i) => i > open && /^```\s*$/.test(line));
if (close < 0) fail(`the \`\`\`js block at README.md:${open + 1} is not closed`);
const snippet = lines.slice(open + 1, close).join("\n") + "\n";

// The two rewrites; each must find what it rewrites, or the README drifted.
const url = "http://127.0.0.1:8080";
const specifier = /(from\s+)(["'])inbetween-client\2/g;
if (!snippet.includes(url)) fail(`the snippet (README.md:${open + 2}) does not use ${url}`);
if (!snippet.match(specifier)) fail(`the snippet (README.md:${open + 2}) does not import from "inbetween-client"`);
const code = snippet
  .replaceAll(url, base.replace(/\/+$/, ""))
  .replace(specifier, (_, from) => `${from}${JSON.stringify(pathToFileURL(modulePath).href)}`);

const dir = mkdtempSync(join(tmpdir(), "inbetween-readme-"));
try {
  const file = join(dir, "try.mjs");
  writeFileSync(file, code);
  const run = spawnSync(process.execPath, [file], { encoding: "utf8", timeout: 60000 });
  process.stderr.write(run.stderr ?? "");
  process.stdout.write(run.stdout ?? "");
  if (run.error) fail(`node try.mjs: ${run.error.message}`);
  if (run.status !== 0) fail(`node try.mjs (README.md:${open + 1}) exited with ${run.status ?? run.signal}`);
  if (!run.stdout?.trim()) fail(`node try.mjs (README.md:${open + 1}) printed nothing`);
  console.log(`test-readme: the README's try.mjs (README.md:${open + 1}) ran against ${base}`);
} finally {
  rmSync(dir, { recursive: true, force: true });
}
