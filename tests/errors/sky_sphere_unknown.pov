#version 3.7;
sky_sphere { pigment { rgb 1 } emision 2 }
