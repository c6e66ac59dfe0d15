// pattern_noise.pov — the noise patterns: Open Babel's sky (a gradient sky
// under a bozo cloud layer with turbulence 0.65, octaves 6, omega 0.7,
// lambda 2 and two-colour map entries, the sky rotated), a granite sphere,
// marble with turbulence, spotted; and noise-free parts that must stay
// exact: a checker floor and a plain sphere.  The noise is POV-Ray's,
// measured (src/render/noise.c, scripts/measure-noise.py): all of it exact.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -7> look_at <0, 1.8, 0> angle 75 }
light_source { <-4, 10, -6> color rgb 1 }
sky_sphere {
  pigment { gradient y color_map { [0.0 1.0 color rgb <0.2, 0.6, 0.9> color rgb <0, 0, 0.5>] }
            scale 2 translate -1 }
  pigment { bozo turbulence 0.65 octaves 6 omega 0.7 lambda 2
            color_map { [0.0 0.1 color rgb <0.85, 0.85, 0.85> color rgb <0.75, 0.75, 0.75>]
                        [0.1 0.5 color rgb <0.75, 0.75, 0.75> color rgbt <1, 1, 1, 1>]
                        [0.5 1.0 color rgbt <1, 1, 1, 1> color rgbt <1, 1, 1, 1>] }
            scale <0.2, 0.5, 0.2> }
  rotate -135 * x
}
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 scale 2 } }
sphere { <-2.6, 1, 1>, 1 pigment { granite color_map { [0 rgb 0.1] [0.5 rgb <0.7, 0.6, 0.5>] [1 rgb 1] } scale 2 } }
sphere { <0, 1, 1>, 1 pigment { marble turbulence 0.8 color_map { [0 rgb 1] [0.7 rgb <0.6, 0.6, 0.7>] [1 rgb 0.1] } scale 0.7 } }
sphere { <2.6, 1, 1>, 1 pigment { spotted color_map { [0.3 rgb <0.1, 0.3, 0.1>] [0.7 rgb <0.9, 0.8, 0.2>] } scale 0.3 } }
sphere { <0, 0.5, -2.5>, 0.5 pigment { rgb <0.9, 0.3, 0.2> } }
