light_source { color rgb 1 spotlight point_at <0, 0, 0> }
