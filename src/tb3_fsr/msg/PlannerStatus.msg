# Outcome of one planning request (latched /planner/status, and the response of /planner/make_plan).
uint8 OK=0
uint8 START_OCCUPIED=1
uint8 GOAL_OCCUPIED=2
uint8 OUTSIDE_MAP=3
uint8 INVALID_REQUEST=4
uint8 NO_PATH=5
uint8 TIMEOUT=6
uint8 NO_MAP=7
uint8 INVALID_MAP=8     # a /map the planner cannot use (message says why); it keeps planning on the last good one

Header header
string goal_id            # the navigation goal the request was for (the move_base action goal id; may be empty)
uint8 code
string message
string planner             # e.g. birrt, ompl_rrtconnect
float64 planning_time_ms   # time spent planning this request
float64 length             # m, length of the returned path (0 when none)
uint32 node_count          # vertices in all trees / roadmaps
bool obstacles_block      # START_OCCUPIED, GOAL_OCCUPIED or NO_PATH only because of the obstacle layer's marks:
                          # the request is feasible on the static map alone
