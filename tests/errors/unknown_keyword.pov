spher { 0, 1 }
