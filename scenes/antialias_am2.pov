// antialias_am2.pov — isolates adaptive antialiasing method 2 (rendered with
// +AM2 +A0.1 +R3): the thin bars, small spheres and checker of
// antialias.pov, ambient-only.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> }
#declare F = finish { ambient 1 diffuse 0 }
box { <-3.5, -2.5, 0>, <-3.43, 2.5, 0.1> pigment { color rgb 1 } finish { F } rotate <0, 0, 7> }
box { <-2.5, -2.5, 0>, <-2.35, 2.5, 0.1> pigment { color rgb 1 } finish { F } rotate <0, 0, 17> }
box { <-4, -0.02, 0>, <4, 0.02, 0.1> pigment { color rgb 1 } finish { F } rotate <0, 0, -3> }
box { <-4, 1.2, 0>, <4, 1.26, 0.1> pigment { color rgb <1, 0.2, 0.2> } finish { F } rotate <0, 0, 12> }
sphere { <2, -1, 0>, 0.9 pigment { color rgb <1, 1, 0.3> } finish { F } }
sphere { <0.8, -2, 0>, 0.12 pigment { color rgb 1 } finish { F } }
box { <0.5, 0.5, 0>, <2.5, 2.5, 0.1> pigment { checker color rgb 1, color rgb 0 scale 0.23 } finish { F } rotate <0, 0, 21> }
