// fog_turbulence.pov — isolates fog turbulence: a constant fog stirred by
// turbulence (a vector amount, octaves, omega, lambda, turb_depth .7, where
// the depth reaches its floor at some pixels) and a ground fog with the
// default turbulence settings over it, on a checker floor and spheres at
// growing distances; the mirror's reflected rays are fogged too, and rays
// that miss keep the plain fog (infinite depth: the turbulence factor is 1).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1.2, 0> angle 60 }
light_source { <-6, 12, -8> color rgb 1 }
background { rgb <0.1, 0.2, 0.6> }
plane { y, 0 pigment { checker color rgb <0.8, 0.7, 0.5> color rgb <0.2, 0.3, 0.2> scale 2 } }
#for (I, 0, 5)
  sphere { <-5 + I * 2, 1, I * 6>, 1 pigment { rgb <1, 0.3 + 0.1 * I, 0.2> } }
#end
box { <2, 0, -3>, <2.3, 3, 1> finish { reflection 0.9 ambient 0 diffuse 0.1 } rotate y * -30 }
fog { fog_type 1 distance 30 color rgb <0.7, 0.75, 0.8>
      turbulence <0.6, 0.3, 0.9> octaves 5 omega 0.6 lambda 2.2 turb_depth 0.7 }
fog { fog_type 2 fog_offset 0.5 fog_alt 1.5 distance 12 color rgb <0.9, 0.85, 0.7> turbulence 0.8 }
