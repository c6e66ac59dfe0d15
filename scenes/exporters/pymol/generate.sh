#!/bin/sh
# generate.sh — exporter scenes stage: write PyMOL's POV-Ray output
# (cmd.get_povray(), Debian's pymol 2.5.0, run headless with -qc) for the
# peptide /usr/share/pymol/data/demo/pept.pdb that the pymol-data package
# ships.  get_povray() returns (header, body); the file is header + body, as
# PyMOL's own "save as .pov" does.
#
#   pept_sticks.pov    sticks, perspective camera (PyMOL's default view)
#   pept_surface.pov   sticks and a 40 % transparent molecular surface, one
#                      mesh2 per triangle, orthographic camera (orthoscopic)
#
# Usage: scenes/exporters/pymol/generate.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
/usr/bin/python3 - <<'PY'
import pymol
pymol.finish_launching(['pymol', '-qc'])
from pymol import cmd

def save(name):
    cmd.viewport(320, 240)
    header, body = cmd.get_povray()
    with open(name, 'w') as f:
        f.write(header + body)

cmd.load('/usr/share/pymol/data/demo/pept.pdb', 'pept')
cmd.hide('everything')
cmd.show('sticks')
cmd.orient()
save('pept_sticks.pov')

cmd.show('surface')
cmd.set('surface_quality', -1)
cmd.set('transparency', 0.4)
cmd.set('orthoscopic', 1)
cmd.orient()
save('pept_surface.pov')
PY
