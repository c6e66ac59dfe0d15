// mesh_basic.pov — mesh of flat and smooth triangles: a faceted octahedron
// (flat) with inside_vector, a smooth-shaded bumpy sheet from a loop, and
// a transformed copy of the octahedron.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.4, 0> angle 52 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 0.8, color rgb 0.3 } }
#declare Octa = mesh {
  triangle { <1, 0, 0>, <0, 1, 0>, <0, 0, 1> }
  triangle { <0, 0, 1>, <0, 1, 0>, <-1, 0, 0> }
  triangle { <-1, 0, 0>, <0, 1, 0>, <0, 0, -1> }
  triangle { <0, 0, -1>, <0, 1, 0>, <1, 0, 0> }
  triangle { <1, 0, 0>, <0, -1, 0>, <0, 0, 1> }
  triangle { <0, 0, 1>, <0, -1, 0>, <-1, 0, 0> }
  triangle { <-1, 0, 0>, <0, -1, 0>, <0, 0, -1> }
  triangle { <0, 0, -1>, <0, -1, 0>, <1, 0, 0> }
  inside_vector y
}
object { Octa rotate y*20 translate <-2.2, 0.2, 0.5> pigment { color rgb <1, 0.4, 0.3> } finish { phong 0.5 } }
object { Octa scale <0.5, 1.2, 0.5> rotate z*30 translate <2.3, 0.3, 0.8> pigment { color rgb <0.3, 0.5, 1> } }
#declare N = 12;
mesh {
  #declare I = 0;
  #while (I < N)
    #declare J = 0;
    #while (J < N)
      #declare X0 = I / N * 2 - 1; #declare X1 = (I + 1) / N * 2 - 1;
      #declare Z0 = J / N * 2 - 1; #declare Z1 = (J + 1) / N * 2 - 1;
      #declare P00 = <X0, 0.3 * sin(3 * X0) * cos(3 * Z0), Z0>;
      #declare P10 = <X1, 0.3 * sin(3 * X1) * cos(3 * Z0), Z1 - (Z1 - Z0)>;
      #declare P01 = <X0, 0.3 * sin(3 * X0) * cos(3 * Z1), Z1>;
      #declare P11 = <X1, 0.3 * sin(3 * X1) * cos(3 * Z1), Z1>;
      #declare N00 = <-0.9 * cos(3 * X0) * cos(3 * Z0), 1, 0.9 * sin(3 * X0) * sin(3 * Z0)>;
      #declare N10 = <-0.9 * cos(3 * X1) * cos(3 * Z0), 1, 0.9 * sin(3 * X1) * sin(3 * Z0)>;
      #declare N01 = <-0.9 * cos(3 * X0) * cos(3 * Z1), 1, 0.9 * sin(3 * X0) * sin(3 * Z1)>;
      #declare N11 = <-0.9 * cos(3 * X1) * cos(3 * Z1), 1, 0.9 * sin(3 * X1) * sin(3 * Z1)>;
      smooth_triangle { P00, N00, P10, N10, P11, N11 }
      smooth_triangle { P00, N00, P11, N11, P01, N01 }
      #declare J = J + 1;
    #end
    #declare I = I + 1;
  #end
  pigment { color rgb <0.3, 0.9, 0.4> } finish { phong 0.7 phong_size 50 }
  scale 1.1 translate <0, -0.2, -1.2>
}
