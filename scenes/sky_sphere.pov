// sky_sphere.pov — isolates sky_sphere: a gradient sky (scaled and
// translated so the map spans the horizon to the zenith) under a second,
// partly transmitting radial layer, the whole sky rotated; seen directly,
// in a mirror sphere, and through a transparent (rgbt) sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -6> look_at <0, 1.6, 0> angle 70 }
light_source { <-5, 10, -6> color rgb 1 }
background { rgb <1, 0, 0> } // hidden: the sky is opaque
sky_sphere {
  pigment { gradient y color_map { [0.0 rgb <0.9, 0.8, 0.7>] [0.5 rgb <0.3, 0.5, 0.9>] [1.0 rgb <0.05, 0.1, 0.4>] }
            scale 2 translate -1 }
  pigment { radial frequency 8 color_map { [0.5 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 0.6, 0.6>] } }
  rotate <-10, 20, 0>
}
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 } }
sphere { <-1.3, 1, 0>, 1 finish { reflection 1 ambient 0 diffuse 0 } }
sphere { <1.3, 1, 0>, 1 pigment { rgbt <0.6, 1, 0.6, 0.7> } }
