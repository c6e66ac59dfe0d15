#!/bin/sh
# patch_bspline.sh — bspline_patch, a povtrace extension without a POV-Ray
# reference: scenes/patch_ext/bspline.pov rendered with its surfaces
# intersected exactly must agree with the same surfaces tessellated finely
# (every `// steps` marker becomes `u_steps 7`: 128 x 128 cells per Bezier
# piece).  The bound, at most 0.5 % of the pixels off by more than 2/255,
# leaves room for the silhouette pixels where the cells' corners show.
set -u
src=$(cd "$(dirname "$0")/.." && pwd)
pt=${POVTRACE:-./povtrace}
if [ ! -x "$pt" ]; then
    echo "patch_bspline: no povtrace at $pt"
    exit 1
fi
if ! command -v idiff >/dev/null 2>&1; then
    echo "patch_bspline: idiff (OpenImageIO) not installed: skip"
    exit 77
fi
tmp=$(mktemp -d /tmp/patch_bspline.XXXXXX) || exit 1
trap 'rm -rf "$tmp"' EXIT
scene="$src/scenes/patch_ext/bspline.pov"
sed 's|// steps|u_steps 7|' "$scene" > "$tmp/tessellated.pov"
opts="+W320 +H240 -D -GA -J -A +FN8 -UA"
for kind in exact tessellated; do
    in="$scene"
    [ "$kind" = tessellated ] && in="$tmp/tessellated.pov"
    if ! "$pt" $opts "+I$in" "+O$tmp/$kind.png" > "$tmp/$kind.log" 2>&1; then
        cat "$tmp/$kind.log"
        echo "patch_bspline: the $kind render failed"
        exit 1
    fi
done
report=$(idiff -fail 0.0098039 -failpercent 0.5 "$tmp/exact.png" "$tmp/tessellated.png" 2>&1)
status=$?
printf '%s\n' "$report" | grep -E "Mean|Max|pixels|PASS|FAIL"
echo "patch_bspline: exact against u_steps 7, idiff exit status $status"
# idiff exits 0 (identical within the bounds) or 1 (differences, but within them).
[ $status -le 1 ]
