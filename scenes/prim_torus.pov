// prim_torus.pov — tori: upright, tilted (with sturm), seen edge-on, and a
// fat one whose hole has closed (minor > major is avoided: POV-Ray differs).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
torus { 0.8, 0.25 rotate <60, 0, 0> translate <-2.3, 0.4, 0> pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.6 } }
torus { 0.7, 0.2 sturm rotate <0, 30, 70> translate <0, 0.3, 0.5> pigment { color rgb <0.3, 0.9, 0.3> } }
torus { 1, 0.1 translate <2.2, 0.9, 0> pigment { color rgb <0.9, 0.9, 0.2> } }
torus { 0.5, 0.45 translate <1.8, -0.55, -1.5> pigment { color rgb <0.3, 0.5, 1> } }
