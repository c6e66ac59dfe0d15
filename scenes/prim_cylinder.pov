// prim_cylinder.pov — cylinders: closed and open (seen inside through the
// open end), an oblique axis, a thin long one, and a non-uniformly scaled one.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
cylinder { <-2.6, -1, 0>, <-2.6, 1.2, 0>, 0.6 pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.6 } }
cylinder { <-1, -0.5, -0.5>, <0.2, 1.4, 1>, 0.45 open pigment { color rgb <0.3, 0.9, 0.3> } }
cylinder { <0.8, -0.2, -1.5>, <3, 0.1, 1>, 0.08 pigment { color rgb <0.9, 0.9, 0.2> } }
cylinder { <2, -1, 1.5>, <2, 0.5, 1.5>, 0.5 scale <1.6, 1, 0.6> rotate <0, 0, 10> pigment { color rgb <0.3, 0.5, 1> } }
