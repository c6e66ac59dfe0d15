#!/bin/sh
# generate.sh — exporter scenes stage: write Jmol's POV-Ray output
# ("write POVRAY", Debian's jmol 14.32.83, under xvfb-run) with the .pov.ini
# Jmol writes beside each .pov.
#
#   caffeine.pov   caffeine (built by Open Babel from SMILES, --gen3d, saved
#                  as caffeine.mol here) in Jmol's default ball and stick
#   pept.pov       the peptide /usr/share/pymol/data/demo/pept.pdb (pymol-data)
#                  as thin sticks, cartoon and a translucent molecular
#                  isosurface (mesh2)
#
# Usage: scenes/exporters/jmol/generate.sh   (needs jmol, xvfb, openbabel,
# pymol-data)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/povtrace-jmol.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
obabel -:"CN1C=NC2=C1C(=O)N(C(=O)N2C)C caffeine" --gen3d -O caffeine.mol
cp /usr/share/pymol/data/demo/pept.pdb .
cat > caffeine.spt <<'SPT'
load caffeine.mol
write POVRAY caffeine.pov
exit
SPT
cat > pept.spt <<'SPT'
load pept.pdb
wireframe 0.15; spacefill 0.3
cartoon on; color cartoon structure
isosurface s1 resolution 2 molecular translucent 0.5
zoom 65
write POVRAY pept.pov
exit
SPT
for s in caffeine pept; do
    timeout 600 xvfb-run -a jmol -n -g320x240 -s "$s.spt" >"$s.log" 2>&1 ||
        { cat "$s.log"; exit 1; }
    [ -f "$s.pov" ] || { cat "$s.log"; exit 1; }
    cp "$s.pov" "$s.pov.ini" "$here/"
done
cp caffeine.mol "$here/"
