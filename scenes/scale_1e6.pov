// scale_1e6.pov — isolates scale invariance: basics.pov with every length
// multiplied by 1e6 (camera, light, objects).  It is compared with
// reference/basics.png (see scale_1e6.reference): povtrace's tolerances are
// relative, so the picture must not change.  (POV-Ray itself, with its
// absolute epsilons, is not used for this one.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare S = 1e6;
camera { location <0, 2, -6>*S look_at <0, 0.6, 0>*S }
light_source { <-4, 8, -6>*S color rgb <1, 1, 1> }
plane { y, 0 pigment { color rgb <0.6, 0.6, 0.6> } }
sphere { <-1.6, 1, 0.5>*S, 1*S pigment { color rgb <0.9, 0.2, 0.2> } }
box { <0.3, 0, -0.4>*S, <2.1, 1.4, 1.2>*S pigment { color rgb <0.2, 0.4, 0.9> } }
sphere { <0.2, 0.35, -1.6>*S, 0.35*S pigment { color rgb <0.2, 0.8, 0.3> } }
