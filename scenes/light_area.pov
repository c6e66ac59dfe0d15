// light_area.pov — isolates area lights sampled on their full grid (no
// adaptive): a 4x3 grid (sizes that are not 2^n+1, so the grid's halves
// do not share their middle row), a 5x1 linear light, float axes promoted
// to vectors (as LeoCAD writes them) and a rotated light (the transform
// turns the axes).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -8> look_at <0, 0.5, 0> }
light_source { <-2, 7, -2> color rgb <1, 0.9, 0.7> area_light <3, 0, 0>, <0, 0, 2>, 4, 3 }
light_source { <4, 5, -1> color rgb <0.4, 0.5, 0.8> area_light <0, 0, 4>, <0, 1, 0>, 5, 1 }
light_source { <0, 6, 4> color rgb 0.3 area_light 1, <1, 0, -1>, 3, 2 rotate 20*y }
plane { y, 0 pigment { color rgb 1 } finish { ambient 0 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb 1 } finish { ambient 0 } }
box { <0.8, 0, -0.5>, <2.2, 1.5, 1> pigment { color rgb 1 } finish { ambient 0 } }
