// no_shadow.pov — isolates no_shadow: two identical spheres over a floor, the
// right one marked no_shadow (it is lit but casts no shadow).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <2, 8, -3> color rgb 1 }
plane { y, 0 pigment { color rgb <0.9, 0.9, 0.8> } }
sphere { <-1.5, 1.2, 0>, 0.8 pigment { color rgb <0.2, 0.5, 0.9> } }
sphere { <1.5, 1.2, 0>, 0.8 pigment { color rgb <0.2, 0.5, 0.9> } no_shadow }
