# State of a controller (published on /controller/status on every change and at a low rate).
uint8 IDLE=0
uint8 TRACKING=1
uint8 FINAL_APPROACH=2
uint8 GOAL_REACHED=3
uint8 FAILED=4

Header header
string controller          # posture or iofl
uint8 state
string goal_id             # goal of the plan being executed (from /navigator/plan; empty for a bare /plan)
time plan_stamp            # header stamp of the plan being executed
uint32 waypoint_index      # index of the current target pose in the plan
float64 position_error     # m, to the final goal
float64 heading_error      # rad, to the goal yaw
uint32 steps               # control steps since the plan arrived
uint32 limited_steps       # of which the velocity limiter was active
float64 lower_bound_time   # s, lower bound of the time to goal for this plan from the pose it arrived at
string message             # reason for FAILED, or a short description
