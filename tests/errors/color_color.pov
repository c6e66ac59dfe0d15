#version 3.7;
background { color color rgb <0.2, 0.4, 0.6> }
