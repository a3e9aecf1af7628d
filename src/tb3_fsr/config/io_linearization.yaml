# io_linearization node: I/O feedback linearization tracking of point B (seed section 3.2), then the final
# approach with the posture law (final_gains in controller_common.yaml). Loaded after controller_common.yaml.
gains:
  k1: 2.0                # 1/s, error gain along map x
  k2: 2.0                # 1/s, along map y
  b: 0.08                # m, B ahead of the wheel axle, inside the footprint (radius 0.105 m); with T^-1,
                         # |omega| <= |u| / b: 0.2 m/s of B sideways is 2.5 rad/s
# continuous: the axle drives a continuous path through the vertices, corners blended by clothoid pairs inside
# the /costmap's free cells, at the fastest speed within `trajectory` (include/tb3_fsr/control/
# continuous_trajectory.h); polyline: the seed's code, y_d along the vertices at polyline_speed.
reference: continuous
polyline_speed: 0.15     # m/s (reference: polyline)
# What the continuous reference may use of the Burger's limits (burger.yaml); the rest is room for feedback.
trajectory:
  max_speed: 0.215              # m/s (robot 0.22)
  max_wheel_rim: 0.22           # m/s, |v| + (d/2)|omega| (robot 0.2272)
  max_acceleration: 1.0         # m/s^2 (robot 2.5)
  max_turn_rate: 2.5            # rad/s (robot 2.84)
  max_turn_acceleration: 3.0    # rad/s^2, |a kappa + v^2 dkappa/ds| (robot 3.2)
# Corner blends (include/tb3_fsr/control/blended_route.h): the largest clothoid pair within max_deviation of
# the vertex whose cells are all free in /costmap; shorter than min_blend or sharper than max_turn_deg: the robot
# stops there and turns on the spot.
blend:
  max_deviation: 0.10    # m
  min_blend: 0.03        # m
  max_turn_deg: 170.0
  check_spacing: 0.01    # m
  shrink: 0.7
use_costmap: true        # check the blends against the planner's latched /costmap
switch_distance: 0.01    # m, |y - y_d| at the reference's end before the switch to posture regulation
switch_radius: 0.0       # m; > 0: also switch once the axle is this close to the goal (the seed: 0.2)
settle_timeout: 10.0     # s after the reference's end for B to get there, else FAILED
