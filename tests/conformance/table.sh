#!/bin/sh
# table.sh — conformance stage: print the conformance table from the test
# logs that `make check` left (the ROW: lines of check-scene.sh).
#
# Usage: tests/conformance/table.sh [BUILDDIR]   (default: .)
set -u
dir=${1:-.}
printf '%-18s %10s %8s %8s %6s %s\n' scene rms psnr '%off>2' bound verdict
n=0; pass=0
for log in "$dir"/scenes/*.log; do
    [ -f "$log" ] || continue
    row=$(grep '^ROW: ' "$log" | tail -n 1 | sed 's/^ROW: //')
    [ -n "$row" ] || row="$(basename "$log" .log) (no result row in log)"
    echo "$row"
    n=$((n + 1))
    case $row in *" PASS") pass=$((pass + 1)) ;; esac
done
echo "$pass of $n scenes pass"
