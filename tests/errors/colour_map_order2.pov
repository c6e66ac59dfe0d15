#version 3.7;
sphere { 0, 1 pigment { marble color_map { [0 0.5 rgb 0 rgb 1] [0.7 0.6 rgb 1 rgb 0] } } }
