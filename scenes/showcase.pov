// showcase.pov — everything together: checker floor, mirror and glass balls,
// coloured lights with fading, phong and specular highlights, filtered
// shadows, transformed boxes and named colours.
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
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> rotate <0, 35, 0> translate <2.2, 0, 1.2>
  pigment { color Firebrick } finish { specular 0.5 roughness 0.03 } }
box { <-0.3, -0.3, -0.3>, <0.3, 0.3, 0.3> rotate <30, 40, 0> translate <2.2, 1.65, 1.2>
  pigment { color rgbf <1, 0.8, 0.1, 0.7> } }
sphere { <-0.2, 0.3, -2.3>, 0.3 pigment { color SkyBlue } finish { phong 0.7 } }
sphere { <1.1, 0.25, -2.0>, 0.25 pigment { color ForestGreen } finish { brilliance 2 phong 0.5 } }
box { <-4, 0, 3>, <4, 0.5, 3.5> pigment { checker color Gold, color MediumOrchid scale 0.25 } }
