image: doorway.pgm
resolution: 0.025000
origin: [-6.025000, -4.025000, 0.000000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

