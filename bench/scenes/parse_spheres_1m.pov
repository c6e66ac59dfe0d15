// bench: parse_spheres.pov with N = 1,000,000 spheres (memory and speed at scale).
#declare N = 1000000;
#include "parse_spheres.pov"
