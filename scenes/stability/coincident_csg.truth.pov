// coincident_csg.truth.pov — the ground truth of coincident_csg.pov: the
// same scene with the intersection of two equal spheres replaced by the
// sphere it equals exactly (rendered by POV-Ray).  Original comment:
// CSG with coincident surfaces.  A box
// differenced with a box whose front face lies exactly in the first one's
// front face, a union of two boxes sharing a face (internal surface on
// the outer boundary), and an intersection of two equal spheres (the
// exact result is the sphere itself: see coincident_csg.note).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 0.5, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, -1 pigment { color rgb 0.6 } }
difference {
  box { <-1, -1, -0.5>, <1, 1, 0.5> pigment { color rgb <1, 0.4, 0.2> } }
  box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.2> pigment { color rgb <0.3, 0.9, 0.4> } }
  translate <-1.8, 0, 0>
}
union {
  box { <-0.6, -1, -0.5>, <0, 0.5, 0.5> pigment { color rgb <0.4, 0.6, 1> } }
  box { <0, -1, -0.5>, <0.6, 0.5, 0.5> pigment { color rgb <0.9, 0.9, 0.3> } }
  translate <0.4, 0, 0>
}
sphere { 0, 0.8 pigment { color rgb <0.9, 0.3, 0.8> } translate <2.3, 0, 0> }
