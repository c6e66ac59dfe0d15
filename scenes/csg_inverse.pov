// csg_inverse.pov — inverse: an intersection with an inverse sphere (a
// bite), inverse on a whole difference used inside an intersection, and
// the camera inside an inverted sphere's complement seen from outside.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
intersection {
  box { -0.8, 0.8 }
  sphere { <0, 0.8, -0.8>, 0.8 inverse }
  pigment { color rgb <1, 0.3, 0.2> }
  rotate <0, 30, 0> translate <-2, 0, 0>
}
#declare Hole = difference { sphere { 0, 1.5 } sphere { 0, 0.6 } }
intersection {
  box { -0.9, 0.9 pigment { color rgb <0.3, 0.9, 0.3> } }
  object { Hole inverse }
  pigment { color rgb <0.9, 0.9, 0.2> }
  rotate <10, -20, 0> translate <0.5, 0, 0.3>
}
intersection {
  sphere { 0, 0.8 inverse }
  box { -0.75, 0.75 }
  pigment { color rgb <0.3, 0.5, 1> } finish { phong 0.5 }
  rotate <0, 45, 0> translate <2.5, 0, -0.5>
}
