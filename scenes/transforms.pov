// transforms.pov — isolates transforms and their order: translate-then-rotate
// versus rotate-then-translate, non-uniform scale, a shear `matrix`, a
// transformed texture (checker scaled/rotated with its object), and a
// texture transformed on its own.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> }
light_source { <-6, 10, -8> color rgb 1 }
plane { y, -0.01 pigment { color rgb 0.7 } }
#declare Tex = texture { pigment { checker color rgb <1, 0.3, 0.2>, color rgb <0.95, 0.95, 0.9> scale 0.25 } }
// same box, opposite orders
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> texture { Tex } translate <2, 0, 0> rotate <0, 40, 0> }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> texture { Tex } rotate <0, 40, 0> translate <2, 0, 0> }
// non-uniform scale of a sphere with its texture
sphere { <0, 0, 0>, 1 texture { Tex } scale <0.6, 1.2, 0.6> translate <-2.8, 1.2, 0.5> }
// shear by matrix: x += 0.6*y
box { <-0.5, 0, -0.5>, <0.5, 1.4, 0.5>
  texture { pigment { color rgb <0.3, 0.5, 1> } }
  matrix < 1, 0, 0,  0.6, 1, 0,  0, 0, 1,  0, 0, 0 >
  translate <-0.6, 0, 1.8> }
// texture transformed alone (object not moved)
sphere { <0.3, 0.6, -2.2>, 0.6
  texture { pigment { checker color rgb <0.1, 0.2, 0.8>, color rgb 1 } scale 0.3 rotate <0, 0, 45> } }
// transform { } block
#declare T = transform { rotate <0, 0, 30> translate <3.2, 0.6, 1.5> }
box { <-0.3, -0.3, -0.3>, <0.3, 0.3, 0.3> pigment { color rgb <0.2, 0.8, 0.3> } transform { T } }
