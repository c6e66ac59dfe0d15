#version 3.7;
#include "woods.inc"
