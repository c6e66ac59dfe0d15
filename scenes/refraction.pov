// refraction.pov — isolates refraction (interior { ior 1.5 }) with total
// internal reflection: a glass sphere and a glass block seen at a grazing
// angle in front of a striped wall; the block's far faces show TIR.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 1.6, -6> look_at <0, 1, 0> }
light_source { <-5, 9, -7> color rgb 1 }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
// stripes built from boxes (no pattern needed)
box { <-6, 0, 4>, <-4, 5, 4.2> pigment { color rgb <0.9, 0.1, 0.1> } }
box { <-4, 0, 4>, <-2, 5, 4.2> pigment { color rgb <0.1, 0.7, 0.1> } }
box { <-2, 0, 4>, < 0, 5, 4.2> pigment { color rgb <0.1, 0.2, 0.9> } }
box { < 0, 0, 4>, < 2, 5, 4.2> pigment { color rgb <0.9, 0.8, 0.1> } }
box { < 2, 0, 4>, < 4, 5, 4.2> pigment { color rgb <0.1, 0.8, 0.8> } }
box { < 4, 0, 4>, < 6, 5, 4.2> pigment { color rgb <0.8, 0.2, 0.8> } }
sphere { <-1.4, 1.1, 0>, 1.05
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } }
box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6>
  rotate <0, 52, 0>
  translate <1.6, 0.9, 0.5>
  pigment { color rgbt <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } }
