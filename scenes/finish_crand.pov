// finish_crand.pov — crand: a random darkening of the diffuse light, by
// crand times a uniform number in [0, 1) at each point, per light.  The
// floor has FreeCAD's crand .01 (at most 1.8/255 darker: within the
// comparison's 2/255), the left sphere crand .3 (grainy: random per pixel
// in POV-Ray, so no pixel can be compared; see finish_crand.bound), the
// right sphere none.  Lit by two lights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 10, -6> color rgb 0.6 }
light_source { <6, 4, -8> color rgb 0.4 }
background { rgb <0.1, 0.1, 0.2> }
plane { y, 0 pigment { rgb <0.7, 0.7, 0.6> } finish { crand 0.01 diffuse 0.8 } }
sphere { <-1.3, 1, 0>, 0.9 pigment { rgb <0.9, 0.5, 0.3> } finish { crand 0.3 } }
sphere { <1.3, 1, 0>, 0.9 pigment { rgb <0.3, 0.5, 0.9> } }
