#version 3.7;
#include "skies.inc"
