#include "colors.inc"
#declare C = CH2RGB(120);
