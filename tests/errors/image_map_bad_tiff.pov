// a file named .tif that is not a TIFF: the reader's complaint is passed on
plane { z, 0 pigment { image_map { tiff "image_map_bad.tif" } } }
