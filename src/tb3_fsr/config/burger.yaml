# TurtleBot3 Burger constants; must match include/tb3_fsr/common/burger.h (checked by test_burger).
robot:
  radius: 0.105            # m, footprint disc
  wheel_separation: 0.160  # m
  wheel_radius: 0.033      # m
  max_linear: 0.22         # m/s
  max_angular: 2.84        # rad/s
  max_wheel_rim: 0.2272    # m/s, max_angular * wheel_separation / 2
  max_linear_accel: 2.5    # m/s^2, ROBOTIS turtlebot3_navigation2 velocity_smoother max_accel
  max_angular_accel: 3.2   # rad/s^2
