// coincident_faces.pov — isolates the nearest-hit rule at coincident
// faces: a filtering box standing on an opaque one shares its bottom face
// with the other's top.  POV-Ray shows what lies beyond the face the ray
// leaves (the clear box's bottom), whichever object is declared first, for
// boxes and for meshes alike.  Four pairs: box declared clear-first and
// opaque-first, mesh clear-first and opaque-first.  All faces are exactly
// representable: where rounding makes two faces differ in the last bits
// (a `rotate 33*y rotate -33*y` on one mesh) POV-Ray shows speckle, which
// no rule can match, so that case is not here.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -6> look_at <0, 0, 0.3> angle 52 }
light_source { <-3, 10, -6> color rgb 1 }
background { rgb <0.1, 0.2, 0.3> }
#declare Clear = texture { pigment { rgbf <0.8, 0.9, 1, 0.9> } }
#declare Red = texture { pigment { rgb <1, 0.15, 0.1> } }
#declare Green = texture { pigment { rgb <0.1, 0.9, 0.2> } }
// The box from A to B as a mesh of 12 triangles, in world coordinates (a
// transformed mesh meets the ray through rounding: speckle in POV-Ray).
#macro Cube(A, B, T)
  #local P = array[8];
  #for (I, 0, 7)
    #local P[I] = <(mod(I, 2) ? B.x : A.x), (mod(div(I, 2), 2) ? B.y : A.y), (div(I, 4) ? B.z : A.z)>;
  #end
  mesh {
    triangle { P[0], P[1], P[3] } triangle { P[0], P[3], P[2] }
    triangle { P[4], P[7], P[5] } triangle { P[4], P[6], P[7] }
    triangle { P[0], P[2], P[6] } triangle { P[0], P[6], P[4] }
    triangle { P[1], P[7], P[3] } triangle { P[1], P[5], P[7] }
    triangle { P[0], P[4], P[5] } triangle { P[0], P[5], P[1] }
    triangle { P[2], P[7], P[6] } triangle { P[2], P[3], P[7] }
    texture { T }
  }
#end
// Boxes, clear one declared first (left, back).
box { <-2.6, 0, 0.6>, <-1.0, 1, 2.2> texture { Clear } }
box { <-3.0, -1, 0.2>, <-0.6, 0, 2.6> texture { Red } }
// Boxes, opaque one declared first (right, back).
box { <0.6, -1, 0.2>, <3.0, 0, 2.6> texture { Green } }
box { <1.0, 0, 0.6>, <2.6, 1, 2.2> texture { Clear } }
// Meshes, clear first (left, front).
Cube(<-2.6, 0, -2.2>, <-1.0, 1, -0.6>, Clear)
Cube(<-3.0, -1, -2.6>, <-0.6, 0, -0.2>, Red)
// Meshes, opaque first (right, front).
Cube(<0.6, -1, -2.6>, <3.0, 0, -0.2>, Green)
Cube(<1.0, 0, -2.2>, <2.6, 1, -0.6>, Clear)
