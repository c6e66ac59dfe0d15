// a GIF whose LZW data starts with a code that is neither a literal nor clear
plane { z, 0 pigment { image_map { gif "image_map_corrupt.gif" } } }
