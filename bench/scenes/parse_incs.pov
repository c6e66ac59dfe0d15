// bench: macros of POV-Ray's math.inc and transforms.inc in a loop: each of
// N spheres is placed and oriented through VPerp_To_Vector, VRotationD,
// VProject_Plane, VWith_Len, Reorient_Trans, Axis_Rotate_Trans and
// Rotate_Around_Trans.
#version 3.7;
#ifndef (N) #declare N = 10000; #end
#include "math.inc"
#include "transforms.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 0, -30> look_at 0 }
light_source { <10, 20, -30>, rgb 1 }
#declare S = seed(11);
#declare I = 0;
#while (I < N)
  #local D = <rand(S), rand(S), rand(S)> - 0.5 + 0.01;
  #local Perp = VPerp_To_Vector(D);
  #local Ang = VRotationD(x, VProject_Plane(D, z) + 0.001 * y, z);
  #local P = VWith_Len(D, 5 + 5 * rand(S));
  sphere { 0, 0.2
    scale <1, 0.5 + rand(S), 1>
    transform { Reorient_Trans(y, Perp) }
    transform { Axis_Rotate_Trans(D, Ang) }
    translate P
    transform { Rotate_Around_Trans(<0, 10 * rand(S), 0>, <1, 0, 0>) }
    pigment { rgb <rand(S), rand(S), rand(S)> }
  }
  #declare I = I + 1;
#end
