// conserve_energy.pov — isolates finish { conserve_energy }: what an
// object filters and transmits is scaled by what its reflection leaves
// over (1 - reflection), at each surface a ray crosses, with constant and
// variable (min, max with falloff) reflection.  (Not here: fresnel
// reflection with conserve_energy on a glass sphere is 3.2 % of pixels
// off POV-Ray, though flat slabs seen head on and at 30 and 60 degrees
// match it exactly; see src/render/trace.c.)
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> angle 45 }
light_source { <-4, 8, -6>, rgb 1 }
plane { y, 0 pigment { checker rgb <0.9, 0.8, 0.6>, rgb <0.3, 0.4, 0.6> } }
plane { z, 5 pigment { gradient x color_map { [0 rgb <1, 0.3, 0.2>] [1 rgb <0.2, 0.5, 1>] } scale 3 } }
sphere { <-1.2, 0.8, 0>, 0.8 pigment { rgbt <1, 1, 1, 0.9> }
         finish { ambient 0 diffuse 0.1 reflection 0.4 conserve_energy } }
sphere { <1.2, 0.8, 0>, 0.8 pigment { rgbf <0.6, 1, 0.7, 0.9> }
         finish { ambient 0 diffuse 0.1 reflection { 0.05, 0.8 falloff 2 } conserve_energy }
         interior { ior 1.4 } }
