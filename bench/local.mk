# bench: benchmark targets (make bench)
