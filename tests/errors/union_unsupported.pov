union { sphere { 0, 1 } }
