#!/usr/bin/env bash
# One round trip against many: a /v1/animation clip of 100 tracks, each the
# yardstick's small curve (20 keys, 3-D natural cubic spline, 240 samples:
# benches/yardstick/bodies.py), against 100 separate /v1/sample requests of
# that curve, as tracks per second of one server core. Set up as
# benches/yardstick/compare.sh is: the server on CPU 0, wrk (one thread) on
# CPU 1, S seconds each, the small request at c connections (default 32)
# and the clip, a large answer (1.8 MB), at compare.sh's 4 for its large
# one; both bodies in one run, in turn for R rounds (default 3: this
# shared VM's speed drifts between runs of seconds, so each round's ratio
# is of two runs side by side, and the median of the rounds is reported).
#
#   benches/animation.sh target/release/inbetween [seconds] [connections] [rounds]
#
# Needs wrk, curl, taskset and python3. Port 18380.
set -u
here=$(cd "$(dirname "$0")" && pwd)
bench=$here/yardstick
bin=${1:?usage: animation.sh BINARY [seconds] [connections]}
secs=${2:-8}; conns=${3:-32}; rounds=${4:-3}
work=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null; rm -rf "$work"' EXIT
python3 "$bench/bodies.py" "$work"
python3 - "$work" <<'PY'
import json, sys
out = sys.argv[1]
small = json.load(open(f"{out}/small.json"))
curve = {k: small[k] for k in ("method", "params", "keyframes")}
clip = {"samples": small["samples"], "tracks": [dict(curve, name=f"o{i}.position") for i in range(100)]}
json.dump(clip, open(f"{out}/clip100.json", "w"))
PY
INBETWEEN_LOG=warn taskset -c 0 "$bin" --addr 127.0.0.1:18380 >>"$work/server.log" 2>&1 & pids+=($!)
for _ in $(seq 1 100); do curl -fs -o /dev/null http://127.0.0.1:18380/healthz && break; sleep 0.1; done
declare -A rps=()
ratios=()
for round in $(seq 1 "$rounds"); do
for case in small:/v1/sample:1:$conns clip100:/v1/animation:100:4; do
  IFS=: read -r name path tracks c <<<"$case"
  code=$(curl -s -o "$work/$name.out" -w '%{http_code}' -H 'content-type: application/json' --data-binary @"$work/$name.json" "http://127.0.0.1:18380$path")
  [ "$code" = 200 ] || { echo "$name: HTTP $code: $(head -c 300 "$work/$name.out")"; exit 1; }
  out=$(BODY="$work/$name.json" taskset -c 1 wrk -t1 -c"$c" -d"${secs}s" --latency -s "$bench/post.lua" "http://127.0.0.1:18380$path" 2>&1)
  rps[$name]=$(echo "$out" | awk '/Requests\/sec/ {print $2}')
  echo "$name ($path, $tracks tracks, c=$c, $(wc -c <"$work/$name.out") bytes): ${rps[$name]} req/s, $(python3 -c "print(f'{float(\"${rps[$name]}\") * $tracks:.0f}')") tracks/s, p99 $(echo "$out" | awk '/ 99%/ {print $2}')"
done
ratios+=("$(python3 -c "print(f'{100 * float(\"${rps[clip100]}\") / float(\"${rps[small]}\"):.2f}')")")
echo "round $round: tracks per second, one clip of 100 / 100 requests: ${ratios[-1]}x"
done
python3 -c "import statistics, sys; print(f'median of {len(sys.argv) - 1} rounds: {statistics.median(map(float, sys.argv[1:])):.2f}x')" "${ratios[@]}"
