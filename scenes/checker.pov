// checker.pov — isolates the checker pattern: default (unit cubes) on the
// floor, scaled and rotated on a box and on a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 6, -5> look_at <0, 0.4, 0.4> }
light_source { <-3, 10, -5> color rgb 1 }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.9>, color rgb <0.2, 0.3, 0.6> } }
box { <-2.5, 0, -0.5>, <-0.5, 1.5, 1.5>
  pigment { checker color rgb <1, 0.2, 0.1>, color rgb <1, 0.9, 0.2> scale 0.37 rotate <0, 30, 0> } }
sphere { <1.5, 1, 0.4>, 1
  pigment { checker pigment { color rgb <0.1, 0.6, 0.2> }, pigment { color rgb 1 } scale <0.3, 0.55, 0.3> rotate <20, 0, 35> } }
