#!/bin/sh
# accuracy.sh BUILD_DIR — speed against accuracy (issue 6), povtrace and
# POV-Ray 3.7 on the same scenes and switches.
#
# Scenes: the showcase, the deep glass scene (bench/scenes/glass_deep.pov)
# and the checker scene (scenes/checker.pov), at 160x120, linear 16-bit
# output (+FN16 File_Gamma=1.0; the scenes use assumed_gamma 1).  Sweep:
# no anti-aliasing, then method 1 at thresholds 0.3, 0.1, 0.03, 0 and
# depths 2, 3, 4, without jitter (-J).
# Error: RMS over all channels (idiff, values in [0,1]) against a converged
# reference: povtrace at +A0.0 +R8 -J, i.e. every pixel the mean of its
# centre and an 8x8 grid.  Why this one: it is the limit both renderers'
# method 1 approaches (the same box filter over the pixel, far more
# samples than any point of the sweep; +R8 against +R6 differs by less
# than the smallest errors plotted), and it renders in seconds, where a 4x
# supersampled-and-downscaled image would have only 16 samples per pixel.
# POV-Ray is measured against the same reference, so its curve levels off
# at its small shading differences from povtrace (the conformance bound);
# its own +A0.0 +R8 render gives that floor, printed as "pov floor".
# Time: each program's own trace seconds (compute only; POV-Ray's start-up
# of ~0.7 s would swamp 160x120 renders), median of RUNS (3) runs.
# Then, for each POV-Ray point, whether some povtrace point of the same
# scene is at least as fast and at least as accurate (the issue's "curve
# below POV-Ray's everywhere"), listing the points where none is.
# SCENES="..." limits the scenes, RUNS the repeats.
# Writes BUILD_DIR/bench/out/speed_accuracy.txt and speed_accuracy.png.
set -e
b=$(cd "${1:-.}" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
R="$b/bench/runcmd"
out="$b/bench/out"
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
runs=${RUNS:-3}
. "$src/bench/need.sh"
bench_need povray povray || { echo "accuracy.sh: povray not installed: skipped"; exit 0; }
bench_need idiff openimageio-tools || { echo "accuracy.sh: idiff (OpenImageIO) not installed: skipped"; exit 0; }
povinc=/usr/share/povray-3.7/include
export POVINI="$src/reference/povray.ini"
sw="+W160 +H120 -D -J +FN16 File_Gamma=1.0 -UA +Q9"

# render PROG SCENE OUT SWITCHES...: one render; prints its trace seconds.
render() {
    prog=$1 scene=$2 png=$3
    shift 3
    : >"$tmp/log"
    if [ "$prog" = povtrace ]; then
        "$R" -o "$tmp/log" 1 "$b/povtrace" +I"$scene" +O"$png" +L"$(dirname "$scene")" +L"$povinc" $sw "$@" +V >/dev/null
        awk '/^Trace Time/ {print $3}' "$tmp/log"
    else
        "$R" -o "$tmp/log" 1 povray +I"$scene" +O"$png" +L"$(dirname "$scene")" +L"$povinc" $sw "$@" >/dev/null
        sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$tmp/log" | head -n 1
    fi
}

# rms A B: RMS difference (idiff prints none for identical images: 0).
rms() {
    v=$(idiff "$1" "$2" 2>/dev/null | sed -n 's/.*RMS error = \([0-9.e+-]*\).*/\1/p' | head -n 1)
    echo "${v:-0}"
}

median() { sort -g | awk '{v[n++] = $1} END {print (n % 2) ? v[int(n / 2)] : (v[n / 2 - 1] + v[n / 2]) / 2}'; }

: >"$tmp/data"
{
echo "accuracy.sh: $(date -u '+%Y-%m-%d %H:%M UTC'), load $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) shared cores: trace-time medians of $runs, noisy"
printf '%-10s %-12s %10s %12s %10s %12s\n' scene setting "pov s" "pov RMS" "pt s" "pt RMS"
for sc in ${SCENES:-showcase glass_deep checker}; do
    case $sc in
    glass_deep) f="$src/bench/scenes/glass_deep.pov" ;;
    *) f="$src/scenes/$sc.pov" ;;
    esac
    render povtrace "$f" "$tmp/ref.png" +A0.0 +R8 >/dev/null
    render povray "$f" "$tmp/povref.png" +A0.0 +R8 >/dev/null
    floor=$(rms "$tmp/ref.png" "$tmp/povref.png")
    for set in "-A" "+A0.3 +R2" "+A0.3 +R3" "+A0.3 +R4" "+A0.1 +R2" "+A0.1 +R3" "+A0.1 +R4" \
               "+A0.03 +R3" "+A0.03 +R4" "+A0.0 +R2" "+A0.0 +R3" "+A0.0 +R4"; do
        for prog in povray povtrace; do
            : >"$tmp/times"
            i=0
            while [ $i -lt "$runs" ]; do
                # shellcheck disable=SC2086
                render $prog "$f" "$tmp/$prog.png" $set >>"$tmp/times"
                i=$((i + 1))
            done
            eval "t_$prog=\$(median <\"\$tmp/times\")"
            eval "e_$prog=\$(rms \"\$tmp/ref.png\" \"\$tmp/$prog.png\")"
        done
        label=$(echo "$set" | tr -d ' ')
        printf '%-10s %-12s %10.4f %12.6f %10.4f %12.6f\n' "$sc" "$label" "$t_povray" "$e_povray" "$t_povtrace" "$e_povtrace"
        echo "$sc $label $t_povray $e_povray $t_povtrace $e_povtrace" >>"$tmp/data"
    done
    echo "$sc: pov floor (POV-Ray's own +A0.0 +R8 against the reference): RMS $floor"
done
# Where povtrace's curve does not lie below POV-Ray's: a POV-Ray point
# (time t, error e) is covered when some povtrace point of the same scene
# has time <= t and error <= e (as fast and as accurate, or better).
echo "dominance: POV-Ray points no povtrace point beats on both time and error:"
awk '{ s[NR] = $1; set[NR] = $2; pt[NR] = $3; pe[NR] = $4; tt[NR] = $5; te[NR] = $6 }
     END {
        bad = 0
        for (i = 1; i <= NR; i++) {
            ok = 0
            for (j = 1; j <= NR; j++)
                if (s[j] == s[i] && tt[j] <= pt[i] && te[j] <= pe[i]) { ok = 1; break }
            if (!ok) {
                # the best povtrace error within POV-Ray'"'"'s time, if any
                best = -1
                for (j = 1; j <= NR; j++)
                    if (s[j] == s[i] && tt[j] <= pt[i] && (best < 0 || te[j] < best)) best = te[j]
                printf "  %-10s %-12s POV-Ray %.4f s RMS %.6f; povtrace within that time: %s\n",
                       s[i], set[i], pt[i], pe[i], best < 0 ? "no point" : sprintf("RMS %.6f", best)
                bad++
            }
        }
        printf "  %d of %d POV-Ray points not beaten%s\n", bad, NR, bad ? "" : ": povtrace lies below everywhere" }' "$tmp/data"
} | tee "$out/speed_accuracy.txt"

if bench_need gnuplot gnuplot-nox && [ -s "$tmp/data" ]; then
    scs=$(awk '{print $1}' "$tmp/data" | uniq)
    n=$(echo $scs | wc -w)
    {
    echo "set terminal pngcairo size $((500 * n)),520 noenhanced font \",9\""
    echo "set output \"$out/speed_accuracy.png\""
    echo "set multiplot layout 1,$n title \"speed against accuracy: RMS error vs povtrace +A0.0 +R8 reference, against trace seconds (160x120, medians, shared machine)\""
    echo "set logscale xy; set grid; set xlabel \"trace time (s)\"; set ylabel \"RMS error\"; set key top right"
    for sc in $scs; do
        awk -v s="$sc" '$1 == s {print $3, $4 + 1e-7, $2}' "$tmp/data" | sort -g >"$tmp/$sc.pov.dat"
        awk -v s="$sc" '$1 == s {print $5, $6 + 1e-7, $2}' "$tmp/data" | sort -g >"$tmp/$sc.pt.dat"
        echo "set title \"$sc\""
        echo "plot \"$tmp/$sc.pov.dat\" using 1:2 with points pt 7 ps 1.3 lc rgb \"#c03020\" title \"POV-Ray 3.7\", \"$tmp/$sc.pt.dat\" using 1:2 with points pt 5 ps 1.3 lc rgb \"#2060c0\" title \"povtrace\""
    done
    echo "unset multiplot"
    } >"$tmp/plot.gp"
    gnuplot "$tmp/plot.gp"
    echo "chart: $out/speed_accuracy.png"
fi
