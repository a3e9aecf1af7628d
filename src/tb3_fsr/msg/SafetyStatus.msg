# The collision monitor's state (/safety/status, latched): on every change and at status_rate.
uint8 CLEAR=0      # commands pass unchanged
uint8 SLOWING=1    # the speed is cut (curvature kept): a laser return in the slow-down zone
uint8 STOPPED=2    # zero command: a return in the stop zone, or no /scan for scan_timeout

Header header
uint8 state
string reason               # why it is slowing or stopped (empty when clear)
float64 free_distance       # m the footprint could travel along the last command before a return (inf: none)
float64 stop_zone           # m, at the current speed: reaction, braking at the drive's limit, margin
float64 slow_zone           # m, the same at a comfortable deceleration
float64 speed_limit         # m/s allowed for that free travel (inf: none)
uint32 stops                # times it went to STOPPED from another state
