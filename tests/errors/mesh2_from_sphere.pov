#declare S = sphere { 0, 1 }
mesh2 { S }
