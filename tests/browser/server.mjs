// The service under test, for the browser tests: started from its binary on
// 127.0.0.1:0 (the address read from its JSON "inbetween listening" log
// line), stopped with SIGTERM (at most 5 s for it to drain).

import { spawn } from "node:child_process";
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
