// image_map_formats.pov — image_map files in the formats povtrace reads
// without its OpenImageIO module: the 16x12 test card of image_map.pov as
// PNG, GIF (87a, a palette), TGA, JPEG and Radiance HDR (the others made
// from the PNG: ppmtogif and oiiotool, same sample values).  Files that
// say nothing of their encoding are decoded as POV-Ray does (measured):
// PNG, GIF, TGA, JPEG as sRGB; HDR as linear.  povtrace decodes TGA, GIF
// and HDR itself and JPEG through libjpeg; TIFF and OpenEXR, which need
// the module, are in image_map_module.pov.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2, 1.5, -5> look_at <2, 1.5, 0> right x*4.2 up y*3.15 }
background { color rgb <0.1, 0.12, 0.2> }
#declare F = finish { ambient 1 diffuse 0 }
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { png "image_map_card.png" } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <0.05, 2.1, 0> }
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { gif "image_map_card.gif" } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <1.05, 2.1, 0> }
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { tga "image_map_card.tga" } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <2.05, 2.1, 0> }
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { jpeg "image_map_card.jpg" } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <3.05, 2.1, 0> }
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { hdr "image_map_card.hdr" } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <2.05, 1.1, 0> }
// The gamma override applies to the other readers too; once.
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { tga "image_map_card.tga" gamma 1.0 interpolate 2 } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <3.05, 1.1, 0> }
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { jpeg "image_map_card.jpg" once } scale 0.6 scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <1.05, 0.1, 0> }
// A GIF's palette index: entry 0 of the card's palette let through.
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { gif "image_map_card.gif" transmit 0, 1 } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <2.05, 0.1, 0> }
