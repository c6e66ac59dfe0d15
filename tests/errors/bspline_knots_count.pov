// povtrace extension: a knot vector needs points + degree + 1 knots
bspline_patch { degree 3, 1
  knots_u { 0, 0, 0, 1, 1, 1 }
  knots_v { 0, 0, 1, 1 }
  control_points { 4, 2, <0,0,0>, <1,0,0>, <0,0,1>, <1,0,1>,
    <0,0,2>, <1,0,2>, <0,0,3>, <1,0,3> } }
