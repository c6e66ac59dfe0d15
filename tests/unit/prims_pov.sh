#!/bin/sh
# prims_pov.sh — tests stage: silhouettes of the cylinder, cone, torus and
# disc against POV-Ray 3.7 renders of the same objects (made here, so the
# test needs the povray binary; exit 77, skip, without it).  The objects
# and the comparison are in test_prims (--list, --pov K FILE).
T=tests/unit/test_prims
command -v povray >/dev/null 2>&1 || { echo "povray not installed: skipped"; exit 77; }
[ -x "$T" ] || { echo "$T not built"; exit 77; }
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
status=0
k=0
"$T" --list > "$dir/list" || exit 1
while IFS= read -r obj; do
    cat > "$dir/s$k.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,0,-10> direction z right 4*x up 4*y }
object { $obj pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
POV
    # POV-Ray 3.7 sometimes gives up at start on a loaded machine ("Timed
    # out waiting for worker thread startup"): retried, up to twice.
    try=0
    while ! povray -D -GA -A +W200 +H200 +I"$dir/s$k.pov" +O"$dir/s$k.ppm" +FP File_Gamma=1.0 \
        >"$dir/log$k" 2>&1 && grep -q 'Timed out waiting for worker thread startup' "$dir/log$k" &&
        [ $try -lt 2 ]; do
        try=$((try + 1))
        echo "retry: POV-Ray timed out waiting for worker thread startup"
    done
    if [ ! -s "$dir/s$k.ppm" ] || grep -q 'Timed out waiting for worker thread startup' "$dir/log$k"; then
        echo "povray failed on: $obj"; cat "$dir/log$k"; status=1
    else
        "$T" --pov $k "$dir/s$k.ppm" || status=1
    fi
    k=$((k + 1))
done < "$dir/list"
exit $status
