// pattern_gradient.pov — isolates the gradient pattern and colour maps:
// colour_map and color_map spellings, steps (two entries at one value), the
// two-colour entry form [f0 f1 c0 c1] (Open Babel), a declared map,
// frequency, phase, the three wave shapes, pattern transforms, a
// pigment_map, and filter/transmit blended through a map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 12, -8> color rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Sunset = colour_map {
  [0.0 rgb <0.9, 0.2, 0.1>]
  [0.4 rgb <1.0, 0.8, 0.2>]
  [0.4 rgb <0.2, 0.3, 0.9>]
  [1.0 rgb <0.9, 0.9, 1.0>]
}
// the floor: a diagonal gradient, scaled, through the declared map
plane { y, 0
  pigment { gradient <1, 0, 1> color_map { Sunset } scale 1.7 rotate y * 10 } }
// Open Babel's two-colour entries, gradient y with translate and scale
sphere { <-3, 1, 0>, 1
  pigment { gradient y color_map { [0.0 0.5 color rgb <0.1, 0.5, 1> color rgb <0, 0, 0.3>]
                                   [0.5 1.0 color rgb <1, 1, 0> color rgb <1, 0.3, 0>] }
            scale 2 translate -1 } }
// frequency and phase, triangle wave
sphere { <-1, 1, 0>, 1
  pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 1, 0.5>] }
            frequency 2.5 phase 0.3 triangle_wave } }
// sine wave, rotated pattern
sphere { <1, 1, 0>, 1
  pigment { gradient z sine_wave color_map { [0.2 rgb 0.1] [0.8 rgb <1, 0.9, 0.6>] }
            scale 0.6 rotate <30, 40, 0> } }
// pigment_map: a checker and a solid blended along y
box { <2.2, 0, -0.8>, <3.8, 2, 0.8>
  pigment { gradient y ramp_wave
            pigment_map { [0.0 checker color rgb 1 color rgb 0 scale 0.25]
                          [0.5 color rgb <0.2, 0.7, 0.3>]
                          [1.0 gradient x color_map { [0 rgb <1, 0, 1>] [1 rgb <0, 1, 1>] }] }
            scale 2 } }
// transmit through a map: the floor shows through the bands
box { <-4, 0.01, -2.8>, <4, 0.6, -2.4>
  pigment { gradient x frequency 0.5
            color_map { [0.0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 0.2, 0.2, 0.2>] [1.0 rgbf <0.2, 1, 0.2, 0.8>] } } }
