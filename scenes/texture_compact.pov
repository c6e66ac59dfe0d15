// texture_compact.pov — isolates the texture forms of the scene model: solid
// rgb pigments (stored compact: the colour inline, scene.h Texture) given in
// each way an object gets one — a loop with a colour per object and the same
// finish written every iteration, a finish after pigment and transform, a
// declared texture moved and refinished, CSG passing one down, object copies,
// #default finishes — beside the general form (filter, checker) they turn
// into or come from.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -8.5> look_at <0, 0.6, 0> angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.75> } }
// a loop: colour per object, the same finish in each iteration
#declare S = seed(7);
#declare I = 0;
#while (I < 12)
  sphere { <-5 + I * 0.9, 0.35, 2.5>, 0.35
    texture { pigment { rgb <rand(S), rand(S), rand(S)> } finish { phong 0.8 phong_size 30 } } }
  #declare I = I + 1;
#end
// a finish after pigment and transform: the colour stays
sphere { 0, 0.6 pigment { rgb <0.9, 0.3, 0.2> } translate <-3, 0.6, 0>
  finish { specular 0.6 roughness 0.02 } }
// a declared texture reused, moved, and refinished
#declare T = texture { pigment { rgb <0.2, 0.5, 0.9> } }
sphere { 0, 0.6 texture { T translate x } translate <-1.5, 0.6, 0> }
sphere { 0, 0.6 texture { T finish { reflection 0.3 } } translate <0, 0.6, 0> }
// filter: the general form; beside it the same colour without
sphere { 0, 0.6 pigment { rgbf <0.3, 0.9, 0.4, 0.6> } translate <1.5, 0.6, 0> }
sphere { 0, 0.6 pigment { rgb <0.3, 0.9, 0.4> } translate <3, 0.6, 0> }
// a union passing its texture down; one child keeps its own
union {
  box { -0.5, 0.5 }
  sphere { <0, 0.6, 0>, 0.4 pigment { rgb <1, 0.8, 0.1> } }
  pigment { rgb <0.6, 0.2, 0.7> }
  rotate y * 30 translate <-2.5, 0.5, -2>
}
// an rgb pigment replaced after a transform; a checker replaced by rgb.
// (Not here: a checker given
// after a transform, placed differently by POV-Ray than by povtrace's rule
// that a later pigment is not moved by earlier object transforms — a
// parser rule, the same with either texture form.)
box { -0.5, 0.5 pigment { rgb 1 } scale 0.8 pigment { rgb <0.95, 0.95, 0.9> }
  translate <-0.5, 0.4, -2> }
box { -0.5, 0.5 pigment { checker rgb <1, 0, 0>, rgb <0, 0, 1> } rotate y * 45
  pigment { rgb <0.1, 0.8, 0.8> } translate <1, 0.5, -2> }
// copies of an object with a compact texture, one refinished
#declare B = sphere { 0, 0.3 pigment { rgb <0.95, 0.5, 0.1> } }
object { B translate <2.6, 0.3, -2.6> }
object { B finish { phong 1 } translate <3.4, 0.3, -2.2> }
// #default: its finish reaches a compact texture still on the default one.
// (Not here: an object's own `finish { ... }` under a #default finish, where
// POV-Ray starts from the #default finish and povtrace from the built-in
// one, a difference of the parser's #default rules, not of the texture form.)
#default { texture { pigment { rgb <0.4, 0.9, 0.5> } finish { ambient 0.35 diffuse 0.5 } } }
sphere { <-4.4, 0.4, 0.4>, 0.4 pigment { rgb <0.9, 0.2, 0.6> } }
