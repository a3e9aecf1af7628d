# io_linearization node: I/O feedback linearization tracking of point B (seed section 3.2), then the final
# approach with the posture law (final_gains in controller_common.yaml). Loaded after controller_common.yaml.
gains:
  k1: 2.0                # 1/s, error gain along map x
  k2: 2.0                # 1/s, along map y
  b: 0.08                # m, B ahead of the wheel axle, inside the footprint (radius 0.105 m); with T^-1,
                         # |omega| <= |u| / b: 0.2 m/s of B sideways is 2.5 rad/s
# Time law of y_d(t) (include/tb3_fsr/control/trajectory.h): B runs along each segment shifted forward by b and on
# arcs of radius b around each vertex (a turn on the spot for the axle); every piece is a rest-to-rest
# trapezoidal profile. Speeds leave room under 0.22 m/s and 2.84 rad/s for the feedback term.
trajectory:
  max_speed: 0.20               # m/s on lines
  max_acceleration: 0.5         # m/s^2
  max_turn_rate: 2.5            # rad/s on arcs (wheel rim 0.08 * 2.5 = 0.2 m/s)
  max_turn_acceleration: 3.0    # rad/s^2 (within the robot's max_angular_accel 3.2, burger.yaml)
switch_distance: 0.01    # m, |y - y_d| at the trajectory's end before the switch to posture regulation
settle_timeout: 10.0     # s after the trajectory's end for B to get there, else FAILED
