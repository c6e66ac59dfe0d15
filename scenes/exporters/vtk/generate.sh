#!/bin/sh
# generate.sh — exporter scenes stage: write VTK's POV-Ray output
# (vtkPOVExporter, Debian's python3-vtk9 9.1.0, an off-screen render window
# under xvfb-run).
#
#   iso.pov      three isosurfaces of a quadric sampled on a 24^3 grid
#                (vtkSampleFunction + vtkContourFilter), coloured by scalar:
#                one mesh2 with a per-vertex texture_list
#   actors.pov   a half-transparent sphere, a shiny cone, a cube with a
#                per-actor colour and an orthographic (parallel projection)
#                camera, two extra lights (a positional spot light and a
#                coloured one)
#
# vtkPOVExporter writes no .ini; the file starts with a "+W320 +H240"
# comment (the window size).
# Usage: scenes/exporters/vtk/generate.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
timeout 600 xvfb-run -a /usr/bin/python3 - <<'PY'
import vtk

def export(ren, name):
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    win.SetSize(320, 240)
    win.Render()
    e = vtk.vtkPOVExporter()
    e.SetRenderWindow(win)
    e.SetFileName(name)
    e.Write()

# Isosurfaces coloured by the sampled value.
q = vtk.vtkQuadric()
q.SetCoefficients(.5, 1, .2, 0, .1, 0, 0, .2, 0, 0)
s = vtk.vtkSampleFunction()
s.SetImplicitFunction(q)
s.SetSampleDimensions(24, 24, 24)
c = vtk.vtkContourFilter()
c.SetInputConnection(s.GetOutputPort())
c.GenerateValues(3, 0.0, 1.2)
m = vtk.vtkPolyDataMapper()
m.SetInputConnection(c.GetOutputPort())
m.SetScalarRange(0.0, 1.2)
a = vtk.vtkActor()
a.SetMapper(m)
ren = vtk.vtkRenderer()
ren.AddActor(a)
ren.SetBackground(0.1, 0.2, 0.4)
ren.ResetCamera()
ren.GetActiveCamera().Azimuth(30)
ren.GetActiveCamera().Elevation(20)
export(ren, 'iso.pov')

# Actors with different properties.
ren = vtk.vtkRenderer()
ren.SetBackground(1.0, 1.0, 1.0)

def actor(source, colour, pos, **props):
    m = vtk.vtkPolyDataMapper()
    m.SetInputConnection(source.GetOutputPort())
    a = vtk.vtkActor()
    a.SetMapper(m)
    a.SetPosition(*pos)
    p = a.GetProperty()
    p.SetColor(*colour)
    for k, v in props.items():
        getattr(p, 'Set' + k)(v)
    ren.AddActor(a)
    return a

sph = vtk.vtkSphereSource()
sph.SetThetaResolution(32)
sph.SetPhiResolution(16)
actor(sph, (0.9, 0.2, 0.2), (0, 0, 0), Opacity=0.5)
cone = vtk.vtkConeSource()
cone.SetResolution(24)
actor(cone, (0.2, 0.8, 0.3), (1.3, 0, 0), Specular=0.8, SpecularPower=40,
      Ambient=0.1)
cube = vtk.vtkCubeSource()
cube.SetXLength(0.8); cube.SetYLength(0.8); cube.SetZLength(0.8)
cb = actor(cube, (0.3, 0.4, 0.9), (-1.3, 0, 0), Diffuse=0.7)
cb.RotateX(30); cb.RotateY(20); cb.SetScale(1.0, 1.5, 1.0)
spot = vtk.vtkLight()
spot.SetPositional(1)
spot.SetPosition(0, 4, 3)
spot.SetFocalPoint(0, 0, 0)
spot.SetConeAngle(25)
spot.SetColor(1.0, 1.0, 0.8)
ren.AddLight(spot)
blue = vtk.vtkLight()
blue.SetPosition(-3, -1, 2)
blue.SetColor(0.3, 0.3, 1.0)
blue.SetIntensity(0.6)
ren.AddLight(blue)
ren.ResetCamera()
cam = ren.GetActiveCamera()
cam.Elevation(25)
cam.ParallelProjectionOn()
ren.ResetCamera()
export(ren, 'actors.pov')
PY
