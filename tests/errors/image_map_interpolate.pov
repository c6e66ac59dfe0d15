// interpolate takes 0, 2 or 4
plane { z, 0 pigment { image_map { png "x.png" interpolate 3 } } }
