image: bookstore.pgm
resolution: 0.025000
origin: [-9.650000, -7.550000, 0.000000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

