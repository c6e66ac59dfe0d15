#version 3.7;
sphere { 0, 1 pigment { rgb 1 color_map { [0 rgb 0] [1 rgb 1] } } }
