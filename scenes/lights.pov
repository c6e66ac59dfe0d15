// lights.pov — isolates point lights: three coloured lights, two with
// fade_distance/fade_power (linear and quadratic fading), one shadowless.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <-4, 5, -3> color rgb <1, 0.3, 0.3> fade_distance 4 fade_power 1 }
light_source { <4, 5, -3> color rgb <0.3, 0.4, 1> fade_distance 3 fade_power 2 }
light_source { <0, 6, -6> color rgb <0.3, 0.6, 0.3> shadowless }
plane { y, 0 pigment { color rgb 1 } finish { ambient 0 } }
sphere { <-1.3, 1, 0>, 1 pigment { color rgb 1 } finish { ambient 0 } }
box { <0.4, 0, -0.5>, <2.2, 1.6, 1> pigment { color rgb 1 } finish { ambient 0 } }
