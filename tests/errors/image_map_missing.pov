// the image file does not exist
plane { z, 0 pigment { image_map { png "no_such_image.png" } } }
