// light_area_jitter.pov — isolates jittered area lights: a 5x5 jittered
// light with adaptive 1 (as ASE writes them) and a 10x10 jittered light with
// float axes and no adaptive (as LeoCAD writes them).  POV-Ray's jitter is
// random, povtrace's a fixed hash: see light_area_jitter.bound.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -8> look_at <0, 0.5, 0> }
light_source { <-3, 7, -2> color rgb <0.8, 0.7, 0.6> area_light <3, 0, 0>, <0, 0, 3>, 5, 5
  adaptive 1 jitter }
light_source { <3, 6, -3> color rgb <0.4, 0.5, 0.7> area_light 1.5, 1.5, 10, 10 jitter }
plane { y, 0 pigment { color rgb 1 } finish { ambient 0 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb 1 } finish { ambient 0 } }
box { <0.8, 0, -0.5>, <2.2, 1.5, 1> pigment { color rgb 1 } finish { ambient 0 } }
