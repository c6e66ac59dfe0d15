// map_type 3 and 4 are "still under development" in POV-Ray: refused
plane { z, 0 pigment { image_map { png "x.png" map_type 3 } } }
