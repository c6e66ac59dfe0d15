// teapot.pov — POV-Ray's Utah teapot: the 32 bicubic patches of the
// Debian sample's teapot.inc (type 1, flatness 0.0001, u_steps 5 v_steps 5,
// included in place from povray-examples), with a simple texture and the
// sample's camera, light and floor (the sample's teapot.pov itself needs
// quadric and metals.inc, not supported yet).  Run by tests/patch_teapot.sh,
// which finds teapot.inc and skips without povray-examples.
// (In scenes/patch_ext/: it needs teapot.inc, which make-references.sh
// does not provide; its reference is made by tests/patch_teapot.sh --make-reference.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Teapot_Texture = texture { pigment { color rgb <0.9, 0.5, 0.3> } finish { phong 0.6 } }
#declare Teapot_Orientation = <-110, 20, 0>;
#include "teapot.inc"
camera { location <0, 0, -10> angle 55 up y right x*4/3 }
light_source { <10, 40, -30> color rgb 1 }
plane { y, -8 pigment { checker color rgb 0, color rgb 0.8 scale 5 } }
