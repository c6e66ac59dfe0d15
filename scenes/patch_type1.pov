// patch_type1.pov — bicubic_patch type 1 (preprocessed sub-patches) at
// several step counts: a saddle with 1x1, 2x4 and 8x8 sub-patches, a
// bulging dome with 16x4, smooth-shaded, and a patch seen edge-on.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> angle 55 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
#declare Saddle = bicubic_patch { type 1 flatness 0 u_steps 0 v_steps 0
  <0, 0, 0>, <1, 1, 0>, <2, 1, 0>, <3, 0, 0>,
  <0, 1, 1>, <1, 0, 1>, <2, 0, 1>, <3, 1, 1>,
  <0, 1, 2>, <1, 0, 2>, <2, 0, 2>, <3, 1, 2>,
  <0, 0, 3>, <1, 1, 3>, <2, 1, 3>, <3, 0, 3>
  translate <-1.5, 0, -1.5> scale 0.6 }
object { Saddle translate <-2.4, 0, 1.2> pigment { color rgb <1, 0.4, 0.3> } }
bicubic_patch { type 1 u_steps 1 v_steps 2
  <0, 0, 0>, <1, 1.5, 0>, <2, 1.5, 0>, <3, 0, 0>,
  <0, 1.5, 1>, <1, -0.5, 1>, <2, -0.5, 1>, <3, 1.5, 1>,
  <0, 1.5, 2>, <1, -0.5, 2>, <2, -0.5, 2>, <3, 1.5, 2>,
  <0, 0, 3>, <1, 1.5, 3>, <2, 1.5, 3>, <3, 0, 3>
  translate <-1.5, 0, -1.5> scale 0.6 translate <0, 0, 1.2>
  pigment { color rgb <0.3, 0.9, 0.4> } finish { phong 0.6 } }
bicubic_patch { type 1 flatness 0 u_steps 3 v_steps 3
  <0, 0, 0>, <1, 2, 0>, <2, 2, 0>, <3, 0, 0>,
  <0, 2, 1>, <1, -1, 1>, <2, -1, 1>, <3, 2, 1>,
  <0, 2, 2>, <1, -1, 2>, <2, -1, 2>, <3, 2, 2>,
  <0, 0, 3>, <1, 2, 3>, <2, 2, 3>, <3, 0, 3>
  translate <-1.5, 0, -1.5> scale 0.6 rotate y*30 translate <2.4, 0, 1.2>
  pigment { color rgb <0.3, 0.5, 1> } finish { phong 0.8 phong_size 60 } }
bicubic_patch { type 1 u_steps 4 v_steps 2
  <0, 0, 0>, <1, 0, -0.5>, <2, 0, -0.5>, <3, 0, 0>,
  <-0.5, 0, 1>, <1, 3, 1>, <2, 3, 1>, <3.5, 0, 1>,
  <-0.5, 0, 2>, <1, 3, 2>, <2, 3, 2>, <3.5, 0, 2>,
  <0, 0, 3>, <1, 0, 3.5>, <2, 0, 3.5>, <3, 0, 3>
  translate <-1.5, -0.9, -1.5> scale <0.5, 0.7, 0.4> translate <-1, 0, -1.6>
  pigment { color rgb <1, 0.85, 0.3> } }
bicubic_patch { type 1 u_steps 2 v_steps 2
  <0, 0, 0>, <1, 0.5, 0>, <2, -0.5, 0>, <3, 0, 0>,
  <0, 0, 1>, <1, 0.5, 1>, <2, -0.5, 1>, <3, 0, 1>,
  <0, 0, 2>, <1, 0.5, 2>, <2, -0.5, 2>, <3, 0, 2>,
  <0, 0, 3>, <1, 0.5, 3>, <2, -0.5, 3>, <3, 0, 3>
  scale 0.4 rotate x*-80 translate <1.2, -0.9, -2.2>
  pigment { color rgb <0.9, 0.5, 0.9> } }
