#!/bin/sh
# startup.sh BUILD_DIR — start-up benchmark (issue: povtrace --version and a
# 16x16 one-sphere render must each take <= 10 ms wall and <= 15 MB peak RSS).
# Runs povtrace and, when installed, POV-Ray on the same 16x16 scene with the
# same switches, alternating, and prints medians and the ratio.
set -e
b=$(cd "${1:-.}" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
runs=${RUNS:-21}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
R="$b/bench/runcmd"
scene="$src/bench/scenes/one-sphere.pov"
sw="+W16 +H16 -D -GA -V"
printf '%-30s %10s %10s %12s %13s\n' "case" "median ms" "min ms" "median CPU ms" "peak RSS KiB"
row() { name=$1; shift; set -- $("$R" "$runs" "$@"); printf '%-30s %10s %10s %12s %13s\n' "$name" "${1#median_ms=}" "${2#min_ms=}" "${4#median_cpu_ms=}" "${3#median_rss_kb=}"; echo "$name ${1#median_ms=} ${3#median_rss_kb=}" >>"$tmp/res"; }
row "povtrace --version" "$b/povtrace" --version
row "povtrace 16x16 one sphere" "$b/povtrace" +I"$scene" +O"$tmp/pt.png" $sw
. "$src/bench/need.sh"
if bench_need povray povray; then
    echo "[Bench]" >"$tmp/pov.ini"
    export POVINI="$tmp/pov.ini"
    row "povray 16x16 one sphere" povray +I"$scene" +O"$tmp/pov.png" $sw
    awk '/^povtrace 16x16/{a=$(NF-1)} /^povray 16x16/{p=$(NF-1)} END{if(a>0) printf "whole-process wall ratio povray/povtrace: %.1fx\n", p/a}' "$tmp/res"
fi
awk '$0 ~ /^povtrace/ { ms=$(NF-1); kb=$NF; ok = (ms <= 10 && kb <= 15*1024) ? "meets" : "MISSES";
     printf "target <=10 ms, <=15 MB: %s (%s)\n", ok, $0 }' "$tmp/res"
