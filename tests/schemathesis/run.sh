#!/usr/bin/env bash
# Schemathesis against a server: every check, for a bounded time.
#   tests/schemathesis/run.sh BINARY [SECONDS]
# Starts BINARY on a free loopback port, runs schemathesis on openapi.yaml
# with tests/schemathesis/schemathesis.toml, stops the server, and exits
# with schemathesis's status (non-zero on any failure). SCHEMATHESIS names
# the `st` to run (default: the one on PATH).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
binary=${1:?usage: run.sh BINARY [SECONDS]}
seconds=${2:-120}
log=$(mktemp)
"$binary" --addr 127.0.0.1:0 --log-format json --log warn,inbetween=info >"$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null; rm -f "$log"' EXIT
addr=""
for _ in $(seq 1 100); do
  addr=$(python3 -c "
import json, sys
for line in open('$log'):
    try:
        e = json.loads(line)
    except ValueError:
        continue
    if e.get('fields', {}).get('message') == 'inbetween listening':
        print(e['fields']['addr']); break
")
  [ -n "$addr" ] && break
  sleep 0.1
done
[ -n "$addr" ] || { echo "the server did not start"; cat "$log"; exit 1; }
cd "$root"
# The GET forms of the computing endpoints (operation ids ending in Get) are
# left to tests/cacheable.rs: schemathesis 4.32.5 fails inside its own
# coverage phase walking a request schema given as a query parameter
# (a Python SystemError, "AST constructor recursion depth mismatch"), and
# past 64 KiB a target is refused by hyper itself, with no body to check.
"${SCHEMATHESIS:-st}" --config-file "$here/schemathesis.toml" run openapi.yaml \
  --url "http://$addr" --checks all --max-time "$seconds" --workers 2 --no-color \
  --exclude-operation-id-regex 'Get$'
