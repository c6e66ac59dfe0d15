// gamma must come right after the file name
plane { z, 0 pigment { image_map { png "x.png" once gamma 2.2 } } }
