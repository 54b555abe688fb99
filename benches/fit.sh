#!/usr/bin/env bash
# /v1/fit's speed, side by side with the tools it is measured against, on the
# same points in one run: the server pinned to CPU 0 (the client on CPU 1),
# each fit over HTTP (curl's time_total, median of R), and in the same run
# fit-curve and simplify-js in Node (their call alone, median of R) on the
# same points. Prints keys, the largest error and the milliseconds of each.
#
#   benches/fit.sh target/release/inbetween [rounds]
#
# And scipy on its methods, pinned to CPU 0, the call alone, median of R:
# make_splprep (FITPACK) on the 10^5-point path at a smoothing factor whose
# largest error is near bspline's tolerance (its count and error printed), and
# make_smoothing_spline (GCV) per coordinate on the first 10^4 points.
#
# Needs curl, python3 and node; fit-curve@0.2.0 and simplify-js@1.2.4 are
# installed in a scratch directory (npm) when NODE_TOOLS is not given;
# scipy is used where `python3 -c "import scipy"` works (else skipped).
# Port 18290.
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:?usage: fit.sh BINARY [rounds]}
rounds=${2:-5}
work=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null; rm -rf "$work"' EXIT
tools=${NODE_TOOLS:-$work/node}
if [ ! -d "$tools/node_modules/fit-curve" ]; then
  mkdir -p "$tools" && (cd "$tools" && npm install --silent fit-curve@0.2.0 simplify-js@1.2.4 >/dev/null)
fi
python3 - "$work" <<'PY'
import json, math, random, sys
out = sys.argv[1]
rng = random.Random(7)
# 10^4 points of a 2-D stroke drawn with a mouse (no t): loops at a varying speed.
stroke = []
for i in range(10_000):
    s = i / 9_999
    u = s + 0.1 * math.sin(2 * math.pi * s)
    stroke.append([400 * u + 60 * math.sin(14 * math.pi * u) + rng.gauss(0, 0.05),
                   150 + 90 * math.cos(10 * math.pi * u)])
# 10^5 points of a 3-D flight logged at 60 Hz (t), 28 minutes.
path = []
for i in range(100_000):
    t = i / 60
    path.append({"t": t, "value": [12 * math.sin(0.021 * t) + 0.8 * math.sin(0.13 * t),
                                   6 + 2.5 * math.sin(0.037 * t + 1),
                                   -15 + 0.11 * t + 2 * math.cos(0.05 * t)]})
json.dump(stroke, open(f"{out}/stroke.json", "w"))
cases = {
    "stroke_composite_bezier": {"method": "composite_bezier", "points": [{"value": p} for p in stroke], "tolerance": 0.5},
    "stroke_linear": {"method": "linear", "points": [{"value": p} for p in stroke], "tolerance": 0.5},
    "path_linear": {"method": "linear", "points": path, "tolerance": 0.01},
    "path_cubic_spline": {"method": "cubic_spline", "points": path, "tolerance": 0.01},
    "path_hermite": {"method": "hermite", "points": path, "tolerance": 0.01},
    "path_bspline": {"method": "bspline", "points": path, "tolerance": 0.01},
    "path_10k_smoothed_cubic_spline": {"method": "cubic_spline", "points": path[:10_000], "tolerance": 0.01, "smoothing": "auto"},
}
json.dump(path, open(f"{out}/path.json", "w"))
for name, body in cases.items():
    json.dump(body, open(f"{out}/{name}.json", "w"))
PY
taskset -c 0 "$bin" --addr 127.0.0.1:18290 --log warn >>"$work/server.log" 2>&1 & pids+=($!)
for _ in $(seq 1 100); do curl -fs -o /dev/null "http://127.0.0.1:18290/healthz" && break; sleep 0.1; done
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
printf '%-26s %6s %12s %10s\n' case keys max_error ms
for body in "$work"/stroke_*.json "$work"/path_*.json; do
  name=$(basename "$body" .json)
  for _ in $(seq 1 "$rounds"); do
    taskset -c 1 curl -s -o "$work/answer.json" -w '%{time_total}\n' \
      -H 'content-type: application/json' --data-binary "@$body" http://127.0.0.1:18290/v1/fit
  done | awk '{print $1 * 1000}' | median >"$work/ms"
  python3 -c "
import json, sys
a = json.load(open('$work/answer.json'))
print('%-26s %6d %12.6g %10.1f' % ('$name', a['keys'], a['max_error'], float(open('$work/ms').read())))"
done
cat >"$work/anchors.mjs" <<'JS'
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";
const require = createRequire(path.join(process.argv[2], "package.json"));
const fitCurve = require("fit-curve");
const simplify = require("simplify-js");
const stroke = JSON.parse(fs.readFileSync(process.argv[3]));
const rounds = Number(process.argv[4]);
const median = (xs) => xs.sort((a, b) => a - b)[Math.floor((xs.length - 1) / 2)];
const time = (f) => { const ms = []; let r; for (let i = 0; i < rounds; i++) { const t = performance.now(); r = f(); ms.push(performance.now() - t); } return [r, median(ms)]; };
const [beziers, fitMs] = time(() => fitCurve(stroke, 0.5 * 0.5));
const xy = stroke.map(([x, y]) => ({ x, y }));
const [kept, simplifyMs] = time(() => simplify(xy, 0.5, true));
console.log(`${"stroke fit-curve".padEnd(26)} ${String(beziers.length + 1).padStart(6)} ${"(0.5)".padStart(12)} ${fitMs.toFixed(1).padStart(10)}`);
console.log(`${"stroke simplify-js".padEnd(26)} ${String(kept.length).padStart(6)} ${"(0.5)".padStart(12)} ${simplifyMs.toFixed(1).padStart(10)}`);
JS
taskset -c 0 node "$work/anchors.mjs" "$tools" "$work/stroke.json" "$rounds"

if python3 -c "import scipy" 2>/dev/null; then
  cat >"$work/scipy_times.py" <<'PY'
import json, statistics, sys, time
import numpy as np
from scipy.interpolate import make_smoothing_spline, make_splprep
work, rounds = sys.argv[1], int(sys.argv[2])
path = json.load(open(f"{work}/path.json"))
x = np.array([p["t"] for p in path])
values = np.array([p["value"] for p in path])
def timed(f):
    ms = []
    for _ in range(rounds):
        t = time.perf_counter(); r = f(); ms.append(1000 * (time.perf_counter() - t))
    return r, statistics.median(ms)
def splprep(s):
    spline, _ = make_splprep(list(values.T), u=x, s=s, k=3)
    return spline
def largest(spline):
    return np.linalg.norm(np.asarray(spline(x)).T - values, axis=1).max()
# One call at the smoothing factor (the sum of squared residuals FITPACK
# is held to) whose largest error is near bspline's 0.01: its bisection
# (tests/fixtures/fit/make_fitpack_counts.py) costs minutes at 10^5 points.
spline, ms = timed(lambda: splprep(len(x) * 0.0025 ** 2))
print("%-26s %6d %12.6g %10.1f" % ("path scipy make_splprep", spline.c.shape[0], largest(spline), ms))
x10, v10 = x[:10_000], values[:10_000]
_, ms = timed(lambda: [make_smoothing_spline(x10, v10[:, d]) for d in range(3)])
print("%-26s %6s %12s %10.1f" % ("path10k scipy smoothing", "-", "(GCV)", ms))
PY
  taskset -c 0 python3 "$work/scipy_times.py" "$work" "$rounds"
else
  echo "(scipy not importable: its rows skipped)"
fi
