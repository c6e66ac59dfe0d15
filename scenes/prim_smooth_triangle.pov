// prim_smooth_triangle.pov — smooth triangles: a quad of two with normals
// bent outwards (looks like a cushion), and one with unnormalised vertex
// normals of different lengths (POV-Ray normalises them).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
#declare Nf = 0.6;
smooth_triangle { <-3, -0.5, 0>, <-Nf, -Nf, -1>, <-1, -0.5, 0>, <Nf, -Nf, -1>, <-1, 1.5, 0>, <Nf, Nf, -1>
  pigment { color rgb <1, 0.5, 0.3> } finish { phong 0.7 phong_size 30 } }
smooth_triangle { <-3, -0.5, 0>, <-Nf, -Nf, -1>, <-1, 1.5, 0>, <Nf, Nf, -1>, <-3, 1.5, 0>, <-Nf, Nf, -1>
  pigment { color rgb <1, 0.5, 0.3> } finish { phong 0.7 phong_size 30 } }
smooth_triangle { <0, -0.8, 0>, <0, 0, -5>, <2.5, -0.5, 1>, <1, 0.3, -0.2>, <1, 1.6, 0.5>, <-0.4, 2, -2>
  pigment { color rgb <0.4, 0.7, 1> } finish { specular 0.6 roughness 0.02 } }
