// image_map.pov — image_map pigments with committed PNGs (made for this
// scene: a 16x12 sRGB test card, an 8x8 RGBA disc, a 4x4 palette image):
// planar mapping repeated and `once`, interpolate 0, 2 and 4, gamma
// override, filter/transmit all, palette filter and transmit, the alpha
// channel, and image_map through uv_mapping on a sphere and a mesh2.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 50 }
light_source { <-10, 20, -30> color rgb 1 }
#declare F = finish { ambient 0.6 diffuse 0.4 }
// Back wall: the card repeated, nearest pixel.
plane { z, 2 pigment { image_map { png "image_map_card.png" } scale <2, 1.5, 1> } finish { F } }
// Top row: once (the wall shows around it), interpolate 2, interpolate 4.
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "image_map_card.png" once } scale 1.6 }
  finish { F } translate <-0.3, -0.3, 0> scale 1.4 translate <-3.4, 1.2, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "image_map_card.png" interpolate 2 } }
  finish { F } scale 2 rotate <0, 20, 8> translate <-1, 1.2, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "image_map_card.png" interpolate 4 } }
  finish { F } scale 2 rotate <0, -20, -8> translate <1.5, 1.2, 0> }
// Middle row: gamma override, filter and transmit all, the alpha disc.
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "image_map_card.png" gamma 1.0 } }
  finish { F } scale 1.5 translate <-4, -1, -1> }
box { <0, 0, 0>, <1, 1, 0.1>
  pigment { image_map { png "image_map_card.png" filter all 0.4 transmit all 0.2 interpolate 2 } }
  finish { F } scale 1.5 translate <-2.2, -1, -1> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "image_map_alpha.png" interpolate 2 } }
  finish { F } scale 1.5 translate <-0.4, -1, -1> }
box { <0, 0, 0>, <1, 1, 0.1>
  pigment { image_map { png "image_map_palette.png" filter 0, 0.8 transmit 2, 0.6 } }
  finish { F } scale 1.5 translate <1.4, -1, -1> }
// uv_mapping: the card around a sphere and over a mesh2.
sphere { 0, 0.9 texture { uv_mapping pigment { image_map { png "image_map_card.png" interpolate 2 } }
  finish { F } } rotate <20, -30, 0> translate <3.9, -0.3, -1> }
mesh2 {
  vertex_vectors { 4, <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0> }
  uv_vectors { 4, <0, 0>, <2, 0>, <2, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  texture { uv_mapping pigment { image_map { png "image_map_card.png" } } finish { F } }
  scale <1.2, 0.6, 1> rotate <20, 30, 0> translate <0, -2.9, -1> }
