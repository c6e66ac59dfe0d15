// showcase.pov — everything together: checker floor, mirror and glass balls,
// coloured lights with fading, phong and specular highlights, filtered
// shadows, transformed boxes and named colours; every primitive (cylinder,
// cone, torus, disc, polygon, triangle, smooth_triangle) and every CSG
// operation (union, intersection, difference, merge, inverse, clipped_by).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 ambient_light rgb 0.8 }
#include "colors.inc"
background { color rgb <0.05, 0.08, 0.15> }
camera { location <1.2, 3.2, -7.5> look_at <0, 0.9, 0.5> angle 55 }
light_source { <-5, 9, -6> color rgb <1, 0.95, 0.9> }
light_source { <5, 4, -3> color rgb <0.35, 0.45, 0.8> fade_distance 6 fade_power 2 }
light_source { <0, 6, -8> color rgb 0.15 shadowless }
plane { y, 0
  pigment { checker color rgb <0.85, 0.85, 0.8>, color rgb <0.12, 0.12, 0.15> scale 0.8 rotate <0, 20, 0> }
  finish { diffuse 0.8 reflection 0.12 } }
plane { z, 9 pigment { color rgb <0.2, 0.25, 0.35> } }
sphere { <-1.9, 1, 0.6>, 1
  pigment { color rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection rgb <0.9, 0.85, 0.7> phong 0.9 phong_size 120 } }
sphere { <0.35, 0.8, -0.6>, 0.8
  pigment { color rgbf <0.95, 1, 0.95, 0.92> } finish { ambient 0 diffuse 0.05 specular 0.8 roughness 0.005 reflection 0.05 }
  interior { ior 1.5 } }
difference {
  box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> }
  cylinder { <0, 0.6, -1>, <0, 0.6, 1>, 0.3 pigment { color Gold } }
  sphere { <0.6, 1.2, -0.6>, 0.35 }
  rotate <0, 35, 0> translate <2.2, 0, 1.2>
  pigment { color Firebrick } finish { specular 0.5 roughness 0.03 } }
box { <-0.3, -0.3, -0.3>, <0.3, 0.3, 0.3> rotate <30, 40, 0> translate <2.2, 1.65, 1.2>
  pigment { color rgbf <1, 0.8, 0.1, 0.7> } }
sphere { <-0.2, 0.3, -2.3>, 0.3 pigment { color SkyBlue } finish { phong 0.7 } }
sphere { <1.1, 0.25, -2.0>, 0.25 pigment { color ForestGreen } finish { brilliance 2 phong 0.5 } }
box { <-4, 0, 3>, <4, 0.5, 3.5> pigment { checker color Gold, color MediumOrchid scale 0.25 } }
// a torus around the blue ball, a disc coaster under the green one
torus { 0.42, 0.07 translate <-0.2, 0.07, -2.3> pigment { color Orange } finish { phong 0.6 } }
disc { <1.1, 0.004, -2.0>, y, 0.42, 0.18 pigment { color rgb <0.9, 0.9, 0.95> } }
// a cone and a union of cylinders (a gate) at the back left
cone { <-3.4, 0, 2.2>, 0.5, <-3.4, 1.8, 2.2>, 0 pigment { color MediumSeaGreen } finish { phong 0.4 } }
union {
  cylinder { <-0.5, 0, 0>, <-0.5, 1.4, 0>, 0.1 }
  cylinder { <0.5, 0, 0>, <0.5, 1.4, 0>, 0.1 }
  cylinder { <-0.7, 1.45, 0>, <0.7, 1.45, 0>, 0.12 pigment { color Firebrick } }
  pigment { color rgb 0.9 } rotate <0, -15, 0> translate <-0.2, 0, 2.2> }
// a glass merge (no inner surfaces) and a lens (intersection)
merge { sphere { <-0.25, 0, 0>, 0.3 } sphere { <0.25, 0, 0>, 0.3 }
  pigment { color rgbf <0.9, 0.95, 1, 0.9> } finish { ambient 0 diffuse 0.05 specular 0.6 roughness 0.01 }
  interior { ior 1.4 } translate <-1.4, 0.3, -1.8> }
intersection { sphere { <0, 0, -0.35>, 0.5 } sphere { <0, 0, 0.35>, 0.5 }
  pigment { color SkyBlue } finish { phong 0.8 } rotate <0, 0, 90> rotate <0, 30, 0> translate <3.1, 0.45, -0.8> }
// a cube with a spherical hollow (inverse) and a bowl (clipped_by)
intersection { box { -0.3, 0.3 } sphere { <0.3, 0.3, -0.3>, 0.35 inverse }
  pigment { color Gold } rotate <0, 20, 0> translate <1.9, 0.3, -1.3> }
sphere { 0, 0.35 clipped_by { plane { y, 0.1 } } pigment { color MediumOrchid } finish { phong 0.5 }
  translate <0.5, 0.35, -2.9> }
// a tent of flat triangles and a smooth-shaded one, and a star polygon
triangle { <-3.3, 0, -0.5>, <-2.7, 0, -0.5>, <-3, 0.7, -0.2> pigment { color Tan } }
triangle { <-2.7, 0, -0.5>, <-2.7, 0, 0.1>, <-3, 0.7, -0.2> pigment { color Tan } }
smooth_triangle { <-3.3, 0, -0.5>, <-1, 0.3, -1>, <-3, 0.7, -0.2>, <0, 1, -0.3>, <-3.3, 0, 0.1>, <-1, 0.3, 0>
  pigment { color Wheat } }
polygon { 11, <0, 1>, <0.22, 0.3>, <0.95, 0.31>, <0.36, -0.12>, <0.59, -0.81>, <0, -0.38>,
  <-0.59, -0.81>, <-0.36, -0.12>, <-0.95, 0.31>, <-0.22, 0.3>, <0, 1>
  pigment { color Yellow } finish { ambient 0.5 } scale 0.6 translate <-2.6, 2.6, 8.98> }
