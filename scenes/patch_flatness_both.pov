// patch_flatness_both.pov — bicubic_patch flatness, a patch bent both ways
// (heights 1.2 b_i b_j, b = 0 1 1 0): the test is on the whole control
// net against the plane of three corners, and pieces of different depth
// leave cracks (T-junctions) through which the dark floor shows.  Copies
// at flatness .9 (2 x 2), .3, .1 and .03, u_steps = v_steps = 4, one with
// u_steps 2 (doc/patch.md).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 5.5, -6> look_at <0, 0.3, 0.2> angle 56 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.4 }
plane { y, -0.3 pigment { color rgb 0.05 } }
#macro Bump(F, U)
  bicubic_patch { type 0 flatness F u_steps U v_steps 4
    <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <3, 0, 0>,
    <0, 0, 1>, <1, 1.2, 1>, <2, 1.2, 1>, <3, 0, 1>,
    <0, 0, 2>, <1, 1.2, 2>, <2, 1.2, 2>, <3, 0, 2>,
    <0, 0, 3>, <1, 0, 3>, <2, 0, 3>, <3, 0, 3>
    translate <-1.5, 0, -1.5> scale 0.6
    pigment { color rgb <0.4, 0.8, 1> } finish { diffuse 0.8 specular 0.4 roughness 0.02 } }
#end
object { Bump(0.9, 4) rotate y*10 translate <-2.2, 0, 1.6> }
object { Bump(0.3, 4) rotate y*-25 translate <0, 0, 1.6> }
object { Bump(0.1, 4) rotate y*40 translate <2.2, 0, 1.6> }
object { Bump(0.03, 4) rotate y*-10 translate <-1.2, 0, -0.9> }
object { Bump(0.1, 2) rotate y*70 translate <1.3, 0, -0.9> }
