#!/bin/sh
# parse.sh BUILD_DIR — parse benchmark against POV-Ray 3.7 (issue 4: parse
# >= 10x faster than POV-Ray on each scene; peak RSS of the 1M-sphere scene
# <= 1/6 of POV-Ray's).
#
# Each scene is run by povtrace and by povray alternately, RUNS times each
# (default 5; 3 for the 1M-sphere scene), at +W8 +H8 so parsing dominates.
# Parse seconds come from each program's own report: povtrace's "+V"
# statistics ("Parse Time  X s"), POV-Ray's end-of-run statistics
# ("Parse Time: ... (X seconds)", printed unless -GA; POVINI points at an
# empty ini so Debian's povray.ini is not read).  Wall time and peak RSS of
# the whole process come from bench/runcmd (wait4).  Medians are reported:
#   scene, povray parse s, povtrace parse s, parse ratio, wall ratio, RSS ratio
# (ratios are povray / povtrace) to stdout and BUILD_DIR/bench/out/parse.txt,
# then the 1M-sphere loop's peak RSS per sphere.  PARSE_SCENES="a b" limits
# the run to those scenes.
set -e
b=$(cd "${1:-.}" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
scenes="$src/bench/scenes"
R="$b/bench/runcmd"
mkdir -p "$b/bench/out"
report="$b/bench/out/parse.txt"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$src/bench/need.sh"
if ! bench_need povray povray; then
    echo "parse.sh: povray is not installed: nothing to compare with" >&2
    exit 0
fi
echo "[Bench]" >"$tmp/empty.ini"
export POVINI="$tmp/empty.ini"
povinc=/usr/share/povray-3.7/include
sw="+W8 +H8 -D"

# one PROG SCENE TAG: a single run; appends "TAG parse_s wall_ms rss_kb".
one() {
    prog=$1 scene=$2 tag=$3
    : >"$tmp/log"
    if [ "$prog" = povtrace ]; then
        set -- $("$R" -o "$tmp/log" 1 "$b/povtrace" +I"$scenes/$scene" +O"$tmp/pt.png" $sw -GA +V)
        p=$(awk '/^Parse Time/ { print $3 }' "$tmp/log")
    else
        set -- $(cd "$scenes" && "$R" -o "$tmp/log" 1 povray +I"$scene" +O"$tmp/pov.png" \
                 +L"$scenes" +L"$povinc" $sw)
        p=$(sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$tmp/log")
    fi
    [ -n "$p" ] || { echo "parse.sh: no parse time from $prog on $scene" >&2; cat "$tmp/log" >&2; exit 1; }
    echo "$tag $p ${1#median_ms=} ${3#median_rss_kb=}" >>"$tmp/res"
}

# median of the lines "TAG a b c" for TAG, column COL (2..4)
med() {
    awk -v t="$1" -v c="$2" '$1 == t { v[n++] = $c } END {
        for (i = 0; i < n; i++) for (j = i + 1; j < n; j++) if (v[j] < v[i]) { x = v[i]; v[i] = v[j]; v[j] = x }
        print (n % 2) ? v[int(n / 2)] : (v[n / 2 - 1] + v[n / 2]) / 2 }' "$tmp/res"
}

{
printf '%-22s %10s %10s %8s %8s %8s %10s %10s %5s\n' scene "pov parse" "pt parse" ratio wall rss "pov MiB" "pt MiB" runs
per=""
for s in ${PARSE_SCENES:-parse_spheres parse_spheres_1m parse_macros parse_incs}; do
    runs=${RUNS:-5}
    [ "$s" = parse_spheres_1m ] && runs=${RUNS_1M:-3}
    : >"$tmp/res"
    i=0
    while [ $i -lt "$runs" ]; do
        one povtrace "$s.pov" pt
        one povray "$s.pov" pov
        i=$((i + 1))
    done
    pp=$(med pov 2) tp=$(med pt 2) pw=$(med pov 3) tw=$(med pt 3) pr=$(med pov 4) tr=$(med pt 4)
    awk -v s="$s" -v pp="$pp" -v tp="$tp" -v pw="$pw" -v tw="$tw" -v pr="$pr" -v tr="$tr" -v n="$runs" 'BEGIN {
        printf "%-22s %10.3f %10.3f %7.1fx %7.1fx %7.1fx %10.1f %10.1f %5d\n", s, pp, tp,
               (tp > 0 ? pp / tp : 0), (tw > 0 ? pw / tw : 0), (tr > 0 ? pr / tr : 0), pr / 1024, tr / 1024, n }'
    [ "$s" = parse_spheres_1m ] && per="$pr $tr"
done
echo "(parse and wall: median seconds/ratios povray/povtrace; rss: median peak RSS ratio; targets: parse >= 10x on each scene, rss >= 6x on parse_spheres_1m)"
# Peak RSS per sphere of the 1M-sphere loop (whole process / 10^6).
set -- $per
[ $# -eq 2 ] && awk -v p="$1" -v t="$2" 'BEGIN {
    printf "parse_spheres_1m peak RSS per sphere: POV-Ray %.0f bytes, povtrace %.0f bytes\n", p * 1024 / 1e6, t * 1024 / 1e6 }'
echo "load average at the end: $(cut -d" " -f1-3 /proc/loadavg) ($(nproc) cores, shared)"
} | tee "$report"
