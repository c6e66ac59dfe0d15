// csg_clipped_by.pov — clipped_by: a sphere clipped by a plane (open: the
// inside shows), a box clipped by a sphere and transformed after the clip
// (the clip moves with it), clipped_by { bounded_by }, bounded_by alone
// (no visible effect when it encloses the object) and a clipped union.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
sphere { 0, 1 clipped_by { plane { <0.3, 1, -0.5>, 0.3 } }
  pigment { color rgb <1, 0.3, 0.2> } translate <-2.2, 0, 0> }
box { -0.8, 0.8 clipped_by { sphere { 0, 1 } } pigment { color rgb <0.3, 0.9, 0.3> }
  rotate <0, 30, 20> translate <0, 0.1, 0.6> }
cylinder { <0, -1, 0>, <0, 1, 0>, 0.6
  bounded_by { box { <-0.7, -1, -0.7>, <0.7, 0.4, 0.7> } }
  clipped_by { bounded_by }
  pigment { color rgb <0.9, 0.9, 0.2> } translate <2.2, 0, 0> }
torus { 0.6, 0.25 bounded_by { sphere { 0, 0.9 } }
  pigment { color rgb <0.3, 0.5, 1> } translate <-1, -0.7, -2> }
union { sphere { <-0.3, 0, 0>, 0.5 } sphere { <0.3, 0, 0>, 0.5 }
  clipped_by { box { <-1, -1, -1>, <1, 0.2, 1> } }
  pigment { color rgb <0.8, 0.3, 0.8> } translate <1.3, -0.5, -2> }
