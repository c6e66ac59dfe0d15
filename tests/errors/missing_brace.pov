sphere { <0,0,0>, 1
  pigment { rgb 1 }
light_source { <0,0,-5> rgb 1 }
