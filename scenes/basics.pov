// basics.pov — isolates the three basic primitives: sphere, box and plane,
// plain pigments, default finish, one white point light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> }
light_source { <-4, 8, -6> color rgb <1, 1, 1> }
plane { y, 0 pigment { color rgb <0.6, 0.6, 0.6> } }
sphere { <-1.6, 1, 0.5>, 1 pigment { color rgb <0.9, 0.2, 0.2> } }
box { <0.3, 0, -0.4>, <2.1, 1.4, 1.2> pigment { color rgb <0.2, 0.4, 0.9> } }
sphere { <0.2, 0.35, -1.6>, 0.35 pigment { color rgb <0.2, 0.8, 0.3> } }
