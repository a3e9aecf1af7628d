# State of the localizer after each scan (published on /localization/status). The navigator aborts its goal
# with "localization lost" on LOST (which already means no accepted match for lost_timeout).
uint8 OK=0        # the scan matched the map and constrains every direction
uint8 DEGRADED=1  # the scan did not match, or left a direction to odometry (a corridor, too few returns)
uint8 LOST=2      # no accepted match for lost_timeout, no initial pose or no map: do not trust the pose

Header header              # stamp of the scan, frame_id map
uint8 state
float32 match_quality      # fraction of the returns used that lie on the map's surfaces (0..1)
uint32 returns             # usable returns of the scan
float32 constraint         # returns' worth of constraint in the weakest direction (near 0 in a corridor)
float32 time_since_match   # s since the last accepted match
time seeded                # when the estimate last started from an initial pose (~initial_pose, /initialpose)
bool searched              # a correlative search ran before the match (initial pose, recovery)
float32 cpu_ms             # CPU time of this update
string message
