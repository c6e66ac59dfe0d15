// extents.pov — min_extent() and max_extent(): the corners of an object's
// bounding box, for the shapes and CSG where povtrace's box is POV-Ray
// 3.7's (see doc/language.md for where they differ).
#version 3.7;
#macro E(N, O)
  #debug concat(N, ": ", vstr(3, min_extent(O), ",", 0, 4), " / ", vstr(3, max_extent(O), ",", 0, 4), "\n")
#end
E("sphere", sphere { <1, 2, 3>, 2 })
E("sphere rotated", sphere { <0, 0, 0>, 1 rotate 45*z translate <1, 0, 0> })
E("sphere scaled", sphere { <0, 0, 0>, 1 scale <1, 2, 3> translate x })
E("box rotated", box { <-1, -2, -3>, <1, 2, 3> rotate 30*y })
E("cylinder", cylinder { <0, 0, 0>, <0, 2, 0>, 0.5 })
E("cylinder z", cylinder { <0, 0, 0>, <0, 0, 2>, 0.5 open })
E("cone", cone { <0, 0, 0>, 1, <0, 2, 0>, 0.5 })
E("torus", torus { 2, 0.5 translate y })
E("union", union { sphere { 0, 1 } sphere { x*3, 1 } })
E("merge", merge { sphere { 0, 1 } box { <2, -1, -1>, <4, 0.5, 2> } })
E("intersection", intersection { sphere { 0, 1 } sphere { x*1.5, 1 } })
E("difference", difference { sphere { 0, 1 } sphere { x*1.5, 1 } })
E("mesh", mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 2> } triangle { <0, 0, 0>, <-1, 0, 0>, <0, -1, -2> } })
E("ellipsoid quadric", quadric { <1, 4, 9>, <0, 0, 0>, <0, 0, 0>, -1 })
E("bounded_by", sphere { 0, 1 bounded_by { box { -2, 2 } } })
E("clipped_by", sphere { 0, 1 clipped_by { box { -0.5, 0.5 } } })
E("inverse", sphere { 0, 1 inverse })
#declare Ball = sphere { 0, 1 }
E("identifier scaled", object { Ball scale 2 })
#declare Balls = array[2] { sphere { 0, 1 }, sphere { y, 3 } }
E("array element", Balls[1])
#declare Floor = plane { y, 0 }
#debug concat("plane: ", vstr(3, min_extent(Floor), ",", 0, 0), "\n")
#debug concat("plane: ", vstr(3, max_extent(Floor), ",", 0, 0), "\n")
#declare Cut = union { sphere { 0, 1 } plane { y, 0 } }
#debug concat("union with a plane: ", vstr(3, min_extent(Cut), ",", 0, 0), "\n")
