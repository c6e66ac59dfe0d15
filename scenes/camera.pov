// camera.pov — isolates the perspective camera: a non-default angle, a
// non-square `right` (wider than the image aspect, so shapes are squeezed),
// a tilted sky vector, all aimed with look_at.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <3, 4, -7>
  sky <0.2, 1, 0>
  up y
  right 2.0*x
  angle 48
  look_at <0, 0.8, 0>
}
light_source { <5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb <0.5, 0.55, 0.6> } }
sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0.6, 0.1> } }
box { <-3.2, 0, 1>, <-2.2, 2.5, 2> pigment { color rgb <0.3, 0.3, 0.9> } }
box { <2.2, 0, 1>, <3.2, 1.5, 2> pigment { color rgb <0.3, 0.9, 0.3> } }
