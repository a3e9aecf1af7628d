# What a controller aimed at during one control step (published on /controller/reference).
Header header                  # stamp of the control step, frame_id map
string controller              # posture or iofl
geometry_msgs/Pose2D pose      # robot pose (base_footprint in map) used for this step
geometry_msgs/Pose2D desired   # desired pose (x_d, y_d, theta_d): current waypoint or goal
geometry_msgs/Point b_point            # point B (tracking controller; equals pose otherwise)
geometry_msgs/Point b_reference        # y_d(t) (tracking controller; desired position otherwise)
geometry_msgs/Vector3 b_reference_velocity  # y_d_dot(t)
float64 rho                    # distance to the desired position, m
float64 gamma                  # posture regulation angle, rad
float64 delta                  # posture regulation angle, rad
float64 position_error         # m, |p - p_d|
float64 heading_error          # rad, theta - theta_d normalised
float64 b_error                # m, |y - y_d| (tracking controller)
geometry_msgs/Twist command    # the limited command that was sent
bool limited                   # true when the limiter scaled the command
