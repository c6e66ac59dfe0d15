#version 3.7;
sphere { 0, 1 pigment { bozo agate_turb 0.5 } }
