#!/bin/sh
# tests/errors/sanity.sh — lang tests: the brief's sanity scene (sanity.pov.in,
# which includes colors.inc) parses to 1 light and 3 objects, and its camera
# vectors equal those computed here from POV-Ray's documented camera rules:
# direction = unit(look_at - location) * (0.5*|right| / tan(angle/2)),
# right = unit(sky x direction) * |right|, up = unit(direction x right) * |up|.
builddir=$(pwd)
srcdir=${srcdir:-.}
driver="$builddir/tests/unit/parse_driver"
[ -x "$driver" ] || exit 77
[ -f /usr/share/povray-3.7/include/colors.inc ] || { echo "colors.inc not installed"; exit 77; }
command -v python3 >/dev/null || exit 77
out=$("$driver" --dump "$srcdir/tests/errors/sanity.pov.in") || { echo "FAIL: parse error"; exit 1; }
echo "$out"
printf '%s\n' "$out" | python3 -c '
import sys, math
d = {}
for line in sys.stdin:
    w = line.split()
    if w[0] == "camera" and w[1] in ("dir", "up", "right"):
        d[w[1]] = [float(x) for x in w[2:5]]
    elif w[0] in ("objects", "lights"):
        d[w[0]] = int(w[1])
    elif w[0] == "working_gamma":
        d["gamma"] = float(w[1])
def unit(v):
    l = math.sqrt(sum(c*c for c in v)); return [c/l for c in v]
def cross(a, b):  # same formula in either handedness
    return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
loc, at, sky = [0,2,-5], [0,1,0], [0,1,0]
L = 0.5*1.33/math.tan(math.radians(50/2))
dirv = [c*L for c in unit([a-b for a, b in zip(at, loc)])]
right = [c*1.33 for c in unit(cross(sky, dirv))]
up = unit(cross(dirv, right))
ok = d.get("objects") == 3 and d.get("lights") == 1 and d.get("gamma") == 1.0
for k, want in (("dir", dirv), ("right", right), ("up", up)):
    if any(abs(a-b) > 1e-5 for a, b in zip(d[k], want)):
        print("FAIL camera", k, d[k], "expected", want); ok = False
print("sanity scene", "ok" if ok else "FAIL")
sys.exit(0 if ok else 1)'
