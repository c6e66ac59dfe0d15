// max_trace_level.pov — isolates the recursion limit: two facing mirrors with
// a red ball between them; max_trace_level 6 limits the visible repeats.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0.6, 1.8, -3.2> look_at <0, 1.1, 3> angle 70 }
light_source { <0, 4, -1> color rgb 1 }
plane { y, 0 pigment { color rgb <0.5, 0.5, 0.45> } }
box { <-3, 0, 3>, <3, 3, 3.1> pigment { color rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.92 } }
box { <-3, 0, -3.6>, <3, 3, -3.5> pigment { color rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.92 } }
sphere { <0.4, 0.9, 0.8>, 0.5 pigment { color rgb <1, 0.15, 0.1> } }
