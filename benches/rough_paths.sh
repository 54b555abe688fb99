#!/usr/bin/env bash
# Issue 29's rough paths end to end: for each method of
# benches/rough_paths.py, POST /v1/sample by time and by arc length with
# `accept: application/octet-stream` (f32 rows), the server pinned to CPU 0
# and curl to CPU 1, curl's time_total, median of R rounds (the two
# parameterizations in turn). Prints both and the ratio.
#
#   benches/rough_paths.sh target/release/inbetween [rounds]
#
# rounds: odd (the median is the middle one; default 7). Needs curl,
# python3 and taskset (on one CPU the two share it). Port 18291.
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:?usage: rough_paths.sh BINARY [rounds]}
rounds=${2:-7}
work=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null; rm -rf "$work"' EXIT
python3 "$here/rough_paths.py" "$work" || exit 1
if [ "$(nproc)" -ge 2 ]; then on_server=(taskset -c 0); on_client=(taskset -c 1)
else on_server=(); on_client=(); fi
"${on_server[@]}" "$bin" --addr 127.0.0.1:18291 --log warn >>"$work/server.log" 2>&1 & pids+=($!)
up=""
for _ in $(seq 1 100); do curl -fs -o /dev/null "http://127.0.0.1:18291/healthz" && up=1 && break; sleep 0.1; done
[ -n "$up" ] || { echo "the server did not start"; cat "$work/server.log"; exit 1; }
post() {
  "${on_client[@]}" curl -s -o /dev/null -w '%{http_code} %{time_total}\n' \
    -H 'content-type: application/json' -H 'accept: application/octet-stream' \
    --data-binary "@$1" http://127.0.0.1:18291/v1/sample
}
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
printf '%-16s %10s %12s %7s\n' method time_ms arc_length_ms ratio
for body in "$work"/*.time.json; do
  name=$(basename "$body" .time.json)
  : >"$work/t"; : >"$work/a"
  for _ in $(seq 1 "$rounds"); do
    post "$body" >>"$work/t"
    post "$work/$name.arc_length.json" >>"$work/a"
  done
  if grep -qv '^200 ' "$work/t" "$work/a"; then echo "$name: not 200"; cat "$work/t" "$work/a"; continue; fi
  t=$(awk '{print $2 * 1000}' "$work/t" | median)
  a=$(awk '{print $2 * 1000}' "$work/a" | median)
  printf '%-16s %10.2f %12.2f %6.2fx\n' "$name" "$t" "$a" "$(awk -v a="$a" -v t="$t" 'BEGIN {print a / t}')"
done
