// filtered_shadows.pov — isolates shadows through transparent objects: a
// filtering (rgbf) red sphere casts a red shadow, a transmitting (rgbt) blue
// box casts a lighter neutral shadow, an opaque sphere a black one.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -6> look_at <0, 0.5, 0> }
light_source { <1, 9, -2> color rgb 1 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <-1.8, 1.2, 0>, 0.8 pigment { color rgbf <1, 0.2, 0.1, 0.8> } }
box { <-0.5, 0.8, -0.5>, <0.5, 1.6, 0.5> pigment { color rgbt <0.2, 0.3, 1, 0.6> } }
sphere { <1.8, 1.2, 0>, 0.6 pigment { color rgbft <0.3, 1, 0.3, 0.5, 0.3> } }
sphere { <0, 0.3, -2>, 0.3 pigment { color rgb <0.8, 0.8, 0.8> } }
