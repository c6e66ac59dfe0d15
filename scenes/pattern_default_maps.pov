// pattern_default_maps.pov — the maps patterns use when given none:
// marble (red, black, white), wood (two browns, a sharp step), radial
// (yellow, cyan, magenta), and the grey ramp of gradient, onion, leopard
// and spiral1.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -8> look_at <0, 0.5, 0> angle 55 }
light_source { <-4, 12, -8> color rgb 1 }
plane { y, 0 pigment { radial frequency 3 } }
sphere { <-3, 1, 1>, 1 pigment { marble scale 0.6 } }
sphere { <-1, 1, 1>, 1 pigment { wood scale 0.4 rotate x * 80 } }
sphere { <1, 1, 1>, 1 pigment { onion scale 0.5 } }
sphere { <3, 1, 1>, 1 pigment { leopard scale 0.2 } }
box { <-3, 0, -2.5>, <-1, 1.5, -2> pigment { gradient y scale 0.7 } }
box { <1, 0, -2.5>, <3, 1.5, -2> pigment { spiral1 4 scale 0.3 translate <2, 0.75, 0> } }
