// mesh_textures.pov — textures of mesh triangles: mesh triangles with their
// own texture (one with a checker that must move with the rotated mesh, one
// with none that takes the mesh's), mesh2 texture_list with one texture per
// face, three per face (blended across the triangle: same finish, and
// different finishes), and a transmitting per-vertex face casting a
// coloured shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.4, 0> angle 55 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
// (POV-Ray takes only a declared texture inside a mesh triangle.)
#declare Gold = texture { pigment { rgb <1, 0.8, 0.2> } finish { phong 0.6 } }
#declare Check = texture { pigment { checker rgb <0.2,0.3,1>, rgb 1 scale 0.25 } }
mesh {
  triangle { <0,0,0>, <1,0,0>, <1,1,0> texture { Gold } }
  triangle { <0,0,0>, <1,1,0>, <0,1,0> texture { Check } }
  triangle { <0,0,0>, <0,1,0>, <0,1,1> }
  triangle { <0,0,0>, <0,1,1>, <0,0,1> texture { Gold } }
  pigment { rgb <0.2, 0.9, 0.3> }
  scale 1.5 rotate <0, -30, 10> translate <-3, -0.8, 0>
}
mesh2 {
  vertex_vectors { 5, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0>, <0.5,1.6,0> }
  texture_list { 3,
    texture { pigment { rgb <1,0.2,0.2> } }
    texture { pigment { rgb <0.2,1,0.2> } finish { phong 0.8 } }
    texture { pigment { rgb <0.2,0.2,1> } }
  }
  face_indices { 3, <0,1,2>, 0, <0,2,3>, 1, <3,2,4>, 2 }
  scale 1.6 rotate y*-15 translate <-1.4, -0.9, 0.5>
}
// Per vertex, one finish: the colours blend.
mesh2 {
  vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
  texture_list { 3,
    texture { pigment { rgb <1,0,0> } }
    texture { pigment { rgb <0,1,0> } }
    texture { pigment { rgb <0,0,1> } }
  }
  face_indices { 2, <0,1,2>, 0, 1, 2, <0,2,3>, 0, 2, 1 }
  scale 1.8 rotate y*10 translate <0.6, -0.9, 0.2>
}
// Per vertex, different finishes and a transmitting texture (shadow).
mesh2 {
  vertex_vectors { 3, <0,0,0>, <1.5,0,0>, <0.4,1.4,0.3> }
  texture_list { 3,
    texture { pigment { rgb <1,1,0.2> } finish { ambient 0 diffuse 1 } }
    texture { pigment { rgb <0.2,1,1> transmit 0.7 } finish { phong 1 } }
    texture { pigment { rgb <1,0.3,1> } finish { ambient 0.4 diffuse 0.3 } }
  }
  face_indices { 1, <0,1,2>, 0, 1, 2 }
  rotate <70, 20, 0> translate <2.2, -0.2, -1.5>
}
