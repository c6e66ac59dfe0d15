// ambient.pov — isolates ambient: finish ambient 0, 0.3, 1 and a coloured
// ambient, under a coloured global ambient_light; no light source at all.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.8, 0.9, 1.2> }
camera { location <0, 0, -10> look_at <0, 0, 0> }
#declare P = pigment { color rgb <0.9, 0.6, 0.4> }
sphere { <-3, 0, 0>, 0.9 pigment { P } finish { ambient 0 } }
sphere { <-1, 0, 0>, 0.9 pigment { P } finish { ambient 0.3 } }
sphere { < 1, 0, 0>, 0.9 pigment { P } finish { ambient 1 } }
sphere { < 3, 0, 0>, 0.9 pigment { P } finish { ambient rgb <0.2, 0.7, 0.4> } }
box { <-4, -2.6, 1>, <4, -1.4, 2> pigment { color rgb 1 } }
