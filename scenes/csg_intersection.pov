// csg_intersection.pov — intersection: a lens of two spheres, a rounded box
// (box and sphere, each surface keeping its child's texture), a half-space
// cut by a plane, and an intersection with an inverse child.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
intersection {
  sphere { <0, 0, -0.5>, 1 }
  sphere { <0, 0, 0.5>, 1 pigment { color rgb <0.3, 0.9, 0.3> } }
  pigment { color rgb <1, 0.3, 0.2> }
  rotate <0, 50, 0> translate <-2.3, 0.3, 0>
}
intersection {
  box { -0.7, 0.7 pigment { color rgb <0.9, 0.9, 0.2> } }
  sphere { 0, 0.95 pigment { color rgb <0.3, 0.5, 1> } }
  rotate <20, 35, 0> translate <-0.2, 0.1, 0.5>
}
intersection {
  sphere { 0, 0.9 }
  plane { <1, 1, -1>, 0.2 }
  pigment { color rgb <0.8, 0.3, 0.8> } finish { phong 0.6 }
  translate <1.8, 0, -0.4>
}
intersection {
  cylinder { <0, -1, 0>, <0, 0.6, 0>, 0.6 }
  sphere { <0, 0.6, 0>, 0.45 inverse }
  pigment { color rgb <0.3, 0.9, 0.9> }
  translate <2.8, 0, 1.8>
}
