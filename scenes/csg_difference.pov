// csg_difference.pov — difference: a box with a spherical bite and a hole
// drilled through (the cut surfaces take the cutters' textures), a sphere
// minus two others, an open cylinder subtracted (inside = the solid), and
// a difference of a difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
difference {
  box { -0.8, 0.8 pigment { color rgb <1, 0.3, 0.2> } }
  sphere { <0.8, 0.8, -0.8>, 0.7 pigment { color rgb <0.9, 0.9, 0.2> } }
  cylinder { <0, 0, -1>, <0, 0, 1>, 0.35 pigment { color rgb <0.3, 0.5, 1> } }
  rotate <0, 25, 0> translate <-2, 0, 0>
}
difference {
  sphere { 0, 1 }
  sphere { <0, 0.6, -0.6>, 0.6 }
  sphere { <0.7, 0, -0.4>, 0.4 }
  pigment { color rgb <0.3, 0.9, 0.3> } finish { phong 0.5 }
  translate <0.4, 0, 0.3>
}
difference {
  box { <-0.5, -1, -0.5>, <0.5, 0.4, 0.5> }
  cylinder { <0, 0, -1>, <0, 0, 1>, 0.3 open }
  pigment { color rgb <0.8, 0.3, 0.8> }
  rotate <0, -30, 0> translate <2.4, 0, -0.6>
}
difference {
  difference { cylinder { <0, -1, 0>, <0, 0, 0>, 0.5 } cylinder { <0, -2, 0>, <0, 1, 0>, 0.35 } }
  box { <-1, -0.7, -1>, <0, 1, 0> }
  pigment { color rgb <0.3, 0.9, 0.9> }
  translate <2.6, 0, 1.8>
}
