// a gif that is not there
plane { z, 0 pigment { image_map { gif "absent.gif" } } }
