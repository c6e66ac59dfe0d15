// camera_ortho_angle.pov — isolates `angle` on an orthographic camera (as
// VTK's exporter writes it): the image area is the one the perspective
// camera of that angle has at the look_at distance, so right and up are
// scaled to the width 2 d tan(angle/2); a mirrored right as VTK gives it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  orthographic
  location <0.3, 3, 7>
  sky <0, 1, 0>
  right <-1, 0, 0>
  angle 30
  look_at <0.3, 0, 0>
}
light_source { <5, 10, 8> color rgb 1 }
background { color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 0.8 pigment { color rgb <1, 0.2, 0.2> } }
box { <-2.6, -0.6, -0.6>, <-1.6, 0.6, 0.6> pigment { color rgb <0.2, 0.3, 1> } }
cone { <1.5, 0, 0>, 0.6, <2.8, 0, 0>, 0 pigment { color rgb <0.2, 0.8, 0.2> } }
