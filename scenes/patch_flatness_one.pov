// patch_flatness_one.pov — bicubic_patch flatness, a patch bent one way
// only (rows of heights 0 H H 0): POV-Ray 3.7 halves a piece while a
// control point lies farther than `flatness` from the plane of its
// corners (doc/patch.md).  Four copies, u_steps = v_steps = 4, at
// flatness 0 (full), .05, .2 and .9 (one piece: a flat quad).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -6.5> look_at <0, 0.2, 0.3> angle 52 }
light_source { <-4, 9, -7> color rgb 1 }
light_source { <7, 3, -2> color rgb 0.35 }
background { color rgb <0.15, 0.2, 0.35> }
#macro Arch(F)
  bicubic_patch { type 1 flatness F u_steps 4 v_steps 4
    <0, 0, 0>, <1, 0.8, 0>, <2, 0.8, 0>, <3, 0, 0>,
    <0, 0, 1>, <1, 0.8, 1>, <2, 0.8, 1>, <3, 0, 1>,
    <0, 0, 2>, <1, 0.8, 2>, <2, 0.8, 2>, <3, 0, 2>,
    <0, 0, 3>, <1, 0.8, 3>, <2, 0.8, 3>, <3, 0, 3>
    translate <-1.5, 0, -1.5> scale 0.7
    pigment { color rgb <1, 0.6, 0.3> } finish { phong 0.7 phong_size 40 } }
#end
object { Arch(0) rotate y*20 translate <-1.6, 0, 1.4> }
object { Arch(0.05) rotate y*-15 translate <1.6, 0, 1.4> }
object { Arch(0.2) rotate y*35 translate <-1.6, 0, -1.0> }
object { Arch(0.9) rotate y*-30 translate <1.6, 0, -1.0> }
