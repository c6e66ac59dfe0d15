// gif needs the OpenImageIO reader, not there yet
plane { z, 0 pigment { image_map { gif "x.gif" } } }
