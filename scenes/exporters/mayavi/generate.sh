#!/bin/sh
# generate.sh — exporter scenes stage: write Mayavi's POV-Ray output
# (Debian's mayavi2 4.8.0 on python3-vtk9 9.1.0: mlab.savefig('NAME.pov')
# goes through vtkPOVExporter; off-screen under xvfb-run).
#
#   contours.pov  two half-transparent isosurfaces (contour3d, opacity 0.5)
#                 of x^2 + y^2/2 + z^2 sampled on a 20^3 grid, coloured by
#                 value, and two glyph spheres (points3d), on a dark
#                 background, camera from mlab.view
#
# Mayavi needs python3-vtk9, which Debian 12's python3-paraview replaces
# (scenes/exporters/paraview/generate.sh): the two cannot be installed at
# the same time.  The exporter writes no .ini; the file starts with a
# "+W320 +H240" comment.
# Usage: scenes/exporters/mayavi/generate.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
cat > /tmp/mayavi-generate.$$.py <<'PY'
import numpy as np
from mayavi import mlab
mlab.options.offscreen = True
f = mlab.figure(size=(320, 240), bgcolor=(0.1, 0.1, 0.2))
x, y, z = np.mgrid[-2:2:20j, -2:2:20j, -2:2:20j]
s = x * x + y * y * 0.5 + z * z
mlab.contour3d(x, y, z, s, contours=[1.0, 2.5], opacity=0.5)
mlab.points3d([0, 1.5], [0, 0], [0, 0], [0.5, 0.8], scale_factor=1.0, color=(0.9, 0.3, 0.2))
mlab.view(azimuth=40, elevation=60, distance=10)
mlab.savefig('contours.pov')
PY
for try in 1 2 3; do
    HOME=${HOME:-/tmp} timeout 600 xvfb-run -a -s "-screen 0 1024x768x24 +extension GLX +render -noreset" \
        /usr/bin/python3 /tmp/mayavi-generate.$$.py && break
done
rm -f /tmp/mayavi-generate.$$.py
