#version 3.7;
#include "textures.inc"
