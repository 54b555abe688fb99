#!/usr/bin/env python3
"""Issue 29's rough paths: 1000 random 3-D keys (each coordinate uniform
over [-3, 3], gaps between keys uniform in 0.2-1.5 s; seed 29), 100000
samples, one /v1/sample body per method and parameterization.

  python3 benches/rough_paths.py OUT_DIR

writes OUT_DIR/{method}.{time,arc_length}.json for the methods the issue
names (cubic_spline natural, catmull_rom alpha 0.5 and 0, monotone_cubic
pchip, bspline degree 3). Time them end to end with benches/rough_paths.sh.
"""
import json
import os
import random
import sys

# (file name, method, params)
METHODS = [
    ("cubic_spline", "cubic_spline", {"bc": "natural"}),
    ("catmull_rom_05", "catmull_rom", {"alpha": 0.5}),
    ("catmull_rom_0", "catmull_rom", {"alpha": 0.0}),
    ("monotone_cubic", "monotone_cubic", {"variant": "pchip"}),
    ("bspline", "bspline", {"degree": 3}),
]


def keys(rng, n=1000):
    t, out = 0.0, []
    for _ in range(n):
        out.append({"t": round(t, 6), "value": [round(rng.uniform(-3, 3), 6) for _ in range(3)]})
        t += rng.uniform(0.2, 1.5)
    return out


def main():
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    ks = keys(random.Random(29))
    for name, method, params in METHODS:
        # A B-spline's keys are control points: no times.
        frames = [{"value": k["value"]} for k in ks] if method == "bspline" else ks
        for p in ("time", "arc_length"):
            body = {"method": method, "params": params, "keyframes": frames,
                    "samples": {"count": 100000}, "parameterization": p}
            with open(os.path.join(out_dir, f"{name}.{p}.json"), "w") as f:
                json.dump(body, f, separators=(",", ":"))


if __name__ == "__main__":
    main()
