#!/bin/sh
# generate.sh — exporter scenes stage: write ASE's POV-Ray output (.pov + .ini)
# with ase.io.write(..., format='pov') from Debian's python3-ase (3.22.1).
#
#   benzene   C6H6 from ASE's g2 molecule set, bonds from ASE's covalent radii,
#             orthographic camera (ASE's default), mirrored right -x.
#   slab      Pt(111) 6x6x4 slab with a CO overlayer: ~600 bonds, unit cell
#             drawn, perspective camera, depth cueing (fog), a different ASE
#             finish per layer, transmittance on the top layer.
#   large     (only with "large" as argument; not committed) 108,000-atom Cu
#             crystal, for parse speed: written to DIR (default /tmp) as
#             large.pov + large.ini (about 7 MB).
#
# Usage: scenes/exporters/ase/generate.sh [large [DIR]]
# Writes next to this script (large: into DIR).  Needs /usr/bin/python3 with
# ase (python3-ase).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
what=${1:-small}
if [ "$what" = large ]; then
    cd "${2:-/tmp}"
fi
/usr/bin/python3 - "$what" <<'PY'
import sys
from ase.build import molecule, fcc111, add_adsorbate, bulk
from ase.io import write
from ase.io.pov import get_bondpairs

what = sys.argv[1]

def bbox43(atoms, rotation, margin=1.0, cell=True):
    """A 4:3 bounding box (in ASE's rotated coordinates) around the atoms and
    the unit cell, so that canvas_width=320 gives a 320x240 image."""
    import itertools
    import numpy as np
    from ase.utils import rotate
    pts = [atoms.positions]
    if cell:
        c = np.array(atoms.cell)
        pts.append(np.array([np.dot(f, c) for f in
                             itertools.product((0, 1), repeat=3)]))
    R = np.dot(np.vstack(pts), rotate(rotation))
    x0, y0 = R[:, 0].min() - margin, R[:, 1].min() - margin
    x1, y1 = R[:, 0].max() + margin, R[:, 1].max() + margin
    w, h = x1 - x0, y1 - y0
    if w / h < 4 / 3:
        cx = (x0 + x1) / 2; w = h * 4 / 3; x0, x1 = cx - w / 2, cx + w / 2
    else:
        cy = (y0 + y1) / 2; h = w * 3 / 4; y0, y1 = cy - h / 2, cy + h / 2
    return (x0, y0, x1, y1)

if what == 'small':
    # Benzene: ASE's defaults (orthographic camera, jittered area light,
    # 'ase3' finish with metallic) plus bonds.
    mol = molecule('C6H6')
    rot = '-60x,20y,0z'
    write('benzene.pov', mol, format='pov', rotation=rot,
          radii=0.4, show_unit_cell=0,
          bbox=bbox43(mol, rot, margin=1.2, cell=False),
          povray_settings=dict(canvas_width=320, transparent=False,
                               display=False, pause=False,
                               bondatoms=get_bondpairs(mol, radius=1.1)))

    # Pt(111) slab with CO on top sites.
    slab = fcc111('Pt', size=(6, 6, 4), vacuum=2.0)
    for i, j in [(0, 0), (1.5, 1.5), (3, 3), (4.5, 0), (0, 4.5)]:
        add_adsorbate(slab, 'C', 1.85, position=(i * 2.77 + 1.0, j * 2.4))
        add_adsorbate(slab, 'O', 3.0, position=(i * 2.77 + 1.0, j * 2.4))
    rot = '-70x,10y,5z'
    styles = ['ase2', 'vmd', 'jmol', 'intermediate']
    textures = []
    trans = []
    z = slab.positions[:, 2]
    layers = sorted(set(round(v, 2) for v in z))
    for a in slab:
        if a.symbol == 'Pt':
            k = layers.index(round(a.position[2], 2)) % 4
            textures.append(styles[k])
            trans.append(0.4 if k == 3 else 0.0)
        else:
            textures.append('glass' if a.symbol == 'O' else 'simple')
            trans.append(0.0)
    bonds = get_bondpairs(slab, radius=1.1)
    print('slab: %d atoms, %d bonds' % (len(slab), len(bonds)))
    write('slab.pov', slab, format='pov', rotation=rot,
          radii=0.8, show_unit_cell=2,
          bbox=bbox43(slab, rot, margin=0.5),
          povray_settings=dict(canvas_width=320, transparent=False,
                               display=False, pause=False,
                               camera_type='perspective', camera_dist=60.0,
                               depth_cueing=True, cue_density=1e-2,
                               textures=textures, transmittances=trans,
                               point_lights=[((20, 20, 50), 'rgb <0.3,0.3,0.3>')],
                               background='rgb <0.9,0.9,1.0>',
                               bondatoms=bonds))
elif what == 'large':
    big = bulk('Cu', 'fcc', a=3.6, cubic=True).repeat((30, 30, 30))
    print('large: %d atoms' % len(big))
    write('large.pov', big, format='pov', rotation='10x,20y,0z', radii=0.5,
          povray_settings=dict(canvas_width=320, transparent=False,
                               display=False, pause=False))
PY
