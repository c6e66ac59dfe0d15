#!/bin/sh
# threads.sh BUILD_DIR — thread scaling of the trace phase (issue 6: 2
# threads >= 1.9x one thread).
#
# Each scene is rendered by povtrace with +WT1 and +WT2 alternately, RUNS
# times each (default 5), at the conformance switches (reference/SWITCHES
# plus the scene's .switches; the showcase also at 640x480 +A0.3 +R3).
# Trace seconds come from povtrace's +V statistics ("Trace Time"); the
# process CPU seconds from bench/runcmd.  Reported per scene: the minimum
# trace time of each thread count (on a shared machine the minimum is the
# run least disturbed by other jobs; a median is printed too), the
# speed-up min(1 thread) / min(2 threads), and the load average before and
# after the scene, since a loaded machine cannot show a 2x speed-up at all
# (with load L on 2 cores a second thread gets a core ~2/L of the time).
# Images are also compared: 1 and 2 threads must give the same bytes.
# SCENES="a b" limits the run; writes BUILD_DIR/bench/out/threads.txt.
set -e
b=$(cd "${1:-.}" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
R="$b/bench/runcmd"
out="$b/bench/out"
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
runs=${RUNS:-5}
povinc=/usr/share/povray-3.7/include
base=$(grep -v '^#' "$src/reference/SWITCHES" | grep -v '^[[:space:]]*$' | head -n 1)

# one NAME SCENE THREADS SWITCHES...: one render; appends "T trace_s cpu_ms"
# to $tmp/NAME.res and keeps the image as $tmp/NAME.T.png.
one() {
    name=$1 scene=$2 t=$3
    shift 3
    : >"$tmp/log" # runcmd -o appends
    set -- $(cd "$(dirname "$scene")" && "$R" -o "$tmp/log" 1 "$b/povtrace" +I"$scene" \
             +O"$tmp/$name.$t.png" +L"$(dirname "$scene")" +L"$povinc" "$@" +WT"$t" +V)
    tr=$(awk '/^Trace Time/ {print $3}' "$tmp/log")
    [ -n "$tr" ] || { echo "threads.sh: no trace time for $name" >&2; cat "$tmp/log" >&2; exit 1; }
    echo "$t $tr ${4#median_cpu_ms=}" >>"$tmp/$name.res"
}

# stat NAME T: "min median" of the trace times of thread count T.
stat() {
    awk -v t="$2" '$1 == t { v[n++] = $2 } END {
        for (i = 0; i < n; i++) for (j = i + 1; j < n; j++) if (v[j] < v[i]) { x = v[i]; v[i] = v[j]; v[j] = x }
        printf "%s %s", v[0], (n % 2) ? v[int(n / 2)] : (v[n / 2 - 1] + v[n / 2]) / 2 }' "$tmp/$1.res"
}

scene() {
    name=$1 f=$2
    shift 2
    if [ -n "$SCENES" ]; then
        case " $SCENES " in *" $name "*) ;; *) return 0 ;; esac
    fi
    l0=$(cut -d' ' -f1 /proc/loadavg)
    : >"$tmp/$name.res"
    i=0
    while [ $i -lt "$runs" ]; do
        one "$name" "$f" 1 "$@"
        one "$name" "$f" 2 "$@"
        i=$((i + 1))
    done
    same=yes
    cmp -s "$tmp/$name.1.png" "$tmp/$name.2.png" || same=NO
    set -- $(stat "$name" 1) $(stat "$name" 2)
    awk -v s="$name" -v a="$1" -v am="$2" -v c="$3" -v cm="$4" -v l0="$l0" \
        -v l1="$(cut -d' ' -f1 /proc/loadavg)" -v same="$same" 'BEGIN {
        printf "%-22s %8.3f %8.3f %8.3f %8.3f %7.2f %7.2f  %5s-%-5s %s\n", s, a, am, c, cm,
               (c > 0 ? a / c : 0), (cm > 0 ? am / cm : 0), l0, l1, same }'
}

{
echo "threads.sh: $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores shared with other jobs; trace seconds of $runs runs each"
printf '%-22s %8s %8s %8s %8s %7s %7s  %11s %s\n' scene "1T min" "1T med" "2T min" "2T med" \
    "x min" "x med" "load" "same image"
for n in ${SCENES:-light_area showcase csg_nested basics reflection}; do
    f="$src/scenes/$n.pov"
    [ -f "$f" ] || continue
    extra=""
    [ -f "$src/scenes/$n.switches" ] && extra=$(grep -v '^#' "$src/scenes/$n.switches" | tr '\n' ' ')
    # shellcheck disable=SC2086
    scene "$n" "$f" $base $extra
done
# shellcheck disable=SC2086
scene showcase_640 "$src/scenes/showcase.pov" +W640 +H480 -D -J +FN8 +Q9 -UA +A0.3 +R3 -GA
echo "goal: x >= 1.9 (2 threads against 1, trace phase) on a quiet machine"
} | tee "$out/threads.txt"
