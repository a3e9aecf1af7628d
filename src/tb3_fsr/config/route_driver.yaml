# Parameters of the route driver (private namespace): see scripts/route_driver. The Burger's limits
# (config/burger.yaml, loaded under robot/) cap the speeds.
rate: 20.0              # Hz (simulated time), command updates
waypoint_timeout: 60.0  # s (simulated time) to reach a waypoint before it is skipped
startup_timeout: 30.0   # s to wait for the robot's pose
max_linear: 0.22        # m/s
max_angular: 1.5        # rad/s, gentler than the Burger's 2.84 so turns do not smear the scans
k_linear: 1.0           # 1/s
k_angular: 2.5          # 1/s
turn_in_place: 0.5      # rad of heading error above which the robot turns on the spot
tolerance: 0.1          # m
map_frame: map
base_frame: base_footprint
save_service: /mapper/save
