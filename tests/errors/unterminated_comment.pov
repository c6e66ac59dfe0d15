sphere { 0, 1 }
/* start
   /* nested */ still open
