// pattern_agate_turb.pov — agate with its built-in turbulence: the default
// (agate_turb 1) with the built-in map on a box, agate_turb 0.5 with a
// colour map on a sphere, as textures.inc's agate textures use it; a plain
// sphere and a floor that must stay exact.  The turbulence is POV-Ray's,
// measured (src/render/noise.c).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -8> look_at <0, 1, 0> angle 60 }
light_source { <-4, 10, -6> color rgb 1 }
background { rgb <0.1, 0.1, 0.2> }
plane { y, -1 pigment { rgb <0.4, 0.5, 0.4> } }
box { <0.5, 1.2, 0>, <3, 3, 1> pigment { agate scale 1.5 } finish { ambient 0.6 diffuse 0.4 } }
sphere { <-1.2, 1.2, 0>, 1.3
  pigment { agate agate_turb 0.5
            color_map { [0 rgb <0.3, 0.3, 0.6>] [0.5 rgb <0.7, 0.6, 0.9>] [1 rgb <0.1, 0.1, 0.3>] }
            scale 0.8 } }
sphere { <2, 0.5, -1>, 0.8 pigment { rgb <0.9, 0.4, 0.2> } }
