// gamma_assumed22.pov — isolates a non-linear working space: a #version 3.7
// scene with assumed_gamma 2.2 (colours and lighting are then computed on
// gamma-encoded values): the grey ramp and lit sphere of gamma_default.pov.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 0, -10> look_at <0, 0, 0> }
light_source { <-5, 5, -10> color rgb 1 }
#declare F = finish { ambient 1 diffuse 0 }
box { <-4.5, 1, 0>, <-3.5, 3, 1> pigment { color rgb 0.1 } finish { F } }
box { <-3.5, 1, 0>, <-2.5, 3, 1> pigment { color rgb 0.2 } finish { F } }
box { <-2.5, 1, 0>, <-1.5, 3, 1> pigment { color rgb 0.3 } finish { F } }
box { <-1.5, 1, 0>, <-0.5, 3, 1> pigment { color rgb 0.4 } finish { F } }
box { <-0.5, 1, 0>, < 0.5, 3, 1> pigment { color rgb 0.5 } finish { F } }
box { < 0.5, 1, 0>, < 1.5, 3, 1> pigment { color rgb 0.6 } finish { F } }
box { < 1.5, 1, 0>, < 2.5, 3, 1> pigment { color rgb 0.7 } finish { F } }
box { < 2.5, 1, 0>, < 3.5, 3, 1> pigment { color rgb 0.8 } finish { F } }
box { < 3.5, 1, 0>, < 4.5, 3, 1> pigment { color rgb 0.9 } finish { F } }
sphere { <0, -1.5, 0>, 1.6 pigment { color rgb <0.8, 0.5, 0.3> } }
