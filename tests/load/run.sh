#!/usr/bin/env bash
# Load scenarios of issue 12 against a release binary, on loopback, bounded
# in time. Prints the counts; exits non-zero when a request was lost.
#   tests/load/run.sh BINARY [SECONDS]
#   1. wrk c=64 and c=512 on the small request: req/s, non-2xx, socket errors.
#   2. a burst of 2000 connections: how long they take to connect.
#   3. SIGTERM under load (64 kept-alive clients): requests lost.
#   4. 64 concurrent 1M-sample requests in every representation: peak RSS.
# Needs wrk and python3.
set -u
here=$(cd "$(dirname "$0")" && pwd)
binary=${1:?usage: run.sh BINARY [SECONDS]}
seconds=${2:-20}
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
ulimit -n 65536 2>/dev/null || true

start() {
  "$binary" --addr 127.0.0.1:0 --log-format json --log warn,inbetween=info "$@" >"$work/log" 2>&1 &
  pid=$!
  for _ in $(seq 1 100); do
    addr=$(python3 -c "
import json
for l in open('$work/log'):
    try: e = json.loads(l)
    except ValueError: continue
    if e.get('fields', {}).get('message') == 'inbetween listening': print(e['fields']['addr']); break")
    [ -n "$addr" ] && return 0
    sleep 0.1
  done
  echo "the server did not start"; exit 1
}

python3 - "$work/small.json" <<'PY'
import json, sys
keys = [{"t": i * 0.5, "value": [i % 3, i * 0.2, 1]} for i in range(20)]
json.dump({"method": "cubic_spline", "params": {"bc": "natural"}, "keyframes": keys, "samples": {"count": 240}}, open(sys.argv[1], "w"))
PY
cat >"$work/post.lua" <<'LUA'
local f = io.open(os.getenv("BODY"), "r")
wrk.method = "POST"; wrk.body = f:read("*a"); f:close()
wrk.headers["Content-Type"] = "application/json"
LUA

start
for c in 64 512; do
  out=$(BODY="$work/small.json" wrk -t2 -c$c -d"${seconds}s" --latency -s "$work/post.lua" "http://$addr/v1/sample" 2>&1)
  echo "wrk c=$c: $(echo "$out" | awk '/Requests\/sec/ {print $2}') req/s, p99 $(echo "$out" | awk '/ 99%/ {print $2}'), non-2xx $(echo "$out" | awk '/Non-2xx/ {print $NF}' | grep . || echo 0), socket errors: $(echo "$out" | grep 'Socket errors' || echo none)"
done
python3 - "$addr" <<'PY'
import socket, sys, time
host, port = sys.argv[1].rsplit(":", 1)
started = time.time(); conns = []
for _ in range(2000):
    s = socket.socket(); s.settimeout(30); s.connect((host, int(port))); conns.append(s)
print(f"burst: 2000 connections in {time.time() - started:.2f} s")
for s in conns: s.close()
PY
python3 "$here/clients.py" memory "$addr" "$pid" 64
kill "$pid"; wait "$pid" 2>/dev/null

start
python3 "$here/clients.py" drain "$addr" "$pid" 64 5
lost=$?
wait "$pid"; echo "server exit status after SIGTERM: $?"
exit $lost
