# Profile `report` (issue 15): the seed's I/O linearization as its code ran it (report sections 3.2 and 4.1.2):
# B 0.2 m ahead of the axle, gains (2, 1.5), y_d along the polyline of the nodes at a constant 0.15 m/s, and the
# switch to posture regulation with gains (0.8, 1.2, 1.5) once the axle is within 0.2 m of the goal. Loaded
# over controller_common.yaml and io_linearization.yaml.
gains: {k1: 2.0, k2: 1.5, b: 0.2}
reference: polyline
polyline_speed: 0.15       # m/s
switch_radius: 0.2         # m
final_gains: {k1: 0.8, k2: 1.2, k3: 1.5}
final_approach_timeout: 400.0   # s
