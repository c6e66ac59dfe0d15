// prim_triangle.pov — triangles: a fan of six around a shared vertex (no
// cracks along the shared edges), a sliver, and a transformed one.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
#declare R = 1.3;
#declare C = <-1.2, 0.5, 0>;
triangle { C, C + <R, 0, 0>, C + <R*0.5, R*0.866, 0> pigment { color rgb <1, 0.3, 0.2> } }
triangle { C, C + <R*0.5, R*0.866, 0>, C + <-R*0.5, R*0.866, 0> pigment { color rgb <0.3, 0.9, 0.3> } }
triangle { C, C + <-R*0.5, R*0.866, 0>, C + <-R, 0, 0> pigment { color rgb <0.3, 0.5, 1> } }
triangle { C, C + <-R, 0, 0>, C + <-R*0.5, -R*0.866, 0> pigment { color rgb <0.9, 0.9, 0.2> } }
triangle { C, C + <-R*0.5, -R*0.866, 0>, C + <R*0.5, -R*0.866, 0> pigment { color rgb <0.8, 0.3, 0.8> } }
triangle { C, C + <R*0.5, -R*0.866, 0>, C + <R, 0, 0> pigment { color rgb <0.3, 0.9, 0.9> } }
triangle { <0.8, -0.9, -1>, <3, 1.5, 1>, <3.05, 1.45, 1> pigment { color rgb 1 } }
triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> scale <1.2, 1.5, 1> rotate <40, -30, 10> translate <1.6, -0.4, -1.5>
  pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.8 } }
