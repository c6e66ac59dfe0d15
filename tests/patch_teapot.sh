#!/bin/sh
# patch_teapot.sh — scenes/patch_ext/teapot.pov (POV-Ray's teapot.inc from the
# Debian povray-examples package, included in place) against POV-Ray 3.7's
# render reference/patch_teapot.png, with the switches in
# reference/SWITCHES.  teapot.inc may be gzipped: it is then decompressed
# into a temporary directory.  Skips (77) when povray-examples is absent.
# Passes when at most 1% of the pixels differ by more than 2/255.
# With --make-reference, renders the reference with POV-Ray instead.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
dir=/usr/share/doc/povray/examples/advanced/teapot
work=$(mktemp -d /tmp/patch_teapot.XXXXXX) || exit 1
trap 'rm -rf "$work"' EXIT
if [ -f "$dir/teapot.inc" ]; then
    cp "$dir/teapot.inc" "$work/"
elif [ -f "$dir/teapot.inc.gz" ]; then
    gzip -dc "$dir/teapot.inc.gz" > "$work/teapot.inc" || exit 1
else
    echo "patch_teapot: $dir/teapot.inc not found (povray-examples not installed): skip"
    exit 77
fi
base=$(grep -v '^#' "$top/reference/SWITCHES" | grep -v '^[[:space:]]*$' | head -n 1)
POVINI="$top/reference/povray.ini"
export POVINI
cp "$top/scenes/patch_ext/teapot.pov" "$work/patch_teapot.pov"
if [ "${1:-}" = "--make-reference" ]; then
    # shellcheck disable=SC2086
    (cd "$work" && povray $base +L/usr/share/povray-3.7/include +Ipatch_teapot.pov \
        +Opatch_teapot.png) >/dev/null 2>&1 || { echo "povray failed"; exit 1; }
    cp "$work/patch_teapot.png" "$top/reference/patch_teapot.png"
    exit 0
fi
pt=${POVTRACE:-$PWD/povtrace}
[ -x "$pt" ] || { echo "patch_teapot: povtrace not built: $pt"; exit 1; }
command -v idiff >/dev/null 2>&1 || { echo "patch_teapot: no idiff"; exit 1; }
# shellcheck disable=SC2086
(cd "$work" && "$pt" $base +L/usr/share/povray-3.7/include +Ipatch_teapot.pov \
    +Oout.png) >"$work/log" 2>&1 || { cat "$work/log"; echo "patch_teapot: render failed"; exit 1; }
out=$(idiff -fail 0.0098039 -failpercent 1 "$top/reference/patch_teapot.png" "$work/out.png" 2>&1)
rc=$?
echo "$out" | grep -E "RMS|Max|pixels"
echo "patch_teapot: idiff status $rc (0 pass, 1 within bounds)"
case $rc in
0 | 1) exit 0 ;;
*) exit 1 ;;
esac
