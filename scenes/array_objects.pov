// Isolates: objects stored in an array and placed with object { A[i] }
// (each use is a copy, so modifiers do not change the array's element).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 8, -6> color White }
#declare Shapes = array[3] {
    sphere { 0, 0.6 },
    box { -0.5, 0.5 },
    cylinder { -0.5*y, 0.5*y, 0.4 }
}
#declare I = 0;
#while (I < 3)
    object { Shapes[I] translate <(I - 1) * 1.6, 0.6, 0>
             pigment { color rgb <1 - I/2, 0.4, I/2> } finish { phong 0.6 } }
    #declare I = I + 1;
#end
object { Shapes[0] scale 0.3 translate <0, 0.3, -1.5> pigment { Yellow } }
plane { y, 0 pigment { checker White, Gray50 } }
