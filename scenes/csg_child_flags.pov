// csg_child_flags.pov — isolates no_image, no_reflection and no_shadow on
// the children of CSG objects.  POV-Ray 3.7 hides a flagged child of a
// union or merge from that kind of ray as if it were not there (a merge
// then keeps the other child's surface inside it), and ignores the flags
// of an intersection's or a difference's children.  Each group is two
// overlapping spheres over a mirror floor, so camera, reflected and shadow
// rays all meet them.  (Not here: a merge child with no_shadow, which
// povtrace does not match yet; see src/shapes/csg.c.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -10> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8>, rgb 1 }
plane { y, 0 pigment { rgb 0.8 } finish { reflection 0.4 } }
#declare L = <-0.45, 0.8, 0>;
#declare R = < 0.45, 0.8, 0>;
// back row: union and merge, a child without the camera
union { sphere { L, 0.8 no_image } sphere { R, 0.8 } pigment { rgb <1, 0.3, 0.2> } translate <-3, 0, 2> }
merge { sphere { L, 0.8 no_image } sphere { R, 0.8 } pigment { rgb <0.2, 0.8, 0.3> } translate <0, 0, 2> }
merge { sphere { L, 0.8 no_reflection } sphere { R, 0.8 } pigment { rgb <0.3, 0.4, 1> } translate <3, 0, 2> }
// front row: a union child without reflection and without shadow; the
// flags of intersection and difference children change nothing
union { sphere { L, 0.8 no_reflection } sphere { R, 0.8 no_shadow } pigment { rgb <1, 0.8, 0.2> } translate <-3, 0, -1.5> }
intersection { sphere { L, 0.8 no_image no_shadow } sphere { R, 0.8 no_reflection } pigment { rgb <0.9, 0.3, 0.9> } translate <0, 0, -1.5> }
difference { sphere { L, 0.8 no_shadow } sphere { R, 0.8 no_image } pigment { rgb <0.3, 0.9, 0.9> } translate <3, 0, -1.5> }
