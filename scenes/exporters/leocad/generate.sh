#!/bin/sh
# generate.sh — exporter scenes stage: write LeoCAD's POV-Ray output
# (File > Export > POV-Ray..., Debian's leocad 21.06) for a five-brick model.
#
# Debian has no LDraw parts library, so the script writes a tiny one of its
# own (plain boxes, no studs: 3001 brick 2x4, 3003 brick 2x2, 3024 plate
# 1x1, and an LDConfig.ldr with seven colours, one translucent) and the model
# model.ldr, all in a temporary folder.  LeoCAD has no command-line POV-Ray
# export, so the menu is driven with xdotool on a private Xvfb screen
# (1280x900; a fresh LeoCAD configuration, so the window opens where the
# click positions below expect it).
#
#   model.pov   #version 3.7, assumed_gamma 1, one mesh of smooth_triangles
#               per part, textures per colour (filter for the translucent
#               one), four jittered area lights (area_light 200, 200, 10, 10
#               with floats for the axes), camera with sky and an angle from
#               image_width/image_height, objects placed by matrix
#
# Usage: scenes/exporters/leocad/generate.sh   (needs leocad, xvfb, xdotool)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/povtrace-leocad.XXXXXX)
xpid=""
lpid=""
cleanup() {
    [ -n "$lpid" ] && kill "$lpid" 2>/dev/null
    [ -n "$xpid" ] && kill "$xpid" 2>/dev/null
    rm -rf "$work"
}
trap cleanup EXIT
cd "$work"
mkdir -p ldraw/parts ldraw/p config
cat > ldraw/LDConfig.ldr <<'LDR'
0 LDraw colour table of a tiny test library (povtrace exporter scenes)
0 Name: LDConfig.ldr
0 !COLOUR Black        CODE   0 VALUE #05131D EDGE #595959
0 !COLOUR Blue         CODE   1 VALUE #0055BF EDGE #333333
0 !COLOUR Green        CODE   2 VALUE #257A3E EDGE #333333
0 !COLOUR Red          CODE   4 VALUE #C91A09 EDGE #333333
0 !COLOUR Yellow       CODE  14 VALUE #F2CD37 EDGE #333333
0 !COLOUR White        CODE  15 VALUE #FFFFFF EDGE #333333
0 !COLOUR Trans_Clear  CODE  47 VALUE #FCFCFC EDGE #C3C3C3 ALPHA 128
0 !COLOUR Main_Colour  CODE  16 VALUE #7F7F7F EDGE #333333
0 !COLOUR Edge_Colour  CODE  24 VALUE #7F7F7F EDGE #333333
LDR
/usr/bin/python3 - <<'PY'
# A plain box part: 8 corners, 6 quads (type 4), 12 edges (type 2), LDraw
# units (y down, origin at the top face's centre).
def box(name, title, sx, sy, sz):
    def corner(i):
        return (sx / 2 if i & 1 else -sx / 2, sy if i & 2 else 0,
                sz / 2 if i & 4 else -sz / 2)
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6),
             (0, 2, 6, 4), (1, 5, 7, 3)]
    edges = [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7),
             (0, 4), (1, 5), (2, 6), (3, 7)]
    out = ['0 %s' % title, '0 Name: %s' % name, '0 Author: povtrace tests',
           '0 BFC CERTIFY CCW', '']
    for f in faces:
        out.append('4 16 ' + ' '.join('%g %g %g' % corner(i) for i in f))
    for e in edges:
        out.append('2 24 ' + ' '.join('%g %g %g' % corner(i) for i in e))
    with open('ldraw/parts/' + name, 'w') as fd:
        fd.write('\n'.join(out) + '\n')

box('3001.dat', 'Brick  2 x  4', 80, 24, 40)
box('3003.dat', 'Brick  2 x  2', 40, 24, 40)
box('3024.dat', 'Plate  1 x  1', 20, 8, 20)
PY
cat > model.ldr <<'LDR'
0 Five bricks
0 Name: model.ldr
1 4 0 0 0 1 0 0 0 1 0 0 0 1 3001.dat
1 1 20 -24 0 1 0 0 0 1 0 0 0 1 3003.dat
1 14 -30 -24 10 0 0 1 0 1 0 -1 0 0 3003.dat
1 47 0 -48 0 1 0 0 0 1 0 0 0 1 3001.dat
1 2 30 -56 10 1 0 0 0 1 0 0 0 1 3024.dat
LDR
cp model.ldr "$here/"
# A free display number of our own.
Xvfb -displayfd 3 -screen 0 1280x900x24 3>display.txt >xvfb.log 2>&1 &
xpid=$!
n=0
while [ ! -s display.txt ] && [ $n -lt 50 ]; do sleep 0.2; n=$((n + 1)); done
DISPLAY=:$(cat display.txt)
export DISPLAY
XDG_CONFIG_HOME="$work/config" XDG_RUNTIME_DIR="$work/config" \
    leocad -l "$work/ldraw" model.ldr >leocad.log 2>&1 &
lpid=$!
n=0
while ! xdotool search --name 'model.ldr' >/dev/null 2>&1 && [ $n -lt 100 ]; do
    sleep 0.3; n=$((n + 1))
done
sleep 2
# File, Export, POV-Ray... (positions on the 1280x900 screen), then accept
# the proposed name model.pov in the file dialog (current folder: $work).
xdotool mousemove 220 209 click 1; sleep 1
xdotool mousemove 255 410 click 1; sleep 1
xdotool mousemove 500 535 click 1; sleep 2
xdotool key Return
n=0
while [ ! -s model.pov ] && [ $n -lt 50 ]; do sleep 0.2; n=$((n + 1)); done
sleep 1
[ -s model.pov ] || { echo "generate.sh: LeoCAD wrote no model.pov" >&2; exit 1; }
cp model.pov "$here/"
