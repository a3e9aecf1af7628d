# posture_regulation node: the book's posture law in waypoint mode (seed sections 3.1, 4.1.1). Loaded after
# controller_common.yaml. The robot turns on the spot towards each vertex, regulates to it with theta_des =
# the direction of the segment arriving at it, moves on when rho < switch_tolerance; at the last vertex the
# final approach regulates the goal pose (final_gains).
# Seed mode: gains and final_gains {k1: 0.2, k2: 1.2, k3: 0.8} (slow by design: v = k1 rho falls with rho, and
# the heading settles at -0.027 1/s; raise final_approach_timeout to 400 s). Defaults: measured, see
# controller_common.yaml and bench_controllers (median time 1.3x the lower bound on the benchmark routes).
gains: {k1: 1.0, k2: 3.0, k3: 2.0}
switch_tolerance: 0.02   # m
