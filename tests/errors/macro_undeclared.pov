#macro Area(R)
  pi * R * Rr
#end
#declare A = Area(2);
