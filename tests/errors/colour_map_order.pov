#version 3.7;
sphere { 0, 1 pigment { gradient y color_map { [0.6 rgb 1] [0.2 rgb 0] } } }
