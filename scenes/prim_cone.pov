// prim_cone.pov — cones: a pointed cone (cap radius 0), a frustum, an open
// frustum seen from inside, a pointed cone with the zero radius at the base,
// and a transformed one.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
cone { <-2.6, -1, 0>, 0.8, <-2.6, 1.3, 0>, 0 pigment { color rgb <1, 0.4, 0.1> } finish { phong 0.5 } }
cone { <-1, -1, 0.8>, 0.7, <-1, 0.6, 0.8>, 0.3 pigment { color rgb <0.2, 0.8, 0.3> } }
cone { <0.6, -0.2, -1>, 0.2, <0.9, 1.2, 0.4>, 0.6 open pigment { color rgb <0.9, 0.9, 0.3> } }
cone { <2.4, -1, 1>, 0, <2.4, 1, 1>, 0.7 pigment { color rgb <0.3, 0.5, 1> } }
cone { 0, 0.5, y, 0.1 scale <1, 1.5, 1> rotate <30, 0, 40> translate <1.6, -0.6, -2> pigment { color rgb <0.8, 0.3, 0.8> } }
