#!/bin/sh
# generate.sh — exporter scenes stage: write FreeCAD's POV-Ray output (the
# Raytracing workbench, Debian's freecad 0.20.2) for three parts: the
# bracket of FreeCAD's own RaytracingExample.py (a box with a cylinder and
# two boxes cut away), a sphere and a torus, seen in the isometric view
# (perspective camera, as povViewCamera() writes a perspective camera).
#
# The GUI runs under xvfb-run (povViewCamera() reads the 3D view); a
# RayProject with a template gets one RayFeature per part (the sphere 50 %
# transparent) and FreeCAD writes the project file, which is copied here:
#
#   std.pov        template ProjectStd.pov: #version 3.6, sky_sphere,
#                  ground plane, one point light at cam_location +
#                  cam_angle * 100, the parts as mesh2s in unions
#   radiosity.pov  template RadiosityNormal.pov: radiosity (rad_def.inc's
#                  Rad_Settings), #default finish, crand, a jittered
#                  adaptive area light
#
# Usage: scenes/exporters/freecad/generate.sh   (needs freecad, xvfb)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/povtrace-freecad.XXXXXX)
trap 'rm -rf "$work"' EXIT
cat > "$work/make.py" <<PY
import os, shutil, traceback
import FreeCAD, FreeCADGui, Part
import RaytracingGui
status = 1
try:
    doc = FreeCAD.newDocument('Parts')
    shape = Part.makeBox(100, 100, 100).cut(Part.makeCylinder(80, 100)).cut(
        Part.makeBox(90, 40, 100)).cut(Part.makeBox(20, 85, 100))
    a = doc.addObject('Part::Feature', 'Bracket')
    a.Shape = shape
    b = doc.addObject('Part::Sphere', 'Ball')
    b.Radius = 30
    b.Placement.Base = FreeCAD.Vector(-60, 50, 30)
    c = doc.addObject('Part::Torus', 'Ring')
    c.Radius1 = 40
    c.Radius2 = 8
    c.Placement.Base = FreeCAD.Vector(50, -60, 10)
    doc.recompute()
    view = FreeCADGui.ActiveDocument.ActiveView
    view.setCameraType("Perspective")
    view.viewIsometric()
    view.fitAll()
    templates = '/usr/share/freecad/Mod/Raytracing/Templates/'
    for name, template in (('std', 'ProjectStd.pov'),
                           ('radiosity', 'RadiosityNormal.pov')):
        proj = doc.addObject('Raytracing::RayProject', name)
        proj.Template = templates + template
        proj.Camera = RaytracingGui.povViewCamera()
        for obj, col, tr in ((a, (0.8, 0.6, 0.2), 0), (b, (0.2, 0.4, 0.9), 50),
                             (c, (0.9, 0.2, 0.2), 0)):
            f = doc.addObject('Raytracing::RayFeature', name + obj.Name)
            f.Source = obj
            f.Color = col
            f.Transparency = tr
            proj.addObject(f)
        doc.recompute()
        shutil.copy(proj.PageResult, '$work/' + name + '.pov')
    status = 0
except Exception:
    with open('$work/error.txt', 'w') as fd:
        fd.write(traceback.format_exc())
os._exit(status)
PY
QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox HOME="$work/home" \
    timeout 600 xvfb-run -a -s '-screen 0 1280x1024x24' freecad "$work/make.py" \
    >"$work/freecad.log" 2>&1 || true
if [ ! -s "$work/std.pov" ] || [ ! -s "$work/radiosity.pov" ]; then
    cat "$work/error.txt" "$work/freecad.log" 2>/dev/null | tail -n 20
    exit 1
fi
for n in std radiosity; do
    cp "$work/$n.pov" "$here/$n.pov"
    chmod 644 "$here/$n.pov"
done
