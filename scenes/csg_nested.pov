// csg_nested.pov — nested CSG with textures and transforms at every level:
// a declared object reused three times with different modifiers, textures
// given before and after transforms, and inner textures that win over
// outer ones, and a declared textured union re-textured on use.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
#declare Knob = difference {
  union {
    sphere { 0, 0.6 }
    cylinder { <0, -0.9, 0>, <0, 0, 0>, 0.25 pigment { color rgb <0.9, 0.9, 0.2> } }
    rotate <0, 0, 15>
  }
  box { <-1, 0.2, -1>, <1, 1, 1> pigment { checker color rgb <1, 0.3, 0.2>, color rgb 1 scale 0.2 } }
  intersection { sphere { <0, 0, -0.5>, 0.3 } box { <-0.2, -1, -1>, <0.2, 1, 0> } }
  scale 1.1
}
object { Knob pigment { color rgb <0.3, 0.9, 0.3> } translate <-2.2, 0.1, 0> }
object { Knob translate <0, 0.1, 0.5> pigment { checker color rgb <0.3, 0.5, 1>, color rgb 0.9 scale 0.3 } rotate <0, 30, 0> }
union {
  object { Knob pigment { color rgb <0.8, 0.3, 0.8> } scale 0.6 translate <-0.4, 0, 0> }
  object { Knob scale 0.6 rotate <0, 0, 30> translate <0.5, 0, 0> }
  pigment { color rgb <0.3, 0.9, 0.9> }
  rotate <0, -20, 0> translate <2.3, 0, -0.5>
}
// A declared union with its own texture, re-textured where it is used: the
// new pigment reaches the child without a texture (POV-Ray promotes
// textures when the object enters the scene, not at #declare).
#declare Pair = union { sphere { <-0.35, 0, 0>, 0.3 } sphere { <0.35, 0, 0>, 0.3 pigment { color rgb <0.3, 0.5, 1> } }
  pigment { color rgb <1, 0.3, 0.2> } }
object { Pair pigment { color rgb <0.9, 0.9, 0.2> } translate <-0.6, -0.7, -2.2> }
object { Pair translate <0.9, -0.7, -2.2> }
