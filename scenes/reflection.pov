// reflection.pov — isolates reflection: a grey mirror ball (reflection 0.8),
// a coloured reflection (reflection rgb <...>) and a half-reflective floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { color rgb <0.4, 0.4, 0.4> } finish { reflection 0.4 } }
sphere { <-1.3, 1, 0>, 1 pigment { color rgb 0.1 } finish { ambient 0 diffuse 0.2 reflection 0.8 } }
sphere { <1.3, 1, 0>, 1 pigment { color rgb 0.1 } finish { ambient 0 diffuse 0.2 reflection rgb <0.9, 0.5, 0.1> } }
box { <-3, 0, 2.5>, <3, 2.5, 3> pigment { color rgb <0.9, 0.9, 0.2> } }
sphere { <0, 0.4, -2.2>, 0.4 pigment { color rgb <0.1, 0.8, 0.2> } }
