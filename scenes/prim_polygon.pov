// prim_polygon.pov — polygons: a concave 2-D one, one with a hole (two
// sub-polygons), overlapping sub-polygons (even-odd fill), an unclosed
// point list, a 3-D tilted one, and a non-coplanar one (never drawn).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
polygon { 7, <0, 0>, <1.5, 0>, <1.5, 1.5>, <0.75, 0.6>, <0, 1.5>, <0, 0.2>, <0, 0>
  pigment { color rgb <1, 0.3, 0.2> } translate <-3.2, -0.5, 0> }
polygon { 10, <0, 0>, <1.6, 0>, <1.6, 1.6>, <0, 1.6>, <0, 0>,
  <0.4, 0.4>, <1.2, 0.4>, <1.2, 1.2>, <0.4, 1.2>, <0.4, 0.4>
  pigment { color rgb <0.3, 0.9, 0.3> } rotate <0, -20, 0> translate <-1.3, -0.4, 0.5> }
polygon { 8, <0, 0>, <1.2, 0>, <1.2, 1.2>, <0, 0>, <0.6, 0.3>, <1.8, 0.3>, <1.8, 1.5>, <0.6, 0.3>
  pigment { color rgb <0.9, 0.9, 0.2> } translate <0.6, -0.3, 0> }
polygon { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1>
  pigment { color rgb <0.8, 0.3, 0.8> } translate <2.3, 0.9, 0> }
polygon { 5, <2, -1, -1>, <3.2, -1, -1.5>, <3.4, 0, -2>, <2.9, -0.1, -1.75>, <2, -1, -1>
  pigment { color rgb <0.3, 0.5, 1> } }
// not coplanar (the fourth point is 1e-3 off the plane): POV-Ray drops it
polygon { 4, <-3, -0.9, -1.5>, <-2, -0.9, -1.5>, <-2, -0.4, -1.5>, <-3, -0.4, -1.499>
  pigment { color rgb 1 } }
