# Tolerance profile for a real TurtleBot3 (launch/controller.launch profile:=real_robot), loaded after the
# controller's own YAML: wheel odometry and a localiser cannot promise 5 mm, and a creeping final approach on
# carpet only wears the motors.
goal_tolerance:
  position: 0.03         # m
  heading_deg: 3.0
final_approach_timeout: 20.0
odom_timeout: 0.5        # wall s; the Burger's bringup publishes /odom at about 30 Hz
