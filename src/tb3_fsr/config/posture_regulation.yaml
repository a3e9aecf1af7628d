# posture_regulation node: the book's posture law in waypoint mode (seed sections 3.1, 4.1.1). Loaded after
# controller_common.yaml. The robot turns on the spot towards each vertex, regulates to it with theta_des =
# the direction of the segment arriving at it, moves on when rho < switch_tolerance; at the last vertex the
# final approach regulates the goal pose (final_gains).
# Seed mode: gains and final_gains {k1: 0.2, k2: 1.2, k3: 0.8} (slow by design: v = k1 rho falls with rho, and
# the heading settles at -0.027 1/s; raise final_approach_timeout to 400 s). Defaults: measured with
# bench_controllers --queries 20 (20 planned routes and 7 fixed ones): k1 = 2 brakes into each vertex along a tail
# of time constant 1/k1: median time / lower bound 1.23 (worst 2.29), largest cross-track 7 mm; k1 = 1: 1.35
# (2.84), 12 mm; k1 = 3: 1.23 (2.51). Ending the turns towards the vertices at 1 to 3 deg rather than
# turn_tolerance_deg saves little (1.20 to 1.18) and strays 2 to 6 cm from the segments.
gains: {k1: 2.0, k2: 3.0, k3: 2.0}
switch_tolerance: 0.02   # m
