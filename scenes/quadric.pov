// quadric.pov — isolates the quadric primitive: an ellipsoid with all
// cross terms (checks POV-Ray's coefficient order D=xy, E=xz, F=yz, G..I
// linear), a one-sheet hyperboloid clipped by a box, a paraboloid inside an
// intersection (the inside test), and shapes.inc's Cylinder_Y (a quadric
// from shapes_old.inc) cut to length, scaled and moved by transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
camera { location <0, 4, -10> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { color rgb 0.8 } }
quadric { <1, 2, 1.5>, <0.6, -0.4, 0.8>, <0.3, -0.2, 0.1>, -1
  pigment { color rgb <1, 0.4, 0.3> } finish { phong 0.6 } translate <-3, 0.5, 0> }
quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.3
  clipped_by { box { <-1.5, -1, -1.5>, <1.5, 1.5, 1.5> } }
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.4 } translate <0, 0, 1> }
intersection {
  quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 }
  plane { y, 2 }
  pigment { color rgb <0.4, 0.5, 1> } rotate -20*z translate <3, -0.5, 0>
}
object { Cylinder_Y clipped_by { plane { y, 1.2 } } clipped_by { plane { -y, 1 } }
  scale <0.5, 1, 0.5> translate <1.4, 0, -2.5> pigment { color rgb <1, 0.9, 0.3> } }
