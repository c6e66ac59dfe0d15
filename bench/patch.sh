#!/bin/sh
# patch.sh — bench stage: bicubic_patch and mesh figures (make bench-patch).
#  1. Patch speed against accuracy: scenes/patch_ext/exact.pov rendered with
#     u_steps = v_steps = 0..8 and with `accuracy exact`; each render's time
#     and its RMS against the exact render (the converged image), and the
#     same at u_steps = v_steps = 8 with POV-Ray's adaptive subdivision at
#     flatness 0.3 .. 0.001 (pieces cut only where the net is not flat),
#     charted with gnuplot (bench/out/patch.{txt,png},
#     bench/out/patch_flatness.txt).
#  2. A mesh2 of about 1M triangles (a wavy 708x708 grid, written here):
#     parse + render time and peak RSS, and the bytes per triangle of the
#     mesh structures (vertices + normals + 28-byte triangles + BVH nodes).
# Usage: patch.sh BUILDDIR
set -u
b=${1:-.}
top=$(cd "$(dirname "$0")/.." && pwd)
pt="$b/povtrace"
out="$b/bench/out"
mkdir -p "$out"
work=$(mktemp -d /tmp/bench-patch.XXXXXX) || exit 1
trap 'rm -rf "$work"' EXIT
sw="+W320 +H240 -D -GA -J -A +FN8 -UA"
now() { date +%s.%N; }
t0=$(now)
"$pt" $sw "+I$top/scenes/patch_ext/exact.pov" "+O$work/exact.png" >/dev/null 2>&1 || exit 1
t1=$(now)
texact=$(echo "$t1 - $t0" | bc)
# point LABEL ITEMS: exact.pov with `accuracy exact` replaced by ITEMS,
# rendered; prints "LABEL seconds rms_vs_exact".
point() {
    sed "s/accuracy exact/$2/" "$top/scenes/patch_ext/exact.pov" >"$work/p.pov"
    t0=$(now)
    "$pt" $sw "+I$work/p.pov" "+O$work/p.png" >/dev/null 2>&1 || exit 1
    t1=$(now)
    rms=$(idiff "$work/exact.png" "$work/p.png" 2>/dev/null | sed -n 's/.*RMS error = //p')
    echo "$1 $(echo "$t1 - $t0" | bc) ${rms:-0}"
}
{
    echo "# steps  seconds  rms_vs_exact"
    for s in 0 1 2 3 4 5 6 7 8; do
        point "$s" "u_steps $s v_steps $s"
    done
    echo "# exact: $texact seconds"
} | tee "$out/patch.txt"
{
    echo "# flatness  seconds  rms_vs_exact  (u_steps = v_steps = 8)"
    for f in 0.3 0.1 0.03 0.01 0.003 0.001; do
        point "$f" "flatness $f u_steps 8 v_steps 8"
    done
} | tee "$out/patch_flatness.txt"
. "$top/bench/need.sh"
if bench_need gnuplot gnuplot-nox; then
    gnuplot <<GP
set terminal png size 640,420
set output "$out/patch.png"
set xlabel "render seconds (320x240, two patches)"
set ylabel "image RMS vs exact mode"
set logscale y
set title "bicubic_patch: steps 0..8, flatness (f) at steps 8, vs exact ($texact s)"
plot "$out/patch.txt" using 2:(\$3 > 0 ? \$3 : 1e-6):1 with labels point pt 7 offset 1,0.5 title "u_steps = v_steps", \
     "$out/patch_flatness.txt" using 2:(\$3 > 0 ? \$3 : 1e-6):(sprintf("f%s", stringcolumn(1))) with labels point pt 5 offset 1,-0.5 title "flatness, steps 8"
GP
fi
# 2. the 1M-triangle mesh2
n=708
python3 - "$n" >"$work/m.pov" <<'PY'
import math, sys
n = int(sys.argv[1])
w = sys.stdout.write
w('camera { location <0, 2.5, -3> look_at <0, 0, 0> }\n')
w('light_source { <-3, 6, -4> color rgb 1 }\n')
w('mesh2 { vertex_vectors { %d' % (n * n))
for i in range(n):
    for j in range(n):
        x = i / (n - 1) * 2 - 1; z = j / (n - 1) * 2 - 1
        w(',\n<%.5f,%.5f,%.5f>' % (x, 0.1 * math.sin(12 * x) * math.cos(9 * z), z))
w('}\nface_indices { %d' % (2 * (n - 1) ** 2))
for i in range(n - 1):
    for j in range(n - 1):
        a = i * n + j
        w(',\n<%d,%d,%d>,<%d,%d,%d>' % (a, a + n, a + n + 1, a, a + n + 1, a + 1))
w('}\npigment { color rgb <0.8, 0.6, 0.4> } }\n')
PY
ntri=$((2 * (n - 1) * (n - 1)))
t0=$(now)
/usr/bin/time -v "$pt" +W320 +H240 -D -GA +FN8 "+I$work/m.pov" "+O$work/m.png" \
    >"$work/mlog" 2>&1 || { cat "$work/mlog"; exit 1; }
t1=$(now)
rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/mlog")
# Mesh structures: 24-byte vertices, 28-byte triangles, BVH nodes (32 bytes,
# fewer than 2 ntri / MESH_BVH_LEAF * 2 with leaves of 2-4 triangles).
{
    echo "mesh2: $ntri triangles, $((n * n)) vertices"
    echo "parse+render 320x240: $(echo "$t1 - $t0" | bc) s, peak RSS ${rss} kB"
    echo "peak RSS per triangle: $(echo "$rss * 1024 / $ntri" | bc) bytes (includes the parser's token array)"
    echo "mesh structure per triangle: 28 (triangle) + $(echo "24 * $n * $n / $ntri" | bc) (vertices) + about 16-32 (BVH) bytes"
} | tee "$out/mesh.txt"
