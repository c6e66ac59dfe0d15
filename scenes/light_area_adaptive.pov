// light_area_adaptive.pov — isolates adaptive area-light sampling: corners
// first, blocks split below the adaptive level or where neighbouring corners
// differ by more than 0.1 (sum over r, g, b): adaptive 0 on a 9x9 grid,
// adaptive 1 on 5x5, adaptive 2 on a 6x4 grid, and a dim light (rgb 0.03,
// whose corners never differ by 0.1) that adaptive 0 never splits; with a
// spotlight cone and fading taken at the light's centre.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -8> look_at <0, 0.5, 0> }
light_source { <-3, 7, -2> color rgb <0.8, 0.7, 0.6> area_light <3, 0, 0>, <0, 0, 3>, 9, 9
  adaptive 0 }
light_source { <3, 6, -3> color rgb <0.4, 0.6, 0.9> area_light <2, 0, 0>, <0, 2, 0>, 5, 5
  adaptive 1 spotlight radius 20 falloff 40 point_at <0, 0, 0> fade_distance 6 fade_power 2 }
light_source { <0, 5, 4> color rgb <0.5, 0.2, 0.2> area_light <4, 0, 0>, <0, 0, 2>, 6, 4
  adaptive 2 }
light_source { <0, 8, -6> color rgb 0.03 area_light <4, 0, 0>, <0, 0, 4>, 9, 9 adaptive 0 }
plane { y, 0 pigment { color rgb 1 } finish { ambient 0 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb 1 } finish { ambient 0 phong 0.5 } }
box { <0.8, 0, -0.5>, <2.2, 1.5, 1> pigment { color rgb 1 } finish { ambient 0 } }
