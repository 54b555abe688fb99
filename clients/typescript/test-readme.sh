#!/usr/bin/env bash
# The README's Node snippet against a live server:
#   bash test-readme.sh SERVER_BINARY
# Starts SERVER_BINARY on a free loopback port (the address read from its
# JSON "inbetween listening" log line), waits at most 30 s for /healthz, runs
# `node test-readme.mjs http://ADDR`, stops the server and exits with the
# test's status. Needs `npm run build` first.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
binary=${1:?usage: test-readme.sh SERVER_BINARY}
log=$(mktemp)
server=""
cleanup() {
  if [ -n "$server" ]; then
    kill "$server" 2>/dev/null || true
    wait "$server" 2>/dev/null || true
  fi
  rm -f "$log"
}
trap cleanup EXIT

"$binary" --addr 127.0.0.1:0 --log-format json --log warn,inbetween=info >"$log" 2>&1 &
server=$!

# The address, then /healthz, within 30 s in all.
addr=""
deadline=$((SECONDS + 30))
while [ -z "$addr" ] && [ "$SECONDS" -lt "$deadline" ]; do
  kill -0 "$server" 2>/dev/null || { echo "test-readme: the server exited:"; cat "$log"; exit 1; }
  addr=$(node -e '
    for (const line of require("node:fs").readFileSync(process.argv[1], "utf8").split("\n")) {
      try {
        const entry = JSON.parse(line);
        if (entry.fields?.message === "inbetween listening") { console.log(entry.fields.addr); break; }
      } catch {}
    }' "$log")
  [ -n "$addr" ] || sleep 0.1
done
[ -n "$addr" ] || { echo "test-readme: no 'inbetween listening' line within 30 s:"; cat "$log"; exit 1; }
healthy=""
while [ "$SECONDS" -lt "$deadline" ]; do
  if node -e "fetch(process.argv[1]).then(r => process.exit(r.ok ? 0 : 1), () => process.exit(1))" "http://$addr/healthz"; then
    healthy=1
    break
  fi
  sleep 0.2
done
[ -n "$healthy" ] || { echo "test-readme: http://$addr/healthz did not answer 200 within 30 s:"; cat "$log"; exit 1; }

status=0
node "$here/test-readme.mjs" "http://$addr" || status=$?
exit "$status"
