#include "functions.inc"
#declare V = f_sphere(1, 0, 0, 1);
