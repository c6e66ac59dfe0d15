// light_parallel.pov — isolates parallel lights: the light's direction is
// location -> point_at everywhere (shadows do not spread), one with the
// default point_at <0,0,1>, one with point_at, plus a faded one (fading uses
// the distance to the plane through the location, across the light).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -8> look_at <0, 0.5, 0> }
light_source { <0, 1, 0> color rgb <0.5, 0.4, 0.3> parallel }
light_source { <-3, 8, -2> color rgb <0.3, 0.5, 0.7> parallel point_at <0, 0, 0> }
light_source { <4, 3, -4> color rgb <0.6, 0.3, 0.3> parallel point_at <0, 0, 0>
  fade_distance 4 fade_power 1 }
plane { y, 0 pigment { color rgb 1 } finish { ambient 0 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb 1 } finish { ambient 0 } }
box { <0.8, 0, -0.5>, <2.2, 1.5, 1> pigment { color rgb 1 } finish { ambient 0 } }
