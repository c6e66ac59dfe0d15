// refraction_tir_reflection.pov — isolates total internal reflection on a
// surface that also has a finish `reflection`: a glass block with
// reflection 0.3 seen from above; rays that enter its top and front faces
// meet the bottom and side faces beyond the critical angle.  POV-Ray 3.7
// then adds only the mirrored (TIR) ray, not the finish's reflection on top
// of it (adding both made 20 % of these pixels too bright).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 1.5, -6> look_at <0, 0, 0> angle 35 }
light_source { <-4, 8, -6>, rgb 1 }
plane { y, -2 pigment { checker rgb <0.9, 0.2, 0.2>, rgb <0.1, 0.1, 0.6> } }
plane { z, 6 pigment { gradient x color_map { [0 rgb <0, 1, 0>] [1 rgb <1, 1, 0>] } scale 3 } }
box { -1, 1 rotate <0, 30, 0>
  pigment { rgbf <0.95, 0.98, 1, 0.9> }
  finish { reflection 0.3 }
  interior { ior 1.5 } }
// Two overlapping spheres, glass and mirror: rays reflected by the mirror
// inside the glass run round the glass by TIR (bench/scenes/glass_deep.pov).
sphere { <-2.4, -1.0, -1>, 0.8 pigment { rgbf <0.95, 0.98, 1, 0.9> } finish { reflection 0.1 } interior { ior 1.5 } }
sphere { <-1.6, -1.0, -1>, 0.8 pigment { rgb <0.8, 0.7, 0.5> } finish { reflection 0.85 } }
