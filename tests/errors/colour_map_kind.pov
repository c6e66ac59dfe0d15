#version 3.7;
#declare P = pigment_map { [0 rgb 1] [1 rgb 0] }
sphere { 0, 1 pigment { bozo color_map { P } } }
