// brilliance.pov — isolates diffuse brilliance (and the diffuse amount):
// brilliance 0.3, 1, 3, 8 on the top row; diffuse 0.2, 0.5, 0.8, 1.0 below.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 50 }
light_source { <-8, 4, -6> color rgb 1 }
#declare P = pigment { color rgb <0.85, 0.8, 0.7> }
sphere { <-3, 1.2, 0>, 0.95 pigment { P } finish { ambient 0.05 brilliance 0.3 } }
sphere { <-1, 1.2, 0>, 0.95 pigment { P } finish { ambient 0.05 brilliance 1 } }
sphere { < 1, 1.2, 0>, 0.95 pigment { P } finish { ambient 0.05 brilliance 3 } }
sphere { < 3, 1.2, 0>, 0.95 pigment { P } finish { ambient 0.05 brilliance 8 } }
sphere { <-3, -1.2, 0>, 0.95 pigment { P } finish { ambient 0.05 diffuse 0.2 } }
sphere { <-1, -1.2, 0>, 0.95 pigment { P } finish { ambient 0.05 diffuse 0.5 } }
sphere { < 1, -1.2, 0>, 0.95 pigment { P } finish { ambient 0.05 diffuse 0.8 } }
sphere { < 3, -1.2, 0>, 0.95 pigment { P } finish { ambient 0.05 diffuse 1.0 } }
