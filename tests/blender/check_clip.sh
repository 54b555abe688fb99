#!/usr/bin/env bash
# Blender 3.4 imports a /v1/animation clip as one object per node, the
# camera a camera, each object at the JSON answer's positions (import_clip.py).
# Not part of `cargo test`; needs Debian's Blender (apt-get install blender).
#
#   tests/blender/check_clip.sh target/release/inbetween
#
# Writes tests/blender/clip_import.json (the result, kept in the repository).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:?usage: check_clip.sh BINARY}
work=$(mktemp -d)
INBETWEEN_LOG=warn "$bin" --addr 127.0.0.1:18480 >"$work/server.log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 1 100); do curl -fs -o /dev/null http://127.0.0.1:18480/healthz && break; sleep 0.1; done
cat >"$work/clip.json" <<'JSON'
{"name": "flyby", "samples": {"fps": 24}, "gltf": {"bake": true}, "tracks": [
  {"name": "ship.position", "method": "catmull_rom", "params": {"alpha": 0.5},
   "keyframes": [{"t": 0, "value": [0, 0, 0]}, {"t": 2, "value": [4, 1, 0]}, {"t": 4, "value": [6, 0, 3]}]},
  {"name": "ship.quaternion", "rotation": "spline",
   "keyframes": [{"t": 0, "rotation": [0, 0, 0, 1]}, {"t": 2, "euler": {"angles": [0.3, 1.2, -0.4]}}, {"t": 4, "euler": {"angles": [0, 2.8, 0.5]}}]},
  {"name": "buoy.position", "method": "linear", "keyframes": [{"t": 1, "value": [2, 0, 2]}, {"t": 3, "value": [2, 1, 2]}]},
  {"name": "lamp.intensity", "method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 4, "value": 5}]},
  {"name": "cam", "camera": {"keyframes": [{"t": 0, "position": [0, 2, 10], "look_at": [0, 0, 0], "fov": 50},
                                           {"t": 4, "position": [8, 3, -2], "look_at": [6, 0, 3], "fov": 35}]}}]}
JSON
for accept in application/json model/gltf-binary; do
  out=$work/answer.json; [ "$accept" = model/gltf-binary ] && out=$work/clip.glb
  curl -fsS -H 'content-type: application/json' -H "accept: $accept" --data-binary @"$work/clip.json" -o "$out" http://127.0.0.1:18480/v1/animation
done
blender -b --factory-startup --python "$here/import_clip.py" -- "$work/clip.glb" "$work/answer.json" "$here/clip_import.json"
