# Parameters of the planner node (loaded into its private namespace by launch/planner.launch).
planner: birrt                 # birrt | ompl_rrtconnect | ompl_rrtstar | ompl_prmstar
global_frame: map
tf_timeout: 0.5                # s to wait for a transform of a request pose given in another frame

# Costmap
inflation_radius: 0.20         # m: Burger radius 0.105 + grid discretisation + tracking margin
footprint_radius: 0.105        # m: a start inside the inflation whose footprint is free is accepted
allow_unknown: false           # unknown cells block (a goal there is GOAL_OCCUPIED)

# BiRRT (seed sections 2.2 and 4)
tree_size: 50                  # nodes per tree before the connection phase
step: 0.8                      # m, edge length while growing
max_connect_edge: 0.8          # m, longest edge of the greedy connection
connections: 8                 # 1 = the seed's single connection; K = multiple connections (8: bench_planner, equal length to RRTConnect)
roadmap_link_radius: 1.6       # m, also join tree nodes this close before A* (0 = the seed's roadmap)
shortcut: true                 # collision-checked shortcutting of the A* route
shortcut_spacing: 0.1          # m, resampling of the route before it is pulled tight
seed: 1                        # random seed: the same seed gives the same path

time_budget: 1.0               # s per request (TIMEOUT beyond it)
anytime_budget: 0.25           # s, fixed planning time of ompl_rrtstar / ompl_prmstar
ompl_range: 0.8                # m, OMPL tree step
