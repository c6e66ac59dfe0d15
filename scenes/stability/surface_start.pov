// surface_start.pov — stability: secondary rays that start on surfaces.
// Spheres resting on a mirror floor and on each other (contact points),
// a cylinder lying on the floor (a contact line), a torus lit at a grazing
// angle (shadow rays leaving a curved surface), and a mirror box.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 2.2, -7> look_at <0, 0.3, 0> angle 45 }
light_source { <-8, 1.2, -3> color rgb 1 }
light_source { <3, 9, -6> color rgb 0.5 }
plane { y, 0 pigment { color rgb 0.5 } finish { reflection 0.4 } }
sphere { <-2, 0.6, 0>, 0.6 pigment { color rgb <1, 0.4, 0.2> } finish { reflection 0.3 } }
sphere { <-2, 1.6, 0>, 0.4 pigment { color rgb <0.3, 0.9, 0.4> } }
cylinder { <-0.8, 0.3, -1>, <0.8, 0.3, 1>, 0.3 pigment { color rgb <0.4, 0.6, 1> } finish { reflection 0.2 } }
torus { 0.7, 0.25 translate <2, 0.25, 0> pigment { color rgb <0.9, 0.9, 0.3> } finish { phong 0.6 } }
box { <-0.5, 0, 1.5>, <0.5, 1, 2.5> pigment { color rgb 0.1 } finish { reflection 0.8 } }
