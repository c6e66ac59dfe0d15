// prim_disc.pov — discs: plain, with a hole, tilted, and scaled into an ellipse.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
disc { <-2.3, 0.4, 0>, <0, 0, -1>, 0.9 pigment { color rgb <1, 0.3, 0.2> } }
disc { <0, 0.5, 0.5>, <0.3, 1, -0.6>, 1, 0.4 pigment { color rgb <0.3, 0.9, 0.3> } finish { phong 0.5 } }
disc { <2.2, 0.5, 0>, <-1, 0.2, -1>, 0.8, 0.2 pigment { color rgb <0.9, 0.9, 0.2> } }
disc { 0, y, 0.5 scale <2, 1, 1> translate <1, -0.9, -2> pigment { color rgb <0.3, 0.5, 1> } }
