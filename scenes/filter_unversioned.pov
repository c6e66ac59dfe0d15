// filter_unversioned.pov — isolates the opacity rule of a scene without
// #version (VTK's exporter writes none): POV-Ray 3.7 then follows 3.62,
// where a filtering surface keeps 1 - filter * max(r, g, b) - transmit of
// its ambient + diffuse light instead of 3.7's 1 - filter - transmit.
// Closed spheres (two filtering surfaces per ray) and a disc over a
// chequered plane; highlights stay unscaled.
global_settings { assumed_gamma 1.0 }
background { color rgb <1, 1, 1> }
camera { location <0, 2, -6> look_at <0, 0.3, 0> angle 45 }
light_source { <-3, 5, -4> color rgb <1, 1, 0.8> }
plane { y, -1 pigment { checker color rgb 0.2 color rgb 0.8 } }
sphere { <-1.6, 0, 0>, 0.8
  texture { pigment { color rgbf <0.9, 0.2, 0.2, 0.5> } finish { ambient 0 diffuse 1 } } }
sphere { <0, 0, 0>, 0.8
  texture { pigment { color rgbft <0.3, 0.6, 0.2, 0.4, 0.3> }
            finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 40 } } }
disc { <1.6, 0, 0>, <0, 0.3, -1>, 0.8
  texture { pigment { color rgbf <0.2, 0.4, 0.9, 0.9> } finish { ambient 0.2 diffuse 0.8 } } }
