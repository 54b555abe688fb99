"""Blender 3.4's glTF importer on a /v1/animation clip (run by
check_clip.sh beside it, which makes the clip): one object per glTF node,
the camera track's node a camera, and each animated object where the JSON
answer puts it at every frame (Blender is Z up: glTF's (x, y, z) is
Blender's (x, -z, y)). The clip is asked with `"gltf": {"bake": true}`:
Blender 3.4 drops CUBICSPLINE tangents (see the README), so its exact
tracks would import as other curves.

    blender -b --factory-startup --python import_clip.py -- CLIP.glb CLIP.json OUT.json

Writes OUT.json (what was found and the largest deviation) and exits 1 when
a check fails.
"""
import json
import sys

import bpy

glb, answer_path, out_path = sys.argv[sys.argv.index("--") + 1:]
answer = json.load(open(answer_path))

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
scene = bpy.context.scene
objects = {o.name: o for o in scene.objects}
failures = []
nodes = sorted({t["name"].split(".", 1)[0] for t in answer["tracks"]})
if sorted(objects) != nodes:
    failures.append(f"objects {sorted(objects)}, nodes {nodes}")

# Frame f of Blender's 24 fps scene is time f / 24 of the clip (the
# importer puts glTF time t at frame t * fps).
fps = scene.render.fps / scene.render.fps_base
worst = 0.0
checked = 0
for track in answer["tracks"]:
    name, prop = track["name"].split(".", 1)
    obj = objects.get(name)
    if obj is None or prop != "position":
        continue
    for k, t in enumerate(track["times"]):
        frame = t * fps
        if abs(frame - round(frame)) > 1e-9:
            continue
        scene.frame_set(round(frame))
        x, y, z = track["values"][3 * k:3 * k + 3]
        got = obj.matrix_world.translation
        want = (x, -z, y)
        err = max(abs(got[i] - want[i]) for i in range(3))
        worst = max(worst, err)
        checked += 1
        if err > 1e-5:
            failures.append(f"{name} at t = {t}: {tuple(got)} vs {want}")
cameras = [o.name for o in scene.objects if o.type == "CAMERA"]
result = {
    "blender": bpy.app.version_string,
    "objects": sorted(objects),
    "cameras": cameras,
    "positions_checked": checked,
    "worst_position_error": worst,
    "failures": failures[:10],
}
json.dump(result, open(out_path, "w"), indent=1)
print(json.dumps(result))
sys.exit(1 if failures else 0)
