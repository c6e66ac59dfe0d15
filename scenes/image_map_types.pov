// image_map_types.pov — image_map map_type 1 (spherical), 2 (cylindrical)
// and 5 (torus), with the 16x12 test card of image_map.pov: each object
// turned so that the image's seam (column 0 starts on +x) and its poles
// or rims show; one cylinder with `once` (the band y in [0, 1) only), one
// sphere with interpolate 2 (across the seam), and a sphere scaled off
// the origin to show the mapping follows the pigment's transform.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -10> look_at <0, 0.2, 0> angle 50 }
light_source { <-10, 20, -30> color rgb 1 }
background { color rgb <0.1, 0.12, 0.2> }
#declare F = finish { ambient 0.6 diffuse 0.4 }
#declare Card = "image_map_card.png"
sphere { 0, 1 pigment { image_map { png Card map_type 1 } } finish { F }
  rotate <-30, 110, 0> translate <-3.3, 1.6, 0> }
sphere { 0, 1 pigment { image_map { png Card map_type 1 interpolate 2 } } finish { F }
  rotate <40, 200, 0> translate <-0.2, 1.6, 0> }
sphere { 0, 1 pigment { image_map { png Card map_type 1 } rotate y*60 } finish { F }
  scale <1.3, 0.8, 1> translate <3.1, 1.6, 0> }
cylinder { <0, -0.8, 0>, <0, 1.6, 0>, 0.8 pigment { image_map { png Card map_type 2 } }
  finish { F } rotate <-20, 140, 0> translate <-3.4, -1.6, 0> }
cylinder { <0, -0.5, 0>, <0, 1.5, 0>, 0.8 open
  pigment { image_map { png Card map_type 2 once } } finish { F }
  rotate <-25, 80, 0> translate <-0.9, -1.5, 0> }
torus { 1, 0.45 pigment { image_map { png Card map_type 5 } } finish { F }
  rotate <-55, 30, 0> translate <2.5, -1.3, 0> }
