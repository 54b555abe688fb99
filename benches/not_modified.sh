#!/usr/bin/env bash
# What a 304 costs against /healthz (issue 32: at most 1.3x), in one run:
# the server pinned to CPU 0, wrk (one thread) to CPU 1, as compare.sh pins
# them. The 304 is the yardstick's small request (20 keys, 3-D cubic
# spline, 240 samples) as a GET (?request=<its JSON>, URL-encoded) with
# If-None-Match its tag; a wrk response hook counts any other status. The
# cost is the server's CPU time per request (from /proc), not req/s.
#
#   benches/not_modified.sh BINARY [seconds] [connections]
#   REQUEST=body.json ROUNDS=5 benches/not_modified.sh BINARY
#
# Needs wrk, curl, python3. Port 18182.
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:?usage: not_modified.sh BINARY [seconds] [connections]}
secs=${2:-6}; conns=${3:-32}
work=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$work"' EXIT
python3 "$here/yardstick/bodies.py" "$work"
# REQUEST: another request's JSON file (default: the yardstick's small one).
body=${REQUEST:-$work/small.json}
taskset -c 0 env INBETWEEN_LOG=warn "$bin" --addr 127.0.0.1:18182 >"$work/server.log" 2>&1 &
pid=$!
for _ in $(seq 1 100); do curl -fs -o /dev/null http://127.0.0.1:18182/healthz && break; sleep 0.1; done
query=$(python3 -c "import json,sys,urllib.parse; print(urllib.parse.quote(json.dumps(json.load(open('$body')), separators=(',', ':')), safe=''))")
url="http://127.0.0.1:18182/v1/sample?request=$query"
# wrk sends no Accept header, and the tag names the Accept asked with.
tag=$(curl -fs -D - -o /dev/null -H 'Accept:' "$url" | awk 'tolower($1) == "etag:" {print $2}' | tr -d '\r')
[ -n "$tag" ] || { echo "no ETag from GET /v1/sample"; exit 1; }
cat >"$work/count.lua" <<LUA
wrk.headers["If-None-Match"] = '$tag'
local other = 0
function response(status, headers, body) if status ~= 304 and status ~= 200 then other = other + 1 end end
function done(summary, latency, requests) io.write(string.format("statuses other than 304 or 200: %d\n", other)) end
LUA
cat >"$work/plain.lua" <<LUA
LUA
# The server's CPU time (user + system, in clock ticks) from /proc.
cpu() { awk '{print $14 + $15}' "/proc/$pid/stat"; }
# Prints the server's CPU microseconds per request of one wrk run, and
# its req/s on stderr. CPU time per request is the cost: req/s moves with
# whatever else the shared machine runs, the server's own time much less.
run() {  # name url script
  local out before after requests
  before=$(cpu)
  out=$(taskset -c 1 wrk -t1 -c"$conns" -d"${secs}s" -s "$3" "$2" 2>&1)
  after=$(cpu)
  requests=$(echo "$out" | awk '/requests in/ {print $1}')
  echo "$1: $(echo "$out" | awk '/Requests\/sec/ {print $2}') req/s, $requests requests $(echo "$out" | grep -E 'statuses' || true)" >&2
  python3 -c "print(($after - $before) * 1e6 / $(getconf CLK_TCK) / $requests)"
}
echo "a GET of $(( ${#url} )) bytes of URL, tag $tag"
# ROUNDS alternating pairs (default 3); the medians are compared.
healthz=(); not_modified=()
for _ in $(seq 1 "${ROUNDS:-3}"); do
  healthz+=("$(run healthz http://127.0.0.1:18182/healthz "$work/plain.lua")")
  not_modified+=("$(run 304 "$url" "$work/count.lua")")
done
python3 -c "
import statistics
h = statistics.median([$(IFS=,; echo "${healthz[*]}")]); n = statistics.median([$(IFS=,; echo "${not_modified[*]}")])
print(f'a 304 costs {n / h:.2f}x what /healthz costs (medians {n:.1f} vs {h:.1f} us of server CPU a request)')"
