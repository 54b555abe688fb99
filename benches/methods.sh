#!/usr/bin/env bash
# Per-method load, side by side with the peer (benches/yardstick/peer, FastAPI +
# SciPy) in one run: the small request of compare.sh is a natural cubic
# spline; these are the other methods both serve, on 40 keys (3-D, 240
# samples), without and with both derivatives. wrk, c connections, each
# body for S seconds on each server; prints req/s, p99 and the ratio, and
# each ratio over the yardstick's (compare.sh's small request, measured in
# the same run: issue 29 asks each method's within 25% of it).
#
#   benches/methods.sh target/release/inbetween [seconds] [connections]
#
# PIN=1 (the default, as compare.sh) runs both servers on CPU 0 and wrk
# (one thread) on CPU 1; PIN=0 shares both cores (wrk -t2).
#
# Needs wrk, curl, python3 and `pip install -r benches/yardstick/peer/requirements.txt`.
# Ports 18280 (project) and 18281 (peer).
set -u
here=$(cd "$(dirname "$0")" && pwd)
bench=${BENCH:-$here/yardstick}
bin=${1:?usage: methods.sh BINARY [seconds] [connections]}
secs=${2:-5}; conns=${3:-32}
work=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null; rm -rf "$work"' EXIT
python3 - "$work" <<'PY'
import json, math, sys
out = sys.argv[1]
keys = [{"t": i * 0.25, "value": [5 * math.sin(0.7 * i), 3 * math.cos(0.45 * i), 0.3 * i]} for i in range(40)]
points = [{"value": k["value"]} for k in keys]
methods = {
    "catmull_rom": {"method": "catmull_rom", "keyframes": keys},
    "bspline": {"method": "bspline", "params": {"degree": 3}, "keyframes": points},
    "monotone_pchip": {"method": "monotone_cubic", "params": {"variant": "pchip"}, "keyframes": keys},
    "monotone_makima": {"method": "monotone_cubic", "params": {"variant": "makima"}, "keyframes": keys},
    "cubic_spline_not_a_knot": {"method": "cubic_spline", "keyframes": keys},
}
for name, body in methods.items():
    for d in (0, 2):
        b = dict(body, samples={"count": 240}, derivatives=d)
        json.dump(b, open(f"{out}/{name}_d{d}.json", "w"))
PY
mkdir -p "$work/yardstick" && python3 "$bench/bodies.py" "$work/yardstick"
pin=${PIN:-1}
[ "$(nproc)" -ge 2 ] || pin=0
if [ "$pin" = 1 ]; then on_server=(taskset -c 0); on_load=(taskset -c 1); wrk_threads=1
else on_server=(); on_load=(); wrk_threads=2; fi
INBETWEEN_LOG=warn "${on_server[@]}" "$bin" --addr 127.0.0.1:18280 >>"$work/servers.log" 2>&1 & pids+=($!)
PORT=18281 "${on_server[@]}" bash "$bench/peer/run.sh" >>"$work/servers.log" 2>&1 & pids+=($!)
for port in 18280 18281; do
  for _ in $(seq 1 100); do curl -fs -o /dev/null "http://127.0.0.1:$port/healthz" && break; sleep 0.1; done
done
yardstick=""
for body in "$work/yardstick/small.json" "$work"/*.json; do
  name=$(basename "$body" .json)
  [ "$name" = small ] && name=yardstick
  declare -A rps=()
  for who in project:18280 peer:18281; do
    n=${who%%:*} port=${who##*:}
    code=$(curl -s -o /dev/null -w '%{http_code}' -H 'content-type: application/json' --data-binary @"$body" "http://127.0.0.1:$port/v1/sample")
    [ "$code" = 200 ] || { echo "$name $n: HTTP $code, skipped"; rps[$n]=0; continue; }
    out=$(BODY="$body" "${on_load[@]}" wrk -t"$wrk_threads" -c"$conns" -d"${secs}s" --latency -s "$bench/post.lua" "http://127.0.0.1:$port/v1/sample" 2>&1)
    rps[$n]=$(echo "$out" | awk '/Requests\/sec/ {print $2}')
    echo "$name $n: ${rps[$n]} req/s, p99 $(echo "$out" | awk '/ 99%/ {print $2}')"
  done
  ratio=$(python3 -c "p, s = float('${rps[project]:-0}' or 0), float('${rps[peer]:-0}' or 0); print(f'{p/s if s else 0:.3f}')")
  [ "$name" = yardstick ] && yardstick=$ratio
  python3 -c "r, y = $ratio, float('${yardstick:-0}' or 0); print(f'$name ratio project/peer = {r:.2f}x' + (f', {r/y:.2f} of the yardstick\'s' if y else ''))"
done
