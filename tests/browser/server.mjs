// The service under test, for the browser tests: started from its binary on
// 127.0.0.1:0 (the address read from its JSON "inbetween listening" log
// line), stopped with SIGTERM (at most 5 s for it to drain).

import { spawn } from "node:child_process";
import { readFile } from "node:fs/promises";
import { createServer } from "node:http";
import path from "node:path";
import { createInterface } from "node:readline";

// A rejection after `ms`; unref'd, so a pending limit never keeps node alive.
export const limit = (ms, what) =>
  new Promise((_, reject) => setTimeout(() => reject(new Error(`timed out: ${what}`)), ms).unref());

// `{ server, address }`: the child process and a promise of its host:port
// (`addr` to listen on: any free port by default).
export function startServer(binary, addr = "127.0.0.1:0") {
  const server = spawn(binary, ["--addr", addr, "--log-format", "json", "--log", "warn,inbetween=info"], {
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

export async function stopServer(server) {
  const exited = new Promise(resolve => server.once("exit", resolve));
  server.kill("SIGTERM");
  await Promise.race([exited, new Promise(resolve => setTimeout(resolve, 5000).unref())]);
}

// three.js from `root` (tests/browser/node_modules), on a server of its own on 127.0.0.1 (another port):
// a page's fetches to the service are then cross-origin, as from a front-end's dev server. `{ server, origin }`.
export async function serveThree(root) {
  const importmap = { imports: { three: "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/" } };
  const html = `<!doctype html><title>three</title><link rel="icon" href="data:,"><script type="importmap">${JSON.stringify(importmap)}</script>`;
  const server = createServer(async (req, res) => {
    const pathname = new URL(req.url, "http://x").pathname;
    if (pathname === "/") return res.writeHead(200, { "content-type": "text/html; charset=utf-8" }).end(html);
    const file = path.join(root, path.normalize(pathname));
    if (!file.startsWith(`${root}${path.sep}three${path.sep}`) || !file.endsWith(".js")) return res.writeHead(404).end();
    let source;
    try {
      source = await readFile(file);
    } catch {
      return res.writeHead(404).end();
    }
    res.writeHead(200, { "content-type": "text/javascript; charset=utf-8" }).end(source);
  });
  await new Promise((resolve, reject) => server.once("error", reject).listen(0, "127.0.0.1", resolve));
  return { server, origin: `http://127.0.0.1:${server.address().port}` };
}
