// Isolates: objects stored in an array and placed with object { A[i] }
// (each use is a copy, so modifiers do not change the array's element),
// and textures, pigments and finishes taken from array elements
// (texture { T[i][j] }, pigment { P[i] }, finish { F[i] }), with an
// initialiser that leaves a comma out (POV-Ray 3.7 allows it).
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
#declare Tex = array[2][2] {
    { texture { pigment { Red } }, texture { pigment { Green } finish { phong 1 } } }
    { texture { pigment { Blue } }, texture { pigment { White } } }
}
#declare Pig = array[2] { pigment { Orange } pigment { checker Black, White scale 0.1 } }
#declare Fin = array[1] { finish { ambient 0.4 diffuse 0.3 } }
sphere { <-1.6, 0.25, -1.3>, 0.25 texture { Tex[0][1] } }
sphere { <-0.8, 0.25, -1.3>, 0.25 texture { Tex[1][0] } }
sphere { < 0.8, 0.25, -1.3>, 0.25 pigment { Pig[1] } finish { Fin[0] } }
sphere { < 1.6, 0.25, -1.3>, 0.25 texture { pigment { Pig[0] } finish { Fin[0] } } }
plane { y, 0 pigment { checker White, Gray50 } }
