// interior_fade.pov — isolates an interior's fade_distance, fade_power and
// fade_color: light is attenuated along the stretch a ray travels inside
// (power law 1 / (1 + (d / fade_distance)^fade_power), exponential from
// fade_power 1000 on, tinted by fade_color), for camera rays through the
// glass and for the shadow feelers that cross it.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 50 }
light_source { <-3, 9, -5>, rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.5 } }
plane { z, 4 pigment { rgb <0.8, 0.85, 1> } }
#declare Glass = pigment { rgbf <1, 1, 1, 0.95> }
sphere { <-2.4, 0.8, 0>, 0.8 pigment { Glass } finish { phong 0.5 }
         interior { ior 1.3 fade_distance 0.6 fade_power 1 } }
sphere { <-0.8, 0.8, 0>, 0.8 pigment { Glass } finish { phong 0.5 }
         interior { ior 1.5 fade_distance 0.8 fade_power 2 fade_color <0.9, 0.3, 0.2> } }
box { <0.1, 0.05, -0.6>, <1.3, 1.6, 0.6> rotate 20*y pigment { rgbt <1, 1, 1, 1> }
      interior { ior 1 fade_distance 0.7 fade_power 1001 fade_color <0.2, 0.6, 1> } }
cylinder { <2.3, 0.05, 0>, <2.3, 1.8, 0>, 0.6 pigment { rgbt <0.9, 1, 0.9, 0.9> }
           interior { ior 1.2 fade_distance 1.2 fade_power 0.5 } }
