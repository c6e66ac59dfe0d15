// fog.pov — isolates constant fog (fog_type 1): spheres at growing
// distances fading into it, a mirror whose reflected rays are fogged too,
// and the background (rays that miss take the fog colour); a second fog
// layer with filter and transmit over the first.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1.2, 0> angle 60 }
light_source { <-6, 12, -8> color rgb 1 }
background { rgb <0.1, 0.2, 0.6> }
plane { y, 0 pigment { checker color rgb <0.8, 0.7, 0.5> color rgb <0.2, 0.3, 0.2> scale 2 } }
#for (I, 0, 5)
  sphere { <-5 + I * 2, 1, I * 6>, 1 pigment { rgb <1, 0.3 + 0.1 * I, 0.2> } }
#end
box { <2, 0, -3>, <2.3, 3, 1> finish { reflection 0.9 ambient 0 diffuse 0.1 } rotate y * -30 }
fog { fog_type 1 distance 25 color rgb <0.7, 0.75, 0.8> }
fog { distance 80 color rgbft <0.9, 0.5, 0.3, 0.4, 0.2> }
