// bounded_by_split.pov — bounded_by.pov with Split_Unions on (+SU, in
// bounded_by_split.switches): the union loses its bound too.
#include "bounded_by.pov"
