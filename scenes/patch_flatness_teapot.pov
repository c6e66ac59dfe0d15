// patch_flatness_teapot.pov — bicubic_patch flatness on a teapot-like dome:
// four patches meeting at an apex (one edge of each collapsed to a point,
// as the Utah teapot's lid and bottom are), so the first corner plane of
// the pieces at the apex is degenerate (doc/patch.md).  Three domes, at
// flatness .01, .05 and .2, u_steps = v_steps = 4, and one quarter dome
// whose collapsed edge is the first column (never flat at the apex).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.35 }
plane { y, 0 pigment { checker color rgb 0.7, color rgb 0.35 scale 0.5 } }
// A quarter of the dome over the quadrant x, z >= 0: row 0 is the apex,
// row 3 the rim (radius 1); the circle's Bezier constant 0.5523.
#declare K = 0.5523;
#macro Quarter(F)
  bicubic_patch { type 1 flatness F u_steps 4 v_steps 4
    <0, 1, 0>, <0, 1, 0>, <0, 1, 0>, <0, 1, 0>,
    <K, 1, 0>, <K, 1, K*K>, <K*K, 1, K>, <0, 1, K>,
    <1, K, 0>, <1, K, K>, <K, K, 1>, <0, K, 1>,
    <1, 0, 0>, <1, 0, K>, <K, 0, 1>, <0, 0, 1> }
#end
#macro Dome(F)
  union {
    object { Quarter(F) }
    object { Quarter(F) rotate y*90 }
    object { Quarter(F) rotate y*180 }
    object { Quarter(F) rotate y*270 }
    pigment { color rgb <0.9, 0.9, 0.8> } finish { phong 0.8 phong_size 60 } }
#end
object { Dome(0.01) scale 1.1 translate <-2.3, 0, 0.8> }
object { Dome(0.05) scale 1.1 rotate y*20 translate <0, 0, 1.2> }
object { Dome(0.2) scale 1.1 rotate y*-15 translate <2.3, 0, 0.8> }
// The same quarter with its rows and columns swapped: the apex is column 0.
bicubic_patch { type 0 flatness 0.1 u_steps 4 v_steps 4
  <0, 1, 0>, <K, 1, 0>, <1, K, 0>, <1, 0, 0>,
  <0, 1, 0>, <K, 1, K*K>, <1, K, K>, <1, 0, K>,
  <0, 1, 0>, <K*K, 1, K>, <K, K, 1>, <K, 0, 1>,
  <0, 1, 0>, <0, 1, K>, <0, K, 1>, <0, 0, 1>
  scale 1.3 rotate y*200 translate <0, 0, -1.6>
  pigment { color rgb <1, 0.5, 0.4> } finish { phong 0.5 } }
