// pattern_agate.pov — the agate pattern without its turbulence (agate_turb
// 0), which needs no noise and must match POV-Ray exactly: its bands across
// z on a plane facing x (the built-in brown and white map), on a scaled and
// rotated sphere, with a colour map, frequency and sine_wave.  The turbulent
// agate is noise-based:
// scenes/pattern_agate_turb.pov.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -8> look_at <0, 1, 0> angle 60 }
light_source { <-4, 10, -6> color rgb 1 }
background { rgb <0.1, 0.1, 0.2> }
plane { x, -3 pigment { agate agate_turb 0 scale 0.7 } finish { ambient 0.6 diffuse 0.4 } }
sphere { <-0.8, 1.6, 0>, 1.1
  pigment { agate agate_turb 0 color_map { [0 rgb <0.1, 0.2, 0.6>] [0.7 rgb <0.9, 0.9, 0.3>] [1 rgb 1] }
            scale <0.5, 1, 0.3> rotate <30, 40, 0> } }
sphere { <1.8, 0.2, -1>, 0.9
  pigment { agate agate_turb 0 frequency 2 phase 0.3 sine_wave scale 0.4 rotate 60 * y } }
box { <0.5, 1.8, -0.5>, <2.8, 2.8, 1.5>
  pigment { agate agate_turb 0 color_map { [0 rgb <0.8, 0.2, 0.1>] [1 rgb <0.2, 0.8, 0.3>] }
            scale 0.25 rotate 90 * x } }
