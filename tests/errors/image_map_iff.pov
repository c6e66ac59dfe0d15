// iff (Amiga IFF) is not read yet
plane { z, 0 pigment { image_map { iff "x.iff" } } }
