# The navigator's goals (latched /navigator/status): one message for every goal that ends and for the current
# goal on every change and at feedback_rate while it is active.
uint8 IDLE=0        # no goal yet
uint8 PLANNING=1    # accepted, waiting for its plan
uint8 DRIVING=2     # its plan is with the controller
uint8 SUCCEEDED=3
uint8 ABORTED=4     # message: the reason (planner status name and message, controller FAILED, ...)
uint8 PREEMPTED=5   # canceled, or replaced by a newer goal

Header header
string goal_id                  # the move_base action goal id
uint8 state
string message
geometry_msgs/PoseStamped goal  # in the global frame (zero before a goal was transformed)
time plan_stamp                 # header stamp of the /plan driving it (zero before)
float64 distance_remaining      # m: along the plan while driving, straight to the goal otherwise
uint32 replans                  # plans after the first for this goal (round obstacles the map does not have)
uint32 recoveries               # recoveries (stop, clear the obstacle layer, back off, replan) for this goal
float64 replan_ms               # wall ms of the latest replan's /planner/make_plan call (0 before one)
