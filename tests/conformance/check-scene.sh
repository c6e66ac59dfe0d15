#!/bin/sh
# check-scene.sh — conformance stage: render one feature scene with povtrace
# and compare it pixel by pixel with POV-Ray 3.7's render in reference/.
#
# Usage: POVTRACE=/path/to/povtrace check-scene.sh path/to/scenes/NAME.pov
#
# The reference is reference/NAME.png, or reference/OTHER.png when
# scenes/NAME.reference names OTHER (scale-invariance scenes).
# The switches are the ones the reference was made with: the line in
# reference/SWITCHES, then scenes/NAME.switches if present.  The comparison
# uses OpenImageIO's idiff on the RGB channels (alpha is dropped from both
# images first: the references have none).  A pixel is "off" when any of its
# channels differs by more than 2/255; idiff is given the threshold 2.5/255
# so that, on 8-bit data, a difference of exactly 2/255 is never counted by
# float rounding and 3/255 always is.
#
# Channels: 8-bit PNGs as the references are (+FN8); the IHDR is read
# directly.
#
# Prints one table row:  ROW: scene rms psnr %off bound verdict
# Passes (exit 0) iff %off <= 1, or <= the bound in scenes/NAME.bound (first
# non-comment line: a percentage; the comment lines must give the reason).
# Exit 1 on a mismatch and on any error (povtrace missing or failing,
# reference missing, size mismatch): an absent renderer is a failure, not a
# skip.  Output images go to ./conformance/ in the current (build) directory:
# NAME.png (povtrace), NAME.diff.png (idiff -abs difference).
set -u

THRESH=0.0098039   # 2.5/255: between 2/255 (not off) and 3/255 (off)
DEFAULT_BOUND=1    # percent of pixels allowed off by more than 2/255

fail() {
    why=$1
    shift
    echo "check-scene: $name: $*" >&2
    printf 'ROW: %-18s %10s %8s %8s %6s %s\n' "$name" "-" "-" "-" "-" "FAIL($why)"
    exit 1
}

[ $# -eq 1 ] || { echo "usage: POVTRACE=... $0 scenes/NAME.pov" >&2; exit 1; }
scene=$1
name=$(basename "$scene" .pov)
sdir=$(cd "$(dirname "$scene")" && pwd)
top=$(dirname "$sdir")
# scenes/NAME.reference (optional) names another scene's reference: used by
# the scale-invariance scenes, which must look like the unscaled original.
refname=$name
if [ -f "$sdir/$name.reference" ]; then
    refname=$(grep -v '^#' "$sdir/$name.reference" | grep -v '^[[:space:]]*$' | head -n 1)
fi
ref="$top/reference/$refname.png"
out=conformance
mkdir -p "$out"

[ -n "${POVTRACE:-}" ] || fail "no-povtrace" "POVTRACE is not set"
[ -x "$POVTRACE" ] || fail "no-povtrace" "povtrace not built: $POVTRACE"
[ -f "$ref" ] || fail "no-reference" "missing $ref (run reference/make-references.sh)"
command -v idiff >/dev/null 2>&1 || fail "no-idiff" "OpenImageIO idiff not found"
command -v oiiotool >/dev/null 2>&1 || fail "no-oiiotool" "OpenImageIO oiiotool not found"

base=$(grep -v '^#' "$top/reference/SWITCHES" | grep -v '^[[:space:]]*$' | head -n 1)
extra=""
[ -f "$sdir/$refname.switches" ] && extra=$(grep -v '^#' "$sdir/$refname.switches" | tr '\n' ' ')
[ -f "$sdir/$name.switches" ] && extra=$(grep -v '^#' "$sdir/$name.switches" | tr '\n' ' ')

bound=$DEFAULT_BOUND
if [ -f "$sdir/$name.bound" ]; then
    bound=$(grep -v '^#' "$sdir/$name.bound" | grep -v '^[[:space:]]*$' | head -n 1 | tr -d ' ')
    grep -q '^#.*[[:alnum:]]' "$sdir/$name.bound" ||
        fail "bound-no-reason" "$name.bound gives no reason"
    echo "bound for $name: $bound% because:"
    grep '^#' "$sdir/$name.bound"
fi

# The same INI isolation as the references (POV-Ray-style INI lookup).
POVINI="$top/reference/povray.ini"
export POVINI
rm -f "$out/$name.png" "$out/$name.diff.png"
echo "render: $POVTRACE $base $extra +L/usr/share/povray-3.7/include +I$scene +O$out/$name.png"
# shellcheck disable=SC2086  # word splitting of the switch lists is wanted
"$POVTRACE" $base $extra +L/usr/share/povray-3.7/include "+I$scene" "+O$out/$name.png"
rc=$?
[ $rc -eq 0 ] || fail "render" "povtrace exited with status $rc"
[ -f "$out/$name.png" ] || fail "render" "povtrace wrote no $out/$name.png"

# Width, height and colour type from the PNG header (IHDR), read with od:
# cheaper than starting OpenImageIO only to ask.
png_ihdr() {
    od -An -tu1 -j12 -N14 "$1" 2>/dev/null | tr -s ' \n' ' ' | awk '{
        if ($1 != 73 || $2 != 72 || $3 != 68 || $4 != 82) exit 1   # "IHDR"
        printf "%d %d %d\n", (($5*256+$6)*256+$7)*256+$8, (($9*256+$10)*256+$11)*256+$12, $14 }'
}
rinfo=$(png_ihdr "$ref") || fail "read" "$ref is not a PNG"
pinfo=$(png_ihdr "$out/$name.png") || fail "read" "$out/$name.png is not a PNG"
rsize=${rinfo% *}
psize=${pinfo% *}
[ "$rsize" = "$psize" ] || fail "size" "size $psize differs from the reference's $rsize"
npix=$(echo "$rsize" | awk '{print $1 * $2}')
# Alpha (colour types 4 and 6) is dropped before comparing: the references
# have none, and idiff would count a missing channel as a difference.
cmpimg="$out/$name.png"
case ${pinfo##* } in
    4|6)
        oiiotool "$out/$name.png" --ch R,G,B -o "$out/$name.rgb.png" >/dev/null 2>&1 ||
            fail "read" "cannot read $out/$name.png"
        cmpimg="$out/$name.rgb.png"
        ;;
esac

report=$(idiff -fail $THRESH -failpercent 100 -abs -o "$out/$name.diff.png" \
    "$ref" "$cmpimg" 2>&1)
echo "$report"
rm -f "$out/$name.rgb.png"
case $report in
    *"do not match in size"*|*rror:*) fail "idiff" "idiff could not compare" ;;
esac
rms=$(echo "$report" | sed -n 's/.*RMS error = \([^ ]*\).*/\1/p')
psnr=$(echo "$report" | sed -n 's/.*Peak SNR = \([^ ]*\).*/\1/p')
noff=$(echo "$report" | sed -n "s/^ *\([0-9]*\) pixels .* over $THRESH.*/\1/p")
if [ -z "$rms" ]; then
    # idiff prints no figures when the images are identical.
    case $report in *PASS*) rms=0; psnr=inf; noff=0 ;; *) fail "idiff" "unparsed idiff output" ;; esac
fi
[ -n "$noff" ] || noff=0
pct=$(awk -v n="$noff" -v t="$npix" 'BEGIN { printf "%.3f", 100 * n / t }')
verdict=$(awk -v p="$pct" -v b="$bound" 'BEGIN { print (p <= b) ? "PASS" : "FAIL" }')
echo "$noff of $npix pixels off by more than 2/255 ($pct%); bound $bound%"
printf 'ROW: %-18s %10.6f %8s %8s %6s %s\n' "$name" "$rms" "$psnr" "$pct" "$bound" "$verdict"
[ "$verdict" = PASS ]
