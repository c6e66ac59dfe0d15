#version 3.7;
#declare Red = sphere { 0, 1 texture { pigment { rgb <1, 0, 0> } } }
object { Red texture { pigment { rgbf <0, 0, 1, 0.5> } } }
