// radiosity_sky.pov — isolates radiosity under a sky alone: no light
// source, a bluish gradient sky_sphere, a sphere and a box on a white
// plane.  Every surface is lit only by the sky its hemisphere sees
// (an ambient-occlusion look: dark contact shadows under the sphere), the
// default radiosity settings but recursion_limit 1.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity { recursion_limit 1 count 100 error_bound 0.5 nearest_count 5 }
}
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 60 }
sky_sphere {
  pigment { gradient y color_map { [0.0 rgb <0.9, 0.9, 1.0>] [1.0 rgb <0.4, 0.6, 1.0>] } }
}
plane { y, 0 pigment { rgb 0.8 } finish { diffuse 1 } }
sphere { <-0.9, 1, 0>, 1 pigment { rgb <1, 0.8, 0.6> } finish { diffuse 1 } }
box { <0.6, 0, -0.6>, <1.8, 0.8, 0.6> rotate y*30 pigment { rgb 0.7 } finish { diffuse 1 } }
