# Parameters of the collision monitor node (private namespace; launch/collision_monitor.launch loads them with
# burger.yaml, whose robot/radius and robot/max_linear_accel size the footprint and the stop zone).
odom_frame: odom         # the fixed frame the returns are kept in between scans
slow_decel: 0.5          # m/s^2, comfortable braking: sizes the slow-down zone (the drive's limit sizes the stop zone)
stop_margin: 0.05        # m kept between the footprint and a laser return
reaction_time: 0.1       # s: command period, transport and the drive's delay, travelled before braking
scan_timeout: 0.5        # s without /scan -> zero commands
range: 2.0               # m: returns farther away are not considered
min_speed: 0.01          # m/s: a slower allowed speed stops the robot instead
at_rest: 0.02            # m/s: slower, a robot stopped for a return still turns on the spot as commanded
status_rate: 2.0         # Hz, /safety/status besides every change
lockstep_relay_timeout: 0.05  # wall s a lockstep answer waits for upstream commands that may have been lost
