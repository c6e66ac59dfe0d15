// mesh2_basic.pov — mesh2: a cube from 8 shared vertices and 12 faces
// (flat), a smooth mesh2 with per-vertex normals (no normal_indices: the
// vertex indices are used), and one with explicit normal_indices.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.4, 0> angle 52 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
mesh2 {
  vertex_vectors { 8, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0>, <0,0,1>, <1,0,1>, <1,1,1>, <0,1,1> }
  face_indices { 12,
    <0,1,2>, <0,2,3>, <4,6,5>, <4,7,6>, <0,4,5>, <0,5,1>,
    <3,2,6>, <3,6,7>, <0,3,7>, <0,7,4>, <1,5,6>, <1,6,2> }
  inside_vector <0.3, 1, 0.2>
  translate -0.5 scale 1.3 rotate <10, 35, 0> translate <-2.2, 0.1, 0.6>
  pigment { color rgb <1, 0.4, 0.3> } finish { phong 0.5 }
}
// A smooth dome: a fan of 8 triangles around the top, normals per vertex.
mesh2 {
  vertex_vectors { 9, <0, 1, 0>,
    <1, 0, 0>, <0.707, 0, 0.707>, <0, 0, 1>, <-0.707, 0, 0.707>,
    <-1, 0, 0>, <-0.707, 0, -0.707>, <0, 0, -1>, <0.707, 0, -0.707> }
  normal_vectors { 9, <0, 1, 0>,
    <1, 0.3, 0>, <0.707, 0.3, 0.707>, <0, 0.3, 1>, <-0.707, 0.3, 0.707>,
    <-1, 0.3, 0>, <-0.707, 0.3, -0.707>, <0, 0.3, -1>, <0.707, 0.3, -0.707> }
  face_indices { 8, <0,1,2>, <0,2,3>, <0,3,4>, <0,4,5>, <0,5,6>, <0,6,7>, <0,7,8>, <0,8,1> }
  scale <1.2, 1, 1.2> translate <0, -0.6, -1>
  pigment { color rgb <0.3, 0.9, 0.4> } finish { phong 0.7 phong_size 40 }
}
mesh2 {
  vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
  normal_vectors { 3, <-0.5,0,-1>, <0.5,0,-1>, <0,0.5,-1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  normal_indices { 2, <0,1,2>, <0,2,1> }
  scale 1.4 rotate y*-20 translate <1.6, -0.4, 0.5>
  pigment { color rgb <0.3, 0.5, 1> } finish { phong 0.6 }
}
