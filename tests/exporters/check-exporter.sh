#!/bin/sh
# check-exporter.sh — conformance stage: render one exporter scene
# (scenes/exporters/DIR, issue 7) with povtrace the way
# reference/exporters/make.sh ran POV-Ray, and compare it pixel by pixel with
# reference/exporters/NAME.png.
#
# Usage: POVTRACE=/path/to/povtrace check-exporter.sh reference/exporters/NAME.switches
#
# NAME.switches gives the folder (`dir DIR`) and the arguments (`args ...`,
# maybe an exporter .ini); povtrace runs in a private copy of the folder with
# those arguments plus -D, POV-Ray's include directory and +FN8, as the
# reference was made.  The comparison is check-scene.sh's: a pixel is off when
# a channel differs by more than 2/255 (idiff threshold 2.5/255); the test
# passes iff at most 1 % of the pixels are off, or the bound in
# tests/exporters/NAME.bound (first non-comment line, a percentage; its `#`
# lines must give the reason).  Prints `ROW: name rms psnr %off bound verdict`.
# Exit 1 on a mismatch and on any error (an absent renderer is a failure).
set -u
THRESH=0.0098039   # 2.5/255: between 2/255 (not off) and 3/255 (off)
DEFAULT_BOUND=1    # percent of pixels allowed off by more than 2/255
sw=$1
name=$(basename "$sw" .switches)
here=$(cd "$(dirname "$0")" && pwd)
top=$(dirname "$(dirname "$here")")
ref="$top/reference/exporters/$name.png"
fail() {
    echo "check-exporter: $name: $2" >&2
    printf 'ROW: %-24s %10s %8s %8s %6s %s\n' "$name" "-" "-" "-" "-" "FAIL($1)"
    exit 1
}
[ -n "${POVTRACE:-}" ] && [ -x "$POVTRACE" ] || fail no-povtrace "povtrace not built: ${POVTRACE:-}"
[ -f "$ref" ] || fail no-reference "missing $ref"
command -v idiff >/dev/null 2>&1 || fail no-idiff "OpenImageIO idiff not found"
dir=$(grep '^dir ' "$sw" | head -n 1 | cut -c5-)
args=$(grep '^args ' "$sw" | head -n 1 | cut -c6-)
[ -n "$dir" ] && [ -d "$top/scenes/exporters/$dir" ] || fail switches "no 'dir' folder in $sw"
bound=$DEFAULT_BOUND
bf="$here/$name.bound"
if [ -f "$bf" ]; then
    bound=$(grep -v '^#' "$bf" | grep -v '^[[:space:]]*$' | head -n 1 | tr -d ' ')
    grep -q '^#.*[[:alnum:]]' "$bf" || fail bound-no-reason "$bf gives no reason"
    echo "bound for $name: $bound% because:"
    grep '^#' "$bf"
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/pt-exporter.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$top/scenes/exporters/$dir" "$work/scene"
mkdir -p exporters
out="$(pwd)/exporters/$name.png"
rm -f "$out"
POVINI="$top/reference/povray.ini"
export POVINI
echo "render (in a copy of scenes/exporters/$dir): $POVTRACE $args -D +L/usr/share/povray-3.7/include +FN8 +O$out"
# shellcheck disable=SC2086  # word splitting of the argument list is wanted
(cd "$work/scene" && "$POVTRACE" $args -D +L/usr/share/povray-3.7/include +FN8 "+O$out") ||
    fail render "povtrace failed"
[ -f "$out" ] || fail render "povtrace wrote no $out"
report=$(idiff -fail $THRESH -failpercent 100 -abs -o "exporters/$name.diff.png" "$ref" "$out" 2>&1)
echo "$report"
case $report in
    *"do not match in size"*) fail size "size differs from the reference's" ;;
    *rror:*) fail idiff "idiff could not compare" ;;
esac
rms=$(echo "$report" | sed -n 's/.*RMS error = \([^ ]*\).*/\1/p')
psnr=$(echo "$report" | sed -n 's/.*Peak SNR = \([^ ]*\).*/\1/p')
noff=$(echo "$report" | sed -n "s/^ *\([0-9]*\) pixels .* over $THRESH.*/\1/p")
if [ -z "$rms" ]; then
    case $report in *PASS*) rms=0; psnr=inf; noff=0 ;; *) fail idiff "unparsed idiff output" ;; esac
fi
[ -n "$noff" ] || noff=0
npix=$(oiiotool --info "$ref" 2>/dev/null | sed -n 's/.*: *\([0-9]*\) x *\([0-9]*\),.*/\1 \2/p' | awk '{print $1 * $2}')
[ -n "$npix" ] && [ "$npix" -gt 0 ] || fail read "cannot read the size of $ref"
pct=$(awk -v n="$noff" -v t="$npix" 'BEGIN { printf "%.3f", 100 * n / t }')
verdict=$(awk -v p="$pct" -v b="$bound" 'BEGIN { print (p <= b) ? "PASS" : "FAIL" }')
echo "$noff of $npix pixels off by more than 2/255 ($pct%); bound $bound%"
printf 'ROW: %-24s %10.6f %8s %8s %6s %s\n' "$name" "$rms" "$psnr" "$pct" "$bound" "$verdict"
[ "$verdict" = PASS ]
