// csg_merge.pov — merge against union with transparent children: the
// union shows the internal surfaces of the overlap, the merge does not.
// Glass (ior) and plain transmitting variants.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2.5, -7> look_at <0, 0.4, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.2 } }
plane { z, 4 pigment { checker color rgb <0.9, 0.4, 0.2>, color rgb <0.2, 0.3, 0.8> } }
#declare Pair = union { sphere { <-0.45, 0, 0>, 0.8 } sphere { <0.45, 0, 0>, 0.8 } }
union { sphere { <-0.45, 0, 0>, 0.8 } sphere { <0.45, 0, 0>, 0.8 }
  pigment { color rgbt <0.9, 1, 0.9, 0.6> } finish { phong 0.5 } translate <-1.6, 1, 0> }
merge { sphere { <-0.45, 0, 0>, 0.8 } sphere { <0.45, 0, 0>, 0.8 }
  pigment { color rgbt <0.9, 1, 0.9, 0.6> } finish { phong 0.5 } translate <1.6, 1, 0> }
union { box { -0.6, 0.6 } cylinder { <0, -0.9, 0>, <0, 0.9, 0>, 0.4 }
  pigment { color rgbf <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0.1 } interior { ior 1.3 }
  translate <-1.6, -0.3, -1.5> }
merge { box { -0.6, 0.6 } cylinder { <0, -0.9, 0>, <0, 0.9, 0>, 0.4 }
  pigment { color rgbf <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0.1 } interior { ior 1.3 }
  translate <1.6, -0.3, -1.5> }
