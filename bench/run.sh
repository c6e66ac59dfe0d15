#!/bin/sh
# run.sh BUILD_DIR — render benchmark against POV-Ray 3.7 (issue 6).
#
# Every conformance scene (scenes/*.pov at 320x240, the base switches of
# reference/SWITCHES without -GA plus the scene's .switches), the showcase
# at 640x480 +A0.3, the 100k- and 1M-sphere loops (bench/scenes/
# parse_spheres*.pov, shared with the parse benchmark), a deep glass
# scene (bench/scenes/glass_deep.pov) and ASE's 108,000-atom crystal are rendered by povtrace and povray
# alternately, RUNS times each (5; 3 for the sphere loops).  Both use every
# core (2 threads here).  Two clocks:
#   compute: each program's own phase report — POV-Ray's Parse + Bounding
#            + Radiosity + Photon + Trace seconds (its end-of-run
#            statistics), povtrace's Parse + Prepare + Trace seconds (+V
#            statistics; its Trace includes the radiosity pretrace);
#   wall:    the whole process, with its peak RSS (bench/runcmd, wait4).
# Prints medians and ratios (povray / povtrace: > 1 means povtrace is
# faster or smaller) to stdout and BUILD_DIR/bench/out/bench.txt, and
# draws the ratios to BUILD_DIR/bench/out/ratios.png with gnuplot.
# SCENES="a b" limits the run to those names; RUNS overrides the counts;
# THREADS=n renders with n threads in both programs (+WTn; default: all
# cores), e.g. THREADS=1 for the single-thread table of issue 6.
set -e
b=$(cd "${1:-.}" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
R="$b/bench/runcmd"
out="$b/bench/out"
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$src/bench/need.sh"
bench_need povray povray || { echo "run.sh: povray not available: nothing to compare with" >&2; exit 0; }
povinc=/usr/share/povray-3.7/include
export POVINI="$src/reference/povray.ini"
base=$(grep -v '^#' "$src/reference/SWITCHES" | grep -v '^[[:space:]]*$' | head -n 1 | sed 's/-GA//')
wt=""
[ -n "$THREADS" ] && wt="+WT$THREADS"

# one PROG SCENE_PATH TAG SWITCHES...: a single run; appends
# "TAG parse build trace wall_ms rss_kb" to $tmp/res.
one() {
    prog=$1 scene=$2 tag=$3
    shift 3
    : >"$tmp/log"
    dir=$(dirname "$scene")
    if [ "$prog" = povtrace ]; then
        set -- $(cd "$dir" && "$R" -o "$tmp/log" 1 "$b/povtrace" +I"$scene" +O"$tmp/pt.png" \
                 +L"$dir" +L"$povinc" "$@" $wt +V)
        awk '/^Parse Time/ {p=$3} /^Prepare Time/ {q=$3} /^Trace Time/ {t=$3}
             END {printf "%s %s %s ", p, q, t}' "$tmp/log" >"$tmp/phase"
    else
        # POV-Ray sometimes gives up at start ("Timed out waiting for worker
        # thread startup") on a loaded machine: such a run is tried again,
        # up to 3 times.
        args="$*"
        try=0
        while :; do
            : >"$tmp/log"
            # shellcheck disable=SC2086
            set -- $(cd "$dir" && "$R" -o "$tmp/log" 1 povray +I"$scene" +O"$tmp/pov.png" \
                     +L"$dir" +L"$povinc" $args $wt 2>/dev/null)
            try=$((try + 1))
            case "$1" in median_ms=*) break ;; esac
            grep -q 'Timed out waiting for worker thread' "$tmp/log" && [ $try -lt 3 ] || break
        done
        # POV-Ray reports its radiosity pretrace and photon shooting apart
        # from Trace Time; povtrace's Trace Time includes both, so they are
        # added to POV-Ray's trace column.
        for k in Parse Bounding Trace Radiosity Photon; do
            v=$(sed -n "s/.*$k Time:.*(\([0-9.]*\) seconds).*/\1/p" "$tmp/log" | head -n 1)
            printf '%s ' "${v:-0}"
        done | awk '{ printf "%s %s %.3f ", $1, $2, $3 + $4 + $5 }' >"$tmp/phase"
    fi
    case "$1" in median_ms=*) ;; *) echo "run.sh: $prog failed on $scene" >&2; cat "$tmp/log" >&2; exit 1 ;; esac
    echo "$tag $(cat "$tmp/phase") ${1#median_ms=} ${3#median_rss_kb=}" >>"$tmp/res"
}

# med TAG COL: median of column COL over the lines of TAG.
med() {
    awk -v t="$1" -v c="$2" '$1 == t { v[n++] = $c } END {
        for (i = 0; i < n; i++) for (j = i + 1; j < n; j++) if (v[j] < v[i]) { x = v[i]; v[i] = v[j]; v[j] = x }
        print (n % 2) ? v[int(n / 2)] : (v[n / 2 - 1] + v[n / 2]) / 2 }' "$tmp/res"
}
# medc TAG: median of parse + build + trace.
medc() {
    awk -v t="$1" '$1 == t { v[n++] = $2 + $3 + $4 } END {
        for (i = 0; i < n; i++) for (j = i + 1; j < n; j++) if (v[j] < v[i]) { x = v[i]; v[i] = v[j]; v[j] = x }
        print (n % 2) ? v[int(n / 2)] : (v[n / 2 - 1] + v[n / 2]) / 2 }' "$tmp/res"
}

# bench NAME SCENE RUNS SWITCHES...
bench() {
    name=$1 scene=$2 runs=$3
    shift 3
    if [ -n "$SCENES" ]; then
        case " $SCENES " in *" $name "*) ;; *) return 0 ;; esac
    fi
    [ -n "$RUNS" ] && runs=$RUNS
    : >"$tmp/res"
    i=0
    while [ $i -lt "$runs" ]; do
        one povtrace "$scene" pt "$@"
        one povray "$scene" pov "$@"
        i=$((i + 1))
    done
    awk -v s="$name" -v n="$runs" \
        -v pp="$(med pov 2)" -v pb="$(med pov 3)" -v pt="$(med pov 4)" -v pc="$(medc pov)" \
        -v pw="$(med pov 5)" -v pr="$(med pov 6)" \
        -v tp="$(med pt 2)" -v tb="$(med pt 3)" -v tt="$(med pt 4)" -v tc="$(medc pt)" \
        -v tw="$(med pt 5)" -v tr="$(med pt 6)" 'function r(a, b) { return b > 0 ? a / b : 0 }
        BEGIN {
        printf "%-22s %7.3f %6.3f %7.3f %7.3f %7.3f %7.1f | %7.3f %6.3f %7.3f %7.3f %7.3f %7.1f | %6.2f %6.2f %6.2f %6.2f %2d\n",
            s, pp, pb, pt, pc, pw / 1000, pr / 1024, tp, tb, tt, tc, tw / 1000, tr / 1024,
            r(pt, tt), r(pc, tc), r(pw, tw), r(pr, tr), n }' | tee -a "$tmp/table"
}

hdr() {
    printf '%-22s %-46s | %-46s | %-27s\n' "" "POV-Ray 3.7 (median s, MiB)" "povtrace (median s, MiB)" "ratio povray/povtrace"
    printf '%-22s %7s %6s %7s %7s %7s %7s | %7s %6s %7s %7s %7s %7s | %6s %6s %6s %6s %2s\n' scene \
        parse bound trace compute wall rss parse prep trace compute wall rss trace comp wall rss n
}

: >"$tmp/table"
{
echo "run.sh: $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores shared with other jobs, threads ${THREADS:-all} (load $(cut -d' ' -f1-3 /proc/loadavg)): medians, noisy"
hdr
for f in "$src"/scenes/*.pov; do
    name=$(basename "$f" .pov)
    extra=""
    [ -f "$src/scenes/$name.switches" ] && extra=$(grep -v '^#' "$src/scenes/$name.switches" | tr '\n' ' ')
    # shellcheck disable=SC2086
    bench "$name" "$f" 5 $base $extra
done
bench showcase_640 "$src/scenes/showcase.pov" 5 +W640 +H480 -D -J +FN8 +Q9 -UA +A0.3 +R3
bench glass_deep "$src/bench/scenes/glass_deep.pov" 5 $base
bench spheres_100k "$src/bench/scenes/parse_spheres.pov" 3 $base
bench spheres_1m "$src/bench/scenes/parse_spheres_1m.pov" 3 $base
# The 108,000-atom Cu crystal ASE writes (issue 7): generated here by the
# committed exporter script (needs python3-ase), run with its own .ini's
# settings as switches (320x276 +A0.1; -J and the ASE area light's own
# jitter left as ASE has it, so the two pictures differ by the jitter).
ase_dir="$b/bench/ase_large"
if [ ! -s "$ase_dir/large.pov" ] && ! /usr/bin/python3 -c 'import ase' 2>/dev/null; then
    # Only when the run includes this scene (SCENES unset or naming it).
    case " ${SCENES:-ase_108k} " in *" ase_108k "*) bench_install python3-ase || true ;; esac
fi
if [ ! -s "$ase_dir/large.pov" ] && [ -x /usr/bin/python3 ] && /usr/bin/python3 -c 'import ase' 2>/dev/null; then
    mkdir -p "$ase_dir" && sh "$src/scenes/exporters/ase/generate.sh" large "$ase_dir" >/dev/null
fi
if [ -s "$ase_dir/large.pov" ]; then
    bench ase_108k "$ase_dir/large.pov" 3 +W320 +H276 +A0.1 -J -D +FN8
else
    echo "ase_108k: skipped (python3-ase not installed: apt-get install python3-ase)"
fi
echo "compute = parse + bounding/prepare + trace as each program reports it; wall and rss: whole process."
# Memory per sphere in the 1M-sphere loop: peak RSS / 10^6.
awk '$1 == "spheres_1m" { printf "spheres_1m peak RSS per sphere: POV-Ray %.0f bytes, povtrace %.0f bytes\n",
     $7 * 1048576 / 1e6, $14 * 1048576 / 1e6 }' "$tmp/table"
echo "goals: compute >= 3x on every conformance scene; spheres_1m wall >= 10x and rss >= 6x."
} | tee "$out/bench.txt"

# The chart: compute, wall and rss ratios per scene, log scale, goal lines.
if bench_need gnuplot gnuplot-nox >/dev/null 2>&1 && [ -s "$tmp/table" ]; then
    awk '{ print $1, $(NF-3), $(NF-2), $(NF-1) }' "$tmp/table" >"$tmp/ratios.dat"
    n=$(wc -l <"$tmp/ratios.dat")
    gnuplot <<EOF
set terminal pngcairo size $((300 + n * 28)),600 noenhanced font ",9"
set output "$out/ratios.png"
set title "povtrace vs POV-Ray 3.7: ratio povray/povtrace (medians; >1 = povtrace faster/smaller)"
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set logscale y
set yrange [0.1:100]
set grid ytics
set xtics rotate by -60 scale 0
set key top left
plot "$tmp/ratios.dat" using 2:xtic(1) title "compute (parse+build+trace)", \
     "" using 3 title "wall", "" using 4 title "peak RSS", \
     3 with lines lw 2 dt 2 lc rgb "black" title "goal 3x compute", \
     1 with lines lw 1 lc rgb "grey" notitle
EOF
    echo "chart: $out/ratios.png"
fi
