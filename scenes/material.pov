// material.pov — material blocks: textures.inc's M_Glass (its Glass
// texture and Glass_Interior, ior 1.5) on a sphere, a material declared
// here with a gradient texture moved by a transform in the material, a
// material made from another one with its interior replaced, and a
// checker floor seen through the glass.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "textures.inc"
camera { location <0, 2, -7> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 10, -6> color rgb 1 }
background { rgb <0.1, 0.1, 0.2> }
plane { y, 0 pigment { checker rgb <0.8, 0.7, 0.5> rgb <0.2, 0.3, 0.4> } }
sphere { <-1.6, 1, 0>, 0.9 material { M_Glass } }
#declare M1 = material {
  texture { pigment { gradient y color_map { [0 rgb <0.9, 0.2, 0.1>] [1 rgb <0.1, 0.3, 0.9>] } } }
  interior { ior 1.3 }
  translate 0.4 * y
}
sphere { <0.4, 1, 0>, 0.8 material { M1 } }
#declare M2 = material { M1 interior { ior 1.0 } }
sphere { <2.2, 0.7, -0.5>, 0.7 material { M2 } }
