// radiosity_room.pov — isolates radiosity's colour bleeding: a closed white
// box room lit by one point light, its left wall red and its right wall
// green (boxes through the white walls, leaving no crevice); two white
// boxes stand on the floor.  With recursion_limit 1 the
// walls in shadow are lit only by light bounced once off the lit floor and
// walls, tinted red and green near the coloured walls.  Every ambient is
// ignored under radiosity (0.5 here to show it has no effect).
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity {
    pretrace_start 0.08 pretrace_end 0.02
    count 200 nearest_count 7 error_bound 0.3
    recursion_limit 1 low_error_factor 0.75 minimum_reuse 0.017
  }
}
#default { finish { ambient 0.5 diffuse 0.8 } }
camera { location <0, 2, -4.6> look_at <0, 1.6, 0> angle 70 }
light_source { <1.2, 3.6, -1.5> color rgb 1.2 }
box { <-3, 0, -5>, <3, 4, 3> inverse pigment { rgb 0.9 } }
box { <-3.1, -0.1, -5.1>, <-2.98, 4.1, 3.1> pigment { rgb <0.9, 0.1, 0.1> } }
box { <2.98, -0.1, -5.1>, <3.1, 4.1, 3.1> pigment { rgb <0.1, 0.8, 0.1> } }
box { <-1.8, 0, 0>, <-0.6, 2.2, 1.2> rotate y*15 pigment { rgb 0.9 } }
box { <0.4, 0, -1.2>, <1.4, 1, -0.2> rotate -y*20 pigment { rgb 0.9 } }
