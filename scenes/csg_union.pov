// csg_union.pov — union: overlapping spheres and a box (all surfaces kept,
// each child's own texture; the union's texture goes to the children that
// have none), a union of a plane-clipped pair, a transformed union, and a
// union with one no_shadow child (only that child casts no shadow).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
union {
  sphere { <-0.4, 0, 0>, 0.7 pigment { color rgb <1, 0.3, 0.2> } }
  sphere { <0.4, 0, 0>, 0.7 }
  box { <-0.3, -0.9, -0.3>, <0.3, 0.9, 0.3> }
  pigment { color rgb <0.3, 0.9, 0.3> }
  finish { phong 0.5 }
  translate <-2, 0.2, 0>
}
union {
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.4 }
  torus { 0.7, 0.2 }
  cone { <0, 1, 0>, 0.6, <0, 1.8, 0>, 0 pigment { color rgb <0.9, 0.9, 0.2> } }
  pigment { color rgb <0.3, 0.5, 1> }
  rotate <0, 0, -20> translate <0.6, -0.2, 0.5>
}
union {
  box { -0.5, 0.5 }
  sphere { <0, 0.5, 0>, 0.5 }
  pigment { color rgb <0.8, 0.3, 0.8> }
  scale <1, 1.5, 0.8> rotate <0, 30, 0> translate <2.4, -0.2, -0.5>
}
// no_shadow on one child of a union: only that child casts no shadow
union {
  sphere { <-0.35, 0, 0>, 0.3 no_shadow }
  sphere { <0.35, 0, 0>, 0.3 }
  pigment { color rgb <1, 0.6, 0.2> }
  translate <-0.6, -0.7, -2>
}
