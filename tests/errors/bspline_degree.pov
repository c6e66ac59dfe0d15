// povtrace extension: degrees 1 to 3 only
bspline_patch { degree 4, 1
  knots_u { 0, 0, 1, 1 }
  knots_v { 0, 0, 1, 1 }
  control_points { 2, 2, <0,0,0>, <1,0,0>, <0,0,1>, <1,0,1> } }
