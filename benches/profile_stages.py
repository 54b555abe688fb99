#!/usr/bin/env python3
"""Where a request's time goes, by stage, from a profile with call chains.

    perf record --call-graph dwarf,32768 -F 3000 -o p.data \
        target/release/examples/harness router 240 20000
    perf script -i p.data | python3 benches/profile_stages.py [US_PER_REQUEST]

Each sample goes to the stage of the first frame, from the leaf up, that
names one (so a copy or an allocation counts for the stage that made it,
and zmij's digits for the writing of the numbers, not for the handler
around it). With US_PER_REQUEST (the harness's time per request) each
share is also given in microseconds. docs/performance.md opens with the
table this prints.
"""

import re
import sys

# (stage, pattern), tried in this order on each frame.
STAGES = [
    ("write the numbers (zmij, separators)", r"zmij|encode::number"),
    ("evaluate the samples", r"curve::sampling|as inbetween::curve::Curve>::evaluate|SamplePlan::evaluate|SamplePlan::parameters|sampling::Grid"),
    ("build the spline", r"compute::build|inbetween::method::|curve::cubic_spline|curve::tridiagonal|curve::piecewise|SamplePlan::(new|with_domain|finite)"),
    ("parse and check the body", r"serde_json|serde_core|inbetween::api::|serde_path_to_error"),
    ("write the answer's structure (JSON, head)", r"http::pieces|http::stream|http::encode|sample_pieces"),
    ("ETag (hash of the request)", r"cacheable::tag|TagHasher"),
    ("admission, deadline, compute slot", r"admission|http::handlers::(admit|respond)|Deadline"),
    ("metrics layer", r"http::metrics"),
    ("front door layer (limits, headers)", r"FrontDoor"),
    ("CORS layer", r"tower_http::cors"),
    ("compression layer", r"tower_http::compression"),
    ("body read (extractor)", r"http::extract|http_body_util|to_bytes|Limited"),
    ("the handler's own (negotiation, response head)", r"inbetween::http::(handlers|cacheable|negotiate|validators|headers)"),
    ("routing (axum, tower)", r"axum::|tower::"),
    ("the harness's own loop", r"harness::"),
]
COMPILED = [(name, re.compile(p)) for name, p in STAGES]


def samples(lines):
    """Each sample's frames' symbols, leaf first."""
    frames = []
    for line in lines:
        line = line.rstrip("\n")
        if not line.strip():
            if frames:
                yield frames
            frames = []
            continue
        if line.startswith("\t") or line.startswith(" "):
            parts = line.strip().split(" ", 1)
            if len(parts) == 2:
                frames.append(parts[1])
    if frames:
        yield frames


def stage_of(frames):
    for symbol in frames:
        for name, pattern in COMPILED:
            if pattern.search(symbol):
                return name
    return "other (the runtime, the allocator, the kernel outside a stage)"


def main():
    per_request = float(sys.argv[1]) if len(sys.argv) > 1 else None
    counts = {}
    total = 0
    for frames in samples(sys.stdin):
        if any("ld-linux" in f or "_dl_start" in f for f in frames):
            continue
        stage = stage_of(frames)
        counts[stage] = counts.get(stage, 0) + 1
        total += 1
    print(f"| stage | share of {total} samples |" + (" us |" if per_request else ""))
    print("|---|---|" + ("---|" if per_request else ""))
    order = [n for n, _ in STAGES] + [n for n in counts if n not in dict(STAGES)]
    for name in order:
        n = counts.get(name, 0)
        if not n:
            continue
        share = n / total
        us = f" {share * per_request:.1f} |" if per_request else ""
        print(f"| {name} | {100 * share:.1f}% |{us}")


if __name__ == "__main__":
    main()
