// an identifier that was never declared
sphere { <0, 1, 0>, Radius }
