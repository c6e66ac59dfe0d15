// default_csg.pov — isolates #default with CSG: objects inside a union
// that carry no texture take the union's texture, not the #default one
// (FreeCAD's exports: union { mesh2 {...} ... texture {...} } after
// #default { finish { ambient 0 } }); an object with no texture at all
// gets the #default texture, and a texture without a finish gets the
// #default finish.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#default { finish { ambient 0 diffuse 0.5 } }
camera { location <0, 1, -6> look_at <0, 0.5, 0> }
light_source { <-3, 6, -6> color rgb 1 }
union {
  sphere { <-1.6, 0.5, 0>, 0.6 }
  box { <-0.9, 0, -0.5>, <-0.1, 1, 0.5> }
  texture { pigment { rgb <0.9, 0.6, 0.2> } finish { ambient 0.2 diffuse 0.8 } }
}
union {
  sphere { <0.6, 0.5, 0>, 0.5 }
  sphere { <1.7, 0.5, 0>, 0.5 pigment { rgb <0.2, 0.9, 0.3> } }
  pigment { rgb <0.3, 0.4, 1> }
}
sphere { <0, 1.8, 0>, 0.4 }
plane { y, 0 pigment { rgb 0.8 } }
