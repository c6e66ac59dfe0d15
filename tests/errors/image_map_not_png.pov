// a file that is not a PNG
plane { z, 0 pigment { image_map { png "image_map_missing.pov" } } }
