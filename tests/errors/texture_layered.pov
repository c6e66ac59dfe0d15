#version 3.7;
#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <1, 0, 0, 0.5> } }
#declare M = material { texture { T } }
sphere { 0, 1 material { M } }
