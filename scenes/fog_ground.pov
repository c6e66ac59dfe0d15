// fog_ground.pov — isolates ground fog (fog_type 2): density 1 below
// fog_offset, thinning above it at the rate fog_alt, measured along a
// tilted up vector; columns rising out of it and the sky above.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -10> look_at <0, 1.5, 0> angle 65 }
light_source { <-6, 12, -8> color rgb 1 }
background { rgb <0.3, 0.4, 0.7> }
plane { y, 0 pigment { checker color rgb <0.7, 0.6, 0.4> color rgb <0.3, 0.2, 0.1> } }
#for (I, 0, 6)
  cylinder { <-6 + I * 2, 0, 4 + I * 3>, <-6 + I * 2, 5, 4 + I * 3>, 0.5 pigment { rgb <0.9, 0.2 + 0.1 * I, 0.1> } }
#end
fog { fog_type 2 distance 8 color rgb <0.9, 0.9, 0.95> fog_offset 0.5 fog_alt 1.2 up <0.1, 1, 0> }
