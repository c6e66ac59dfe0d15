// bounded_by_kept.pov — bounded_by.pov with Remove_Bounds off (-UR, in
// bounded_by_kept.switches): every bound is kept.
#include "bounded_by.pov"
