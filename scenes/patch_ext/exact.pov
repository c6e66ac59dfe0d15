// exact.pov — povtrace extension, not POV-Ray: `accuracy exact` makes
// a bicubic_patch intersect the true Bezier surface instead of its
// tessellation (POV-Ray rejects the keyword here, so there is no POV-Ray
// reference).  tests/patch_exact.sh compares this render with a converged
// tessellated render of the same patches (u_steps 8 v_steps 8).
// (In scenes/patch_ext/, not scenes/: make-references.sh renders every
// scenes/*.pov with POV-Ray, which rejects this extension.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> angle 55 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
bicubic_patch { type 1 accuracy exact
  <0, 0, 0>, <1, 2, 0>, <2, 2, 0>, <3, 0, 0>,
  <0, 2, 1>, <1, -1, 1>, <2, -1, 1>, <3, 2, 1>,
  <0, 2, 2>, <1, -1, 2>, <2, -1, 2>, <3, 2, 2>,
  <0, 0, 3>, <1, 2, 3>, <2, 2, 3>, <3, 0, 3>
  translate <-1.5, 0, -1.5> scale 0.8 rotate y*30 translate <-1.4, 0, 1>
  pigment { color rgb <0.3, 0.5, 1> } finish { phong 0.8 phong_size 60 } }
bicubic_patch { type 1 accuracy exact
  <0, 0, 0>, <1, 0, -0.5>, <2, 0, -0.5>, <3, 0, 0>,
  <-0.5, 0, 1>, <1, 3, 1>, <2, 3, 1>, <3.5, 0, 1>,
  <-0.5, 0, 2>, <1, 3, 2>, <2, 3, 2>, <3.5, 0, 2>,
  <0, 0, 3>, <1, 0, 3.5>, <2, 0, 3.5>, <3, 0, 3>
  translate <-1.5, -0.9, -1.5> scale <0.6, 0.9, 0.5> translate <1.5, 0, -0.5>
  pigment { color rgb <1, 0.85, 0.3> } finish { phong 0.5 } }
