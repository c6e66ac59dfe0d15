// torus_edge_on.pov — stability: tori seen exactly edge-on (the camera in
// their plane): a thin one (minor/major = 1/100), a far-away one (moved 1e4
// along the view and scaled up to look the same size) and a very thin one
// seen slightly from above.  Thin silhouettes test the quartic solver's
// conditioning at grazing rays.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.1, 0.12, 0.2> }
torus { 1.5, 0.015 pigment { color rgb <1, 0.6, 0.2> } translate <0, 1, 0> }
torus { 1.2, 0.06 sturm pigment { color rgb <0.3, 0.9, 0.4> } scale 2000 translate <0, 0, 12000> }
torus { 1.5, 0.1 pigment { color rgb <0.4, 0.6, 1> } finish { phong 0.8 } rotate <3, 0, 0> translate <0, -1.2, 0> }
torus { 0.6, 0.004 rotate <0.5, 0, 0> translate <-1.6, -0.3, -1> pigment { color rgb 1 } }
