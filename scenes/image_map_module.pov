// image_map_module.pov — image_map files in the formats povtrace still
// reads through its OpenImageIO module (loaded only for them: 0.3-0.45 s
// and ~128 MB per start): the 16x12 test card of image_map.pov as TIFF
// and OpenEXR (made from the PNG with oiiotool, same sample values).
// Files that say nothing of their encoding are decoded as POV-Ray does
// (measured): TIFF and EXR as linear.  The other formats are in
// image_map_formats.pov.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2, 1.5, -5> look_at <2, 1.5, 0> right x*4.2 up y*3.15 }
background { color rgb <0.1, 0.12, 0.2> }
#declare F = finish { ambient 1 diffuse 0 }
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { tiff "image_map_card.tif" } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <0.05, 1.1, 0> }
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { exr "image_map_card.exr" } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <1.05, 1.1, 0> }
// The gamma override applies to the module's readers too.
box { <0, 0, 0>, <1, 0.75, 0.01> pigment { image_map { tiff "image_map_card.tif" gamma srgb } scale <1, 0.75, 1> }
  finish { F } scale 0.95 translate <0.05, 0.1, 0> }
