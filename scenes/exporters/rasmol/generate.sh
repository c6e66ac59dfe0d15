#!/bin/sh
# generate.sh — exporter scenes stage: write RasMol's POV-Ray output
# (Debian's rasmol 2.7.6.0, the 32-bit-visual binary with -nodisplay; RasMol
# refuses "write" inside a -script file, so the commands come on standard
# input) for the peptide /usr/share/pymol/data/demo/pept.pdb (pymol-data).
#
#   pept_bs.pov (+ pept_bs.inc)  "write povray3": ball and stick, POV-Ray 3
#                   syntax, orthographic camera with a negative up vector,
#                   a union of objects from the .inc scaled by a matrix.
#                   RasMol's window is 576x576 without a display, so the
#                   camera is square: render it 240x240.
#   pept_spacefill.pov  "write povray": space fill in RasMol's POV-Ray 2.2
#                   syntax (sphere {<c> r} with no comma, shapes.inc and
#                   textures.inc included), default camera: 320x240.
#
# Usage: scenes/exporters/rasmol/generate.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
ras=/usr/lib/rasmol/rasmol.32
pdb=/usr/share/pymol/data/demo/pept.pdb
printf 'wireframe 0.2\nspacefill 0.5\ncolour cpk\nrotate x 30\nwrite povray3 pept_bs\nquit\n' |
    "$ras" -nodisplay "$pdb" >/dev/null
printf 'wireframe off\nspacefill\ncolour cpk\nrotate y 40\nwrite povray pept_spacefill.pov\nquit\n' |
    "$ras" -nodisplay "$pdb" >/dev/null
ls pept_bs.pov pept_bs.inc pept_spacefill.pov >/dev/null
