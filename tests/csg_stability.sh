#!/bin/sh
# csg_stability.sh — conformance stage: the stability scenes in
# scenes/stability/ (thin and far tori edge-on, grazing cylinders and cones,
# coincident CSG surfaces, rays starting on surfaces, total internal
# reflection chains), each compared by tests/conformance/check-scene.sh
# with POV-Ray 3.7's render reference/stability/NAME.png, or, where a
# NAME.note explains that POV-Ray's picture is wrong, with the ground truth
# reference/stability/NAME.truth.png (POV-Ray's render of NAME.truth.pov,
# an exactly equivalent scene without the ill-conditioned construct).
#
# check-scene.sh finds a reference as ../reference/NAME.png beside the
# scene's directory, so each scene is run from a private copy laid out that
# way.  Environment: POVTRACE (the program), srcdir.  Exit 0 if all pass.
set -u
srcdir=${srcdir:-.}
POVTRACE=${POVTRACE:-$(pwd)/povtrace}
export POVTRACE
top=$(cd "$srcdir" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/pt-stability.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/scenes" "$work/reference"
cp "$top/reference/SWITCHES" "$work/reference/"
status=0
n=0
for scene in "$top"/scenes/stability/*.pov; do
    name=$(basename "$scene" .pov)
    case $name in *.truth) continue ;; esac
    n=$((n + 1))
    cp "$scene" "$work/scenes/"
    for ext in switches bound; do
        [ -f "$top/scenes/stability/$name.$ext" ] && cp "$top/scenes/stability/$name.$ext" "$work/scenes/"
    done
    ref="$top/reference/stability/$name.png"
    what="POV-Ray's render"
    if [ -f "$top/scenes/stability/$name.note" ]; then
        ref="$top/reference/stability/$name.truth.png"
        what="the ground truth (see scenes/stability/$name.note)"
    fi
    if [ ! -f "$ref" ]; then
        echo "FAIL $name: missing $ref"
        status=1
        continue
    fi
    cp "$ref" "$work/reference/$name.png"
    echo "$name: against $what"
    if ! (cd "$work" && sh "$top/tests/conformance/check-scene.sh" "scenes/$name.pov"); then
        status=1
    fi
done
[ "$n" -gt 0 ] || { echo "no stability scenes found"; exit 1; }
exit $status
