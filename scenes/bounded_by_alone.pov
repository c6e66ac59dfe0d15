// bounded_by_alone.pov — in a scene of fewer objects and lights than its
// Bounding_Threshold (+MB3 in bounded_by_alone.switches, as Debian's
// povray.ini sets it; this scene has 2), POV-Ray 3.7 builds no bounding
// tree and drops the bounded_by of a sphere whatever its size: this big
// sphere shows whole, though its box (volume 27) is far bigger than its
// bounding slab's (1.5).  Without +MB3 it would keep it, as in
// bounded_by.pov.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
background { color rgb <0.1, 0.12, 0.2> }
sphere { 0, 1.5 pigment { color rgb <1, 0.35, 0.2> } finish { phong 0.5 }
  bounded_by { box { <-0.25, -2, -1.5>, <0.25, 2, 1.5> } } }
