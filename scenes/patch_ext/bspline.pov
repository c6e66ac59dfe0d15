// bspline.pov — povtrace extension, not POV-Ray: bspline_patch, a
// tensor-product B-spline surface (POV-Ray has none, so there is no POV-Ray
// reference).  tests/patch_bspline.sh compares this render, intersected
// exactly, with a converged tessellated render of the same surfaces (each
// `// steps` marker replaced by `u_steps 7`).
// Three surfaces: a clamped bicubic 6 x 6 wave, a biquadratic over
// unclamped knots with a doubled interior knot (a crease), and a
// linear x cubic ribbon.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> angle 55 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
bspline_patch {
  degree 3, 3
  knots_u { 0, 0, 0, 0, 1, 2, 3, 3, 3, 3 }
  knots_v { 0, 0, 0, 0, 1, 2, 3, 3, 3, 3 }
  control_points { 6, 6,
    <0,0,0>, <1,0.5,0>, <2,0,0>, <3,0.8,0>, <4,0,0>, <5,0.3,0>,
    <0,0.6,1>, <1,1.8,1>, <2,-0.5,1>, <3,1.2,1>, <4,0.2,1>, <5,0.9,1>,
    <0,0,2>, <1,-0.8,2>, <2,2.2,2>, <3,-0.6,2>, <4,1.5,2>, <5,0,2>,
    <0,0.7,3>, <1,1.4,3>, <2,-0.4,3>, <3,2.0,3>, <4,-0.5,3>, <5,0.6,3>,
    <0,0,4>, <1,0.9,4>, <2,0.3,4>, <3,-0.3,4>, <4,1.1,4>, <5,0,4>,
    <0,0.4,5>, <1,0,5>, <2,0.8,5>, <3,0.2,5>, <4,0,5>, <5,0.5,5> }
  // steps
  translate <-2.5, 0, -2.5> scale 0.45 rotate y*25 translate <-1.6, -0.6, 0.6>
  pigment { color rgb <0.3, 0.5, 1> } finish { phong 0.8 phong_size 60 }
}
bspline_patch {
  degree 2, 2
  knots_u { 0, 1, 2, 3, 3, 4, 5, 6 }
  knots_v { 0, 1, 2, 3, 4, 5, 6, 7 }
  control_points { 5, 5,
    <0,0,0>, <1,0.3,0>, <2,0,0>, <3,0.3,0>, <4,0,0>,
    <0,0.5,1>, <1,1.5,1>, <2,1.2,1>, <3,1.5,1>, <4,0.5,1>,
    <0,0.2,2>, <1,2.4,2>, <2,2.6,2>, <3,2.4,2>, <4,0.2,2>,
    <0,0.5,3>, <1,1.5,3>, <2,1.2,3>, <3,1.5,3>, <4,0.5,3>,
    <0,0,4>, <1,0.3,4>, <2,0,4>, <3,0.3,4>, <4,0,4> }
  // steps
  translate <-2, -0.2, -2> scale 0.55 rotate y*-20 translate <1.4, -0.9, 0.4>
  pigment { color rgb <1, 0.85, 0.3> } finish { phong 0.5 }
}
bspline_patch {
  degree 1, 3
  knots_u { 0, 0, 1, 1 }
  knots_v { 0, 0, 0, 0, 1, 1, 1, 1 }
  control_points { 2, 4,
    <0,0,0>, <1,1.5,0>, <2,-1,0>, <3,0.5,0>,
    <0,0.2,0.6>, <1,1.7,0.6>, <2,-0.8,0.6>, <3,0.7,0.6> }
  // steps
  translate <-1.5, 0, 0> scale 0.8 rotate x*-30 translate <0.2, 0.2, -2.2>
  pigment { color rgb <0.9, 0.3, 0.3> } finish { phong 0.6 }
}
