// tir_chain.pov — stability: chains of total internal reflection.  A glass
// slab seen at a grazing angle (light bounces along inside), a glass
// cylinder on its side, and a right-angle glass prism made by intersection
// (two internal reflections send the view back), high max_trace_level.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 20 }
camera { location <0, 1.5, -7> look_at <0, 0.6, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, -0.5 pigment { checker color rgb <0.9, 0.3, 0.2>, color rgb 0.9 } }
plane { z, 5 pigment { checker color rgb <0.2, 0.3, 0.9>, color rgb 0.9 } }
box { <-3, -0.45, -1>, <-1, 0.1, 1.5>
  pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 } interior { ior 1.6 } }
cylinder { <-0.6, 0.3, -1>, <0.6, 0.3, 1>, 0.8
  pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }
intersection {
  box { <-0.8, -0.45, -0.8>, <0.8, 1.1, 0.8> }
  plane { <1, 0, -1>, 0 }
  rotate <0, 45, 0>
  translate <2.2, 0, 0>
  pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 } interior { ior 1.5 }
}
