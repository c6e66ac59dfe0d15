// a TGA file cut short in its pixels
plane { z, 0 pigment { image_map { tga "image_map_short.tga" } } }
