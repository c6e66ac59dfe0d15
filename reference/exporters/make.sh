#!/bin/sh
# make.sh — reference stage for the exporter scenes: render each
# scenes/exporters/DIR/ input with POV-Ray 3.7 the way the exporting program
# runs it, into reference/exporters/NAME.png.
#
# Each reference/exporters/NAME.switches says how (lines starting with # are
# comments):
#   dir  DIR            the folder under scenes/exporters/ holding the input
#   args ARG...         POV-Ray's arguments: the exporter's .ini or +I file
#                       first, then switches, as they are given to povray
# The script copies DIR into a private folder under /tmp (Debian's
# povray.conf lets POV-Ray write only below /tmp and the current folder),
# runs there with POVINI=reference/povray.ini (so neither the user's nor the
# system's povray.ini changes anything) and adds, after ARGs, only
#   -D +L/usr/share/povray-3.7/include +FN8 +O<private>/NAME.png
# (no display, the standard include files, an 8-bit PNG named by us).
#
# Usage: reference/exporters/make.sh [--check] [NAME ...]
# --check: write nothing; fail if a committed PNG's pixels differ from a new
# render (a scene or switches changed without remaking the reference).
# Exit status: 0 if every render succeeded (and, with --check, matched).
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(dirname "$(dirname "$here")")
povray=${POVRAY:-povray}
POVINI="$top/reference/povray.ini"
export POVINI

check=no
if [ "${1:-}" = "--check" ]; then
    check=yes
    shift
fi
if [ $# -eq 0 ]; then
    for f in "$here"/*.switches; do
        set -- "$@" "$(basename "$f" .switches)"
    done
fi

work=$(mktemp -d /tmp/povtrace-expref.XXXXXX) || exit 1
trap 'rm -rf "$work"' EXIT
status=0
for name in "$@"; do
    sw="$here/$name.switches"
    if [ ! -f "$sw" ]; then
        echo "FAIL  $name: no $sw"
        status=1
        continue
    fi
    dir=$(grep '^dir ' "$sw" | head -n 1 | cut -c5-)
    args=$(grep '^args ' "$sw" | head -n 1 | cut -c6-)
    src="$top/scenes/exporters/$dir"
    if [ -z "$dir" ] || [ ! -d "$src" ] || [ -z "$args" ]; then
        echo "FAIL  $name: $sw needs 'dir' (a folder in scenes/exporters) and 'args'"
        status=1
        continue
    fi
    rm -rf "$work/$name"
    cp -r "$src" "$work/$name" || { status=1; continue; }
    start=$(date +%s)
    # shellcheck disable=SC2086  # word splitting of the argument list is wanted
    if (cd "$work/$name" && "$povray" $args -D +L/usr/share/povray-3.7/include \
            +FN8 "+O$work/$name.png" >"$work/$name.log" 2>&1) &&
        [ -f "$work/$name.png" ]; then
        secs=$(( $(date +%s) - start ))
        size=$(python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); print("%dx%d" % struct.unpack(">II", d[16:24]))' "$work/$name.png")
        # POV-Ray stamps the render time into the PNG: keep the committed
        # file unless its pixels changed.
        if [ -f "$here/$name.png" ] &&
            idiff "$here/$name.png" "$work/$name.png" >/dev/null 2>&1; then
            echo "same  $name  $size ${secs}s  ($args)"
        elif [ $check = yes ]; then
            echo "STALE $name: reference/exporters/$name.png is not POV-Ray's render of scenes/exporters/$dir as committed"
            status=1
        else
            cp "$work/$name.png" "$here/$name.png"
            echo "new   $name  $size ${secs}s  ($args)"
        fi
        grep -i -E 'warning:|possible' "$work/$name.log" | sed 's/^File .* line [0-9]*: //' | sort | uniq -c | head -n 5
    else
        echo "FAIL  $name (see below)"
        tail -n 20 "$work/$name.log"
        status=1
    fi
done
exit $status
