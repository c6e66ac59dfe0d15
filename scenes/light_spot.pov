// light_spot.pov — isolates spotlights: one with POV-Ray's defaults
// (radius 30, falloff 45, tightness 0, point_at <0,0,1>), one with radius,
// falloff and tightness set, one with a negative radius (the cone's smooth
// edge reaches the axis), a blue one aimed by point_at and moved by a
// transform (the transform moves point_at too).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -9> look_at <0, 0, 0> }
light_source { <-3, 6, -1> color rgb <1, 0.8, 0.6> spotlight }
light_source { <3, 6, 0> color rgb <0.5, 1, 0.5> spotlight radius 12 falloff 25 tightness 8
  point_at <3, 0, 0> }
light_source { <0, 5, 3> color rgb <1, 0.4, 0.4> spotlight radius -10 falloff 30 tightness 3
  point_at <0, 0, 2> }
light_source { <0, 6, 0> color rgb <0.3, 0.3, 1> spotlight radius 8 falloff 14
  point_at <0, 0, 0> translate <-1, 0, -3> }
plane { y, 0 pigment { color rgb 1 } finish { ambient 0 } }
sphere { <3, 1, 0>, 0.8 pigment { color rgb 1 } finish { ambient 0 } }
