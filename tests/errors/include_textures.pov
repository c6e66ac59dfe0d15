#version 3.7;
#include "textures.inc"
sphere { 0, 1 texture { Water } }
