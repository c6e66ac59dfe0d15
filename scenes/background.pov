// background.pov — isolates the background colour: seen directly, through a
// transmitting sphere and in a mirror.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.25, 0.45, 0.7> }
camera { location <0, 0, -10> look_at <0, 0, 0> }
light_source { <-5, 5, -10> color rgb 1 }
sphere { <-2, 0, 0>, 1.5 pigment { color rgbt <1, 0.5, 0.2, 0.6> } }
sphere { <2, 0, 0>, 1.5 pigment { color rgb 0 } finish { ambient 0 diffuse 0 reflection 0.7 } }
