// colors_inc.pov — isolates #include "colors.inc": a row of spheres in named
// colours, the floor in another, and one colour built by arithmetic on names.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
camera { location <0, 2, -8> look_at <0, 0.8, 0> }
light_source { <-4, 8, -8> color White }
plane { y, 0 pigment { color LightGray } }
sphere { <-3.6, 0.6, 0>, 0.6 pigment { color Red } }
sphere { <-2.4, 0.6, 0>, 0.6 pigment { color Orange } }
sphere { <-1.2, 0.6, 0>, 0.6 pigment { color Yellow } }
sphere { < 0.0, 0.6, 0>, 0.6 pigment { color ForestGreen } }
sphere { < 1.2, 0.6, 0>, 0.6 pigment { color SkyBlue } }
sphere { < 2.4, 0.6, 0>, 0.6 pigment { color MediumOrchid } }
sphere { < 3.6, 0.6, 0>, 0.6 pigment { color Firebrick } }
box { <-1.5, 1.6, 1>, <1.5, 2.6, 1.5> pigment { color (Gold + SteelBlue) * 0.5 } }
