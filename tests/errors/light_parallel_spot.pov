light_source { <0, 5, 0> color rgb 1 spotlight parallel point_at 0 }
