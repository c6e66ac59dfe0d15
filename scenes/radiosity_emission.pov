// radiosity_emission.pov — isolates emission as a light source under
// radiosity: no light_source and a black background; a glowing sphere
// (emission 2, diffuse 0) lights a grey floor and back wall and a white
// cube beside it only through radiosity's sample rays, with two bounces.
// The emissive sphere itself is seen at emission * pigment.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity {
    pretrace_start 0.08 pretrace_end 0.02
    count 300 nearest_count 8 error_bound 0.4 recursion_limit 2
    low_error_factor 0.6
  }
}
camera { location <0, 2, -5> look_at <0, 0.8, 0> angle 60 }
plane { y, 0 pigment { rgb 0.7 } }
plane { z, 2 pigment { rgb 0.7 } }
sphere { <-0.8, 0.7, 0>, 0.7 pigment { rgb <1, 0.9, 0.6> } finish { emission 2 diffuse 0 } }
box { <0.5, 0, -0.5>, <1.5, 1, 0.5> rotate y*25 pigment { rgb 1 } finish { diffuse 0.9 } }
