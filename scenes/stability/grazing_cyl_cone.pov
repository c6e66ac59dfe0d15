// grazing_cyl_cone.pov — stability: long cylinders and cones seen along
// their surfaces (rays nearly tangent to the wall over a long distance),
// an open cylinder seen end-on through its length, and a cone apex.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.3, -8> look_at <0, 0.3, 0> angle 40 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <4, 2, -8> color rgb 0.4 }
plane { y, -1.5 pigment { checker color rgb 0.8, color rgb 0.3 } }
// a long cylinder whose wall contains the camera's line of sight
cylinder { <-1, 0.3, -4>, <-1, 0.3, 40>, 0.7 pigment { color rgb <1, 0.4, 0.2> } }
// an open tube seen end-on
cylinder { <1.4, 0.6, -2>, <1.4, 0.6, 30>, 0.6 open pigment { color rgb <0.3, 0.9, 0.4> } }
// a long thin cone pointing at the camera, and one lying along the view
cone { <0.2, -0.8, 30>, 0.8, <0.2, -0.8, -3>, 0 pigment { color rgb <0.4, 0.6, 1> } }
cone { <-2.5, -1.5, -3>, 0.5, <-2.5, -1.5, 40>, 0.02 pigment { color rgb <0.9, 0.9, 0.3> } }
