// uv_mapping belongs in a texture or pigment, not in a finish
sphere { 0, 1 texture { finish { uv_mapping } } }
