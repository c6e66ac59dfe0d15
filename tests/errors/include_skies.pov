#version 3.7;
#include "colors.inc"
#include "skies.inc"
