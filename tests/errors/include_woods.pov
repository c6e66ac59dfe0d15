#version 3.7;
#include "woods.inc"
box { 0, 1 texture { T_Wood1 } }
