#!/bin/bash
# alternate.sh "ARGS" BIN... : runs each binary (e.g. two builds of
# examples/harness) with ARGS in turn, RUNS times (default 11), and prints
# each one's fastest and median time per repetition in µs (the binaries
# need distinct file names: copy each build aside). On a shared
# machine compare only binaries timed in the same call.
args=$1; shift
runs=${RUNS:-11}
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
for i in $(seq "$runs"); do
  for b in "$@"; do
    "$b" $args 2>&1 | python3 -c "
import re, sys
m = re.search(r'([0-9.]+)(ns|µs|ms|s)/rep', sys.stdin.read())
print(float(m.group(1)) * {'ns': 1e-3, 'µs': 1, 'ms': 1e3, 's': 1e6}[m.group(2)])" >> "$dir/$i.$(basename "$b")"
  done
done
for b in "$@"; do
  name=$(basename "$b")
  cat "$dir"/*."$name" | sort -g | awk -v n="$name" '{a[NR]=$1} END {print n, "min", a[1], "µs, median", a[int((NR+1)/2)]}'
done
