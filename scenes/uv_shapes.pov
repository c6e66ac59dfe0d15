// uv_shapes.pov — uv_mapping on every shape: the pigment shows u in red and
// v in green (a gradient x pigment_map of gradient y pigments), so each
// shape's parametrisation is compared channel by channel.  Sphere, box,
// torus, mesh, mesh2 and bicubic_patch have their own (u, v); plane,
// cylinder, disc and smooth_triangle have none and POV-Ray 3.7 uses the
// world x and y of the hit there.  Objects are rotated, scaled and moved
// (a uv-mapped texture stays on the surface); both the texture and the
// pigment form of uv_mapping are used.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 52 }
light_source { <-10, 20, -30> color rgb 1 }
#declare UV = pigment { gradient x pigment_map {
  [0 gradient y colour_map { [0 rgb <0, 0, 0.2>] [1 rgb <0, 1, 0.2>] }]
  [1 gradient y colour_map { [0 rgb <1, 0, 0.2>] [1 rgb <1, 1, 0.2>] }] } }
#declare F = finish { ambient 0.7 diffuse 0.3 }
sphere { 0, 1 texture { uv_mapping pigment { UV } finish { F } }
  rotate <20, 30, 0> translate <-2.6, 1.4, 0> }
box { <-1, -0.8, -0.6>, <1, 0.8, 0.6> texture { pigment { uv_mapping UV } finish { F } }
  rotate <35, 40, 0> scale 0.9 translate <0, 1.4, 0> }
torus { 0.8, 0.35 texture { uv_mapping pigment { UV } finish { F } }
  rotate x*-55 translate <2.6, 1.4, 0> }
mesh {
  triangle { <-1, -1, 0>, <1, -1, 0>, <1, 1, 0> uv_vectors <0.1, 0.2>, <0.9, 0.3>, <0.8, 0.9> }
  triangle { <-1, -1, 0>, <1, 1, 0>, <-1, 1, 0> uv_vectors <0.1, 0.2>, <0.8, 0.9>, <0.2, 0.7> }
  texture { uv_mapping pigment { UV } finish { F } }
  rotate y*25 scale 0.8 translate <-2.6, -1.2, 0> }
mesh2 {
  vertex_vectors { 4, <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0> }
  uv_vectors { 5, <0.05, 0.1>, <0.95, 0.05>, <0.9, 0.95>, <0.1, 0.9>, <0.5, 0.5> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <0, 1, 4>, <4, 2, 3> }
  texture { uv_mapping pigment { UV } finish { F } }
  rotate <-20, -15, 0> scale 0.8 translate <0, -1.2, 0> }
bicubic_patch { type 1 flatness 0 u_steps 4 v_steps 4
  uv_vectors <0.1, 0.2>, <0.9, 0.1>, <0.8, 0.9>, <0.2, 0.7>
  <0, 0, 0>, <1, 0, 0.5>, <2, 0, -0.5>, <3, 0, 0>,
  <0, 1, 0.5>, <1, 1, 1>, <2, 1, 0>, <3, 1, 0.5>,
  <0, 2, -0.5>, <1, 2, 0>, <2, 2, -1>, <3, 2, -0.5>,
  <0, 3, 0>, <1, 3, 0.5>, <2, 3, -0.5>, <3, 3, 0>
  texture { uv_mapping pigment { UV } finish { F } }
  translate <-1.5, -1.5, 0> scale 0.55 rotate y*-20 translate <2.6, -1.2, 0> }
// The other three faces of a box.
box { <-1, -0.8, -0.6>, <1, 0.8, 0.6> texture { uv_mapping pigment { UV } finish { F } }
  rotate <-35, 220, 0> scale 0.5 translate <1.4, -2.75, 0> }
// No surface coordinates: world x and y.
cylinder { <0, -0.4, 0>, <0, 0.4, 0>, 0.3 texture { uv_mapping pigment { UV scale 0.5 } finish { F } }
  translate <-2.6, -2.75, 0> }
disc { 0, -z, 0.4 texture { uv_mapping pigment { UV } finish { F } } translate <-1.3, -2.75, 0> }
smooth_triangle { <-0.5, -0.4, 0>, <0, 0, -1>, <0.5, -0.4, 0>, <0.3, 0, -1>, <0, 0.4, 0>, <0, 0.3, -1>
  texture { uv_mapping pigment { UV } finish { F } } translate <0, -2.75, 0> }
sphere { 0, 0.45 texture { uv_mapping pigment { UV } finish { F } } rotate x*90 translate <2.7, -2.75, 0> }
plane { z, 3 texture { uv_mapping pigment { UV scale 2 } finish { F } } }
