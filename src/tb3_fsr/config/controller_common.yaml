# Parameters both controller nodes read (private namespace); the robot's velocity and acceleration limits come
# from burger.yaml, loaded under ~robot/ by launch/controller.launch. Every command goes through the core's
# velocity and acceleration limiters. One control step per /odom message (100 Hz in the simulator), with the
# pose of tf global_frame -> odom composed with that message's pose, at its stamp.
global_frame: map
base_frame: base_footprint
odom_timeout: 0.5        # wall s without /odom (at least 5 odometry periods) while driving -> zero, FAILED
status_rate: 2.0         # Hz, /controller/status besides every state change
max_time_gap: 0.1        # s; a longer gap between control steps stops the controller's clocks

goal_tolerance:          # GOAL_REACHED: one zero command, then silence until the next plan
  position: 0.005        # m
  heading_deg: 1.0
final_approach_timeout: 60.0  # s of final approach before FAILED with the errors in the message
rest:                    # GOAL_REACHED once the errors are within tolerance and /odom's twist within these
  linear: 0.002          # m/s
  angular: 0.01          # rad/s
  duration: 0.05         # s of both, while the zero is commanded (a reversal passes through zero for a step)
progress:                # TRACKING: no progress for timeout -> zero command, FAILED "no progress for N s at (x, y)"
  timeout: 10.0          # s (simulated); progress = the distance left along the plan down by `distance`
  distance: 0.01         # m              or the heading error down by `heading_deg`
  heading_deg: 1.0

# Final approach: the book's posture law (Siciliano et al. 11.6.2, WITH k1 in the omega law, which the
# seed's text drops; see include/tb3_fsr/control/posture_regulation.h) on the full goal pose. Measured with
# bench_controllers (96 start poses 0.8 m from the goal, exact arcs, Burger limits): these gains reach
# 5 mm and 1 deg within 13.1 s (median 9.3 s); the seed's (0.2, 1.2, 0.8) need up to 200 s (median 171 s)
# because the heading settles through the slow root of l^2 + k2 l + k1^2 k3 = 0 (-0.027 1/s).
final_gains: {k1: 1.0, k2: 3.0, k3: 2.0}

# Turns on the spot (waypoint mode at every vertex; the final heading once the position is within tolerance):
# omega = -turn_gain * heading error until below turn_tolerance_deg. The final turn follows a rest-to-rest
# heading profile at turn_acceleration (0.9 of the top turn rate) with that feedback on the error to it.
turn_gain: 4.0           # 1/s (8 oscillates on a drive with 0.15-0.3 s of lag: test_controllers_closed_loop)
turn_tolerance_deg: 0.2  # by the truth the final heading is this plus the localizer's error (up to 0.5 deg on the
                         # bookstore): 0.6 left 2 of 40 bench_localization runs over 1 deg
turn_acceleration: 3.0   # rad/s^2: farther out turns brake along omega^2 = 2 a |e| - (a / k)^2, within the
                         # robot's max_angular_accel 3.2, so the acceleration limiter never cuts a braking turn short
