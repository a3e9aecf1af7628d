image: bookstore.pgm
resolution: 0.050000
origin: [-9.500000, -7.350000, 0.000000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

