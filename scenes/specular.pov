// specular.pov — isolates specular (Blinn) highlights: specular amount (top
// row) and roughness (bottom row).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 50 }
light_source { <6, 7, -10> color rgb 1 }
#declare P = pigment { color rgb <0.7, 0.2, 0.15> }
sphere { <-3, 1.2, 0>, 0.95 pigment { P } finish { specular 0.2 } }
sphere { <-1, 1.2, 0>, 0.95 pigment { P } finish { specular 0.5 } }
sphere { < 1, 1.2, 0>, 0.95 pigment { P } finish { specular 0.8 } }
sphere { < 3, 1.2, 0>, 0.95 pigment { P } finish { specular 1.0 } }
sphere { <-3, -1.2, 0>, 0.95 pigment { P } finish { specular 0.9 roughness 0.5 } }
sphere { <-1, -1.2, 0>, 0.95 pigment { P } finish { specular 0.9 roughness 0.1 } }
sphere { < 1, -1.2, 0>, 0.95 pigment { P } finish { specular 0.9 roughness 0.02 } }
sphere { < 3, -1.2, 0>, 0.95 pigment { P } finish { specular 0.9 roughness 0.004 } }
