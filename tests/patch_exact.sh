#!/bin/sh
# patch_exact.sh — exact-mode bicubic patches (scenes/patch_ext/exact.pov, a
# povtrace extension with no POV-Ray reference) against a converged
# tessellated render: the same scene with `accuracy exact` replaced by
# `u_steps 8 v_steps 8` (65536 sub-patches per patch).  Passes when at
# most 0.5% of the pixels differ by more than 2/255 (silhouette pixels,
# where the tessellation's corners still show).
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
pt=${POVTRACE:-./povtrace}
[ -x "$pt" ] || { echo "patch_exact: povtrace not built: $pt"; exit 1; }
command -v idiff >/dev/null 2>&1 || { echo "patch_exact: no idiff: skip"; exit 77; }
work=$(mktemp -d /tmp/patch_exact.XXXXXX) || exit 1
trap 'rm -rf "$work"' EXIT
sed 's/accuracy exact/u_steps 8 v_steps 8/' "$top/scenes/patch_ext/exact.pov" > "$work/tess.pov"
sw="+W320 +H240 -D -GA -J -A +FN8 -UA"
"$pt" $sw "+I$top/scenes/patch_ext/exact.pov" "+O$work/exact.png" >"$work/log" 2>&1 ||
    { cat "$work/log"; echo "patch_exact: exact render failed"; exit 1; }
"$pt" $sw "+I$work/tess.pov" "+O$work/tess.png" >"$work/log" 2>&1 ||
    { cat "$work/log"; echo "patch_exact: tessellated render failed"; exit 1; }
out=$(idiff -fail 0.0098039 -failpercent 0.5 "$work/exact.png" "$work/tess.png" 2>&1)
rc=$?
echo "$out" | grep -E "RMS|Max|pixels|PASS|FAIL"
echo "patch_exact: exact vs u_steps 8 tessellation, idiff status $rc"
case $rc in
0 | 1) exit 0 ;; # idiff: 0 = pass, 1 = warning only (within the fail bounds)
*) exit 1 ;;
esac
