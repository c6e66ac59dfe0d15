// pattern_shapes.pov — isolates the patterns that are exact functions of
// position: marble, wood, onion, radial (with frequency), leopard and
// spiral1, each through a colour map, with their default wave shapes and
// one ramp_wave override.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 0.8, 0> angle 48 }
light_source { <-5, 12, -9> color rgb 1 }
#declare Bands = color_map { [0 rgb <0.9, 0.85, 0.7>] [0.6 rgb <0.5, 0.3, 0.1>] [1 rgb <0.2, 0.1, 0.05>] }
plane { y, 0 pigment { radial frequency 12 color_map { [0.5 rgb 0.9] [0.5 rgb <0.3, 0.4, 0.6>] } } }
sphere { <-3.2, 1, 1.5>, 1 pigment { marble color_map { Bands } scale 0.5 } }
sphere { <-1.1, 1, 1.5>, 1 pigment { wood color_map { Bands } scale 0.3 rotate x * 70 } }
sphere { <1.1, 1, 1.5>, 1 pigment { onion color_map { Bands } scale 0.4 } }
sphere { <3.2, 1, 1.5>, 1 pigment { leopard color_map { [0 rgb <1, 0.8, 0.2>] [0.5 rgb 0.05] } scale 0.15 } }
box { <-3.9, 0, -2.5>, <-1.1, 2.2, -1.5>
  pigment { spiral1 3 color_map { [0 rgb <0.1, 0.2, 0.8>] [1 rgb <1, 1, 0.3>] } scale 0.5 translate <-2.5, 1.1, 0> } }
box { <1.1, 0, -2.5>, <3.9, 2.2, -1.5>
  pigment { spiral1 2 ramp_wave color_map { [0 rgb <0.8, 0.1, 0.2>] [1 rgb <0.2, 1, 0.8>] } scale 0.4 translate <2.5, 1.1, 0> } }
box { <-0.8, 0, -2.5>, <0.8, 2.2, -1.5>
  pigment { marble ramp_wave frequency 3 color_map { Bands } rotate z * 60 } }
