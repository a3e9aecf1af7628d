# Parameters of the navigator node (private namespace; launch/navigator.launch loads them).
global_frame: map              # goals are transformed into this frame (tf, latest transform) or refused
robot_frame: base_footprint    # the start of each plan and the feedback pose
tf_timeout: 0.5                # s to wait for a transform
planner_wait: 10.0             # s to wait for /planner/make_plan before a goal aborts "planner unavailable"
feedback_rate: 5.0             # Hz: action feedback and /navigator/status while a goal is active
