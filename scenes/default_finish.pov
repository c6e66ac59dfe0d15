// default_finish.pov — isolates #default finishes: a finish block (an
// object's, a texture's, a declared one) starts from the #default finish in
// force where it is parsed, as POV-Ray 3.7 does, and #default { finish }
// itself builds on the previous default.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#default { texture { finish { ambient 0.5 diffuse 0.3 } } }
#declare F = finish { phong 0.6 };
#default { finish { specular 0.4 } }
camera { location <0, 0, -7> look_at 0 angle 40 }
light_source { <-4, 8, -6>, rgb 1 }
sphere { <-2.2, 0, 0>, 1 pigment { rgb <1,0.3,0.2> } finish { F } }
sphere { <0, 0, 0>, 1 texture { pigment { rgb <0.2,0.8,0.3> } finish { brilliance 2 } } }
sphere { <2.2, 0, 0>, 1 pigment { checker rgb 1, rgb <0.2,0.3,1> scale 0.3 } finish { roughness 0.01 } }
