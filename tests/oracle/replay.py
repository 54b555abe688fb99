#!/usr/bin/env python3
"""Sends every request body of a corpus to two builds and compares the answers
byte for byte: status, content type and body, in each representation.

    INBETWEEN_RECORD_BODIES=/tmp/corpus.jsonl cargo test   # the corpus
    python3 tests/oracle/replay.py OLD_BIN NEW_BIN /tmp/corpus.jsonl

The corpus holds one JSON line {"path": .., "body": ..} per body the
integration tests posted (tests/common/mod.rs writes it). Each body is sent
with each Accept below; a server answers 406 to the ones its endpoint does
not offer, and that answer is compared too (a problem's `instance`, the
request's id, aside). Exits 1 on any
difference, printing the first ORACLE_SHOW (default 5) of them. Python's
standard library only.
"""

import http.client
import json
import os
import re
import socket
import subprocess
import sys
import time

ACCEPTS = [
    "application/json",
    "text/csv",
    "application/x-ndjson",
    "application/octet-stream",
    "image/svg+xml",
    "model/gltf+json",
    "model/gltf-binary",
]


SHOW = int(os.environ.get("ORACLE_SHOW", "5"))
INSTANCE = re.compile(rb'"instance":"urn:x-request-id:[^"]*"')


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start(binary):
    port = free_port()
    proc = subprocess.Popen(
        [binary, "--addr", f"127.0.0.1:{port}", "--log", "error"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    for _ in range(200):
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.1).close()
            return proc, port
        except OSError:
            time.sleep(0.05)
    proc.kill()
    sys.exit(f"{binary} did not start")


def ask(conn, path, body, accept):
    conn.request(
        "POST",
        path,
        body=body,
        headers={"content-type": "application/json", "accept": accept},
    )
    r = conn.getresponse()
    body = r.read()
    # A problem's instance names the request, different on every server.
    body = INSTANCE.sub(b'"instance":""', body)
    return r.status, r.getheader("content-type"), body


def corpus(path):
    seen = set()
    with open(path, encoding="utf-8") as f:
        for line in f:
            try:
                entry = json.loads(line)
            except json.JSONDecodeError:
                continue  # a line two test threads interleaved
            body = json.dumps(entry["body"], separators=(",", ":")).encode()
            key = (entry["path"], body)
            if key not in seen:
                seen.add(key)
                yield key


def main():
    old_bin, new_bin, corpus_path = sys.argv[1:4]
    (old, old_port), (new, new_port) = start(old_bin), start(new_bin)
    try:
        conns = [
            http.client.HTTPConnection("127.0.0.1", p, timeout=120)
            for p in (old_port, new_port)
        ]
        compared = differ = 0
        for path, body in corpus(corpus_path):
            for accept in ACCEPTS:
                a, b = (ask(c, path, body, accept) for c in conns)
                compared += 1
                if a != b:
                    differ += 1
                    if differ <= SHOW:
                        print(f"differs: POST {path} accept {accept}\n  body {body[:300]!r}")
                        print(f"  old {a[0]} {a[1]} {a[2][:300]!r}\n  new {b[0]} {b[1]} {b[2][:300]!r}")
        print(f"{compared} answers compared, {differ} differ")
        sys.exit(1 if differ else 0)
    finally:
        old.kill()
        new.kill()


if __name__ == "__main__":
    main()
