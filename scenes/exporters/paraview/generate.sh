#!/bin/sh
# generate.sh — exporter scenes stage: write ParaView's POV-Ray output
# (Debian's paraview 5.11.0 with python3-paraview: pvbatch runs the script
# below under xvfb-run, and paraview.simple's ExportView writes the .pov
# through the POV-Ray exporter of ParaView's VTK).
#
#   shapes.pov   a red sphere, a half-transparent blue cone (Opacity 0.6)
#                and a contour of the Wavelet source coloured by its RTData
#                scalars (per-vertex colours: a texture_list), in the
#                default render view: ParaView's light kit (five parallel
#                lights, a headlight among them), perspective camera,
#                mirrored right vector
#
# The exporter writes no .ini; the file starts with a "+W320 +H240"
# comment (the view size).
# Debian 12's python3-paraview replaces python3-vtk9 (which the vtk and
# mayavi scripts need): install it for this script only.
# Usage: scenes/exporters/paraview/generate.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
cat > /tmp/pv-generate.$$.py <<'PY'
from paraview.simple import *
v = GetActiveViewOrCreate('RenderView')
v.ViewSize = [320, 240]
v.OrientationAxesVisibility = 0
s = Sphere(ThetaResolution=24, PhiResolution=16, Radius=1.0, Center=[-1.5, 0, 0])
d = Show(s, v)
d.DiffuseColor = [0.9, 0.3, 0.2]
c = Cone(Center=[1.5, 0, 0], Resolution=16, Height=2.0, Radius=0.8)
d = Show(c, v)
d.DiffuseColor = [0.2, 0.5, 0.9]
d.Opacity = 0.6
w = Wavelet(WholeExtent=[-6, 6, -6, 6, -6, 6])
k = Contour(Input=w, ContourBy=['POINTS', 'RTData'], Isosurfaces=[150.0])
t = Transform(Input=k)
t.Transform.Scale = [0.12, 0.12, 0.12]
t.Transform.Translate = [0, 0, -1.5]
d = Show(t, v)
ColorBy(d, ('POINTS', 'RTData'))
d.RescaleTransferFunctionToDataRange(True)
v.CameraPosition = [0.5, 2.0, 8.0]
v.CameraFocalPoint = [0, 0, -0.5]
v.CameraViewUp = [0, 1, 0]
Render(v)
ExportView('shapes.pov', view=v)
PY
# pvbatch aborts with "bad X server connection" under xvfb-run's default
# server options; with GLX and RENDER given explicitly it runs.  Up to three
# tries (a loaded machine).
for try in 1 2 3; do
    timeout 600 xvfb-run -a -s "-screen 0 1024x768x24 +extension GLX +render -noreset" pvbatch3.11 /tmp/pv-generate.$$.py \
        && break
done
rm -f /tmp/pv-generate.$$.py
