#version 3.7;
#include "shapes.inc"
