// bounded_by.pov — POV-Ray 3.7's Remove_Bounds (on by default): every
// object here is bounded by a thin upright slab through its middle, deep
// enough to hold it from front to back, so where a bound is kept only the
// part seen through the slab shows, and where POV-Ray drops it the whole
// object shows.  A shape's bound is dropped when its box holds no more
// volume than the slab's (0.5 x 3 x 3 = 4.5): the sphere, triangle, small
// cylinder, cone and torus, disc, polygon, mesh and the inverse sphere;
// it is kept for the turned box, the big cylinder and cone and the floor
// plane (bounded by a small box).  Kept always: intersection, difference,
// merge, union (Split_Unions is off) and the quadric.  bounded_by_kept.pov
// renders this scene with -UR, bounded_by_split.pov with +SU, and
// bounded_by_alone.pov shows the rule of a scene of few objects.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -14> look_at <0, 0.9, 0> angle 42 }
light_source { <-6, 12, -10> color rgb 1 }
light_source { <8, 6, -6> color rgb 0.35 }
background { color rgb <0.1, 0.12, 0.2> }
#declare Slab = box { <-0.25, -1.5, -1.5>, <0.25, 1.5, 1.5> }
#declare C1 = pigment { color rgb <1, 0.35, 0.2> }
#declare C2 = pigment { color rgb <0.3, 0.85, 0.35> }
#declare C3 = pigment { color rgb <0.35, 0.5, 1> }
#declare C4 = pigment { color rgb <0.95, 0.85, 0.25> }
plane { y, -1 pigment { checker color rgb 0.75, color rgb 0.35 }
  bounded_by { box { <-1, -2, -1>, <1, 0, 1> } } }
// Row 1 (back): always dropped, then dropped by volume.
sphere { 0, 0.8 pigment { C1 } bounded_by { object { Slab } } translate <-4.5, 3.2, 3> }
box { -0.7, 0.7 rotate <20, 30, 0> pigment { C2 } bounded_by { object { Slab } } translate <-2.7, 3.2, 3> }
triangle { <-0.8, -0.8, 0>, <0.8, -0.8, 0>, <0, 0.8, 0.3> pigment { C3 }
  bounded_by { object { Slab } } translate <-0.9, 3.2, 3> }
cylinder { -0.7 * y, 0.7 * y, 0.7 pigment { C4 } bounded_by { object { Slab } } translate <0.9, 3.2, 3> }
cone { -0.7 * y, 0.7, 0.7 * y, 0.2 pigment { C1 } bounded_by { object { Slab } } translate <2.7, 3.2, 3> }
torus { 0.55, 0.2 rotate -70 * x pigment { C2 } bounded_by { object { Slab } } translate <4.5, 3.2, 3> }
// Row 2: dropped by volume, then kept by volume.
disc { 0, <0, 0.3, -1>, 0.8 pigment { C3 } bounded_by { object { Slab } } translate <-4.5, 1.2, 1> }
polygon { 5, <-0.8, -0.8>, <0.8, -0.8>, <0.8, 0.5>, <0, 0.9>, <-0.8, 0.5> rotate 40 * y pigment { C4 }
  bounded_by { object { Slab } } translate <-2.7, 1.2, 1> }
mesh { triangle { <-0.8, -0.8, -0.3>, <0.8, -0.8, 0.3>, <0, 0.8, 0> }
  triangle { <-0.8, -0.8, -0.3>, <0, 0.8, 0>, <-0.6, 0.7, 0.4> }
  pigment { C1 } bounded_by { object { Slab } } translate <-0.9, 1.2, 1> }
cylinder { -y, y, 0.8 pigment { C2 } bounded_by { object { Slab } } translate <0.9, 1.2, 1> }
cone { -y, 0.9, y, 0.3 pigment { C3 } bounded_by { object { Slab } } translate <2.7, 1.2, 1> }
sphere { 0, 0.8 inverse pigment { C4 } bounded_by { object { Slab } } clipped_by { sphere { 0, 0.81 } }
  translate <4.5, 1.2, 1> }
// Row 3 (front): compound objects and the quadric keep their bounds.
// (Not matched, left out: a quadric both clipped_by and bounded_by, which
// POV-Ray draws unbounded here.)
intersection { sphere { 0, 0.85 } box { -0.7, 0.7 } pigment { C1 } bounded_by { object { Slab } }
  translate <-4.5, -0.1, -1> }
difference { sphere { 0, 0.8 } cylinder { -z, z, 0.35 } pigment { C2 } bounded_by { object { Slab } }
  translate <-2.7, -0.1, -1> }
merge { sphere { -0.3 * x, 0.6 } sphere { 0.3 * x, 0.6 } pigment { C3 } bounded_by { object { Slab } }
  translate <-0.9, -0.1, -1> }
union { sphere { -0.35 * x, 0.55 } box { <0, -0.5, -0.5>, <0.8, 0.5, 0.5> } pigment { C4 }
  bounded_by { object { Slab } } translate <0.9, -0.1, -1> }
quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.36 pigment { C1 } bounded_by { object { Slab } }
  translate <2.7, -0.1, -1> }
// A bound that does enclose its object: the same picture either way.
torus { 0.55, 0.2 rotate -70 * x pigment { C2 } bounded_by { sphere { 0, 0.8 } } translate <4.5, -0.1, -1> }
