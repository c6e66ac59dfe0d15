#!/bin/sh
# make-references.sh — reference stage: render every scenes/*.pov (or the
# scenes named on the command line) with POV-Ray 3.7 into reference/NAME.png,
# with the switches in reference/SWITCHES plus scenes/NAME.switches.
#
# Usage: reference/make-references.sh [--check] [scenes/NAME.pov ...]
# --check: write nothing; render and verify that every committed reference
# still has exactly the pixels POV-Ray gives for the scene as it is now (so a
# scene edited without remaking its reference is caught).
# Exit status: 0 if every render succeeded (and, with --check, matched),
# 1 otherwise.
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(dirname "$here")
povray=${POVRAY:-povray}
base=$(grep -v '^#' "$here/SWITCHES" | grep -v '^[[:space:]]*$' | head -n 1)
# Independent of ~/.povray and /etc/povray/3.7/povray.ini.
POVINI="$here/povray.ini"
export POVINI

check=no
if [ "${1:-}" = "--check" ]; then
    check=yes
    shift
fi
if [ $# -eq 0 ]; then
    set -- "$top"/scenes/*.pov
fi

work=$(mktemp -d /tmp/povtrace-ref.XXXXXX) || exit 1
trap 'rm -rf "$work"' EXIT
status=0
# render_pov NAME SWITCHES...: POV-Ray renders $work/NAME.pov.  On a loaded
# machine POV-Ray 3.7 sometimes gives up before rendering ("Timed out
# waiting for worker thread startup"): that start failure is retried, up
# to twice; any other failure is reported.
render_pov() {
    n=$1
    shift
    for try in 1 2 3; do
        # shellcheck disable=SC2086  # word splitting of the switch lists is wanted
        (cd "$work" && "$povray" $base "$@" +L/usr/share/povray-3.7/include +L"$scenedir" \
            "+I$n.pov" "+O$n.png" >"$n.log" 2>&1) && return 0
        grep -q 'Timed out waiting for worker thread startup' "$work/$n.log" || return 1
        echo "retry $n  (POV-Ray: timed out waiting for worker thread startup, try $try)"
    done
    return 1
}
for scene in "$@"; do
    name=$(basename "$scene" .pov)
    # The scene runs in $work: files it reads (image_map images) are found
    # in its own directory through this library path.
    scenedir=$(cd "$(dirname "$scene")" && pwd)
    if [ -f "$(dirname "$scene")/$name.reference" ]; then
        echo "skip  $name  (compared with reference/$(grep -v '^#' "$(dirname "$scene")/$name.reference" | head -n 1).png)"
        continue
    fi
    extra=""
    sw="$(dirname "$scene")/$name.switches"
    [ -f "$sw" ] && extra=$(grep -v '^#' "$sw" | tr '\n' ' ')
    cp "$scene" "$work/$name.pov" || { status=1; continue; }
    if render_pov "$name" $extra; then
        # POV-Ray stamps the render time into the PNG: keep the committed
        # file unless its pixels changed.
        # scenes/NAME.random: POV-Ray's render is random (crand), so two
        # renders differ; its first non-comment line is the percentage of
        # pixels (off by more than 2/255) two renders may differ in.
        rnd="$(dirname "$scene")/$name.random"
        if [ -f "$here/$name.png" ] &&
            idiff "$here/$name.png" "$work/$name.png" >/dev/null 2>&1; then
            echo "same  $name  ($base $extra)"
        elif [ -f "$here/$name.png" ] && [ -f "$rnd" ] &&
            idiff -fail 0.0098 -failpercent "$(grep -v '^#' "$rnd" | head -n 1)" \
                "$here/$name.png" "$work/$name.png" 2>&1 | grep -q -x -E 'PASS|WARNING'; then
            echo "same  $name  (random: within scenes/$name.random)  ($base $extra)"
        elif [ $check = yes ]; then
            echo "STALE $name: reference/$name.png is not POV-Ray's render of scenes/$name.pov"
            status=1
        else
            cp "$work/$name.png" "$here/$name.png"
            echo "new   $name  ($base $extra)"
        fi
    else
        echo "FAIL  $name (see below)"
        tail -n 20 "$work/$name.log"
        status=1
    fi
done
exit $status
