// a Radiance file stored bottom row first (+Y): refused, as only -Y N +X M is read
plane { z, 0 pigment { image_map { hdr "image_map_rotated.hdr" } } }
